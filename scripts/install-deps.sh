#!/usr/bin/env bash
# Installs every Debian package kpmp needs to build, test and run.
# Safe to run repeatedly; needs root (or sudo) and Debian's package archive.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libbox2d-dev libompl-dev libeigen3-dev
  libcmocka-dev nlohmann-json3-dev libserd-dev libode-dev libbenchmark-dev librsvg2-dev
  python3 python3-venv python3-numpy luajit ompl-demos
  love lua-cjson xvfb xauth libgl1-mesa-dri
)

if [ "$(id -u)" -ne 0 ]; then SUDO=sudo; else SUDO=; fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ "${#missing[@]}" -gt 0 ]; then
  echo "kpmp: installing ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -q
  $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
