#!/usr/bin/env bash
# One-command setup on Debian 12: installs the missing packages, builds into build/, then runs
# the main job (demo) or the whole test suite (test; in CI also the sanitizer suites and the
# fuzzers). Safe to run again: it only installs what
# is missing and rebuilds incrementally.
set -euo pipefail

mode=${1:-}
if [[ $mode != demo && $mode != test ]]; then
    echo "usage: $0 demo|test" >&2
    exit 2
fi
cd "$(dirname "$0")/.."

mapfile -t packages < <(sed 's/#.*//' tools/debian-packages.txt | awk 'NF { print $1 }')
missing=()
for package in "${packages[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q 'install ok installed'; then
        missing+=("$package")
    fi
done
if ((${#missing[@]} > 0)); then
    echo "bootstrap: installing ${missing[*]}"
    sudo=()
    if [[ $(id -u) -ne 0 ]]; then
        sudo=(sudo)
    fi
    export DEBIAN_FRONTEND=noninteractive
    "${sudo[@]}" apt-get update -qq
    "${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# Warnings are errors in CI (CI=true) and for developers who ask (ROSTO_WERROR=ON), never in a
# user's build: another compiler version may warn where ours does not.
werror=${ROSTO_WERROR:-OFF}
if [[ ${CI:-} == true ]]; then
    werror=ON
fi
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DROSTO_WERROR="$werror"
cmake --build build --parallel

if [[ $mode == demo ]]; then
    script=config/scripts/banco.yaml
    if [[ -n ${DISPLAY:-} || -n ${WAYLAND_DISPLAY:-} ]] && [[ -z ${SDL_VIDEODRIVER:-} ]]; then
        echo "bootstrap: the kiosk in demo mode, full screen (Alt+F4 closes it)"
        exec build/bin/rosto kiosk --script "$script" --demo
    fi
    # No display: the same kiosk offscreen, one customer through the script, recorded. A new
    # name each run: nothing from an earlier run is overwritten.
    out=build/demo/$(date +%Y%m%d-%H%M%S)
    mkdir -p "$out"
    echo "bootstrap: no display here; the kiosk runs offscreen for one pass of $script and"
    echo "           saves it as $out/kiosk.mp4 (picture and sound), with a screenshot of each"
    echo "           screen in $out/screens/"
    status=0
    # SDL's dummy driver draws with its software renderer: no GPU or EGL needed, and reading the
    # screen back for the recording costs a copy; offscreen (EGL) is the fallback.
    for driver in dummy offscreen; do
        status=0
        SDL_VIDEODRIVER=$driver build/bin/rosto kiosk --script "$script" --demo --passes 1 \
            --windowed 1920x1080 --run-for 900 --record "$out/kiosk.mp4" \
            --screenshots "$out/screens" --screenshot "$out/last.png" --stats \
            2>"$out/kiosk.log" || status=$?
        cat "$out/kiosk.log" >&2
        if [[ $status -ne 1 ]] || ! grep -q "no display" "$out/kiosk.log"; then
            break
        fi
    done
    exit "$status"
fi
ctest --test-dir build --output-on-failure --parallel "$(nproc)"
# CI (and a developer who asks) also runs the library suites under the sanitizers and
# every fuzzer for a short while from its seed corpus.
if [[ ${CI:-} == true || ${ROSTO_FULL_CHECKS:-} == 1 ]]; then
    tools/sanitize.sh
    tools/fuzz.sh 20
fi
