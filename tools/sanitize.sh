#!/usr/bin/env bash
# The test suites built with AddressSanitizer + UndefinedBehaviorSanitizer into build-asan/ and
# run: any memory error, leak or undefined behaviour fails the run (no recovery). Third-party
# libraries' own leaks: tools/lsan.supp, each entry justified.
#   tools/sanitize.sh       the suites of every library that does not need the rosto program
#                           built under the sanitizers (what CI runs)
#   tools/sanitize.sh all   every suite: also presenter, video_export, photo_builder, kiosk and
#                           cli, which need the program (and the presenter it draws) built so,
#                           about 20 more minutes of compiling on two cores
set -euo pipefail
cd "$(dirname "$0")/.."
suites=(core synth tts_bridge espeak dialogue host demo_host ui playback audio_output service)
if [[ ${1:-} == all ]]; then
    suites+=(presenter video_export photo_builder kiosk cli)
fi
werror=${ROSTO_WERROR:-OFF}
if [[ ${CI:-} == true ]]; then
    werror=ON
fi
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DROSTO_WERROR="$werror" \
    -DROSTO_SANITIZE=address,undefined >/dev/null
targets=("${suites[@]/%/_tests}")
if [[ ${1:-} == all ]]; then
    targets+=(presenter)
fi
cmake --build build-asan --parallel --target "${targets[@]}"
# dlclose made a no-op: see the file. The ASan runtime must come first among the preloads.
cc -shared -fPIC -o build-asan/keep_libraries_loaded.so tools/keep_libraries_loaded.c
export LD_PRELOAD="$(c++ -print-file-name=libasan.so):$PWD/build-asan/keep_libraries_loaded.so"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export LSAN_OPTIONS=suppressions=$PWD/tools/lsan.supp:print_suppressions=0
for suite in "${suites[@]}"; do
    echo "sanitize: ${suite}_tests"
    build-asan/bin/"${suite}"_tests --gtest_brief=1
done
echo "sanitize: ${#suites[@]} suites clean under AddressSanitizer + UBSan"
