// rosto soak: the whole per-utterance path of the kiosk, many times in one process, with the
// resident memory sampled, so that a leak shows as growth long before a terminal runs out.

#include <algorithm>
#include <array>
#include <cstdio>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <thread>

#include "commands.hpp"
#include "rosto/audio_output/portaudio_player.hpp"
#include "rosto/core/frame_rate.hpp"
#include "rosto/core/log.hpp"
#include "rosto/core/process.hpp"
#include "rosto/core/text.hpp"
#include "rosto/playback/speech_in_sync.hpp"
#include "rosto/synth/viseme_track.hpp"

namespace rosto::cli {

namespace {

long residentKb() {
    return static_cast<long>(core::processStatusKb("VmRSS"));
}

// Varied kiosk sentences: greetings, amounts, flight codes, dates, times, long codes, so that
// every normaliser rule and most visemes are exercised with numbers that change each time.
class SentenceMaker {
  public:
    explicit SentenceMaker(unsigned seed) : random_(seed) {}

    std::string next() {
        switch (pick(10)) {
            case 0:
                return "Olá, bom dia! Em que posso ajudar?";
            case 1:
                return "O seu saldo é de R$ " + amount() + ".";
            case 2:
                return "Saque de R$ " + std::to_string(pick(50) * 10 + 10) + ",00 confirmado.";
            case 3: {
                static const std::array<const char*, 6> cities = {"Recife",       "Belo Horizonte",
                                                                  "Porto Alegre", "São Luís",
                                                                  "Manaus",       "Florianópolis"};
                return "O voo " + letters(2) + " " + std::to_string(pick(9000) + 100) + " para " +
                       cities[static_cast<size_t>(pick(6))] + " sai às " + clock() + ", portão " +
                       std::to_string(pick(40) + 1) + ".";
            }
            case 4:
                return "Sua consulta está marcada para o dia " + std::to_string(pick(28) + 1) +
                       "/" + std::to_string(pick(12) + 1) + "/" + std::to_string(2026 + pick(3)) +
                       " às " + clock() + ".";
            case 5:
                return "Anote o protocolo " + digits(6 + pick(12)) + ", por favor.";
            case 6:
                return "Digite a sua senha de " + std::to_string(4 + pick(3)) +
                       " dígitos e aperte confirmar.";
            case 7:
                return "Deseja imprimir o comprovante? Toque em sim ou em não.";
            case 8:
                return "Há " + std::to_string(pick(3000)) + " pessoas na fila; a espera é de " +
                       std::to_string(pick(59) + 1) + " minutos.";
            default:
                return "Obrigada e até logo! Não se esqueça do seu cartão.";
        }
    }

  private:
    int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(random_); }
    std::string digits(int n) {
        std::string s;
        for (int i = 0; i < n; ++i) {
            s += static_cast<char>('0' + pick(10));
        }
        return s;
    }
    std::string letters(int n) {
        std::string s;
        for (int i = 0; i < n; ++i) {
            s += static_cast<char>('A' + pick(26));
        }
        return s;
    }
    std::string amount() {
        std::string whole = std::to_string(pick(1000000));
        for (int i = static_cast<int>(whole.size()) - 3; i > 0; i -= 3) {
            whole.insert(static_cast<size_t>(i), ".");
        }
        const int cents = pick(100);
        return whole + (cents < 10 ? ",0" : ",") + std::to_string(cents);
    }
    std::string clock() {
        const int minutes = pick(60);
        return std::to_string(pick(24)) + (minutes < 10 ? "h0" : "h") + std::to_string(minutes);
    }

    std::mt19937 random_;
};

// One utterance as the kiosk shows it: SpeechInSync stepped once a frame, the mouth drawn with
// the lead it has learnt; `bargeIn` stops it half-way, as a touch would. The frames drawn.
long speakAsTheKioskDoes(playback::SpeechInSync& sync, const synth::Utterance& u,
                         synth::VisemeTrack track, double fps, bool bargeIn,
                         synth::RgbaImage& mouth) {
    using std::chrono::steady_clock;
    const core::Millis half(u.audioMs() / 2);
    const auto period =
        std::chrono::duration_cast<steady_clock::duration>(core::framePeriodAt(fps));
    // a device whose clock never advances must not hold the soak for ever
    const auto deadline = steady_clock::now() + std::chrono::duration_cast<steady_clock::duration>(
                                                    core::Millis(track.endMs) + core::Seconds(5));
    sync.start(u, std::move(track));
    auto next = steady_clock::now();
    long frames = 0;
    while (sync.draw(sync.estimatedLead(), mouth) && steady_clock::now() < deadline) {
        ++frames;
        next += period;
        std::this_thread::sleep_until(next);
        sync.shown();
        if (bargeIn && !sync.interrupted() && sync.mediaTime() >= half) {
            sync.interrupt();
        }
    }
    return frames;
}

}  // namespace

void addSoakCommand(CLI::App& app, const Io& io) {
    struct Options {
        long utterances = 10000;
        long every = 500;
        long warmUp = 1000;
        unsigned seed = 1;
        double fps = 25;
        std::string base;
        std::string tables;
    };
    auto o = std::make_shared<Options>();
    CLI::App* command = app.add_subcommand(
        "soak", "run the kiosk's per-utterance path many times and report the resident memory");
    command->footer(
        "Each utterance: a varied kiosk sentence normalised and spoken by eSpeak NG, its viseme "
        "track, and the audio played through PortAudio with the mouth drawn on its clock at --fps, "
        "as the kiosk does (every seventh one interrupted half-way, as a touch would). Prints the "
        "resident "
        "memory (VmRSS) every --every utterances and, at the end, at the start, after --warm-up "
        "utterances and at the end. Point ALSA at a null device to run faster than real time (the "
        "mouth follows the audio clock, so fewer frames are drawn).");
    command->add_option("--utterances", o->utterances, "how many (default 10000)")
        ->check(CLI::Range(1L, 10000000L));
    command->add_option("--every", o->every, "report every N utterances (default 500)")
        ->check(CLI::Range(1L, 10000000L));
    command
        ->add_option("--warm-up", o->warmUp,
                     "utterances before the memory is taken as settled (default 1000)")
        ->check(CLI::Range(0L, 10000000L));
    command->add_option("--seed", o->seed, "the sentences' random seed (default 1)");
    command->add_option("--fps", o->fps, "frames per second rendered, 1 to 240 (default 25)")
        ->check(fpsRange());
    command->add_option("--base", o->base, "image base (default: the built-in presenter)")
        ->type_name("DIR");
    addTablesOption(*command, o->tables);
    command->callback([o, &io] {
        const synth::PhoneticTables tables = loadTables(o->tables);
        const synth::ImageBase base = loadBase(o->base, tables);
        auto speech = makeSpeech(io, base.voice);
        audio_output::PortAudioPlayer player(core::warningsTo(io.err));
        playback::SpeechInSync sync(base, tables.restViseme(), player, core::steadySeconds,
                                    core::Millis(120), core::framePeriodAt(o->fps));
        synth::RgbaImage mouth;
        SentenceMaker sentences(o->seed);
        const long warmUp = std::min(o->warmUp, o->utterances);
        const long startKb = residentKb();
        long warmKb = startKb;
        long maxKb = startKb;
        long frames = 0;
        double audioMs = 0;
        for (long i = 1; i <= o->utterances; ++i) {
            const synth::Utterance u = speech.speak(sentences.next());
            const long count = speakAsTheKioskDoes(
                sync, u, synth::buildVisemeTrack(u.phones, tables), o->fps, i % 7 == 0, mouth);
            frames += count;
            audioMs += u.audioMs();
            const long kb = residentKb();
            maxKb = std::max(maxKb, kb);
            if (i == warmUp) {
                warmKb = kb;
            }
            if (i % o->every == 0) {
                io.out << "soak: " << i << " utterances, " << frames << " frames, rss " << kb
                       << " kB" << std::endl;
            }
        }
        const long endKb = residentKb();
        io.out << "soak: utterances=" << o->utterances << " frames=" << frames
               << " audio_s=" << core::text::formatMs(audioMs / 1000) << " rss_start_kb=" << startKb
               << " rss_after_warm_up_kb=" << warmKb << " rss_end_kb=" << endKb
               << " rss_max_kb=" << maxKb << " growth_after_warm_up_kb=" << endKb - warmKb << '\n';
    });
}

}  // namespace rosto::cli
