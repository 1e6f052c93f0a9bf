#!/usr/bin/env bash
# Long libFuzzer runs of every glint fuzz target (docs/SECURITY.md). CI runs only the short
# smoke tests (ctest -L fuzz); run this on a spare machine before a release.
#
# Usage: scripts/fuzz-long.sh [build-dir] [seconds-per-target] [target...]
#   build-dir: a clang build configured with -DGLINT_BUILD_FUZZERS=ON (default build/fuzz)
#   seconds-per-target: default 1200
#   targets: default every fuzz_* executable in build-dir/tests/fuzz
# Grown corpora are kept in build-dir/fuzz-long/<target>/corpus, crashes in .../artifacts/,
# the libFuzzer log in .../log.txt; a summary (executions, coverage, findings) is printed.
set -euo pipefail
build=${1:-build/fuzz}
seconds=${2:-1200}
shift $(( $# > 2 ? 2 : $# )) || true
fuzzdir="$build/tests/fuzz"
src="$(cd "$(dirname "$0")/.." && pwd)/tests/fuzz"
[[ -d "$fuzzdir" ]] || { echo "fuzz-long.sh: $fuzzdir not found; configure with -DGLINT_BUILD_FUZZERS=ON" >&2; exit 2; }
targets=("$@")
if (( ${#targets[@]} == 0 )); then
  for exe in "$fuzzdir"/fuzz_*; do [[ -x "$exe" && -f "$exe" ]] && targets+=("$(basename "$exe")"); done
fi
(( ${#targets[@]} > 0 )) || { echo "fuzz-long.sh: no fuzz targets built in $fuzzdir" >&2; exit 2; }
status=0
for t in "${targets[@]}"; do
  out="$build/fuzz-long/$t"
  mkdir -p "$out/corpus" "$out/artifacts"
  args=(-max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1
        -artifact_prefix="$out/artifacts/")
  [[ -f "$src/$t.dict" ]] && args+=(-dict="$src/$t.dict")
  seeds=()
  [[ -d "$fuzzdir/corpus/$t" ]] && seeds+=("$fuzzdir/corpus/$t")
  [[ -d "$src/corpus/$t" ]] && seeds+=("$src/corpus/$t")
  echo "== $t: ${seconds}s, log $out/log.txt"
  touch "$out/.started" # findings are the artifacts of this run, not of earlier ones
  if ! nice -n 19 "$fuzzdir/$t" "${args[@]}" "$out/corpus" "${seeds[@]}" > "$out/log.txt" 2>&1; then
    status=1
  fi
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$out/log.txt" | grep -o '[0-9]*$' || echo "?")
  cov=$(grep -o 'cov: [0-9]*' "$out/log.txt" | tail -1 || echo "cov: ?")
  findings=$(find "$out/artifacts" -type f -newer "$out/.started" | wc -l)
  echo "   executions: $execs, $cov, corpus: $(find "$out/corpus" -type f | wc -l) inputs, findings: $findings"
done
exit $status
