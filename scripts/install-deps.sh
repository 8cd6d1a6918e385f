#!/usr/bin/env bash
# Installs every Debian 12 package cmgp needs to build, test, benchmark and render.
# Idempotent: packages already present are skipped by apt; `apt-get update` runs once.
set -euo pipefail

packages=(
  build-essential cmake git pkg-config
  libompl-dev libfcl-dev libccd-dev libeigen3-dev libyaml-cpp-dev nlohmann-json3-dev libboost-dev
  libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  ompl-demos python3 python3-matplotlib sqlite3 doxygen
  chromium
  # reliability (scripts/sanitizer-trees.sh): clang for the libFuzzer targets, whose fuzzer and
  # sanitizer runtimes are in libclang-rt-14-dev (only recommended by clang, so named here); llvm
  # for llvm-symbolizer (readable sanitizer stacks). GCC's ASan, UBSan and TSan runtimes come with
  # build-essential.
  clang libclang-rt-14-dev llvm
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ "${#missing[@]}" -gt 0 ]; then
  sudo_cmd=""
  [ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
  $sudo_cmd apt-get update
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y --no-install-recommends "${missing[@]}"
fi
