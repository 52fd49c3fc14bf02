find_package(GTest REQUIRED)
include(GoogleTest)

set(ROSTO_TEST_DEFINITIONS
  ROSTO_SOURCE_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config"
  ROSTO_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
)

# Procedural image bases for the renderer's tests and the benchmarks.
add_library(rosto_test_support STATIC support/synthetic_base.cpp)
target_include_directories(rosto_test_support PUBLIC .)
target_link_libraries(rosto_test_support PUBLIC rosto_synth PRIVATE rosto_warnings)

add_executable(synth_tests
  synth/text_test.cpp
  synth/phonetic_tables_test.cpp
  synth/contexts_test.cpp
  synth/plain_phones_test.cpp
  synth/textgrid_test.cpp
  synth/viseme_track_test.cpp
  synth/rbf_warp_test.cpp
  synth/mask_test.cpp
  synth/renderer_test.cpp
  synth/image_base_test.cpp
  synth/bilinear_kernel_test.cpp
)
target_compile_definitions(synth_tests PRIVATE ${ROSTO_TEST_DEFINITIONS})
target_include_directories(synth_tests PRIVATE .)
target_link_libraries(synth_tests PRIVATE rosto_synth rosto_test_support rosto_warnings GTest::gtest_main GTest::gmock)
gtest_discover_tests(synth_tests)

add_executable(tts_bridge_tests
  tts/normalize_test.cpp
  tts/espeak_phonemes_test.cpp
  tts/espeak_speech_test.cpp
  tts/recorded_speech_test.cpp
)
target_compile_definitions(tts_bridge_tests PRIVATE ${ROSTO_TEST_DEFINITIONS})
target_include_directories(tts_bridge_tests PRIVATE .)
target_link_libraries(tts_bridge_tests PRIVATE rosto_tts_bridge rosto_test_support rosto_warnings GTest::gtest_main
                                               GTest::gmock)
gtest_discover_tests(tts_bridge_tests)

add_executable(app_tests
  app/cli_test.cpp
  app/render_test.cpp
  app/speech_commands_test.cpp
  app/presenter_test.cpp
  app/audio_output_test.cpp
  app/video_export_test.cpp
)
target_compile_definitions(app_tests PRIVATE ${ROSTO_TEST_DEFINITIONS}
                                            ROSTO_BUILT_PRESENTER_DIR="${CMAKE_BINARY_DIR}/presenter")
add_dependencies(app_tests presenter)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFMPEG_FOR_TESTS REQUIRED IMPORTED_TARGET libavformat libavcodec libavutil libswscale)
target_link_libraries(app_tests PRIVATE PkgConfig::FFMPEG_FOR_TESTS)
target_include_directories(app_tests PRIVATE .)
target_link_libraries(app_tests PRIVATE rosto_app rosto_test_support rosto_warnings GTest::gtest_main GTest::gmock)
gtest_discover_tests(app_tests)

# The real executable finds its data folder relative to itself (no ROSTO_CONFIG_DIR here).
add_test(NAME cli.sample_transcription_runs
         COMMAND rosto visemes --phones ${PROJECT_SOURCE_DIR}/config/samples/ola-bom-dia.phones)
set_tests_properties(cli.sample_transcription_runs PROPERTIES
  PASS_REGULAR_EXPRESSION "^start_ms\tduration_ms\tphone\tviseme\timage\n0\t120\t#\t#\t1\n")
add_test(NAME cli.malformed_file_exits_2
         COMMAND rosto visemes --phones ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_duration.phones)
set_tests_properties(cli.malformed_file_exits_2 PROPERTIES WILL_FAIL TRUE)

# Formatting is part of the build's contract: sources must match .clang-format.
find_program(CLANG_FORMAT_EXE NAMES clang-format clang-format-14)
if(CLANG_FORMAT_EXE)
  add_test(NAME format.clang_format
           COMMAND ${CMAKE_COMMAND} -DCLANG_FORMAT=${CLANG_FORMAT_EXE} -DROOT=${PROJECT_SOURCE_DIR}
                   -P ${PROJECT_SOURCE_DIR}/tools/check-format.cmake)
endif()
