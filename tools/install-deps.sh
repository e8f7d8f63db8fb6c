#!/usr/bin/env bash
# Installs everything crater needs to build, test and plot on Debian 12 (run as root or via sudo).
# libclang-rt-14-dev holds libFuzzer and the sanitizer runtimes for clang (tools/run-fuzz.sh).
set -euo pipefail
export DEBIAN_FRONTEND=noninteractive
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends \
  build-essential cmake ninja-build pkg-config clang clang-format libclang-rt-14-dev \
  libtomlplusplus-dev libcli11-dev libfmt-dev libhdf5-dev nlohmann-json3-dev \
  libgtest-dev libgmock-dev libbenchmark-dev libomp-dev \
  python3 python3-numpy python3-matplotlib python3-h5py python3-paraview
