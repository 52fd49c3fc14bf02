#pragma once

// Speech made ahead of need, in a thread of its own: what the kiosk must say now goes first,
// then what it will likely say next (the replies to each option on the screen), so that most
// prompts are ready before they are asked for. Ready utterances are kept (a bounded cache, the
// least recently used dropped first), so "Repetir" and the prompts a session returns to cost
// nothing.

#include <condition_variable>
#include <deque>
#include <functional>
#include <list>
#include <memory>
#include <mutex>
#include <optional>
#include <stop_token>
#include <string>
#include <thread>
#include <vector>

#include "rosto/core/log.hpp"
#include "rosto/synth/speech.hpp"

namespace rosto::kiosk {

class SpeechWorker {
  public:
    // Called in the worker thread, once per style, when first needed.
    using MakeSpeech = std::function<std::unique_ptr<synth::SpeechSource>(bool slow)>;

    SpeechWorker(MakeSpeech make, core::WarningSink warn, size_t maxBytes = 16u << 20);
    ~SpeechWorker();
    SpeechWorker(const SpeechWorker&) = delete;
    SpeechWorker& operator=(const SpeechWorker&) = delete;

    // A text to say, and whether it carries something of the customer (a slot's value, a
    // read-back): such speech is forgotten when the customer's session ends.
    struct Text {
        std::string text;
        bool personal = false;
    };

    // Wanted now: before every guess; a guess being made is abandoned for it.
    void request(const std::string& text, bool slow, bool personal = false);
    // Likely next: made when nothing is wanted now; replaces the earlier guesses.
    void prefetch(const std::vector<Text>& texts, bool slow);
    // Drops every ready, queued or half-made utterance that carries something of the customer.
    void forgetPersonal();
    // Ready utterances kept, personal ones among them (for tests).
    size_t kept(bool personalOnly) const;
    // The utterance for `text` if it is ready.
    std::shared_ptr<const synth::Utterance> ready(const std::string& text, bool slow);
    // True (once) when `text` could not be made: the kiosk goes on with captions.
    bool failed(const std::string& text, bool slow);
    // Utterances made so far (for the stats).
    size_t made() const;

  private:
    struct Job {
        std::string text;
        bool slow = false;
        bool wanted = false;  // requested, not guessed
        bool personal = false;
        bool operator==(const Job& o) const { return text == o.text && slow == o.slow; }
    };
    struct Entry {
        std::string text;
        bool slow = false;
        bool personal = false;
        std::shared_ptr<const synth::Utterance> utterance;
    };

    void run(std::stop_token stop);
    std::list<Entry>::iterator find(const std::string& text, bool slow);
    void keep(Entry entry);
    static size_t bytesOf(const Entry& entry);

    MakeSpeech make_;
    core::WarningSink warn_;
    size_t maxBytes_;
    mutable std::mutex mutex_;
    std::condition_variable_any wake_;
    std::deque<Job> queue_;
    std::optional<Job> working_;
    std::stop_source abandon_;  // of the job being made
    std::list<Entry> cache_;    // most recently used first
    size_t cacheBytes_ = 0;
    std::vector<Job> failures_;
    size_t made_ = 0;
    std::jthread thread_;  // last: started when everything above exists
};

}  // namespace rosto::kiosk
