#!/usr/bin/env bash
# Installs the Debian packages pushgrasp builds and tests with. Idempotent: does nothing
# (and needs no network) when every package is already present.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libcgal-dev libgmp-dev libmpfr-dev libeigen3-dev libembree-dev libompl-dev
  liburdfdom-dev libtinyxml2-dev libassimp-dev librapidcheck-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
  libtbb-dev libboost-filesystem-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  librsvg2-bin
  clang-14 libclang-rt-14-dev   # the sanitizer build and libFuzzer (tests/fuzz)
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
