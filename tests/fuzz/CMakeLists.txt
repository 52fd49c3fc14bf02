# libFuzzer harnesses for every parser of outside input (ROSTO_FUZZ=ON, clang): run one with
#   build-fuzz/bin/fuzz_phones tests/fuzz/corpus/phones -max_total_time=600
# Each starts from its committed seed corpus (corpus/NAME/), which includes the inputs that once
# crashed the program. tools/fuzz.sh runs them all.
function(rosto_fuzzer name)
  add_executable(fuzz_${name} ${name}_fuzz.cpp)
  target_include_directories(fuzz_${name} PRIVATE .)
  target_link_libraries(fuzz_${name} PRIVATE ${ARGN} rosto_warnings)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz_${name} PRIVATE
    ROSTO_SOURCE_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config"
    ROSTO_BUILT_PRESENTER_DIR="${PROJECT_SOURCE_DIR}/build/share/rosto/presenter")
endfunction()

rosto_fuzzer(phones rosto_synth)
rosto_fuzzer(textgrid rosto_synth)
rosto_fuzzer(png rosto_synth)
rosto_fuzzer(tables rosto_synth)
rosto_fuzzer(manifest rosto_synth)
rosto_fuzzer(wav rosto_tts_bridge)
rosto_fuzzer(normalizer rosto_tts_bridge)
rosto_fuzzer(script rosto_dialogue)
rosto_fuzzer(wording rosto_dialogue)
rosto_fuzzer(settings rosto_espeak)
rosto_fuzzer(postures rosto_presenter)
rosto_fuzzer(host_protocol rosto_host)
# kiosk.conf's reader alone (the kiosk library would bring the screen and the sound with it)
rosto_fuzzer(kiosk_config rosto_core)
target_sources(fuzz_kiosk_config PRIVATE ${PROJECT_SOURCE_DIR}/app/kiosk/src/kiosk_config.cpp)
target_include_directories(fuzz_kiosk_config PRIVATE ${PROJECT_SOURCE_DIR}/app/kiosk/include)
