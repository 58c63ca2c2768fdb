# raycert: the error of fast's t against exact per pixel, earth.json
# Redraw (and restyle) with: gnuplot earth_limb_fast_errors.gp, in this folder; it reads earth_limb_fast_errors.dat and writes earth_limb_fast_errors.png and earth_limb_fast_errors.svg
if (!exists("png")) png = 'earth_limb_fast_errors.png'
if (!exists("svg")) svg = 'earth_limb_fast_errors.svg'
set terminal pngcairo size 620,420 font 'DejaVu Sans,11' noenhanced
set output png
set title "fast's error in t against exact, per pixel — earth.json\n68000 pixels hit by both; 0 misclassified (magenta); white: both miss\ncamera: eye (-2e+07, 0, 0), target (-2.029e+06, 0, 6.039e+06), field of view 2e-07°"
set xlabel 'pixel column'
set ylabel 'pixel row'
set xrange [-0.5:400-0.5]
set yrange [300-0.5:-0.5]
set size ratio -1
set cbrange [0:19]
set cblabel 'bits of error in t: log2(1 + ulp distance)'
set palette defined (0 '#c6dbef', 0.25 '#6baed6', 0.5 '#fd8d3c', 0.75 '#e31a1c', 1 '#67000d')
set key off
set tics out
plot 'earth_limb_fast_errors.dat' using 1:2:($3 >= 0 ? $3 : 1/0) with image, 'earth_limb_fast_errors.dat' using 1:2:(255):(0):(255):($3 < 0 ? 255 : 0) with rgbalpha
set terminal svg size 620,420 font 'DejaVu Sans,11' noenhanced dynamic background rgb 'white'
set output svg
set title "fast's error in t against exact, per pixel — earth.json\n68000 pixels hit by both; 0 misclassified (magenta); white: both miss\ncamera: eye (-2e+07, 0, 0), target (-2.029e+06, 0, 6.039e+06), field of view 2e-07°"
set xlabel 'pixel column'
set ylabel 'pixel row'
set xrange [-0.5:400-0.5]
set yrange [300-0.5:-0.5]
set size ratio -1
set cbrange [0:19]
set cblabel 'bits of error in t: log2(1 + ulp distance)'
set palette defined (0 '#c6dbef', 0.25 '#6baed6', 0.5 '#fd8d3c', 0.75 '#e31a1c', 1 '#67000d')
set key off
set tics out
plot 'earth_limb_fast_errors.dat' using 1:2:($3 >= 0 ? $3 : 1/0) with image, 'earth_limb_fast_errors.dat' using 1:2:(255):(0):(255):($3 < 0 ? 255 : 0) with rgbalpha
unset output
