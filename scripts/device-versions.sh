#!/usr/bin/env bash
# Re-measures the linear loop versions and the default Hi-Z configuration after the
# split of whole and partial batches (same bundle and conventions as device-bench.sh).
source "$(dirname "$0")/device-env.sh"
bundle/glint-bench --sizes 1920x1080,3840x2160 --tracers linear-v0,linear-v1,linear-v2 --iterations 2000,4000 \
  --frames "$frames" --json "$out/versions.json" --markdown "$out/versions.md"
bundle/glint-bench --sizes 3840x2160 --tracers hiz --iterations 4000 --hiz-start 2,4 \
  --frames "$frames" --json "$out/hiz_default.json" --markdown "$out/hiz_default.md"
cat "$out"/*.md
tar czf "$final/device-versions.tgz" -C "$out" .
