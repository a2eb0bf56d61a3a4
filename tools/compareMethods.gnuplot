# Front error against wall time for tools/compareMethods.sh:
#   gnuplot -e "csv='comparison.csv'; png='errorVsWallTime.png'" tools/compareMethods.gnuplot
# One line of points per method, from coarse to fine, each point labelled
# with its resolution. Columns of the CSV: 1 method, 2 resolution, 8 wall,
# 11 error (after the time shift).
set datafile separator ','
set terminal pngcairo size 900,600 font ',11' noenhanced
set output png
set logscale x
set format x '%g'
set xlabel 'wall time (s), 2 threads'
set ylabel 'front error against Martin & Moyce 1952 (%)'
set title '2D dam break: largest front error over 1 <= T <= 3 (after a time shift |s| <= 0.3)'
set grid
set key top right
set yrange [0:*]
set offsets graph 0.05, graph 0.1, graph 0.1, 0
pick(m) = strcol(1) eq m && strcol(8) ne '' ? 1 : 0
if (!exists('methods')) methods = 'mps explicitMps wcsph'
plot for [i = 1:words(methods)] csv skip 1 \
       using (pick(word(methods, i)) ? $8 : NaN):(100 * $11) with linespoints lw 2 pt 7 ps 1.5 title word(methods, i), \
     for [i = 1:words(methods)] csv skip 1 \
       using (pick(word(methods, i)) ? $8 : NaN):(100 * $11):(sprintf('a/%d', $2)) \
       with labels offset char 0, char 1.1 notitle
