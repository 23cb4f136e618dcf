#!/usr/bin/env bash
# README command 1: install the Debian packages, build everything, run the default a320 study.
set -euo pipefail
cd "$(dirname "$0")/.."
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends $(grep -v '^#' tools/debian-packages.txt) >/dev/null
cmake -S . -B build >/dev/null
cmake --build build -j2
bash tools/default-study.sh build
