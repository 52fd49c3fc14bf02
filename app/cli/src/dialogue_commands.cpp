// rosto check-script / rosto dialogue: the script language for authors, without the kiosk.

#include <chrono>
#include <fstream>
#include <memory>
#include <sstream>
#include <thread>

#include "commands.hpp"
#include "data_paths.hpp"
#include "rosto/audio_output/portaudio_player.hpp"
#include "rosto/core/error.hpp"
#include "rosto/core/file_io.hpp"
#include "rosto/core/log.hpp"
#include "rosto/core/text.hpp"
#include "rosto/dialogue/dot.hpp"
#include "rosto/dialogue/engine.hpp"
#include "rosto/dialogue/format.hpp"
#include "rosto/dialogue/input_kind.hpp"
#include "rosto/dialogue/session.hpp"
#include "rosto/host/http_host.hpp"
#include "rosto/service/systemd.hpp"

namespace rosto::cli {

namespace {

std::string describeInput(const dialogue::InputRequest& in) {
    const int places = dialogue::placesOf(in);
    const std::string what = in.kind == dialogue::InputKind::Digits && places == 0
                                 ? "um número"
                                 : dialogue::Wording::filledIn(dialogue::rowOf(in.kind).described,
                                                               {{"n", std::to_string(places)}});
    return what + (in.secret ? ", sigiloso" : "");
}

// What the attendant does, as text: the node, the caption, the buttons, the input asked for.
void print(const dialogue::Reply& r, const dialogue::Wording& wording, std::ostream& out) {
    if (r.screen == dialogue::Reply::Screen::Welcome) {
        if (!r.caption.empty() && r.caption != wording.invitation) {
            out << "[fim] " << r.caption << '\n';
        }
        out << "[boas-vindas] " << wording.invitation
            << (r.slotsCleared ? " (dados do cliente apagados)" : "") << '\n';
        return;
    }
    out << '[' << r.node << "] " << r.caption << '\n';
    if (!r.choices.empty()) {
        out << "   ";
        for (const auto& c : r.choices) {
            out << "  " << c.key << " " << c.label << (c.available ? "" : " (indisponível)");
        }
        out << '\n';
    }
    if (r.input && r.input->kind != dialogue::InputKind::YesNo) {
        out << "     (" << describeInput(*r.input) << ")\n";
    }
    if (r.call) {
        out << "     (consulta ao sistema: " << r.call->service << ")\n";
    }
    if (!r.callProblem.empty()) {
        out << "     (a consulta falhou: " << core::text::oneLine(r.callProblem, 1000) << ")\n";
    }
    if (r.screen == dialogue::Reply::Screen::Handoff) {
        out << "     (atendimento humano chamado)\n";
    }
    if (r.screen == dialogue::Reply::Screen::Message && r.slotsCleared) {
        out << "[boas-vindas] Toque na tela para começar (dados do cliente apagados)\n";
    }
}

// Speaks each reply through the same path as `say --play` (eSpeak NG, PortAudio or the wall
// clock), waiting for it to end.
class Speaker {
  public:
    explicit Speaker(const Io& io)
        : speech_(makeSpeech(io, voiceOf(""))), utterance_(), player_(core::warningsTo(io.err)) {}
    void say(const std::string& text) {
        if (text.empty()) {
            return;
        }
        synth::Utterance old = speech_.speak(text);
        std::swap(old, utterance_);  // the old samples live until play() closes the old stream
        player_.play(utterance_);
        while (!player_.finished()) {
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
        }
    }

  private:
    espeak::EspeakSpeech speech_;
    synth::Utterance utterance_;  // before the player: destroyed after its stream is closed
    audio_output::PortAudioPlayer player_;
};

}  // namespace

void addCheckScriptCommand(CLI::App& app, const Io& io) {
    struct Options {
        std::vector<std::string> files;
        std::string dot;
    };
    auto o = std::make_shared<Options>();
    CLI::App* command =
        app.add_subcommand("check-script",
                           "check dialogue scripts in full, as a compiler does (every problem, "
                           "file:line:column)");
    command->footer(
        "Exit status 0 when no script has an error (warnings go to standard error), 2 otherwise.");
    command->add_option("SCRIPT", o->files, "the scripts (config/scripts/*.yaml)")
        ->type_name("SCRIPT")
        ->required();
    command
        ->add_option("--dot", o->dot,
                     "also write the dialogue as a Graphviz graph (one script; render it with "
                     "dot -Tsvg)")
        ->type_name("FILE.dot");
    command->callback([o, &io] {
        if (!o->dot.empty() && o->files.size() != 1) {
            throw core::InputError("check-script: --dot draws one script; give just one");
        }
        if (!o->dot.empty()) {
            checkCanWrite(o->dot, true);  // a graph is made again and again: it may be replaced
        }
        int failed = 0;
        for (const auto& file : o->files) {
            const auto script = loadScriptReporting(file, io.err);
            if (!script) {
                ++failed;
                continue;
            }
            io.out << file << ": " << script->nodes.size() << " nodes, no error\n";
            if (!o->dot.empty()) {
                core::writeFileAtomically(o->dot, dialogue::toDot(*script));
                io.out << "graph: " << o->dot << '\n';
            }
        }
        if (failed > 0) {
            throw core::InputError(std::to_string(failed) + " of " +
                                   std::to_string(o->files.size()) + " script" +
                                   (o->files.size() == 1 ? "" : "s") + " with errors");
        }
    });
}

namespace {

struct DialogueOptions {
    std::string script;
    std::string events;
    std::string host;
    bool speak = false;
    int hour = -1;
};

// `rosto dialogue`: the script run line by line, the replies printed (and spoken).
void runDialogue(const DialogueOptions& o, const Io& io) {
    service::forbidCoreDumps();  // what is typed here is a customer's, as on the kiosk
    const auto script = loadScriptReporting(o.script, io.err);
    if (!script) {
        throw core::InputError(o.script + ": the script has errors; nothing was run");
    }
    std::istringstream fromFile;
    if (!o.events.empty()) {
        fromFile.str(core::readFile(o.events));
    }
    std::istream& in = o.events.empty() ? io.in : fromFile;
    const int hour = o.hour;
    const dialogue::Wording wording =
        dialogue::loadWording(operatorFile(kWordingRelativePath),
                              requireConfigDir() / kWordingRelativePath, core::warningsTo(io.err));
    std::unique_ptr<dialogue::Host> host;
    if (!o.host.empty()) {
        host::HostConfig config;
        config.url = o.host;
        config.terminal = "rosto-dialogue";
        try {
            host = host::makeHttpHost(config, core::warningsTo(io.err));
        } catch (const host::ConfigError& e) {
            // the one field this command sets is the URL: --host
            throw core::InputError("dialogue: --host: " + e.why());
        }
    }
    dialogue::Session session(
        *script, wording, [hour] { return hour >= 0 ? hour : dialogue::terminalHour(); },
        host.get());
    std::unique_ptr<Speaker> speaker;
    if (o.speak) {
        speaker = std::make_unique<Speaker>(io);
    }
    const auto show = [&](const dialogue::Reply& r) {
        print(r, wording, io.out);
        if (speaker) {
            speaker->say(r.say);
        }
    };
    const auto showSteps = [&] {
        for (const auto& r : session.steps()) {
            show(r);
        }
    };
    session.begin();
    showSteps();
    std::string line;
    while (std::getline(in, line)) {
        const std::string action(core::text::trim(line));
        if (action.empty() || action[0] == '#') {
            continue;
        }
        // a secret's place is masked whatever is typed there, at a fixed width: not even
        // its length is shown
        io.out << "> " << (session.engine().atSecretQuestion() ? "****" : action) << '\n';
        const bool atHandoff = session.last().screen == dialogue::Reply::Screen::Handoff &&
                               !session.engine().onWelcomeScreen();
        const auto reply = session.act(action);
        if (!reply) {
            io.out << (atHandoff ? "     (a tela do atendente continua: 0 volta ao início)\n"
                                 : "     (nada acontece na tela de boas-vindas)\n");
        } else if (action == "stop") {
            io.out << (reply->stopSpeech ? "     (fala interrompida)\n"
                                         : "     (esta fala não pode ser interrompida)\n");
        } else {
            showSteps();
        }
    }
}

}  // namespace

void addDialogueCommand(CLI::App& app, const Io& io) {
    auto o = std::make_shared<DialogueOptions>();
    CLI::App* command = app.add_subcommand(
        "dialogue", "run a dialogue script in the terminal, with the kiosk's engine");
    command->footer(
        "Each line is what the customer does: an option's key, typed digits or text, "
        "'timeout' (nobody answers), 'stop' (a touch while the attendant speaks), 'repetir', "
        "'cancelar' (the red key), 'voltar' (the question before). A line starting with # is a "
        "comment. On the hand-off screen, as on the kiosk, 0 is Voltar ao início and other "
        "digits change nothing; on the welcome screen (after a goodbye too) any line is the next "
        "customer's touch. A call is answered from the demo data after its delay_s on the "
        "session's own clock: one past timeout_s takes the timeout way. The time of day for "
        "{saudacao} is the terminal's unless --hour is given.");
    command->add_option("--script", o->script, "the dialogue script")
        ->type_name("FILE")
        ->required();
    command->add_option("--events", o->events, "read the customer's actions from a file")
        ->type_name("FILE");
    command
        ->add_option("--host", o->host,
                     "ask this host the script's calls (http://127.0.0.1:PORT of `rosto "
                     "demo-host`, unix:/path; default: the script's demo data)")
        ->type_name("URL");
    command->add_flag("--speak", o->speak,
                      "also speak each reply (eSpeak NG and the audio output)");
    command->add_option("--hour", o->hour, "the hour of the day, 0-23, for the greeting")
        ->check(CLI::Range(0, 23));
    command->callback([o, &io] { runDialogue(*o, io); });
}

}  // namespace rosto::cli
