#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Installs what is missing (Debian 12, as root), then configures build/ and builds the two programs
# (rehab-workbench, rehabctl) and nothing else: scripts/test.sh builds the tests.
set -euo pipefail
cd "$(dirname "$0")/.."
. scripts/install_missing.sh

install_missing \
  build-essential cmake ninja-build pkg-config ccache lld \
  qt6-base-dev qt6-base-dev-tools libqt6serialport6-dev libqt6svg6-dev \
  qt6-tools-dev qt6-tools-dev-tools qt6-l10n-tools linguist-qt6 qt6-translations-l10n \
  libeigen3-dev libqcustomplot-dev libgl-dev fonts-dejavu-core

jobs=$(nproc 2>/dev/null || echo 2)
# Ninja for a new build folder: it starts compiling a target's files while the libraries it links are still being
# built (make waits for each library) and checks what is up to date faster. An existing folder keeps its generator.
gen=()
[ -f build/CMakeCache.txt ] || gen=(-G Ninja)
cmake -S . -B build "${gen[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build build -j"$jobs" --target rehab-workbench rehabctl
