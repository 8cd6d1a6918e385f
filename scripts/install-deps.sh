#!/usr/bin/env bash
# Installs every Debian 12 package cmgp needs to build, test, benchmark and render.
# Idempotent: packages already present are skipped by apt; `apt-get update` runs once.
set -euo pipefail

packages=(
  build-essential cmake git pkg-config
  libompl-dev libfcl-dev libccd-dev libeigen3-dev libyaml-cpp-dev nlohmann-json3-dev libboost-dev
  libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  ompl-demos python3 python3-matplotlib sqlite3
  chromium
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
