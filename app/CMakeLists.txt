# The command-line front end as a library, so tests can drive it without spawning processes.
add_library(rosto_app STATIC
  cli.cpp
  cli_support.cpp
  config_paths.cpp
  render_command.cpp
  contact_sheet.cpp
  speech_commands.cpp
)
target_include_directories(rosto_app PUBLIC .)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
target_link_libraries(rosto_app PUBLIC rosto_synth rosto_tts_bridge PRIVATE rosto_warnings PkgConfig::CAIRO)

add_executable(rosto main.cpp)
target_link_libraries(rosto PRIVATE rosto_app rosto_warnings)
