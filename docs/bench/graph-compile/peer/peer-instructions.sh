#!/usr/bin/env bash
# Steady-state cost per frame of the peer frame graph (skaarj1989/FrameGraph) on glint's
# synthetic frame, independent of the machine's load: callgrind runs `peer-bench
# --profile-frames` twice (LOW and HIGH frames of the P-pass frame) and each count is the
# difference divided by HIGH - LOW, as glint's scripts/graph-instructions.sh does.
#   peer-instructions.sh [passes=1000] [bench=./peer-bench]
# WHICH=glint reads glint's glint-graph-bench instead (give its path as bench), with the
# same columns, so both libraries' counts come from one parser:
#   WHICH=glint peer-instructions.sh 10000 /work/main/build/release/tools/glint-graph-bench
# Simulates branch prediction and the caches (--LL = the core's 1 MB 16-way L2, as
# glint's SIM=1): instructions, mispredicted conditional branches, L1 and L2 data misses.
set -euo pipefail
passes=${1:-1000}
bench=${2:-./peer-bench}
low=${LOW:-4}
high=${HIGH:-14}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
show=Ir,Bcm,D1mr,D1mw,DLmr,DLmw
for n in $low $high; do
  valgrind --tool=callgrind --branch-sim=yes --cache-sim=yes --LL="${L2:-1048576,16,64}" \
    --callgrind-out-file="$tmp/cg.$n" "$bench" --profile-frames "$n" --profile-passes "$passes" > /dev/null 2>&1
  callgrind_annotate --inclusive=yes --show=$show --threshold=100 "$tmp/cg.$n" > "$tmp/annotate.$n" 2>/dev/null
  # KEEP=DIR keeps each run's top of the inclusive profile (the raw numbers behind the table).
  [ -z "${KEEP:-}" ] || head -n 60 "$tmp/annotate.$n" > "$KEEP/${WHICH:-peer}_${passes}_frames$n.annotate.txt"
done
python3 - "$tmp/annotate.$low" "$tmp/annotate.$high" $((high - low)) "$passes" "${WHICH:-peer}" <<'PY'
import re, sys
# A row: one count per event, "N (percent)", a bare "0" or ".", then file:function.
row = re.compile(r"^\s*((?:(?:[\d,]+(?: \([^)]*\))?|\.)\s+)+)\S*?:(.*?)(\(|\s\[|$)")
def load(path):
    counts = {}
    for line in open(path):
        t = re.match(r"^\s*([\d,\s()%.]+?)\s*PROGRAM TOTALS", line)
        if t:
            counts["TOTAL"] = [int(v.replace(",", "")) for v in re.findall(r"[\d,]{2,}|\d", re.sub(r"\([^)]*\)", "", t.group(1)))]
            continue
        m = row.match(line)
        if m:
            values = [0 if t == "." else int(t.replace(",", ""))
                      for t in re.findall(r"([\d,]+)(?: \([^)]*\))?|(\.)", m.group(1)) for t in [t[0] or t[1]]]
            name = m.group(2).strip()
            old = counts.get(name, [0] * len(values))
            counts[name] = [a + b for a, b in zip(old, values)]
    return counts
low, high, frames, passes = load(sys.argv[1]), load(sys.argv[2]), int(sys.argv[3]), sys.argv[4]
rows = {
    "peer": [
        ("whole frame (program total)", "TOTAL"),
        ("setup (fresh FrameGraph, declare)", "peerbench::declareFrame"),
        ("compile (FrameGraph::compile)", "FrameGraph::compile"),
        ("destroy (~FrameGraph)", "peerbench::destroyFrame"),
    ],
    "glint": [
        ("whole frame (program total)", "TOTAL"),
        ("setup (SyntheticFrame::declare)", "glint::bench::SyntheticFrame::declare"),
        ("compile (GraphCompiler::compile)", "glint::graph::GraphCompiler::compile"),
        ("plan snapshot save (PlanSnapshot::save)", "glint::graph::PlanSnapshot::save"),
    ],
}[sys.argv[5]]
def amount(d):
    return f"{d/1e6:9.3f} M" if d >= 1e5 else f"{d/1e3:9.1f} k"
print(f"per frame, {passes} passes (callgrind, frames {sys.argv[1].rsplit('.',1)[1]} to {sys.argv[2].rsplit('.',1)[1]}):")
print(f"  {'':40s} {'instructions':>11s} {'mispredicted':>12s} {'L1 rd miss':>11s} {'L1 wr miss':>11s}"
      f" {'L2 rd miss':>11s} {'L2 wr miss':>11s}")
for label, fn in rows:
    h, l = high.get(fn), low.get(fn)
    d = [(a - b) / frames for a, b in zip(h or [0] * 6, l or [0] * 6)]
    print(f"  {label:40s} " + " ".join(f"{amount(v):>11s}" for v in d))
PY
