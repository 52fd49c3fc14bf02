# The command line (CLI11, header-only, used here and nowhere else): the subcommands and the
# rosto executable. A library, so the tests drive the CLI in-process.
configure_file(include/rosto/cli/version.hpp.in
               ${CMAKE_CURRENT_BINARY_DIR}/generated/rosto/cli/version.hpp @ONLY)
add_library(rosto_cli STATIC
  src/cli.cpp
  src/command_support.cpp
  src/data_paths.cpp
  src/demo_command.cpp
  src/dialogue_commands.cpp
  src/demo_host_command.cpp
  src/host_check_command.cpp
  src/build_base_command.cpp
  src/capture_guide_command.cpp
  src/kiosk_command.cpp
  src/presenter_cache.cpp
  src/landmarks_command.cpp
  src/presenter_command.cpp
  src/progress_bar.cpp
  src/render_command.cpp
  src/soak_command.cpp
  src/speech_commands.cpp
  src/track_format.cpp
  src/visemes_command.cpp
)
target_include_directories(rosto_cli PUBLIC include ${CMAKE_CURRENT_BINARY_DIR}/generated
                                     PRIVATE src)
find_package(CLI11 CONFIG QUIET)
if(NOT CLI11_FOUND)
  find_path(CLI11_INCLUDE_DIR CLI/CLI.hpp REQUIRED)
  add_library(CLI11::CLI11 INTERFACE IMPORTED)
  target_include_directories(CLI11::CLI11 INTERFACE ${CLI11_INCLUDE_DIR})
endif()
target_link_libraries(rosto_cli
  PUBLIC rosto_core
  PRIVATE rosto_warnings CLI11::CLI11 rosto_synth rosto_tts_bridge rosto_espeak rosto_playback
          rosto_audio_output rosto_video_export rosto_presenter rosto_dialogue rosto_kiosk rosto_service rosto_ui
          rosto_photo_builder rosto_host rosto_demo_host)

add_executable(rosto src/main.cpp)
target_link_libraries(rosto PRIVATE rosto_cli rosto_warnings)
install(TARGETS rosto RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The build tree has the installed layout: bin/rosto beside share/rosto/{config,presenter}.
# config is a link to the repository's folder, so an edited table needs no rebuild.
set(ROSTO_DATA_DIR ${CMAKE_BINARY_DIR}/share/rosto)
file(MAKE_DIRECTORY ${ROSTO_DATA_DIR})
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/config ${ROSTO_DATA_DIR}/config SYMBOLIC)

# The built-in presenter is drawn at build time, deterministically, from the generator and the
# posture table.
set(ROSTO_PRESENTER_DIR ${ROSTO_DATA_DIR}/presenter CACHE INTERNAL "")
add_custom_command(
  OUTPUT ${ROSTO_PRESENTER_DIR}/manifest.txt
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${ROSTO_PRESENTER_DIR}
  COMMAND $<TARGET_FILE:rosto> make-presenter --out ${ROSTO_PRESENTER_DIR}
  DEPENDS rosto ${PROJECT_SOURCE_DIR}/config/presenter/postures.txt
          ${PROJECT_SOURCE_DIR}/config/phonetics/pt-br.visemes
  COMMENT "Drawing the built-in presenter"
  VERBATIM)
add_custom_target(presenter ALL DEPENDS ${ROSTO_PRESENTER_DIR}/manifest.txt)

install(DIRECTORY ${PROJECT_SOURCE_DIR}/config/ DESTINATION ${CMAKE_INSTALL_DATADIR}/rosto/config)
install(DIRECTORY ${ROSTO_PRESENTER_DIR}/ DESTINATION ${CMAKE_INSTALL_DATADIR}/rosto/presenter)
