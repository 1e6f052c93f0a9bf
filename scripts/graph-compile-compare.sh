#!/usr/bin/env bash
# Times two builds of glint-graph-bench against each other (issue 13): ROUNDS rounds, each
# running BEFORE then AFTER on the same benchmarks, so that a change in the machine's load
# hits both alike. Writes each run's JSON to OUT_DIR and prints min / median CPU time per
# benchmark over all rounds. Run it on an idle machine: the medians are wall-clock bound.
#   scripts/graph-compile-compare.sh BEFORE_BENCH AFTER_BENCH [OUT_DIR]
#   ROUNDS=2 REPS=10 FILTER='BM_(Setup|Compile|SetupAndCompile)/(1000|10000)$' ...
set -euo pipefail
if [ $# -lt 2 ] || [ ! -x "$1" ] || [ ! -x "$2" ]; then
  echo "usage: $0 BEFORE_BENCH AFTER_BENCH [OUT_DIR]" >&2
  exit 2
fi
before=$1 after=$2 dir=${3:-$(mktemp -d)}
rounds=${ROUNDS:-2} reps=${REPS:-10}
filter=${FILTER:-'BM_(Setup|Compile|SetupAndCompile|SetupAndCompileRotating|PlanReuse)/(100|1000|10000)$'}
mkdir -p "$dir"
for r in $(seq 1 "$rounds"); do
  for side in before after; do
    bench=$before
    [ "$side" = after ] && bench=$after
    "$bench" --benchmark_filter="$filter" --benchmark_repetitions="$reps" --benchmark_min_time=0.2 \
      --benchmark_format=json > "$dir/${side}_round$r.json" 2> /dev/null
  done
done
echo "load average after the runs: $(cut -d' ' -f1-3 /proc/loadavg); JSON in $dir"
python3 - "$dir" "$rounds" <<'PY'
import json, statistics, sys
from collections import defaultdict
dir, rounds = sys.argv[1], int(sys.argv[2])
times = {"before": defaultdict(list), "after": defaultdict(list)}
for side in times:
    for r in range(1, rounds + 1):
        for b in json.load(open(f"{dir}/{side}_round{r}.json"))["benchmarks"]:
            if b.get("run_type") == "iteration":
                times[side][b["run_name"]].append(b["cpu_time"])
print(f"| benchmark (CPU time, us) | before min / median | after min / median |")
print("|---|---|---|")
for name in times["before"]:
    cells = []
    for side in ("before", "after"):
        t = times[side].get(name, [])
        cells.append(f"{min(t):.1f} / {statistics.median(t):.1f}" if t else "-")
    print(f"| {name} | {cells[0]} | {cells[1]} |")
PY
