#!/usr/bin/env python3
"""Compare two raycert fuzz results.json files in every field but the timings
(`seconds`) and the build's `commit`: a refactoring must not change a single count,
histogram bin or percentile.  usage: compare_results.py BEFORE AFTER  (exit 1 on a difference)"""
import json
import sys


def strip(j):
    j.pop("commit", None)
    for run in j.get("runs", []):
        run.pop("seconds", None)
    return j


def diff(a, b, path, out):
    if type(a) is not type(b):
        out.append(f"{path}: {a!r} != {b!r}")
    elif isinstance(a, dict):
        for k in sorted(set(a) | set(b)):
            if k not in a or k not in b:
                out.append(f"{path}.{k}: only in {'after' if k in b else 'before'}")
            else:
                diff(a[k], b[k], f"{path}.{k}", out)
    elif isinstance(a, list):
        if len(a) != len(b):
            out.append(f"{path}: {len(a)} items != {len(b)}")
        for i, (x, y) in enumerate(zip(a, b)):
            diff(x, y, f"{path}[{i}]", out)
    elif a != b:
        out.append(f"{path}: {a!r} != {b!r}")


before, after = (strip(json.load(open(p))) for p in sys.argv[1:3])
if not before.get("runs"):
    sys.exit("the first file holds no runs: nothing was compared")
out = []
diff(before, after, "", out)
for line in out[:50]:
    print(line)
runs = len(before["runs"])
rays = sum(r["rays"] for r in before["runs"])
if out:
    print(f"{len(out)} differences")
    sys.exit(1)
print(f"identical but for seconds and commit: {runs} runs, {rays} verdicts")
