#!/usr/bin/env bash
# The documented recipe (docs/campaigns.md) on a real engine: a campaign as 4 shards run by
# GNU parallel, merged, equals the unsharded run in every field but the timings and the
# build's own description.
# usage: parallel_shards.sh RAYCERT WORK_DIR
set -eu
raycert=$1 work=$2
rm -rf "$work" && mkdir -p "$work" && cd "$work"
common=(--rays 80 --seed 11 --family triangle --family box --family sphere --family mesh --threads 1 --quiet)
"$raycert" fuzz "${common[@]}" --out-dir whole > /dev/null
parallel --will-cite --halt now,fail=1 -j 2 "$raycert" fuzz "${common[@]}" --shard {}/4 --out-dir shard{} '>' /dev/null ::: 0 1 2 3
"$raycert" merge shard0/results.json shard1/results.json shard2/results.json shard3/results.json --out merged.json > /dev/null
python3 - whole/results.json merged.json <<'EOF'
import json, sys
def strip(j):
    # timings differ between runs; the build description is this binary's in both
    for k in ("commit", "compiler", "flags"):
        j.pop(k, None)
    for r in j["runs"]:
        r.pop("seconds")
    return j
whole, merged = (strip(json.load(open(p))) for p in sys.argv[1:3])
assert sum(whole["counts"].values()) > 0, "the campaign traced no ray"
if whole != merged:
    for k in whole:
        if whole[k] != merged.get(k):
            print("differs:", k)
    sys.exit("the merge of the 4 shards differs from the unsharded run")
print("merged 4 shards == unsharded run:", sum(whole["counts"].values()), "verdicts")
EOF
