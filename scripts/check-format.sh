#!/usr/bin/env bash
# Fails, listing the files, when a C++ source of the tree differs from what clang-format
# makes of it (the repo's .clang-format). CTest runs it as `format_check`.
#
#   scripts/check-format.sh [clang-format]
#
# The files are the tracked *.cpp/*.h (git ls-files) or, outside a git checkout, every one
# below engine, passes, samples, tests and tools. Fix with `clang-format -i FILE...`.
set -euo pipefail
cd "$(dirname "$0")/.."
format=${1:-clang-format}
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  mapfile -t files < <(git ls-files -- '*.cpp' '*.h' | while read -r f; do [[ -f "$f" ]] && echo "$f"; done)
else
  mapfile -t files < <(find engine passes samples tests tools -name '*.cpp' -o -name '*.h' | sort)
fi
(( ${#files[@]} > 0 )) || { echo "check-format.sh: no sources found" >&2; exit 1; }
# One clang-format process for all files (one per file takes minutes on a loaded 2-core
# machine); with -Werror it reports each difference as FILE:LINE:COL: error: ...
report=$("$format" --dry-run -Werror "${files[@]}" 2>&1) && status=0 || status=$?
mapfile -t bad < <(grep -oE '^[^:]+:[0-9]+:[0-9]+: error' <<<"$report" | cut -d: -f1 | sort -u)
if (( status != 0 || ${#bad[@]} > 0 )); then
  (( ${#bad[@]} > 0 )) || echo "$report" >&2 # clang-format itself failed
  printf 'check-format.sh: not clang-formatted: %s\n' "${bad[@]}" >&2
  echo "check-format.sh: ${#bad[@]} of ${#files[@]} files differ; run: clang-format -i ${bad[*]}" >&2
  exit 1
fi
echo "check-format.sh: ${#files[@]} files clang-formatted"
