#!/usr/bin/env bash
# Steady-state instructions per frame of every graph phase (issue 13), independent of the
# machine's load: callgrind runs `glint-graph-bench --profile-frames` twice (LOW and HIGH
# frames of the P-pass synthetic frame) and each function's inclusive count is the
# difference divided by HIGH - LOW, so start-up and the first frames' sizing cancel out.
#   scripts/graph-instructions.sh [passes=1000] [bench=build/release/tools/glint-graph-bench]
set -euo pipefail
passes=${1:-1000}
bench=${2:-build/release/tools/glint-graph-bench}
low=${LOW:-4}
high=${HIGH:-14}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for n in $low $high; do
  valgrind --tool=callgrind --callgrind-out-file="$tmp/cg.$n" "$bench" --profile-frames "$n" \
    --profile-passes "$passes" > /dev/null 2>&1
  callgrind_annotate --inclusive=yes --threshold=100 "$tmp/cg.$n" > "$tmp/annotate.$n" 2>/dev/null
done
python3 - "$tmp/annotate.$low" "$tmp/annotate.$high" $((high - low)) "$passes" <<'PY'
import re, sys
def load(path):
    counts = {}
    for line in open(path):
        m = re.match(r"\s*([\d,]+) \([^)]*\)\s+\S*?:(.*?)(\(|\s\[|$)", line)
        if m:
            name = m.group(2).strip()
            counts[name] = counts.get(name, 0) + int(m.group(1).replace(",", ""))
    return counts
low, high, frames, passes = load(sys.argv[1]), load(sys.argv[2]), int(sys.argv[3]), sys.argv[4]
rows = [
    ("declare (SyntheticFrame::declare)", "glint::bench::SyntheticFrame::declare"),
    ("compile, all phases", "glint::graph::GraphCompiler::compile"),
    ("  validate", "glint::graph::detail::validate"),
    ("    edge build", "glint::graph::detail::dependencyEdges"),
    ("    content tracking", "glint::graph::detail::trackContent"),
    ("    declaration checks", "glint::graph::detail::checkDeclarations"),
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
print(f"instructions per frame, {passes} passes (callgrind, frames {sys.argv[1].rsplit('.',1)[1]} to {sys.argv[2].rsplit('.',1)[1]}):")
for label, fn in rows:
    d = (high.get(fn, 0) - low.get(fn, 0)) / frames
    print(f"  {label:38s} {d/1e6:9.3f} M" if d >= 1e5 else f"  {label:38s} {d/1e3:9.1f} k")
PY
