# raycert: a picture of rim_and_torus.json in the certified tier
# Redraw (and restyle) with: gnuplot rim_and_torus.gp, in this folder; it reads rim_and_torus.dat and writes rim_and_torus.png and rim_and_torus.svg
if (!exists("png")) png = 'rim_and_torus.png'
if (!exists("svg")) svg = 'rim_and_torus.svg'
set terminal pngcairo size 700,420 font 'DejaVu Sans,11' noenhanced
set output png
set title "rim_and_torus.json — the certified tier, lit from the eye\nobjects: can, ring\ncamera: eye (4.019, -6.31, 3.55), target (0.075, 0, 0), field of view 40°"
set xlabel 'pixel column'
set ylabel 'pixel row'
set xrange [-0.5:480-0.5]
set yrange [300-0.5:-0.5]
set size ratio -1
set key off
set tics out
plot 'rim_and_torus.dat' using 1:2:3:4:5 with rgbimage
set terminal svg size 700,420 font 'DejaVu Sans,11' noenhanced dynamic background rgb 'white'
set output svg
set title "rim_and_torus.json — the certified tier, lit from the eye\nobjects: can, ring\ncamera: eye (4.019, -6.31, 3.55), target (0.075, 0, 0), field of view 40°"
set xlabel 'pixel column'
set ylabel 'pixel row'
set xrange [-0.5:480-0.5]
set yrange [300-0.5:-0.5]
set size ratio -1
set key off
set tics out
plot 'rim_and_torus.dat' using 1:2:3:4:5 with rgbimage
unset output
