# One GoogleTest executable per library, discovered by CTest.
find_package(GTest REQUIRED)
include(GoogleTest)

set(ROSTO_TEST_DEFINITIONS
  ROSTO_SOURCE_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config"
  ROSTO_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  ROSTO_BUILT_PRESENTER_DIR="${ROSTO_PRESENTER_DIR}"
)

# Procedural image bases for the renderer's tests and the benchmarks.
add_library(rosto_test_support STATIC support/synthetic_base.cpp)
target_include_directories(rosto_test_support PUBLIC .)
target_link_libraries(rosto_test_support PUBLIC rosto_synth PRIVATE rosto_warnings)

# Photo sessions made from the test portrait, for the photo builder's tests and benchmark.
add_library(rosto_photo_session_support STATIC support/photo_session.cpp)
target_include_directories(rosto_photo_session_support PUBLIC .)
target_compile_definitions(rosto_photo_session_support PUBLIC ${ROSTO_TEST_DEFINITIONS})
target_link_libraries(rosto_photo_session_support PUBLIC rosto_photo_builder rosto_synth
                      PRIVATE rosto_warnings)

# rosto_add_tests(LIBRARY [PRESENTER] SOURCES... [LINK more...]): LIBRARY_tests from
# tests/LIBRARY/. PRESENTER: the tests use the built-in presenter, so the program is built first
# (the others build without it, as the sanitizer run of tools/sanitize.sh does).
function(rosto_add_tests library)
  cmake_parse_arguments(ARG "PRESENTER" "" "SOURCES;LINK" ${ARGN})
  list(TRANSFORM ARG_SOURCES PREPEND ${library}/)
  add_executable(${library}_tests ${ARG_SOURCES})
  target_compile_definitions(${library}_tests PRIVATE ${ROSTO_TEST_DEFINITIONS})
  target_include_directories(${library}_tests PRIVATE .)
  target_link_libraries(${library}_tests PRIVATE rosto_${library} rosto_test_support ${ARG_LINK}
                                                 rosto_warnings GTest::gtest_main GTest::gmock)
  if(ARG_PRESENTER)
    add_dependencies(${library}_tests presenter)
  endif()
  gtest_discover_tests(${library}_tests)
endfunction()

rosto_add_tests(core SOURCES text_test.cpp utf8_test.cpp file_io_test.cpp image_header_test.cpp)
rosto_add_tests(synth SOURCES
  expression_test.cpp
  gaze_test.cpp
  head_motion_test.cpp
  phone_symbol_test.cpp
  phonetic_tables_test.cpp
  contexts_test.cpp
  plain_phones_test.cpp
  textgrid_test.cpp
  viseme_track_test.cpp
  rbf_warp_test.cpp
  mask_test.cpp
  renderer_test.cpp
  image_base_test.cpp
  bilinear_kernel_test.cpp
  pixel_kernels_test.cpp)
rosto_add_tests(tts_bridge SOURCES normalize_test.cpp recorded_speech_test.cpp
                LINK rosto_espeak)
rosto_add_tests(espeak SOURCES espeak_phonemes_test.cpp espeak_speech_test.cpp
                voice_settings_test.cpp)
rosto_add_tests(playback SOURCES playback_test.cpp)
rosto_add_tests(audio_output SOURCES portaudio_player_test.cpp)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFMPEG_FOR_TESTS REQUIRED IMPORTED_TARGET libavformat libavcodec libavutil
                  libswscale)
rosto_add_tests(video_export PRESENTER SOURCES video_export_test.cpp
                LINK rosto_espeak rosto_tts_bridge PkgConfig::FFMPEG_FOR_TESTS)
rosto_add_tests(presenter PRESENTER SOURCES presenter_test.cpp fidelity_test.cpp)
rosto_add_tests(ui SOURCES layout_test.cpp display_test.cpp photo_test.cpp LINK rosto_synth)
rosto_add_tests(photo_builder PRESENTER SOURCES landmarks_test.cpp capture_guide_test.cpp registration_test.cpp
                base_builder_test.cpp movement_test.cpp portrait_test.cpp session_test.cpp geometry_test.cpp proportions_test.cpp
                LINK rosto_ui rosto_synth rosto_espeak rosto_presenter rosto_photo_session_support)
target_include_directories(photo_builder_tests PRIVATE ${PROJECT_SOURCE_DIR}/app/photo_builder/src)
rosto_add_tests(dialogue SOURCES format_test.cpp engine_test.cpp call_test.cpp payment_test.cpp validator_test.cpp
                secret_test.cpp input_kind_test.cpp
                scripts_test.cpp wording_test.cpp LINK rosto_espeak rosto_synth)
target_include_directories(dialogue_tests PRIVATE ${PROJECT_SOURCE_DIR}/app/dialogue/src)
rosto_add_tests(host SOURCES host_protocol_test.cpp http_host_test.cpp LINK rosto_demo_host)
target_include_directories(host_tests PRIVATE ${PROJECT_SOURCE_DIR}/app/host/src)
rosto_add_tests(demo_host SOURCES demo_host_test.cpp LINK rosto_host)
rosto_add_tests(kiosk PRESENTER SOURCES kiosk_test.cpp kiosk_customer_test.cpp kiosk_config_test.cpp kiosk_parts_test.cpp
                customer_test.cpp kiosk_call_test.cpp
                LINK rosto_espeak rosto_ui rosto_synth rosto_audio_output)
target_include_directories(kiosk_tests PRIVATE ${PROJECT_SOURCE_DIR}/app/kiosk/src)
rosto_add_tests(service SOURCES watchdog_test.cpp systemd_test.cpp)
rosto_add_tests(cli PRESENTER SOURCES cli_test.cpp render_test.cpp speech_commands_test.cpp
                video_command_test.cpp dialogue_commands_test.cpp kiosk_command_test.cpp
                landmarks_command_test.cpp build_base_command_test.cpp data_folder_test.cpp
                host_check_test.cpp
                LINK rosto_tts_bridge rosto_synth rosto_ui rosto_presenter rosto_photo_session_support
                     rosto_demo_host rosto_dialogue)

# The real executable, run as a user runs it: it finds its data beside itself (no
# ROSTO_CONFIG_DIR), and exits with the documented status and message.
add_test(NAME cli.sample_transcription_runs
         COMMAND rosto visemes --phones ${PROJECT_SOURCE_DIR}/config/samples/ola-bom-dia.phones)
set_tests_properties(cli.sample_transcription_runs PROPERTIES
  PASS_REGULAR_EXPRESSION "^start_ms\tduration_ms\tphone\tviseme\timage\n0\t120\t#\t#\t1\n")
add_test(NAME cli.malformed_file_exits_2
         COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:rosto>
                 -DARGS=visemes|--phones|${CMAKE_CURRENT_SOURCE_DIR}/data/bad_duration.phones
                 -DEXPECT_STATUS=2 "-DEXPECT_STDERR=bad_duration.phones:2: bad duration '-5'"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)

# Formatting is part of the build's contract: sources must match .clang-format, as written by
# the clang-format version it was written for.
find_program(CLANG_FORMAT_EXE NAMES clang-format-14 clang-format)
if(CLANG_FORMAT_EXE)
  add_test(NAME format.clang_format
           COMMAND ${CMAKE_COMMAND} -DCLANG_FORMAT=${CLANG_FORMAT_EXE} -DROOT=${PROJECT_SOURCE_DIR}
                   -P ${PROJECT_SOURCE_DIR}/tools/check-format.cmake)
  set_tests_properties(format.clang_format PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED:")
endif()

# The README's command reference is the program's help, to the letter.
add_test(NAME readme.command_reference_is_the_help
         COMMAND bash ${PROJECT_SOURCE_DIR}/tools/readme-commands.sh $<TARGET_FILE:rosto> --check)

# The kiosk full screen on a virtual X server, where xvfb-run is installed (tools/debian-packages).
find_program(XVFB_RUN_EXE xvfb-run)
if(XVFB_RUN_EXE)
  add_test(NAME kiosk.xvfb_smoke
           COMMAND ${CMAKE_COMMAND} -DXVFB_RUN=${XVFB_RUN_EXE} -DROSTO=$<TARGET_FILE:rosto>
                   -DSCRIPT=${PROJECT_SOURCE_DIR}/config/scripts/banco.yaml
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/xvfb-smoke
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/xvfb_smoke.cmake)
endif()

# The installed program works from its prefix alone: installed into a fresh folder, with no
# build tree to lean on, it finds its data and its presenter.
add_test(NAME install.runs_from_its_prefix
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR}
                 -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/install-test
                 -DSAMPLE=${PROJECT_SOURCE_DIR}/config/samples/ola-bom-dia.phones
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/installed_layout.cmake)

# The Debian package as a terminal gets it: built with CPack from this build, then checked by
# tools/check-package.sh (file list, conffiles, lintian, the unit, the manual, and the program
# unpacked into a folder of its own running from its installed data and /etc/rosto).
add_test(NAME package.deb_installs_and_runs
         COMMAND bash -c "rm -rf \"$1\" && cpack --config \"$2\" -G DEB -B \"$1\" >/dev/null && \
                          \"$3\" \"$1\"/rosto_*.deb"
                 package-test ${CMAKE_CURRENT_BINARY_DIR}/package-test
                 ${CMAKE_BINARY_DIR}/CPackConfig.cmake
                 ${PROJECT_SOURCE_DIR}/tools/check-package.sh)
set_tests_properties(package.deb_installs_and_runs PROPERTIES TIMEOUT 300)

# A crash leaves no copy of what a customer typed: no core file.
add_test(NAME privacy.no_core_dump_of_customer_input
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/no_core_dump.sh $<TARGET_FILE:rosto>
                 ${PROJECT_SOURCE_DIR}/config)
set_tests_properties(privacy.no_core_dump_of_customer_input PROPERTIES SKIP_RETURN_CODE 77)

# systemctl stop: SIGTERM ends the kiosk cleanly within a second.
add_test(NAME kiosk.sigterm_stops_within_a_second
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/kiosk_sigterm.sh $<TARGET_FILE:rosto>
                 ${PROJECT_SOURCE_DIR}/config/scripts/banco.yaml)

# The fleet figures read by Debian's node_exporter, run as another user, from the kiosk's file.
add_test(NAME kiosk.fleet_figures_reach_node_exporter
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fleet_figures_collector.sh $<TARGET_FILE:rosto>
                 ${PROJECT_SOURCE_DIR}/config/scripts/banco.yaml)
set_tests_properties(kiosk.fleet_figures_reach_node_exporter PROPERTIES SKIP_RETURN_CODE 77)

# The tests that run the program itself keep its drawn presenters in the build tree, never in
# the user's ~/.cache.
set_tests_properties(kiosk.sigterm_stops_within_a_second privacy.no_core_dump_of_customer_input
                     kiosk.fleet_figures_reach_node_exporter
                     install.runs_from_its_prefix package.deb_installs_and_runs
                     PROPERTIES ENVIRONMENT "XDG_CACHE_HOME=${CMAKE_CURRENT_BINARY_DIR}/cache")
if(XVFB_RUN_EXE)
  set_tests_properties(kiosk.xvfb_smoke
                       PROPERTIES ENVIRONMENT "XDG_CACHE_HOME=${CMAKE_CURRENT_BINARY_DIR}/cache")
endif()
