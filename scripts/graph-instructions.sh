#!/usr/bin/env bash
# Steady-state instructions per frame of every graph phase (issue 13), independent of the
# machine's load: callgrind runs `glint-graph-bench --profile-frames` twice (LOW and HIGH
# frames of the P-pass synthetic frame) and each function's inclusive count is the
# difference divided by HIGH - LOW, so start-up and the first frames' sizing cancel out.
#   scripts/graph-instructions.sh [passes=1000] [bench=build/release/tools/glint-graph-bench]
# SIM=1 also simulates branch prediction and the caches (slower, about 10x) and prints
# mispredicted conditional branches and L1 data misses per phase: instruction counts miss
# what makes a 10,000-pass frame slower per pass than a 1000-pass one. With SIM=1, the
# simulated last-level cache is the core's L2 (L2=size,ways,line; 1 MB, 16-way: Zen 4/5),
# so "L2 misses" counts the reads and writes that leave the core's private caches.
set -euo pipefail
passes=${1:-1000}
bench=${2:-build/release/tools/glint-graph-bench}
low=${LOW:-4}
high=${HIGH:-14}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
sim=${SIM:-0}
flags=() show=Ir
if [ "$sim" = 1 ]; then
  flags=(--branch-sim=yes --cache-sim=yes --LL="${L2:-1048576,16,64}") show=Ir,Bcm,D1mr,D1mw,DLmr,DLmw
fi
for n in $low $high; do
  valgrind --tool=callgrind "${flags[@]}" --callgrind-out-file="$tmp/cg.$n" "$bench" --profile-frames "$n" \
    --profile-passes "$passes" > /dev/null 2>&1
  callgrind_annotate --inclusive=yes --show=$show --threshold=100 "$tmp/cg.$n" > "$tmp/annotate.$n" 2>/dev/null
done
python3 - "$tmp/annotate.$low" "$tmp/annotate.$high" $((high - low)) "$passes" "$sim" <<'PY'
import re, sys
# A row: one "count (percent)" per event shown (or "." for none), then file:function.
row = re.compile(r"^\s*((?:(?:[\d,]+ \([^)]*\)|\.)\s+)+)\S*?:(.*?)(\(|\s\[|$)")
def load(path):
    counts = {}
    for line in open(path):
        m = row.match(line)
        if m:
            values = [0 if t == "." else int(t.replace(",", ""))
                      for t in re.findall(r"([\d,]+) \([^)]*\)|(\.)", m.group(1)) for t in [t[0] or t[1]]]
            name = m.group(2).strip()
            old = counts.get(name, [0] * len(values))
            counts[name] = [a + b for a, b in zip(old, values)]
    return counts
low, high, frames, passes = load(sys.argv[1]), load(sys.argv[2]), int(sys.argv[3]), sys.argv[4]
sim = sys.argv[5] == "1"
rows = [
    ("declare (SyntheticFrame::declare)", "glint::bench::SyntheticFrame::declare"),
    ("compile, all phases", "glint::graph::GraphCompiler::compile"),
    ("  validate", "glint::graph::detail::validate"),
    ("    edge build", "glint::graph::detail::dependencyEdges"),
    ("    content tracking", "glint::graph::detail::trackContent"),
    ("    pass-name checks", "glint::graph::detail::checkPassNames"),
    ("  cull", "glint::graph::detail::cull"),
    ("  order", "glint::graph::detail::order"),
    ("  lifetimes", "glint::graph::detail::planLifetimes"),
    ("  barriers", "glint::graph::detail::planBarriers"),
    ("  memory plan", "glint::graph::detail::planMemory"),
    ("plan reuse test (PlanSnapshot::matches)", "glint::graph::PlanSnapshot::matches"),
    ("  imports bound (firstUnboundImport)", "glint::graph::firstUnboundImport"),
    ("  imports into the table (bindImports)", "glint::graph::bindImports"),
    ("plan snapshot save (compiling frames)", "glint::graph::PlanSnapshot::save"),
]
def amount(d):
    return f"{d/1e6:9.3f} M" if d >= 1e5 else f"{d/1e3:9.1f} k"
span = f"callgrind, frames {sys.argv[1].rsplit('.',1)[1]} to {sys.argv[2].rsplit('.',1)[1]}"
print(f"per frame, {passes} passes ({span}):")
print(f"  {'':38s} {'instructions':>11s}" + (f" {'mispredicted':>13s} {'L1 misses':>11s} {'L2 misses':>11s}" if sim else ""))
for label, fn in rows:
    h, l = high.get(fn), low.get(fn)
    n = len(h) if h else (6 if sim else 1)
    d = [(a - b) / frames for a, b in zip(h or [0] * n, l or [0] * n)]
    line = f"  {label:38s} {amount(d[0])}"
    if sim:
        line += f"  {amount(d[1])}  {amount(d[2] + d[3])}  {amount(d[4] + d[5])}"
    print(line)
PY
