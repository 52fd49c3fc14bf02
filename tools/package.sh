#!/usr/bin/env bash
# Builds the Debian package rosto_VERSION_ARCH.deb into build/dist/ (CPack's DEB generator) and
# checks it with tools/check-package.sh. Needs the packages of tools/debian-packages.txt
# (tools/bootstrap.sh installs them).
#   tools/package.sh
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build --parallel
rm -rf build/dist
cpack --config build/CPackConfig.cmake -G DEB -B build/dist >/dev/null
deb=$(ls build/dist/*.deb)
echo "package: $deb"
tools/check-package.sh "$deb"
