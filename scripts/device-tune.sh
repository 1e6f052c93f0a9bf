#!/usr/bin/env bash
# The tuning sweep behind docs/PERFORMANCE.md's "missed targets" section: SSR workgroup
# shapes and Hi-Z start levels at 3840x2160 with a cap that reaches the screen edge,
# plus the steps heat maps. Same bundle and conventions as device-bench.sh.
source "$(dirname "$0")/device-env.sh"
bundle/glint-bench --sizes 3840x2160 --tracers linear-v0,linear-v2,hiz --iterations 4000 \
  --workgroups 8x8,16x8,8x16,16x16,32x8,8x4 --hiz-start 2,3,4 --frames "$frames" \
  --json "$out/tune_4k.json" --markdown "$out/tune_4k.md"
for t in linear-v2 hiz; do
  bundle/glint-deferred --size 3840x2160 --ssr $t --max-iterations 4000 --view steps --out "$out/steps_4k_$t.png" \
    > "$out/steps_4k_$t.txt"
done
cat "$out"/*.md "$out"/*.txt
tar czf "$final/device-tune.tgz" -C "$out" .
echo "device tune done: $final/device-tune.tgz"
