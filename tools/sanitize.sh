#!/usr/bin/env bash
# The suites of the libraries that read outside input and draw the frames (core, synth,
# tts_bridge, espeak, dialogue), built with AddressSanitizer + UndefinedBehaviorSanitizer into
# build-asan/ and run: any memory error, leak or undefined behaviour fails the run (no
# recovery). Third-party libraries' own leaks: tools/lsan.supp, each entry justified.
set -euo pipefail
cd "$(dirname "$0")/.."
suites=(core synth tts_bridge espeak dialogue)
werror=${ROSTO_WERROR:-OFF}
if [[ ${CI:-} == true ]]; then
    werror=ON
fi
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DROSTO_WERROR="$werror" \
    -DROSTO_SANITIZE=address,undefined >/dev/null
cmake --build build-asan --parallel --target "${suites[@]/%/_tests}"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export LSAN_OPTIONS=suppressions=$PWD/tools/lsan.supp:print_suppressions=0
for suite in "${suites[@]}"; do
    echo "sanitize: ${suite}_tests"
    build-asan/bin/"${suite}"_tests --gtest_brief=1
done
echo "sanitize: ${#suites[@]} suites clean under AddressSanitizer + UBSan"
