#!/usr/bin/env bash
# Re-measures the linear loop versions and the default Hi-Z configuration after the
# split of whole and partial batches (same bundle and conventions as device-bench.sh).
set -euo pipefail
final=${OUT:-bench-out}
out=$(mktemp -d)
mkdir -p "$final"
export LD_LIBRARY_PATH=$PWD/bundle/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}
if [ -z "${VK_DRIVER_FILES:-}" ] && [ -f /usr/local/nvidia/share/vulkan/icd.d/nvidia_icd.json ]; then
  export VK_DRIVER_FILES=/usr/local/nvidia/share/vulkan/icd.d/nvidia_icd.json
fi
frames=${FRAMES:-40}
bundle/glint-bench --sizes 1920x1080,3840x2160 --tracers linear-v0,linear-v1,linear-v2 --iterations 2000,4000 \
  --frames "$frames" --json "$out/versions.json" --markdown "$out/versions.md"
bundle/glint-bench --sizes 3840x2160 --tracers hiz --iterations 4000 --hiz-start 2,4 \
  --frames "$frames" --json "$out/hiz_default.json" --markdown "$out/hiz_default.md"
cat "$out"/*.md
tar czf "$final/device-versions.tgz" -C "$out" .
