#!/usr/bin/env bash
# Traces the ray sets of embree_check.cpp with Embree 3 (default and robust scene modes),
# judges every first hit with `raycert validate --hits-format embree --precision float32`
# and prints one table: per set and mode, the verdicts that matter for a closed mesh and
# the ulp distribution of Embree's float32 t against the correctly rounded exact t.
#   leaks        rays from inside (or crossing in) that Embree reports as a miss: a first
#                hit lost through an edge or a vertex (degenerate_differs) or beside one
#                (false_miss)
#   false hits   Embree hits where exact misses
#   other prim   a hit on a triangle the ray does not meet at that t (beside an edge)
#   double hits  rays along which Embree's every-hit query (an intersection filter that
#                rejects each hit) counts more hits than raycert's certified contacts: one
#                crossing at an edge or vertex counted twice or more; `lost` fewer
# usage: run.sh RAYCERT EMBREE_CHECK WORK_DIR [--rays N] [--grid N] [--check]
#   --check: exit 1 unless validate flags every leak (every miss of a ray from inside the
#   closed mesh; an independent count) in both modes, and robust mode has no false miss and
#   no false hit on rays that touch no edge or vertex.
set -u
raycert=$1 embree_check=$2 work=$3
shift 3
rays=2000 grid=16 check=0
while [ $# -gt 0 ]; do
  case $1 in
    --rays) rays=$2; shift 2 ;;
    --grid) grid=$2; shift 2 ;;
    --check) check=1; shift ;;
    *) echo "run.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
rm -rf "$work" && mkdir -p "$work" || exit 2
"$embree_check" "$work" --rays "$rays" --grid "$grid" > "$work/embree_check.txt" || exit 2
cd "$work" || exit 2
triangles=$(grep -c '^f ' mesh.obj)
fails=0
fail() { echo "FAIL: $*" >&2; fails=$((fails + 1)); }

{
  echo "Embree 3 ($(dpkg-query -W -f='${Version}' libembree3-3 2>/dev/null || echo '?')) on a closed mesh of $triangles triangles; raycert validate --precision float32 (exact answers for the float inputs Embree saw), t tolerance 4 ulp"
  echo
  echo "| rays | mode | n | agree | degenerate agree | leaks | false hits | other prim | t_off | t ulp p50 / p99 / max | double hits | lost |"
  echo "|---|---|---:|---:|---:|---:|---:|---:|---:|---|---:|---:|"
} > table.md
for set in vertex-inside edge-inside edge-outside grazing uniform; do
  for mode in default robust; do
    v=v_${set}_${mode}.csv
    "$raycert" validate --scene scene.json --rays "rays_$set.csv" --hits "hits_${set}_${mode}.bin" --hits-format embree \
      --precision float32 --out "$v" > "summary_${set}_${mode}.txt" 2> "stderr_${set}_${mode}.txt"
    rc=$?
    [ "$rc" -le 1 ] || fail "validate $set $mode: exit $rc $(cat "stderr_${set}_${mode}.txt")"
    # counts by verdict, the t ulp percentiles (nearest rank), Embree's misses from its own
    # records, and the every-hit counts against raycert's contacts
    row=$(python3 - "$v" "hits_${set}_${mode}.bin" "allhits_${set}_${mode}.csv" <<'EOF2'
import csv, struct, sys
rows = list(csv.DictReader(open(sys.argv[1])))
c = {}
for r in rows:
    c[r["verdict"]] = c.get(r["verdict"], 0) + 1
u = sorted(float(r["t_ulp"]) for r in rows if r["t_ulp"] != "")
pct = lambda q: "%g" % u[int((len(u) - 1) * q)] if u else ""
d = open(sys.argv[2], "rb").read()
misses = sum(1 for i in range(0, len(d), 80) if struct.unpack_from("<I", d, i + 72)[0] == 0xFFFFFFFF)
a = list(csv.DictReader(open(sys.argv[3])))
double = sum(1 for r in a if int(r["embree"]) > int(r["certified"]))
lost = sum(1 for r in a if int(r["embree"]) < int(r["certified"]))
g = lambda k: c.get(k, 0)
print(" ".join(str(x) for x in [len(rows), g("agree"), g("degenerate_agree"), g("degenerate_differs") + g("false_miss"),
      g("false_hit"), g("wrong_prim"), g("t_off"), pct(0.5), pct(0.99), u[-1] if u else "", double, lost, misses,
      g("false_miss") + g("false_hit")]))
EOF2
)
    read -r n agree dagree leaks falsehit oprim toff p50 p99 mx double lost misses strict <<< "$row"
    echo "| $set | $mode | $n | $agree | $dagree | $leaks | $falsehit | $oprim | $toff | $p50 / $p99 / $mx | $double | $lost |" >> table.md
    if [ "$check" -eq 1 ]; then
      if [ "$set" = vertex-inside ] || [ "$set" = edge-inside ] || [ "$set" = uniform ]; then
        # from inside a closed mesh every ray must hit: each of Embree's misses is a leak
        [ "$leaks" -eq "$misses" ] || fail "$set $mode: validate flags $leaks leaks, Embree missed $misses rays from inside"
        [ "$mode" = robust ] || [ "$set" = uniform ] || [ "$misses" -gt 0 ] ||
          fail "$set $mode: no leak to find (expected some in Embree's default mode)"
      fi
      [ "$mode" = default ] || [ "$strict" -eq 0 ] ||
        fail "$set robust: $strict false misses or false hits on rays through no edge or vertex"
    fi
  done
done
cat table.md
exit "$fails"
