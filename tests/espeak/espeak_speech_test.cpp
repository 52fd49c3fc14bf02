// The real eSpeak NG engine, pt-br voice.

#include "rosto/espeak/espeak_speech.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "rosto/synth/phone_symbol.hpp"
#include "support/pitch.hpp"
#include "support/speech.hpp"
#include "support/tables.hpp"

#include <cmath>
#include <set>
#include <thread>

#include "rosto/core/error.hpp"
#include "rosto/core/text.hpp"
#include "rosto/synth/phonetic_tables.hpp"
#include "rosto/synth/viseme_track.hpp"

namespace rosto::espeak {
namespace {

using ::testing::HasSubstr;

const synth::PhoneticTables& tables() {
    return test::shippedTables();
}

std::vector<std::string> symbolsOf(const synth::Utterance& u) {
    std::vector<std::string> s;
    for (const auto& p : u.phones.phones) {
        s.push_back(p.symbol);
    }
    return s;
}

bool containsRun(const std::vector<std::string>& haystack, const std::vector<std::string>& needle) {
    return std::search(haystack.begin(), haystack.end(), needle.begin(), needle.end()) !=
           haystack.end();
}

TEST(Espeak, DurationsAddUpToTheAudioLength) {
    EspeakSpeech speech = test::speech();
    const synth::Utterance u =
        speech.speak("Olá, bom dia. Em que posso ajudar? Seu voo sai às 14h30.");
    EXPECT_EQ(u.sampleRate, 22050);
    ASSERT_FALSE(u.samples.empty());
    ASSERT_FALSE(u.phones.phones.empty());
    double clock = 0;
    for (const auto& p : u.phones.phones) {
        EXPECT_NEAR(p.startMs, clock, 1e-6);
        EXPECT_GE(p.durationMs, 0);
        clock += p.durationMs;
    }
    EXPECT_NEAR(clock, u.audioMs(), 1e-6);
    EXPECT_GT(u.audioMs(), 3000);
    // every phone is one the viseme tables accept
    EXPECT_NO_THROW(synth::buildVisemeTrack(u.phones, tables()));
}

TEST(Espeak, FilhoYieldsPalatalL) {
    EspeakSpeech speech = test::speech();
    const auto s = symbolsOf(speech.speak("filho"));
    EXPECT_TRUE(containsRun(s, {"f", "i", "ʎ", "ʊ"})) << ::testing::PrintToString(s);
}

TEST(Espeak, FoiYieldsOThenGlide) {
    EspeakSpeech speech = test::speech();
    const auto s = symbolsOf(speech.speak("foi"));
    EXPECT_TRUE(containsRun(s, {"f", "o", "ɪ"})) << ::testing::PrintToString(s);
}

TEST(Espeak, CoversEveryBrazilianPortugueseSoundOfAWordList) {
    // Words chosen so that, together, they exercise every group of the phonetic tables.
    EspeakSpeech speech = test::speech();
    const synth::Utterance u = speech.speak(
        "pato bala mala faca vaca tatu dado nada sapo zebra lata chave janela tia dia "
        "filho ninho casa gato rato carro porta mar pé avó ovo uva mãe pão bom um lindo "
        "sim pai céu foi mundial banco");
    const auto track = synth::buildVisemeTrack(u.phones, tables());
    std::set<std::string> groups;
    for (const auto& pv : track.phones) {
        groups.insert(tables().groupOf(pv.phone).representative);
    }
    for (const char* g : {"p", "f", "t", "s", "l", "ʃ", "ʎ", "k", "ɾ", "i",
                          "e", "ɛ", "a", "ɐ", "o", "u", "ɔ", "ɪ", "ʊ", "#"}) {
        EXPECT_TRUE(groups.count(
            tables().groups()[*tables().findGroup(synth::normalizePhoneSymbol(g))].representative))
            << "no phone of group " << g;
    }
}

TEST(Espeak, WordsCarryOffsetsIntoTheWrittenText) {
    EspeakSpeech speech = test::speech();
    const std::string text = "Pague R$ 12,90 às 9h, João.";
    const synth::Utterance u = speech.speak(text);
    EXPECT_EQ(u.text, text);
    std::vector<std::string> words;
    double last = -1;
    for (const auto& w : u.words) {
        words.push_back(text.substr(w.textOffset, w.textLength));
        EXPECT_GE(w.startMs, last);
        last = w.startMs;
    }
    EXPECT_EQ(words, (std::vector<std::string>{"Pague", "R$ 12,90", "às", "9h", "João"}));
}

TEST(Espeak, MarkupCharactersAreSpokenAsText) {
    EspeakSpeech speech = test::speech();
    // In SSML mode "<b>" would vanish and "&" would start an entity; here they are read.
    const synth::Utterance plain = speech.speak("a b");
    const synth::Utterance markup = speech.speak("a <b> & \"b\"");
    EXPECT_GT(markup.audioMs(), plain.audioMs() + 300);
}

TEST(Espeak, EmptyTextIsNothingToSay) {
    EspeakSpeech speech = test::speech();
    for (const char* empty : {"", "   \n\t ", "😀🙂"}) {
        try {
            speech.speak(empty);
            FAIL() << "no error for '" << empty << "'";
        } catch (const core::InputError& e) {
            EXPECT_THAT(e.what(), HasSubstr("nothing to say"));
        }
    }
}

TEST(Espeak, UnspeakableCharactersAreDroppedWithAWarning) {
    std::vector<std::string> warnings;
    EspeakSpeech speech = test::speech({}, [&](const std::string& w) { warnings.push_back(w); });
    const synth::Utterance u = speech.speak("Bom dia 😀\x07!");
    EXPECT_GT(u.audioMs(), 300);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_THAT(warnings[0], HasSubstr("dropped 2 characters"));
}

TEST(Espeak, LongTextIsSynthesisedWhole) {
    std::string text;
    int sentences = 0;
    while (text.size() < 10000) {
        text += "Frase número " + std::to_string(++sentences) + ", para testar um texto longo. ";
    }
    EspeakSpeech speech = test::speech();
    const synth::Utterance u = speech.speak(text);
    // every sentence was spoken: the last number's words are in the captions
    ASSERT_FALSE(u.words.empty());
    const auto& last = u.words.back();
    EXPECT_GT(last.textOffset, text.size() - 60);
    EXPECT_GT(u.audioMs(), sentences * 1500.0);
    EXPECT_NEAR(u.phones.endMs(), u.audioMs(), 1e-6);
}

TEST(Espeak, CancellationStopsSynthesis) {
    std::string text;
    for (int i = 0; i < 200; ++i) {
        text += "Esta frase nunca deveria terminar de ser dita. ";
    }
    EspeakSpeech speech = test::speech();
    std::stop_source stop;
    std::thread canceller([&] {
        std::this_thread::sleep_for(std::chrono::milliseconds(30));
        stop.request_stop();
    });
    EXPECT_THROW(speech.speak(text, stop.get_token()), synth::SpeechCancelled);
    canceller.join();
    // the engine is usable afterwards
    EXPECT_GT(speech.speak("ok").audioMs(), 100);
    std::stop_source already;
    already.request_stop();
    EXPECT_THROW(speech.speak("olá", already.get_token()), synth::SpeechCancelled);
}

TEST(Espeak, VoiceSettingsChangeTheSpeech) {
    EspeakSpeech slow = test::speech({"pt-br", "", 100, 50, 100});
    EspeakSpeech fast = test::speech({"pt-br", "", 300, 50, 100});
    const std::string text = "Bom dia, em que posso ajudar?";
    EXPECT_GT(slow.speak(text).audioMs(), 1.8 * fast.speak(text).audioMs());
}

TEST(Espeak, ConcurrentCallersAreSerialised) {
    EspeakSpeech speech = test::speech();
    // eSpeak carries a little state between utterances (lengths vary by a fraction of a ms),
    // so check integrity rather than equality: no utterance corrupted by another.
    std::vector<synth::Utterance> results(4);
    std::vector<std::thread> threads;
    for (int i = 0; i < 4; ++i) {
        threads.emplace_back([&, i] { results[i] = speech.speak("um dois três quatro"); });
    }
    for (auto& t : threads) {
        t.join();
    }
    for (const auto& u : results) {
        EXPECT_NEAR(u.audioMs(), results[0].audioMs(), 0.01 * results[0].audioMs());
        EXPECT_NEAR(u.phones.endMs(), u.audioMs(), 1e-6);
        EXPECT_EQ(u.words.size(), 4u);
    }
}

TEST(SplitSentences, OnPunctuationAndLongRuns) {
    const auto s = splitSentences("Olá. Tudo bem? Sim! 3.5 e fim");
    ASSERT_EQ(s.size(), 4u);
    EXPECT_EQ(s[3].first, 21u);  // "Olá. " is 6 bytes: á takes two
    const auto longRun = splitSentences(std::string(50, 'a') + " " + std::string(50, 'b'), 40);
    EXPECT_EQ(longRun.size(), 2u);
}

// The measure itself, on tones of known pitch, so that the voice tests below can fail only for
// the voice.
TEST(MedianF0, MeasuresKnownTones) {
    for (const double hz : {110.0, 206.0, 250.0}) {
        std::vector<int16_t> tone(22050);
        for (size_t i = 0; i < tone.size(); ++i) {
            const double t = static_cast<double>(i) / 22050;
            tone[i] = static_cast<int16_t>(6000 * std::sin(2 * M_PI * hz * t) +
                                           2000 * std::sin(2 * M_PI * 2 * hz * t));
        }
        EXPECT_NEAR(test::medianF0(tone, 22050), hz, hz * 0.03) << hz;
    }
    EXPECT_EQ(test::medianF0(std::vector<int16_t>(22050, 0), 22050), 0);
}

// A woman's voice for a woman's face: the female3 variant speaks in the usual female range, and
// the phone timing stays exact (the phones add up to the audio, so the mouth stays in sync).
TEST(Espeak, TheFemaleVariantIsInTheFemaleRangeWithExactTiming) {
    const std::string text = "Bom dia! Eu sou a Ana. Digite o número da sua conta e confirme.";
    const synth::Utterance man = test::speech().speak(text);
    const synth::Utterance woman = test::speech({"pt-br", "f3", 165, 50, 100}).speak(text);
    const double f0 = test::medianF0(woman.samples, woman.sampleRate);
    EXPECT_GE(f0, 165);
    EXPECT_LE(f0, 255);
    EXPECT_LT(test::medianF0(man.samples, man.sampleRate), 140);
    double sum = 0;
    for (const auto& p : woman.phones.phones) {
        sum += p.durationMs;
    }
    EXPECT_NEAR(sum, woman.audioMs(), 1e-6);
    EXPECT_EQ(woman.phones.phones.size(), man.phones.phones.size()) << "the same phones";
}

}  // namespace
}  // namespace rosto::espeak
