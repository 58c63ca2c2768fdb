#!/usr/bin/env bash
# raycert validate from the shell: the exact tier's own hits agree; injected errors get their
# verdicts; a malformed, missing or extra hits row is reported with its line and every ray
# still gets one verdict row; rows out of order are matched by id; binary Embree records;
# bad usage exits 2; the reproducers replay to the same verdicts.
# usage: validate_cli.sh RAYCERT WORK_DIR
set -u
raycert=$1 work=$2
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
# verdict FILE RAY: the verdict column of ray RAY in a verdicts file
verdict() { awk -F, -v r="$2" '$1 == r { print $2 }' "$1"; }
rows() { tail -n +2 "$1" | wc -l; }

# A closed cube of 12 triangles (OBJ, 1-based), a sphere beside it.
cat > cube.obj <<'EOF'
v -1 -1 -1
v 1 -1 -1
v 1 1 -1
v -1 1 -1
v -1 -1 1
v 1 -1 1
v 1 1 1
v -1 1 1
f 1 3 2
f 1 4 3
f 5 6 7
f 5 7 8
f 1 2 6
f 1 6 5
f 4 8 7
f 4 7 3
f 1 5 8
f 1 8 4
f 2 3 7
f 2 7 6
EOF
cat > scene.json <<'EOF'
{"raycert_scene": 1, "objects": [
  {"id": "cube", "type": "mesh", "obj": "cube.obj"},
  {"id": "ball", "type": "sphere", "center": [5, 0, 0], "radius": 1}
]}
EOF
# r0–r9 hit the cube's faces from outside (not on an edge); r10 misses; r11 hits the ball;
# r12 goes from inside through the edge x = y = 1; r13 is tangent to the ball.
{
  echo "ray,ox,oy,oz,dx,dy,dz,tmin,tmax"
  for i in 0 1 2 3 4 5 6 7 8 9; do echo "r$i,-5,0.$i,0.3$i,1,0.01,-0.02,,"; done
  echo "r10,-5,3,0,1,0,0,,"
  echo "r11,5,0,-5,0.01,0.02,1,,"
  echo "r12,0,0,0,1,1,0,,"
  echo "r13,5,1,-5,0,0,1,,"
} > rays.csv
"$raycert" trace --scene scene.json --rays rays.csv --tier exact --outputs t,point,normal,uv --out exact.csv ||
  fail "trace exact"

# 1. exact's own answers agree, one verdict row per ray
"$raycert" validate --scene scene.json --rays rays.csv --hits exact.csv --out v.csv > summary.txt 2> err.txt ||
  fail "exact hits: exit $? $(cat err.txt)"
[ "$(rows v.csv)" -eq 14 ] || fail "14 verdict rows expected, got $(rows v.csv)"
[ "$(verdict v.csv r3)" = agree ] || fail "r3: $(verdict v.csv r3)"
[ "$(verdict v.csv r12)" = degenerate_agree ] || fail "r12: $(verdict v.csv r12)"
[ "$(verdict v.csv r13)" = degenerate_agree ] || fail "r13: $(verdict v.csv r13)"
grep -q "| agree | 12 |" summary.txt || fail "summary: $(cat summary.txt)"

# 2. injected errors
python3 - exact.csv injected.csv <<'EOF'
import csv, sys
rows = list(csv.reader(open(sys.argv[1])))
head, body = rows[0], rows[1:]
col = {k: i for i, k in enumerate(head)}
out = [head]
for r in body:
    if r[0] == "r1": r[col["t"]] = repr(float(r[col["t"]]) * (1 + 1e-9))     # t far off
    if r[0] == "r2": r = [r[0], "0"] + [""] * (len(r) - 2)                    # a dropped hit
    if r[0] == "r3": r[col["object"]] = "ball"                               # the wrong object
    if r[0] == "r4": r[col["t"]] = "abc"                                     # malformed
    if r[0] == "r5": continue                                                # missing
    if r[0] == "r6": r[col["nz"]] = repr(-float(r[col["nz"]])); r[col["nx"]] = repr(-float(r[col["nx"]])); r[col["ny"]] = repr(-float(r[col["ny"]]))
    if r[0] == "r7": r[col["prim"]] = str(int(r[col["prim"]]) ^ 1)            # the other triangle
    if r[0] == "r8": r[col["u"]] = repr(float(r[col["u"]]) + 0.01)
    if r[0] == "r10": r = ["r10", "1", "2"] + [""] * (len(r) - 3)              # a false hit
    if r[0] == "r12": r = [r[0], "0"] + [""] * (len(r) - 2)                   # a leak through the edge
    out.append(r)
out.append(["zz", "0"] + [""] * (len(head) - 2))                             # no such ray
csv.writer(open(sys.argv[2], "w"), lineterminator="\n").writerows(out)
EOF
"$raycert" validate --scene scene.json --rays rays.csv --hits injected.csv --out vi.csv > si.txt 2> ei.txt
rc=$?
[ "$rc" -eq 1 ] || fail "injected: exit $rc, expected 1"
[ "$(rows vi.csv)" -eq 14 ] || fail "injected: 14 verdict rows expected, got $(rows vi.csv)"
for want in r0:agree r1:t_off r2:false_miss r3:wrong_object r4:malformed r5:malformed r6:normal_off \
            r7:wrong_prim r8:uv_off r9:agree r10:false_hit r11:agree r12:degenerate_differs r13:degenerate_agree; do
  got=$(verdict vi.csv "${want%%:*}")
  [ "$got" = "${want#*:}" ] || fail "injected ${want%%:*}: $got, expected ${want#*:}"
done
grep -q "injected.csv:6: t: not a number 'abc'" ei.txt || fail "no line-numbered error for r4: $(cat ei.txt)"
grep -q "no hits row for ray 'r5'" ei.txt || fail "no report of the missing r5: $(cat ei.txt)"
grep -q "injected.csv:15: ray 'zz': no ray of the rays file is left" ei.txt || fail "no report of the extra row: $(cat ei.txt)"
grep -q "| t_off | 1 |" si.txt || fail "summary lacks t_off: $(cat si.txt)"
[ -s vi.repro.jsonl ] || fail "no reproducers beside vi.csv"

# 3. the reproducers replay to the same verdicts
"$raycert" replay vi.repro.jsonl > replay.txt || fail "replay: exit $? $(cat replay.txt)"
grep -q " 0 with a different verdict" replay.txt || fail "replay: $(cat replay.txt)"
grep -q "degenerate_differs" replay.txt || fail "replay lacks the leak: $(cat replay.txt)"

# 4. rows out of order are matched by ray id: the same verdicts, in the rays' order
{ head -1 injected.csv; tail -n +2 injected.csv | sort -r; } > shuffled.csv
"$raycert" validate --scene scene.json --rays rays.csv --hits shuffled.csv --out vs.csv > /dev/null 2>&1
sed 's/shuffled/injected/' vs.csv | cmp -s - vi.csv || fail "shuffled rows give other verdicts: $(diff vs.csv vi.csv)"

# 5. the OBJ mesh directly as the scene (object id "mesh"), prims judged
awk -F, 'NR == 1 || ($1 ~ /^r[0-9]$/) { print }' rays.csv > cube_rays.csv
"$raycert" trace --scene cube.obj --rays cube_rays.csv --tier exact --outputs t,normal --out cube_hits.csv ||
  fail "trace on an OBJ scene"
grep -q ",mesh,[0-9]" cube_hits.csv || fail "an OBJ scene's object is not 'mesh' with prims: $(head -3 cube_hits.csv)"
"$raycert" validate --scene cube.obj --rays cube_rays.csv --hits cube_hits.csv --out vo.csv > /dev/null 2> eo.txt ||
  fail "OBJ scene: exit $? $(cat eo.txt)"
[ "$(rows vo.csv)" -eq 10 ] || fail "OBJ scene: 10 rows expected"

# 6. binary records in Embree's RTCRayHit layout (float32), in the rays' order
python3 - rays.csv exact.csv hits.bin misaligned.bin <<'EOF'
import csv, struct, sys
rays = list(csv.DictReader(open(sys.argv[1])))
hits = {r["ray"]: r for r in csv.DictReader(open(sys.argv[2]))}
recs = []
for r in rays:
    h = hits[r["ray"]]
    f = lambda k: float(r[k])
    hit = h["hit"] == "1"
    geom = {"cube": 0, "ball": 1}[h["object"]] if hit else 0xFFFFFFFF
    prim = int(h["prim"]) if hit and h["prim"] else 0
    t = float(h["t"]) if hit else float("inf")
    n = [float(h[k]) if hit else 0.0 for k in ("nx", "ny", "nz")]
    uv = [float(h[k]) if hit and h[k] else 0.0 for k in ("u", "v")]
    recs.append(struct.pack("<4f4ff3I5f3I", f("ox"), f("oy"), f("oz"), 0.0, f("dx"), f("dy"), f("dz"), 0.0, t,
                            0xFFFFFFFF, 0, 0, *n, *uv, prim, geom, 0))
assert all(len(x) == 80 for x in recs)
open(sys.argv[3], "wb").write(b"".join(recs))
recs[0], recs[1] = recs[1], recs[0]
open(sys.argv[4], "wb").write(b"".join(recs))
EOF
"$raycert" validate --scene scene.json --rays rays.csv --hits hits.bin --hits-format embree --precision float32 \
  --normal-sign any --out vb.csv > sb.txt 2> eb.txt
rc=$?
[ "$rc" -eq 0 ] || fail "embree records: exit $rc $(cat eb.txt) $(cat sb.txt)"
[ "$(rows vb.csv)" -eq 14 ] || fail "embree records: 14 rows expected"
"$raycert" validate --scene scene.json --rays rays.csv --hits misaligned.bin --hits-format embree --precision float32 \
  --out vm.csv > /dev/null 2> em.txt
[ "$(verdict vm.csv r0)" = malformed ] || fail "a misaligned record is judged: $(verdict vm.csv r0)"
grep -q "record 0 (byte offset 0): its ray differs from rays.csv:2" em.txt || fail "misaligned: $(cat em.txt)"
head -c 100 hits.bin > truncated.bin
"$raycert" validate --scene scene.json --rays rays.csv --hits truncated.bin --hits-format embree --precision float32 \
  --out vt.csv > /dev/null 2> et.txt
[ "$(rows vt.csv)" -eq 14 ] || fail "truncated records: 14 rows expected"
grep -q "record 1 (byte offset 80): truncated: 20 of 80 bytes" et.txt || fail "truncated: $(cat et.txt)"

# 7. bad usage and input: exit 2, nothing judged on zero rays, an output never an input
expect2() {
  local pattern=$1; shift
  local err rc
  err=$("$@" 2>&1 >/dev/null); rc=$?
  [ "$rc" -eq 2 ] || fail "exit $rc, expected 2: $*"
  [[ "$err" == *"$pattern"* ]] || fail "stderr of '$*' lacks '$pattern': $err"
}
head -1 rays.csv > none.csv
expect2 "no rays" "$raycert" validate --scene scene.json --rays none.csv --hits exact.csv --out v0.csv
cp exact.csv keep.csv
expect2 "--out" "$raycert" validate --scene scene.json --rays rays.csv --hits keep.csv --out keep.csv
cmp -s keep.csv exact.csv || fail "the hits file was changed"
expect2 "cube.obj" "$raycert" validate --scene scene.json --rays rays.csv --hits exact.csv --out cube.obj
expect2 "--precision" "$raycert" validate --scene scene.json --rays rays.csv --hits exact.csv --precision half --out x.csv
expect2 "unknown column 'colour'" "$raycert" validate --scene scene.json --rays rays.csv --hits <(echo "ray,hit,t,colour") --out x.csv

expect2 "--repro" "$raycert" validate --scene scene.json --rays rays.csv --hits exact.csv --out same.csv --repro same.csv
[ -e same.csv ] && fail "a refused run wrote same.csv"
# the verdicts on standard output stay alone there (the summary goes to stderr)
"$raycert" validate --scene scene.json --rays rays.csv --hits exact.csv --out - > stdout.csv 2> /dev/null || fail "--out -"
[ "$(head -1 stdout.csv)" = "ray,verdict,hit,t,exact_hit,exact_t,exact_object,exact_prim,t_ulp,point_ulp,normal_deg,uv_err" ] &&
  [ "$(wc -l < stdout.csv)" -eq 15 ] || fail "--out - mixed something into the verdicts: $(head -3 stdout.csv)"
# blank lines at the end of a hits file are no rows
{ cat exact.csv; printf '\n\n'; } > blank.csv
"$raycert" validate --scene scene.json --rays rays.csv --hits blank.csv --out vbl.csv > /dev/null 2>&1 || fail "trailing blank lines"

[ "$fails" -eq 0 ] && echo "validate_cli: all checks passed"
exit "$fails"
