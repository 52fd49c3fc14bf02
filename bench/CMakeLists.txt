# Speed targets are measured here, never in unit tests: build/bin/rosto_bench.
find_package(benchmark REQUIRED)
add_executable(rosto_bench render_bench.cpp speech_bench.cpp export_bench.cpp)
target_compile_definitions(rosto_bench PRIVATE ROSTO_SOURCE_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config"
                                              ROSTO_BUILT_PRESENTER_DIR="${CMAKE_BINARY_DIR}/presenter")
add_dependencies(rosto_bench presenter)
target_link_libraries(rosto_bench PRIVATE rosto_synth rosto_tts_bridge rosto_app rosto_test_support rosto_warnings benchmark::benchmark)
