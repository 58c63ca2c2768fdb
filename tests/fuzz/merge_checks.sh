#!/usr/bin/env bash
# raycert merge takes exactly the shards 0 … N−1 of one campaign and range-checks every
# number it reads; replay and fuzz never report a check that checked nothing; replay never
# hands an invalid ray to a tier; usage errors start with "raycert:", are short and strict.
# usage: merge_checks.sh RAYCERT WORK_DIR
set -u
raycert=$1 work=$2
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
# expect N PATTERN CMD…: exit status N and stderr containing PATTERN
expect() {
  local want=$1 pattern=$2; shift 2
  local err rc
  err=$("$@" 2>&1 >/dev/null); rc=$?
  [ "$rc" -eq "$want" ] || fail "exit $rc, expected $want: $* ($err)"
  [[ "$err" == *"$pattern"* ]] || fail "stderr of '$*' lacks '$pattern': $err"
}

common=(--rays 64 --family triangle --family cone --quiet)
for i in 0 1 2 3; do "$raycert" fuzz "${common[@]}" --shard $i/4 --out-dir s$i > /dev/null || fail "shard $i/4"; done
"$raycert" fuzz "${common[@]}" --shard 1/2 --out-dir half > /dev/null || fail "shard 1/2"
"$raycert" fuzz "${common[@]}" --shard 1/4 --seed 7 --out-dir seed7 > /dev/null || fail "seed 7"
"$raycert" fuzz --rays 64 --family triangle --quiet --shard 1/4 --out-dir fam > /dev/null || fail "one family"
"$raycert" fuzz "${common[@]}" --tiers fast,robust --shard 1/4 --out-dir tiers > /dev/null || fail "two tiers"
"$raycert" fuzz --rays 32 --family triangle --family cone --quiet --shard 1/4 --out-dir rays32 > /dev/null || fail "32 rays"

expect 0 "" "$raycert" merge s0/results.json s1/results.json s2/results.json s3/results.json --out all.json
expect 2 "s0/results.json: shard: shard 0/4 is also s0/results.json" \
  "$raycert" merge s0/results.json s0/results.json s2/results.json s3/results.json --out m.json
expect 2 "shard 1/4 is missing" "$raycert" merge s0/results.json --out m.json
expect 2 "half/results.json: shard: a share of 2 shards" \
  "$raycert" merge s0/results.json half/results.json --out m.json
expect 2 "seed7/results.json: seed" "$raycert" merge s0/results.json seed7/results.json s2/results.json s3/results.json --out m.json
expect 2 "fam/results.json: runs" "$raycert" merge s0/results.json fam/results.json s2/results.json s3/results.json --out m.json
expect 2 "tiers/results.json: runs" "$raycert" merge s0/results.json tiers/results.json s2/results.json s3/results.json --out m.json
expect 2 "rays32/results.json: rays_per_generator" \
  "$raycert" merge s0/results.json rays32/results.json s2/results.json s3/results.json --out m.json
[ -e m.json ] && fail "a refused merge wrote m.json"
# a merged file is one whole campaign (shard 0/1): merging it twice is a duplicate
expect 2 "is also all.json" "$raycert" merge all.json all.json --out m.json

# every number read is range-checked; the file and the field are named
edit() {  # edit OUT PYTHON-EXPRESSION-ON-j
  python3 -c "import json,sys; j=json.load(open('s0/results.json')); $2; json.dump(j, open('$1','w'))"
}
edit neg.json "j['runs'][0]['rays'] = -3"
expect 2 "neg.json: runs[0].rays: expected a whole number" "$raycert" merge neg.json --out m.json
edit frac.json "j['seed'] = 1.5"
expect 2 "frac.json: seed: expected a whole number" "$raycert" merge frac.json --out m.json
edit banana.json "j['shard'] = 'banana'"
expect 2 "banana.json: shard: expected i/N" "$raycert" merge banana.json --out m.json
edit junk.json "j['shard'] = '0/4junk'"
expect 2 "junk.json: shard: expected i/N" "$raycert" merge junk.json --out m.json
edit n.json "j['runs'][0]['t_ulp']['n'] += 1"
expect 2 "n.json: runs[0].t_ulp.n" "$raycert" merge n.json --out m.json
edit sum.json "j['runs'][0]['classes']['agree'] += 1"
expect 2 "sum.json: runs[0].classes: they add up to" "$raycert" merge sum.json --out m.json
edit total.json "j['counts']['agree'] += 1"
expect 2 "total.json: counts.agree" "$raycert" merge total.json --out m.json
edit big.json "j['runs'][0]['fallbacks'] = 18446744073709551616"
expect 2 "big.json: runs[0].fallbacks" "$raycert" merge big.json --out m.json
edit secs.json "j['runs'][0]['seconds'] = -1"
expect 2 "secs.json: runs[0].seconds" "$raycert" merge secs.json --out m.json

# zero work is an error, not a pass
: > empty.jsonl
expect 2 "empty.jsonl: no reproducer" "$raycert" replay empty.jsonl
expect 2 "empty.jsonl: no reproducer" "$raycert" replay --regress empty.jsonl
mkdir a_dir
expect 2 "a_dir: is a directory" "$raycert" replay a_dir
expect 2 "no ray was traced" "$raycert" fuzz --rays 16 --family triangle --generator tangent --quiet --out-dir none
expect 2 "this shard holds no ray" "$raycert" fuzz --rays 16 --family triangle --shard 3/4 --quiet --out-dir none

# a reproducer whose ray has a NaN or ∞ origin is rejected before any tier sees it (it
# used to kill replay --regress with GMP's SIGFPE)
line=$(grep -m 1 '"subject":"certified"' s1/repro.jsonl || head -n 1 s1/repro.jsonl)
[ -n "$line" ] || fail "no reproducer to edit"
for bad in nan inf -inf; do
  printf '%s\n' "$line" | sed "s/\"origin\": \[\"[^\"]*\"/\"origin\": [\"$bad\"/" > bad_$bad.jsonl
  grep -q "\"origin\": \[\"$bad\"" bad_$bad.jsonl || fail "the edit to $bad did not apply"
  out=$("$raycert" replay --regress bad_$bad.jsonl 2>&1); rc=$?
  [ "$rc" -eq 0 ] || fail "replay --regress on a $bad origin: exit $rc: $out"
  [[ "$out" == *"rejected"* ]] || fail "replay --regress on a $bad origin: not rejected: $out"
  out=$("$raycert" replay bad_$bad.jsonl 2>&1); rc=$?
  [ "$rc" -le 1 ] || fail "replay on a $bad origin: exit $rc: $out"
  [[ "$out" == *": rejected"* ]] || fail "replay on a $bad origin: not rejected: $out"
done

# usage errors: prefixed "raycert:", short, and strict numbers
for args in "--threads -1" "--seed -1" "--seed 18446744073709551616" "--seed 1e23" "--shard 1/4junk" "--shard 3/2" "--worst -2"; do
  err=$("$raycert" fuzz $args --rays 16 --family triangle --quiet --out-dir usage 2>&1 >/dev/null); rc=$?
  [ "$rc" -eq 2 ] || fail "fuzz $args: exit $rc, expected 2 ($err)"
  [[ "$err" == raycert:* ]] || fail "fuzz $args: the message does not start with 'raycert:': $err"
  [ "${#err}" -lt 200 ] || fail "fuzz $args: a ${#err}-character message: $err"
done
[ -e usage/results.json ] && fail "a usage error wrote results"
err=$("$raycert" trace --frobnicate 2>&1 >/dev/null)
[[ "$err" == raycert:* ]] || fail "an unknown option's message does not start with 'raycert:': $err"

if [ "$fails" -ne 0 ]; then
  echo "$fails check(s) failed"
  exit 1
fi
echo "all merge, replay and zero-work checks passed"
