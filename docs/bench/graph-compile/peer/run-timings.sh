#!/usr/bin/env bash
# One timing round, peer and glint back to back under the same load (results in $1, tag $2):
#   run-timings.sh DIR TAG [peer-bench] [glint-graph-bench] [glint bench with BM_CompileAfterCacheFlush]
set -euo pipefail
dir=$1 tag=$2
peer=${3:-./peer-bench}
glint=${4:-/work/main/build/release/tools/glint-graph-bench}
flush=${5:-}
args=(--benchmark_repetitions=5 --benchmark_report_aggregates_only=true --benchmark_out_format=json)
uptime > "$dir/uptime_$tag.txt"
"$peer" "${args[@]}" --benchmark_out="$dir/peer_$tag.json" > "$dir/peer_$tag.txt" 2>&1
uptime >> "$dir/uptime_$tag.txt"
"$glint" --benchmark_filter='BM_(Setup|SetupAndCompile|SetupAndCompileRotating)/(100|1000|10000)$' "${args[@]}" \
  --benchmark_out="$dir/glint_$tag.json" > "$dir/glint_$tag.txt" 2>&1
uptime >> "$dir/uptime_$tag.txt"
if [ -n "$flush" ]; then
  "$flush" --benchmark_filter='BM_(Compile|CompileAfterCacheFlush)/(1000|10000)$' "${args[@]}" \
    --benchmark_out="$dir/glint_compile_$tag.json" > "$dir/glint_compile_$tag.txt" 2>&1
  uptime >> "$dir/uptime_$tag.txt"
fi
