# raycert: the error of fast's t against exact per pixel, rim_and_torus.json
# Redraw (and restyle) with: gnuplot rim_and_torus_fast_errors.gp, in this folder; it reads rim_and_torus_fast_errors.dat and writes rim_and_torus_fast_errors.png and rim_and_torus_fast_errors.svg
if (!exists("png")) png = 'rim_and_torus_fast_errors.png'
if (!exists("svg")) svg = 'rim_and_torus_fast_errors.svg'
set terminal pngcairo size 700,420 font 'DejaVu Sans,11' noenhanced
set output png
set title "fast's error in t against exact, per pixel — rim_and_torus.json\n22603 pixels hit by both; 0 misclassified (magenta); white: both miss\ncamera: eye (4.019, -6.31, 3.55), target (0.075, 0, 0), field of view 40°"
set xlabel 'pixel column'
set ylabel 'pixel row'
set xrange [-0.5:480-0.5]
set yrange [300-0.5:-0.5]
set size ratio -1
set cbrange [0:9]
set cblabel 'bits of error in t: log2(1 + ulp distance)'
set palette defined (0 '#c6dbef', 0.25 '#6baed6', 0.5 '#fd8d3c', 0.75 '#e31a1c', 1 '#67000d')
set key off
set tics out
plot 'rim_and_torus_fast_errors.dat' using 1:2:($3 >= 0 ? $3 : 1/0) with image, 'rim_and_torus_fast_errors.dat' using 1:2:(255):(0):(255):($3 < 0 ? 255 : 0) with rgbalpha
set terminal svg size 700,420 font 'DejaVu Sans,11' noenhanced dynamic background rgb 'white'
set output svg
set title "fast's error in t against exact, per pixel — rim_and_torus.json\n22603 pixels hit by both; 0 misclassified (magenta); white: both miss\ncamera: eye (4.019, -6.31, 3.55), target (0.075, 0, 0), field of view 40°"
set xlabel 'pixel column'
set ylabel 'pixel row'
set xrange [-0.5:480-0.5]
set yrange [300-0.5:-0.5]
set size ratio -1
set cbrange [0:9]
set cblabel 'bits of error in t: log2(1 + ulp distance)'
set palette defined (0 '#c6dbef', 0.25 '#6baed6', 0.5 '#fd8d3c', 0.75 '#e31a1c', 1 '#67000d')
set key off
set tics out
plot 'rim_and_torus_fast_errors.dat' using 1:2:($3 >= 0 ? $3 : 1/0) with image, 'rim_and_torus_fast_errors.dat' using 1:2:(255):(0):(255):($3 < 0 ? 255 : 0) with rgbalpha
unset output
