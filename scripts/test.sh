#!/usr/bin/env bash
# Installs dependencies, builds glint with tests and runs the whole suite through ctest.
# GPU tests run on Mesa lavapipe with the Khronos validation layer and synchronization
# validation on; any validation warning or error fails the test that caused it.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release
ctest --preset release "$@"
