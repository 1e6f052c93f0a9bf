#!/usr/bin/env python3
"""Median time per pass and the 10,000/1000 per-pass ratio of each benchmark, from Google
Benchmark JSON files (--benchmark_repetitions with aggregates), as a markdown table.
    summarize.py peer_run2.json glint_run2.json [more.json ...]"""
import json, re, sys

rows = {}
for path in sys.argv[1:]:
    for b in json.load(open(path))["benchmarks"]:
        if b.get("aggregate_name") != "median":
            continue
        m = re.match(r"(BM_\w+)/(\d+)", b["run_name"])
        if m:
            rows.setdefault(m.group(1), {})[int(m.group(2))] = (b["real_time"], b["cpu_time"])

print("| benchmark | 1000: wall / cpu (us) | 10,000: wall / cpu (us) | ns per pass at 1000 (cpu) "
      "| ns per pass at 10,000 (cpu) | per-pass ratio 10k/1000 wall / cpu |")
print("|---|---|---|---|---|---|")
for name, by in rows.items():
    if 1000 not in by or 10000 not in by:
        continue
    (w1, c1), (w2, c2) = by[1000], by[10000]
    print(f"| {name} | {w1:.1f} / {c1:.1f} | {w2:.0f} / {c2:.0f} | {c1:.1f} | {c2 / 10:.1f} "
          f"| {w2 / (10 * w1):.2f} / {c2 / (10 * c1):.2f} |")
