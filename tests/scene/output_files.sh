#!/usr/bin/env bash
# The commands never destroy a file (DESIGN.md, "Writing"), tried as a careless user would,
# in a temporary directory (never on real devices):
#   output = an input (by name, through a symlink, a hard link, an OBJ the scene reads) is
#   refused and the input is untouched; a failed run leaves an existing output untouched and
#   no temporary file; SIGINT and SIGTERM in the middle of a run too; a successful run
#   replaces the file (through a symlink: the file it names); a FIFO is written directly
#   and stays a FIFO; fuzz checks --out-dir before the campaign, merge refuses its input.
# usage: output_files.sh RAYCERT DATA_DIR WORK_DIR
set -u
raycert=$1 data=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
# expect_exit N CMD…: runs CMD, checks its exit status, keeps stderr in $err
expect_exit() {
  local want=$1; shift
  err=$("$@" 2>&1 >/dev/null); local rc=$?
  [ "$rc" -eq "$want" ] || fail "exit $rc, expected $want: $* ($err)"
}
same() { cmp -s "$1" "$2" || fail "$1 changed (expected the content of $2)"; }
no_temps() {
  local left
  left=$(find . -name '.*.raycert-*' | head -n 3)
  [ -z "$left" ] || fail "temporary files left behind: $left"
}

cp "$data/small.json" scene.json
cp "$data/small.csv" rays.csv
cp scene.json scene.orig && cp rays.csv rays.orig

# output = input, by name, symlink and hard link: refused before anything is written
for out in rays.csv scene.json ./rays.csv "$work/scene.json"; do
  expect_exit 2 "$raycert" trace --scene scene.json --rays rays.csv --tier fast --out "$out"
  [[ "$err" == *"is also an input"* ]] || fail "no 'is also an input' for --out $out: $err"
done
ln -s rays.csv link.csv && ln rays.csv hard.csv
for out in link.csv hard.csv; do
  expect_exit 2 "$raycert" trace --scene scene.json --rays rays.csv --tier fast --out "$out"
done
same rays.csv rays.orig; same scene.json scene.orig
rm -f link.csv hard.csv

# an OBJ file the scene reads is an input too
printf 'v 0 0 0\nv 4 0 0\nv 0 4 0\nf 1 2 3\n' > tri.obj && cp tri.obj tri.orig
printf '{"raycert_scene": 1, "objects": [{"id": "m", "type": "mesh", "obj": "tri.obj"}]}\n' > mesh.json
expect_exit 2 "$raycert" trace --scene mesh.json --rays rays.csv --tier exact --out tri.obj
[[ "$err" == *"is also an input"* ]] || fail "OBJ as --out: $err"
same tri.obj tri.orig

# a failed run leaves the old output and no temporary file
echo "an earlier result" > old.csv && cp old.csv old.orig
expect_exit 2 "$raycert" trace --scene scene.json --rays "$data/bad_rays.csv" --tier robust --out old.csv
same old.csv old.orig
expect_exit 2 "$raycert" trace --scene "$data/bad_scene.json" --rays rays.csv --tier robust --out old.csv
same old.csv old.orig
no_temps

# a successful run replaces it; through a symlink the named file is replaced, the link stays
expect_exit 0 "$raycert" trace --scene scene.json --rays rays.csv --tier exact --out old.csv
head -n 1 old.csv | grep -q '^ray,hit,t' || fail "old.csv not replaced by the hits"
ln -s old.csv via_link.csv
expect_exit 0 "$raycert" trace --scene scene.json --rays rays.csv --tier fast --out via_link.csv
[ -L via_link.csv ] || fail "the symlink was replaced by a file"
no_temps

# permissions of an existing output are kept
chmod 640 old.csv
expect_exit 0 "$raycert" trace --scene scene.json --rays rays.csv --tier fast --out old.csv
[ "$(stat -c %a old.csv)" = 640 ] || fail "permissions 640 became $(stat -c %a old.csv)"

# a FIFO is written directly, on failure too, and never removed
mkfifo pipe
timeout 30 cat pipe > from_pipe &
expect_exit 0 "$raycert" trace --scene scene.json --rays rays.csv --tier fast --out pipe
wait
head -n 1 from_pipe | grep -q '^ray,hit,t' || fail "nothing came through the FIFO"
timeout 30 cat pipe > /dev/null &
expect_exit 2 "$raycert" trace --scene scene.json --rays "$data/bad_rays.csv" --tier fast --out pipe
wait
[ -p pipe ] || fail "the FIFO was removed or replaced"

# interrupted runs (SIGINT, SIGTERM) leave the old output untouched and no partial file
awk 'BEGIN { print "ray,ox,oy,oz,dx,dy,dz,tmin,tmax";
             for (i = 0; i < 400000; i++) printf "%d,%.6f,%.6f,10,0,0,-1,,\n", i, (i % 997) / 100 - 5, (i % 991) / 100 - 5 }' > many.csv
for sig in INT TERM; do
  echo "an earlier result" > old.csv
  "$raycert" trace --scene scene.json --rays many.csv --tier exact --out old.csv 2>/dev/null &
  pid=$!
  # wait until it has written something to its temporary file, then interrupt it
  for _ in $(seq 1 200); do
    [ -n "$(find . -name '.old.csv.raycert-*' -size +1k)" ] && break
    sleep 0.05
  done
  [ -n "$(find . -name '.old.csv.raycert-*' -size +1k)" ] || fail "SIG$sig: the run wrote no temporary file (finished too soon?)"
  kill -s "$sig" "$pid"
  wait "$pid"
  rc=$?
  [ "$rc" -gt 128 ] || fail "SIG$sig: exit status $rc, expected death by the signal"
  same old.csv old.orig
  no_temps
done

# fuzz: --out-dir is checked before the campaign; merge refuses its own input as --out
touch not_a_dir
expect_exit 2 "$raycert" fuzz --rays 16 --family triangle --quiet --out-dir not_a_dir
[[ "$err" == *"--out-dir"* ]] || fail "fuzz --out-dir on a file: $err"
expect_exit 2 "$raycert" fuzz --rays 16 --family triangle --quiet --out-dir not_a_dir/sub
expect_exit 0 "$raycert" fuzz --rays 16 --family triangle --quiet --out-dir fz
cp fz/results.json results.orig
expect_exit 2 "$raycert" merge fz/results.json --out fz/results.json
[[ "$err" == *"is also an input"* ]] || fail "merge --out = input: $err"
same fz/results.json results.orig
no_temps

if [ "$fails" -ne 0 ]; then
  echo "$fails check(s) failed"
  exit 1
fi
echo "all file checks passed"
