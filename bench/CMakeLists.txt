# Speed targets are measured here, never in unit tests: build/bin/rosto_bench.
find_package(benchmark REQUIRED)
add_executable(rosto_bench render_bench.cpp speech_bench.cpp export_bench.cpp
                           photo_builder_bench.cpp script_bench.cpp)
target_compile_definitions(rosto_bench PRIVATE ROSTO_SOURCE_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config"
                                              ROSTO_BUILT_PRESENTER_DIR="${ROSTO_PRESENTER_DIR}")
add_dependencies(rosto_bench presenter)
target_include_directories(rosto_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(rosto_bench PRIVATE rosto_synth rosto_espeak rosto_video_export
                                          rosto_test_support rosto_photo_session_support rosto_photo_builder
                                          rosto_ui rosto_dialogue rosto_warnings benchmark::benchmark)
