#!/usr/bin/env bash
# Pictures and the cost table from the shell: render draws a picture and an error map (and
# certified's error map against exact is all zero bits, no pixel misclassified), plots are
# PNG and SVG with their data and script beside them (and the script redraws them), without
# gnuplot the data and scripts are still written, costs writes its table and Pareto plot.
# usage: pictures.sh RAYCERT SOURCE_DIR WORK_DIR
set -u
raycert=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
png_size() { python3 -c "import struct,sys; d=open(sys.argv[1],'rb').read(24); assert d[:8]==b'\x89PNG\r\n\x1a\n'; print(*struct.unpack('>II', d[16:24]))" "$1"; }
scene=$src/examples/render/rim_and_torus.json
have_gnuplot=0
command -v gnuplot > /dev/null && have_gnuplot=1

"$raycert" render --scene "$scene" --out pic.png --size 120x80 --quiet 2> err.txt || fail "render: $(cat err.txt)"
for f in pic.dat pic.gp; do [ -s "$f" ] || fail "render wrote no $f"; done
[ "$(head -c 1 pic.gp)" = "#" ] || fail "the script does not open with its comment"
if [ "$have_gnuplot" -eq 1 ]; then
  for f in pic.png pic.svg; do [ -s "$f" ] || fail "render wrote no $f"; done
  [ "$(png_size pic.png)" = "480 360" ] || fail "pic.png is $(png_size pic.png)"
  grep -q "<svg" pic.svg || fail "pic.svg is no SVG"
  # the script left beside the picture redraws it
  rm pic.png && gnuplot pic.gp && [ -s pic.png ] || fail "gnuplot pic.gp does not redraw pic.png"
fi
# certified against exact on every pixel: zero bits, nothing misclassified
"$raycert" render --scene "$scene" --out cert.png --size 96x64 --tier certified --error-map --quiet 2> err.txt ||
  fail "render --error-map: $(cat err.txt)"
grep -q "pixels hit by both, 0 misclassified, worst 0 bits of error" err.txt || fail "certified's error map: $(cat err.txt)"
hits=$(sed -n 's/^render: \([0-9]*\) pixels hit by both.*/\1/p' err.txt)
[ "${hits:-0}" -gt 500 ] || fail "too few hit pixels ($hits) for the map to mean anything"
grep -c " nan$" cert.dat > /dev/null || fail "no background pixel in the map"
"$raycert" render --scene "$scene" --out fast.png --size 96x64 --tier fast --error-map --quiet 2> err.txt ||
  fail "render fast --error-map: $(cat err.txt)"
worst=$(sed -n 's/.*worst \([0-9.e+-]*\) bits of error/\1/p' err.txt)
python3 -c "import sys; sys.exit(0 if float('$worst') > 0 else 1)" || fail "fast's map shows no error at all: $(cat err.txt)"
# bad usage
"$raycert" render --scene "$scene" --out pic.jpg 2> err.txt; [ $? -eq 2 ] || fail "a .jpg output was accepted"
"$raycert" render --scene "$scene" --out pic.png --camera 1,2,3 2> err.txt; [ $? -eq 2 ] && grep -q -- "--camera" err.txt ||
  fail "a camera of 3 numbers was accepted: $(cat err.txt)"

# without gnuplot on PATH: the data and scripts, and a message saying how to draw them
env PATH=/nonexistent "$raycert" fuzz --rays 16 --family triangle --quiet --out-dir nognu > out.txt 2>&1 ||
  fail "fuzz without gnuplot: $(cat out.txt)"
ls nognu/*.gp > /dev/null 2>&1 || fail "no gnuplot scripts written without gnuplot"
ls nognu/*.png > /dev/null 2>&1 && fail "PNGs without gnuplot?"
grep -q "no gnuplot on PATH" out.txt || fail "no word about the missing gnuplot: $(cat out.txt)"

# the cost table
"$raycert" costs --quick --family triangle --family sphere --out costs/ACCURACY.md --pictures costs/pictures --quiet > costs.txt 2>&1 ||
  fail "costs: $(cat costs.txt)"
grep -q "^| triangle | certified |" costs/ACCURACY.md || fail "no certified triangle row"
grep -q "^| sphere | exact |" costs/ACCURACY.md || fail "no exact sphere row"
grep -q "targets met" costs/ACCURACY.md || fail "no targets line"
# the peers, timed and judged in the same run
grep -q "^| triangle | cgal_epick |" costs/ACCURACY.md || fail "no CGAL Epick triangle row"
grep -q "^| triangle | cgal_epeck |" costs/ACCURACY.md || fail "no CGAL Epeck triangle row"
grep -q "^| sphere | cgal_" costs/ACCURACY.md && fail "a CGAL row for the sphere, which the peers do not support"
grep -q "The certified triangle's hit with a correctly rounded" costs/ACCURACY.md || fail "no certified-against-CGAL line"
# Embree's two modes on the triangles (when the command was built with it), none on the sphere
if grep -q "embree_default, embree_robust" costs/ACCURACY.md; then
  for m in default robust; do
    grep -q "^| triangle | embree_$m | [0-9]" costs/ACCURACY.md || fail "no Embree $m triangle row"
  done
  grep -q "^| sphere | embree_" costs/ACCURACY.md && fail "an Embree row for the sphere, which Embree does not hold"
  # float32: its t is not correctly rounded in double, so its max ulp is not 0
  awk -F'|' '$3 ~ /embree_default/ && $2 ~ /triangle/ && $9 + 0 == 0 { bad = 1 } END { exit bad }' costs/ACCURACY.md ||
    fail "Embree's float t shows no error against exact"
fi
cmp -s <(sed -n '/^| family | tier/,$p' costs/ACCURACY.md) <(sed -n '/^| family | tier/,/targets met/p' costs.txt) ||
  fail "the file's numbers are not the ones the command printed"
# certified's error columns are zero: it is correctly rounded
awk -F'|' '$3 ~ /certified/ && ($8 + 0 != 0 || $9 + 0 != 0 || $10 + 0 != 0) { bad = 1 } END { exit bad }' costs/ACCURACY.md ||
  fail "certified shows an error in the table"
[ "$have_gnuplot" -eq 0 ] || [ -s costs/pictures/costs-pareto.png ] || fail "no Pareto plot"

[ "$fails" -eq 0 ] && echo "pictures: all checks passed"
exit "$fails"
