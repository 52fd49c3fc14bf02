#!/usr/bin/env bash
# One-command setup on Debian 12: installs the missing packages, builds into build/, then runs
# the main job (demo) or the whole test suite (test). Safe to run again: it only installs what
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
    exec build/bin/rosto demo --out build/demo --force
fi
exec ctest --test-dir build --output-on-failure --parallel "$(nproc)"
