#!/usr/bin/env bash
# Installs dependencies, builds glint (release) and renders the main sample to PNG.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release
./build/release/samples/glint-deferred "$@"
