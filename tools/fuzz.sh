#!/usr/bin/env bash
# Builds the libFuzzer harnesses of tests/fuzz with clang, AddressSanitizer and UBSan into
# build-fuzz/, then runs each from its committed seed corpus for SECONDS (default 20) and prints
# one line per harness: runs, corpus size, and whether it found anything. A finding is saved as
# build-fuzz/findings/NAME-crash-... and the script exits 1. Needs the main build's presenter
# (build/share/rosto/presenter) for the manifest harness.
#   tools/fuzz.sh [SECONDS] [NAME...]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-20}
shift || true
names=("$@")
if ((${#names[@]} == 0)); then
    names=(phones textgrid wav png tables normalizer script manifest settings postures kiosk_config
        wording host_protocol)
fi
CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DROSTO_FUZZ=ON -DROSTO_SANITIZE=address,undefined -DROSTO_BUILD_TESTS=OFF >/dev/null
cmake --build build-fuzz --parallel --target "${names[@]/#/fuzz_}"
mkdir -p build-fuzz/findings
export ROSTO_PRESENTER_DIR=${ROSTO_PRESENTER_DIR:-$PWD/build/share/rosto/presenter}
failed=0
for name in "${names[@]}"; do
    # New inputs go to a scratch corpus; the committed seeds stay as they are.
    work=build-fuzz/corpus/$name
    mkdir -p "$work"
    log=build-fuzz/findings/$name.log
    status=0
    build-fuzz/bin/fuzz_"$name" "$work" "tests/fuzz/corpus/$name" -max_total_time="$seconds" \
        -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
        -artifact_prefix="build-fuzz/findings/$name-" >"$log" 2>&1 || status=$?
    runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
    if ((status == 0)); then
        echo "fuzz $name: ${runs:-?} runs in ${seconds} s, corpus $(ls "$work" | wc -l) inputs, no finding"
    else
        echo "fuzz $name: FINDING after ${runs:-?} runs (exit $status), see $log:"
        grep -E "^(==|SUMMARY|.*runtime error)" "$log" | head -5 || true
        failed=1
    fi
done
exit "$failed"
