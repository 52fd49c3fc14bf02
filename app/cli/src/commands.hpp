#pragma once

// The subcommands of `rosto`: each file NAME_command.cpp adds its subcommand to the command line
// (options, validators, help text) with a callback that runs it on `io`.

#include <CLI/CLI.hpp>

#include "command_support.hpp"

namespace rosto::cli {

void addDemoCommand(CLI::App& app, const Io& io);           // demo_command.cpp
void addVisemesCommand(CLI::App& app, const Io& io);        // visemes_command.cpp
void addPhonesCommand(CLI::App& app, const Io& io);         // speech_commands.cpp
void addSayCommand(CLI::App& app, const Io& io);            // speech_commands.cpp
void addNormalizeCommand(CLI::App& app, const Io& io);      // speech_commands.cpp
void addMakePresenterCommand(CLI::App& app, const Io& io);  // presenter_command.cpp
void addRenderCommand(CLI::App& app, const Io& io);         // render_command.cpp
void addCheckScriptCommand(CLI::App& app, const Io& io);    // dialogue_commands.cpp
void addDialogueCommand(CLI::App& app, const Io& io);       // dialogue_commands.cpp
void addKioskCommand(CLI::App& app, const Io& io);          // kiosk_command.cpp
void addDemoHostCommand(CLI::App& app, const Io& io);       // demo_host_command.cpp
void addHostCheckCommand(CLI::App& app, const Io& io);      // host_check_command.cpp
void addLandmarksCommand(CLI::App& app, const Io& io);      // landmarks_command.cpp
void addCaptureGuideCommand(CLI::App& app, const Io& io);   // capture_guide_command.cpp
void addBuildBaseCommand(CLI::App& app, const Io& io);      // build_base_command.cpp
void addSoakCommand(CLI::App& app, const Io& io);           // soak_command.cpp

}  // namespace rosto::cli
