#include "rosto/cli/cli.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <exception>
#include <ostream>
#include <sstream>

#include "commands.hpp"
#include "rosto/cli/version.hpp"
#include "rosto/core/error.hpp"
#include "rosto/core/text.hpp"

namespace rosto::cli {

namespace {

// The whole command line: every subcommand with its options, validators and help text. The
// README's command reference is printed from the same definitions (tools/readme-commands.sh).
void defineCommands(CLI::App& app, const Io& io) {
    app.description(
        "Rosto: a photographic, talking attendant for self-service kiosks, speaking Brazilian "
        "Portuguese with its lips in sync.");
    app.footer(
        "Exit status: 0 success, 2 bad arguments or input (the message names file:line), 1 other "
        "failure. 'rosto COMMAND --help' shows a command's options.");
    app.set_version_flag("--version", std::string("rosto ") + kVersion);
    app.require_subcommand(1);
    addDemoCommand(app, io);
    addVisemesCommand(app, io);
    addPhonesCommand(app, io);
    addSayCommand(app, io);
    addNormalizeCommand(app, io);
    addMakePresenterCommand(app, io);
    addRenderCommand(app, io);
    addCheckScriptCommand(app, io);
    addDialogueCommand(app, io);
    addKioskCommand(app, io);
    addDemoHostCommand(app, io);
    addHostCheckCommand(app, io);
    addLandmarksCommand(app, io);
    addCaptureGuideCommand(app, io);
    addBuildBaseCommand(app, io);
    addSoakCommand(app, io);
    app.add_subcommand("version", "print the version")->callback([&io] {
        io.out << "rosto " << kVersion << '\n';
    });
    app.add_subcommand("help", "show this text, or 'rosto help COMMAND' for one command")
        ->allow_extras();
}

bool isCommand(const CLI::App& app, const std::string& name) {
    const auto all = app.get_subcommands([](const CLI::App*) { return true; });
    return std::any_of(all.begin(), all.end(),
                       [&](const CLI::App* c) { return c->get_name() == name; });
}

}  // namespace

int runCli(const std::vector<std::string>& args, std::istream& in, std::ostream& out,
           std::ostream& err, bool errIsTerminal) {
    const Io io{in, out, err, errIsTerminal};
    CLI::App app{"", "rosto"};
    defineCommands(app, io);
    try {
        if (args.empty()) {
            err << app.help();
            return kExitBadInput;
        }
        if (args[0] == "help") {
            const bool one = args.size() > 1 && isCommand(app, args[1]) && args[1] != "help";
            out << (one ? app.get_subcommand(args[1])->help("rosto") : app.help());
            return kExitOk;
        }
        if (args[0].rfind("-", 0) != 0 && !isCommand(app, args[0])) {
            throw core::InputError("unknown command " + core::text::echoed(args[0]) +
                                   " (see 'rosto --help')");
        }
        std::vector<std::string> reversed(args.rbegin(), args.rend());  // as CLI11 takes them
        app.parse(reversed);
        return kExitOk;
    } catch (const CLI::CallForHelp&) {
        out << app.help();
        return kExitOk;
    } catch (const CLI::CallForVersion& e) {
        out << e.what() << '\n';
        return kExitOk;
    } catch (const CLI::Success&) {
        return kExitOk;
    } catch (const CLI::ParseError& e) {
        const auto chosen = app.get_subcommands();
        const std::string command = chosen.empty() ? "" : " " + chosen.front()->get_name();
        err << "rosto" << command << ": " << core::text::printable(e.what()) << " (see 'rosto"
            << command << " --help')\n";
        return kExitBadInput;
    } catch (const core::InputError& e) {
        err << "rosto: " << e.what() << '\n';  // escaped when it was made
        return kExitBadInput;
    } catch (const std::exception& e) {
        err << "rosto: error: " << core::text::printable(e.what()) << '\n';
        return kExitFailure;
    }
}

}  // namespace rosto::cli
