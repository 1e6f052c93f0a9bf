#!/usr/bin/env bash
# The runs behind docs/PERFORMANCE.md section 6: the device's ceiling (glint-ceiling) and
# the one-dispatch Hi-Z pyramid against the per-level build, with every tracer's fetch
# rate as a fraction of the ceiling (glint-bench --ceiling). Same bundle and conventions
# as device-bench.sh.
source "$(dirname "$0")/device-env.sh"
nvidia-smi --query-gpu=name,driver_version,clocks.sm,clocks.max.sm --format=csv > "$out/gpu.txt" 2>&1 || true
for size in 1920x1080 3840x2160; do
  bundle/glint-ceiling --size $size --frames "$frames" --json "$out/ceiling_$size.json" > "$out/ceiling_$size.md"
done
bundle/glint-bench --sizes 1920x1080,3840x2160 --tracers hiz,linear-v2,linear-v0 --iterations 4000 \
  --hiz-build single,per-level --ceiling --frames "$frames" --json "$out/pyramid.json" --markdown "$out/pyramid.md"
cat "$out"/*.md
tar czf "$final/device-pyramid.tgz" -C "$out" .
echo "device pyramid done: $final/device-pyramid.tgz"
