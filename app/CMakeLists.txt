# The command-line front end as a library, so tests can drive it without spawning processes.
add_library(rosto_app STATIC
  cli.cpp
  cli_support.cpp
  config_paths.cpp
  render_command.cpp
  contact_sheet.cpp
  speech_commands.cpp
  presenter.cpp
  audio_output.cpp
  playback.cpp
  video_export.cpp
)
target_include_directories(rosto_app PUBLIC .)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
pkg_check_modules(PORTAUDIO REQUIRED IMPORTED_TARGET portaudio-2.0)
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavformat libavcodec libavutil libswscale libswresample)
target_link_libraries(rosto_app PUBLIC rosto_synth rosto_tts_bridge
                      PRIVATE rosto_warnings PkgConfig::CAIRO PkgConfig::PORTAUDIO PkgConfig::FFMPEG)

add_executable(rosto main.cpp)
target_link_libraries(rosto PRIVATE rosto_app rosto_warnings)

# The built-in presenter is drawn at build time, deterministically, from the generator and the
# posture table: build/presenter (found by the program relative to itself).
set(ROSTO_PRESENTER_DIR ${CMAKE_BINARY_DIR}/presenter)
add_custom_command(
  OUTPUT ${ROSTO_PRESENTER_DIR}/manifest.txt
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${ROSTO_PRESENTER_DIR}
  COMMAND ${CMAKE_COMMAND} -E env ROSTO_CONFIG_DIR=${PROJECT_SOURCE_DIR}/config
          $<TARGET_FILE:rosto> make-presenter --out ${ROSTO_PRESENTER_DIR}
  DEPENDS rosto ${PROJECT_SOURCE_DIR}/config/presenter/postures.txt
          ${PROJECT_SOURCE_DIR}/config/phonetics/pt-br.visemes
  COMMENT "Drawing the built-in presenter"
  VERBATIM)
add_custom_target(presenter ALL DEPENDS ${ROSTO_PRESENTER_DIR}/manifest.txt)
