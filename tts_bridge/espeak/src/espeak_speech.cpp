#include "rosto/espeak/espeak_speech.hpp"

#include <espeak-ng/espeak_ng.h>
#include <espeak-ng/speak_lib.h>

#include <mutex>
#include <stdexcept>

#include "rosto/core/error.hpp"
#include "rosto/core/utf8.hpp"
#include "rosto/tts_bridge/normalize.hpp"

namespace rosto::espeak {

namespace {

// The state of one synthesis, reached from eSpeak's C callback.
struct Job {
    std::vector<int16_t>* samples = nullptr;
    std::vector<RawPhoneme>* phonemes = nullptr;
    std::vector<std::pair<int, int>>* words = nullptr;  // (1-based character position, characters)
    std::vector<long>* wordSamples = nullptr;
    long sampleOffset = 0;  // samples of earlier sentences
    int sampleRate = 0;
    std::stop_token stop;
    bool cancelled = false;
};

std::mutex& engineMutex() {
    static std::mutex m;
    return m;
}

Job* g_job = nullptr;  // guarded by engineMutex()

int onSynth(short* wav, int count, espeak_EVENT* events) {
    Job* job = g_job;
    if (job == nullptr) {
        return 1;
    }
    if (job->stop.stop_requested()) {
        job->cancelled = true;
        return 1;  // tells eSpeak to abort this synthesis
    }
    if (wav != nullptr && count > 0) {
        job->samples->insert(job->samples->end(), wav, wav + count);
    }
    for (espeak_EVENT* e = events; e != nullptr && e->type != espeakEVENT_LIST_TERMINATED; ++e) {
        const double ms =
            1000.0 * static_cast<double>(job->sampleOffset + e->sample) / job->sampleRate;
        if (e->type == espeakEVENT_PHONEME) {
            job->phonemes->push_back({e->id.string, ms});
        } else if (e->type == espeakEVENT_WORD) {
            job->words->emplace_back(e->text_position, e->length);
            job->wordSamples->push_back(job->sampleOffset + e->sample);
        }
    }
    return 0;
}

int initialiseEngine() {
    static int sampleRate = [] {
        const int rate = espeak_Initialize(AUDIO_OUTPUT_SYNCHRONOUS, 0, nullptr,
                                           espeakINITIALIZE_PHONEME_EVENTS);
        if (rate > 0) {
            espeak_SetSynthCallback(onSynth);
        }
        return rate;
    }();
    if (sampleRate <= 0) {
        throw std::runtime_error(
            "eSpeak NG could not start (is the espeak-ng-data package installed?)");
    }
    return sampleRate;
}

// eSpeak NG's own words for what went wrong ("voice does not exist", "not enough memory").
std::string statusText(espeak_ng_STATUS status) {
    char text[256] = {};
    espeak_ng_GetStatusCodeMessage(status, text, sizeof text);
    return text;
}

// Byte offset of the 1-based character position `chars` in UTF-8 `s` (eSpeak NG counts
// characters from 1).
size_t byteOfCharacter(const std::string& s, size_t chars) {
    return chars == 0 ? s.size() : core::utf8::byteOfCodePoint(s, chars - 1);
}

size_t bytesOfCharacters(const std::string& s, size_t from, size_t chars) {
    return core::utf8::byteOfCodePoint(std::string_view(s).substr(from), chars);
}

bool isBlank(char c) {
    return c == ' ' || c == '\n' || c == '\t' || c == '\r';
}

}  // namespace

std::string sanitizeForSpeech(const std::string& text, const core::WarningSink& warn) {
    std::string out;
    size_t dropped = 0;
    for (size_t i = 0; i < text.size();) {
        size_t next = i;
        const int32_t decoded = core::utf8::decodeOne(text, next);
        if (decoded < 0) {
            ++dropped;
            i += 1;
            continue;
        }
        const auto cp = static_cast<uint32_t>(decoded);
        const size_t length = next - i;
        const bool control = cp < 0x20 || (cp >= 0x7F && cp < 0xA0);
        const bool pictograph = (cp >= 0x1F000 && cp <= 0x1FAFF) ||
                                (cp >= 0x2600 && cp <= 0x27BF) || (cp >= 0x2B00 && cp <= 0x2BFF) ||
                                cp == 0x200D || (cp >= 0xFE00 && cp <= 0xFE0F) ||
                                (cp >= 0xE000 && cp <= 0xF8FF) || cp == 0xFFFD;
        if (control && (cp == '\n' || cp == '\t' || cp == '\r')) {
            out += ' ';  // line breaks are spaces to the listener
        } else if (control || pictograph) {
            ++dropped;
        } else {
            out.append(text, i, length);
        }
        i += length;
    }
    if (dropped > 0 && warn) {
        warn("dropped " + std::to_string(dropped) + " character" + (dropped == 1 ? "" : "s") +
             " that cannot be spoken (emoji, symbols or control characters)");
    }
    return out;
}

std::vector<std::pair<size_t, size_t>> splitSentences(const std::string& text, size_t maxBytes) {
    std::vector<std::pair<size_t, size_t>> out;
    size_t begin = 0;
    const auto emit = [&](size_t end) {
        while (begin < end && isBlank(text[begin])) {
            ++begin;
        }
        if (end > begin) {
            out.emplace_back(begin, end - begin);
        }
        begin = end;
    };
    for (size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        const bool ends = (c == '.' || c == '!' || c == '?' || c == ';') &&
                          (i + 1 == text.size() || isBlank(text[i + 1]));
        if (ends) {
            emit(i + 1);
        } else if (i - begin >= maxBytes && isBlank(c)) {
            emit(i);
        }
    }
    emit(text.size());
    return out;
}

EspeakSpeech::EspeakSpeech(std::shared_ptr<const tts_bridge::Normalizer> normalizer,
                           VoiceSettings settings, core::WarningSink warn,
                           PhonemeMapOptions mapping)
    : normalizer_(std::move(normalizer)),
      settings_(std::move(settings)),
      warn_(std::move(warn)),
      mapping_(mapping) {
    if (!normalizer_) {
        throw std::invalid_argument("EspeakSpeech needs a text normaliser");
    }
}

synth::Utterance EspeakSpeech::speak(const std::string& text, std::stop_token stop) {
    const std::string written = sanitizeForSpeech(text, warn_);
    const tts_bridge::NormalizedText normalized = normalizer_->normalize(written);
    const std::string& spoken = normalized.text;
    const auto sentences = splitSentences(spoken);
    if (sentences.empty()) {
        throw core::InputError(
            "nothing to say: the text is empty or has only characters that cannot be spoken");
    }

    std::lock_guard lock(engineMutex());
    const int sampleRate = initialiseEngine();
    const std::string name =
        settings_.voice + (settings_.variant.empty() ? "" : "+" + settings_.variant);
    if (const espeak_ng_STATUS status = espeak_ng_SetVoiceByName(name.c_str()); status != ENS_OK) {
        throw std::runtime_error("eSpeak NG has no voice '" + name + "': " + statusText(status) +
                                 " (is espeak-ng-data installed?)");
    }
    espeak_SetParameter(espeakRATE,
                        std::clamp(settings_.rateWpm, espeakRATE_MINIMUM, espeakRATE_MAXIMUM), 0);
    espeak_SetParameter(espeakPITCH, std::clamp(settings_.pitch, 0, 100), 0);
    espeak_SetParameter(espeakVOLUME, std::clamp(settings_.volume, 0, 200), 0);

    synth::Utterance u;
    u.sampleRate = sampleRate;
    u.text = written;
    std::vector<RawPhoneme> phonemes;
    Job job;
    job.samples = &u.samples;
    job.phonemes = &phonemes;
    job.sampleRate = sampleRate;
    job.stop = stop;
    g_job = &job;
    struct Reset {
        ~Reset() { g_job = nullptr; }
    } reset;

    for (size_t k = 0; k < sentences.size(); ++k) {
        const auto [offset, length] = sentences[k];
        const std::string sentence = spoken.substr(offset, length);
        // Synthesised one by one, sentences need their closing pause; the utterance's last does
        // not.
        const unsigned flags = espeakCHARS_UTF8 | (k + 1 < sentences.size() ? espeakENDPAUSE : 0u);
        std::vector<std::pair<int, int>> words;
        std::vector<long> wordSamples;
        job.words = &words;
        job.wordSamples = &wordSamples;
        job.sampleOffset = static_cast<long>(u.samples.size());
        const espeak_ng_STATUS result = espeak_ng_Synthesize(
            sentence.c_str(), sentence.size() + 1, 0, POS_CHARACTER, 0, flags, nullptr, nullptr);
        if (job.cancelled || stop.stop_requested()) {
            throw synth::SpeechCancelled();
        }
        if (result != ENS_OK) {
            throw std::runtime_error("eSpeak NG failed to synthesise a sentence: " +
                                     statusText(result));
        }
        for (size_t w = 0; w < words.size(); ++w) {
            if (words[w].second <= 0) {
                continue;  // eSpeak ends some clauses with an empty word
            }
            const size_t start = byteOfCharacter(sentence, static_cast<size_t>(words[w].first));
            const size_t bytes =
                bytesOfCharacters(sentence, start, static_cast<size_t>(words[w].second));
            const auto [origin, originLength] = normalized.originalSpan(offset + start, bytes);
            // Several spoken words of one expanded token ("mil duzentos") share its caption span.
            if (!u.words.empty() && u.words.back().textOffset == origin &&
                u.words.back().textLength == originLength) {
                continue;
            }
            u.words.push_back(
                {origin, originLength, 1000.0 * static_cast<double>(wordSamples[w]) / sampleRate});
        }
    }
    u.phones = mapEspeakPhonemes(phonemes, u.audioMs(), warn_, mapping_);
    return u;
}

}  // namespace rosto::espeak
