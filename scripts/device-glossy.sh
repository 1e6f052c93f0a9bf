#!/usr/bin/env bash
# The runs behind docs/PERFORMANCE.md's glossy SSR section (issue #11): the glossy chain
# (GGX-sampled trace + ssr-temporal + ssr-denoise) timed next to the mirror-only trace at
# 1920x1080 (and 3840x2160), Hi-Z and linear, deferred pipeline; plus the glossy views of
# an orbiting camera as PNGs. Same bundle and conventions as device-bench.sh; about two
# minutes on an H100.
source "$(dirname "$0")/device-env.sh"
nvidia-smi --query-gpu=name,driver_version,clocks.sm,clocks.max.sm --format=csv > "$out/gpu.txt" 2>&1 || true
bundle/glint-bench --sizes 1920x1080,3840x2160 --tracers hiz,linear-v2 --iterations 1000 --glossy off,on \
  --frames "$frames" --json "$out/glossy.json" --markdown "$out/glossy.md"
for view in final denoised confidence raw; do
  bundle/glint-deferred --size 1920x1080 --ssr hiz --glossy --camera-path orbit --frames 32 --view "$view" \
    --out "$out/glossy_$view.png" > "$out/glossy_$view.txt"
done
cat "$out"/*.md "$out"/glossy_final.txt
tar czf "$final/device-glossy.tgz" -C "$out" .
echo "device glossy done: $final/device-glossy.tgz"
