#!/usr/bin/env bash
# Runs the GPU benchmarks on a machine that has no build tools: the programs and the
# libraries they need come in bundle/ (made by ../shared/tools/device-bundle from a
# release build), results go to $OUT (or ./bench-out). Used for docs/PERFORMANCE.md.
source "$(dirname "$0")/device-env.sh"
bench=bundle/glint-bench
nvidia-smi --query-gpu=name,driver_version,clocks.sm,clocks.max.sm --format=csv > "$out/gpu.txt" 2>&1 || true
# 1. The article's first table: the three linear loop versions at the article's cap.
$bench --sizes 1920x1080,3840x2160 --tracers linear-v0,linear-v1,linear-v2 --iterations 2000 --frames "$frames" \
  --json "$out/linear_versions.json" --markdown "$out/linear_versions.md"
# 2. The article's second table: linear vs Hi-Z by iteration cap (4000 reaches any screen edge at 4K).
$bench --sizes 1280x720,1920x1080,3840x2160 --tracers linear-v2,hiz --iterations 25,100,300,1000,4000 \
  --frames "$frames" --json "$out/hiz_vs_linear.json" --markdown "$out/hiz_vs_linear.md"
# 3. Forward pipeline: what the normal/mask pre-pass costs.
$bench --sizes 1920x1080,3840x2160 --tracers off,linear-v2,hiz --iterations 1000 --pipeline forward \
  --frames "$frames" --json "$out/forward.json" --markdown "$out/forward.md"
$bench --sizes 1920x1080,3840x2160 --tracers off,linear-v2,hiz --iterations 1000 --pipeline deferred \
  --frames "$frames" --json "$out/deferred.json" --markdown "$out/deferred.md"
bundle/glint-deferred --size 1920x1080 --compare --out "$out/deferred_compare.png" > "$out/deferred_sample.txt"
bundle/glint-graph-bench --benchmark_repetitions=3 --benchmark_report_aggregates_only=true > "$out/graph_compile.txt"
cat "$out"/*.md
tar czf "$final/device-bench.tgz" -C "$out" .
echo "device bench done: $final/device-bench.tgz"

