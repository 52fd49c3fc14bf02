#include "speech_worker.hpp"

#include <algorithm>
#include <exception>

namespace rosto::kiosk {

namespace {
constexpr size_t kMaxGuesses = 12;
}

// What a kept utterance counts against the cache's bound.
size_t SpeechWorker::bytesOf(const Entry& entry) {
    return entry.utterance->samples.size() * sizeof(int16_t);
}

SpeechWorker::SpeechWorker(MakeSpeech make, core::WarningSink warn, size_t maxBytes)
    : make_(std::move(make)),
      warn_(std::move(warn)),
      maxBytes_(maxBytes),
      thread_([this](std::stop_token stop) { run(stop); }) {}

SpeechWorker::~SpeechWorker() {
    {
        const std::lock_guard<std::mutex> lock(mutex_);
        abandon_.request_stop();
    }
    thread_.request_stop();
    wake_.notify_all();
}

std::list<SpeechWorker::Entry>::iterator SpeechWorker::find(const std::string& text, bool slow) {
    return std::find_if(cache_.begin(), cache_.end(),
                        [&](const Entry& e) { return e.text == text && e.slow == slow; });
}

void SpeechWorker::request(const std::string& text, bool slow, bool personal) {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (find(text, slow) != cache_.end()) {
        return;
    }
    const Job job{text, slow, true, personal};
    if (working_ && *working_ == job) {
        working_->wanted = true;
        return;
    }
    std::erase(queue_, job);
    queue_.push_front(job);
    if (working_ && !working_->wanted) {
        abandon_.request_stop();  // a guess gives way to what is wanted now
    }
    wake_.notify_all();
}

void SpeechWorker::prefetch(const std::vector<Text>& texts, bool slow) {
    const std::lock_guard<std::mutex> lock(mutex_);
    std::erase_if(queue_, [](const Job& j) { return !j.wanted; });
    size_t added = 0;
    for (const auto& [text, personal] : texts) {
        const Job job{text, slow, false, personal};
        if (added < kMaxGuesses && !text.empty() && find(text, slow) == cache_.end() &&
            std::find(queue_.begin(), queue_.end(), job) == queue_.end() &&
            !(working_ && *working_ == job)) {
            queue_.push_back(job);
            ++added;
        }
    }
    wake_.notify_all();
}

std::shared_ptr<const synth::Utterance> SpeechWorker::ready(const std::string& text, bool slow) {
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto it = find(text, slow);
    if (it == cache_.end()) {
        return nullptr;
    }
    cache_.splice(cache_.begin(), cache_, it);  // most recently used
    return cache_.front().utterance;
}

bool SpeechWorker::failed(const std::string& text, bool slow) {
    const std::lock_guard<std::mutex> lock(mutex_);
    const Job job{text, slow, true};
    const auto it = std::find(failures_.begin(), failures_.end(), job);
    if (it == failures_.end()) {
        return false;
    }
    failures_.erase(it);
    return true;
}

void SpeechWorker::forgetPersonal() {
    const std::lock_guard<std::mutex> lock(mutex_);
    std::erase_if(queue_, [](const Job& j) { return j.personal; });
    std::erase_if(failures_, [](const Job& j) { return j.personal; });
    if (working_ && working_->personal) {
        abandon_.request_stop();  // not kept when it is done
        working_.reset();         // and a request for the same text now is made anew
    }
    for (auto it = cache_.begin(); it != cache_.end();) {
        if (it->personal) {
            cacheBytes_ -= bytesOf(*it);
            it = cache_.erase(it);
        } else {
            ++it;
        }
    }
}

size_t SpeechWorker::kept(bool personalOnly) const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return static_cast<size_t>(std::count_if(
        cache_.begin(), cache_.end(), [&](const Entry& e) { return e.personal || !personalOnly; }));
}

size_t SpeechWorker::made() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return made_;
}

void SpeechWorker::keep(Entry entry) {
    cacheBytes_ += bytesOf(entry);
    cache_.push_front(std::move(entry));
    while (cacheBytes_ > maxBytes_ && cache_.size() > 1) {
        cacheBytes_ -= bytesOf(cache_.back());
        cache_.pop_back();
    }
}

void SpeechWorker::run(std::stop_token stop) {
    std::unique_ptr<synth::SpeechSource> sources[2];
    for (;;) {
        Job job;
        std::stop_token abandoned;
        {
            std::unique_lock<std::mutex> lock(mutex_);
            wake_.wait(lock, stop, [this] { return !queue_.empty(); });
            if (stop.stop_requested()) {
                return;
            }
            job = queue_.front();
            queue_.pop_front();
            working_ = job;
            abandon_ = std::stop_source();
            abandoned = abandon_.get_token();
        }
        std::shared_ptr<synth::Utterance> made;
        std::string error;
        try {
            auto& source = sources[job.slow ? 1 : 0];
            if (!source) {
                source = make_(job.slow);
            }
            made = std::make_shared<synth::Utterance>(source->speak(job.text, abandoned));
        } catch (const std::exception& e) {
            error = e.what();
        }
        const std::lock_guard<std::mutex> lock(mutex_);
        const bool wanted = working_ && working_->wanted;
        working_.reset();
        if (abandoned.stop_requested()) {
            continue;  // cut short: not kept
        }
        if (made) {
            ++made_;
            keep({job.text, job.slow, job.personal, std::move(made)});
        } else if (wanted) {
            failures_.push_back({job.text, job.slow, true, job.personal});
            if (warn_) {
                warn_("speech: " + error + "; shown as captions only");
            }
        }
    }
}

}  // namespace rosto::kiosk
