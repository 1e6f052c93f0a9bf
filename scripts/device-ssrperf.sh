#!/usr/bin/env bash
# The runs behind docs/PERFORMANCE.md section 7 (issue #12 items 3-6): every SSR
# performance variant against its "before" in the same run, at 1920x1080 and 3840x2160,
# cap 4000 (reaches any screen edge at 4K), built-in scene, default settings otherwise.
#   tiles=off       full-screen dispatch (before item 3); default = tile classification on
#   exit=K          wave-level early exit at K lanes (item 4; default 0 = off)
#   half=on         half-resolution trace + upsample (item 5)
#   batch=2         linear v1/v2 in batches of two (item 6; default 4)
# The Hi-Z run also measures the device's ceiling (glint-ceiling) for the fetch-rate
# fractions. Same bundle and conventions as device-bench.sh; about 3-5 minutes on an H100.
source "$(dirname "$0")/device-env.sh"
bench=bundle/glint-bench
sizes=1920x1080,3840x2160
nvidia-smi --query-gpu=name,driver_version,clocks.sm,clocks.max.sm --format=csv > "$out/gpu.txt" 2>&1 || true
$bench --sizes $sizes --tracers hiz --iterations 4000 --ceiling --frames "$frames" \
  --ssr-variants default,tiles=off,exit=8,exit=16,exit=24,half=on,half=on+tiles=off \
  --json "$out/ssrperf_hiz.json" --markdown "$out/ssrperf_hiz.md"
$bench --sizes $sizes --tracers linear-v2,linear-v1 --iterations 4000 --frames "$frames" \
  --ssr-variants default,tiles=off,batch=2,batch=2+tiles=off,exit=8,exit=16,exit=24,half=on \
  --json "$out/ssrperf_linear_v2_v1.json" --markdown "$out/ssrperf_linear_v2_v1.md"
$bench --sizes $sizes --tracers linear-v0 --iterations 4000 --frames "$frames" \
  --ssr-variants default,tiles=off,exit=16,half=on \
  --json "$out/ssrperf_linear_v0.json" --markdown "$out/ssrperf_linear_v0.md"
cat "$out"/*.md
tar czf "$final/device-ssrperf.tgz" -C "$out" .
echo "device ssrperf done: $final/device-ssrperf.tgz"
