#!/usr/bin/env bash
# Installs dependencies, builds glint with tests and runs the whole suite through ctest.
# GPU tests run on Mesa lavapipe with the Khronos validation layer and synchronization
# validation on; any validation warning or error fails the test that caused it.
#
#   scripts/test.sh [--asan] [ctest args...]
#
# --asan (what CI runs, .ci/run): afterwards also builds the `asan` preset (clang 14,
# ASan + UBSan, libFuzzer targets when tests/fuzz exists) and runs its whole suite,
# fuzz smoke tests included. Further arguments go to both ctest runs.
set -euo pipefail
cd "$(dirname "$0")/.."
asan=0
if [ "${1:-}" = "--asan" ]; then
  asan=1
  shift
fi
bash scripts/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release
ctest --preset release "$@"
if [ "$asan" -eq 0 ]; then exit 0; fi

echo "test.sh: ASan + UBSan build (preset asan)"
cmake --preset asan >/dev/null
cmake --build --preset asan
ctest --preset asan "$@"
# The fuzz smoke tests come with tests/fuzz; if the folder is there they must have run.
if [ -d tests/fuzz ] && ! ctest --preset asan -N -R '[Ff]uzz' | grep -q 'Total Tests: [1-9]'; then
  echo "test.sh: tests/fuzz exists but the asan build registered no fuzz smoke tests" >&2
  exit 1
fi
