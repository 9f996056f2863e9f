# phi_J against N^(-1/(2 nu)), N -> infinity at x = 0
# Written by bijam with its data in size.dat; restyle freely, then redraw with
#   gnuplot size.gp
# run in this folder.
if (!exists("outfile")) outfile = 'size.png'
set encoding utf8
if (strstrt(' ' . GPVAL_TERMINALS . ' ', ' pngcairo ') > 0) {
  set terminal pngcairo size 700,650 enhanced font 'sans,12'
} else {
  set terminal png size 700,650 enhanced
}
set output outfile
set datafile missing 'NaN'
set grid front lc rgb '#c8c8c8'
set key top left box font ',10'
set autoscale xfix
set offsets graph 0.03, graph 0.03, 0, 0
set xrange [0:0.00834570709]
set samples 200
set key below vertical maxcols 3 box
set xlabel 'N^{-1/(2ν)}, ν = 0.71  (N → ∞ at 0)'
set multiplot layout 1,1 title 'δ = 0.7143, X_S = 0.3378 (f_n = 0.5), harmonic'
fixed_quench1(x) = 0.842919512 - 0.191202994 * x
free_quench1(x) = 0.842801707 - 3.99176802 * x**(1.5834979)
set title 'φ_{J1}'
set ylabel 'φ_{J1}'
plot 'size.dat' index 0 using 2:3:4 with yerrorbars pt 7 ps 1.2 lc rgb '#1f77b4' title 'quench (seed mean ± s.e.)', \
     fixed_quench1(x) with lines lw 2 lc rgb '#1f77b4' title 'ν = 0.71: φ_∞ = 0.8429 ± 0.0001', \
     free_quench1(x) with lines lw 2 dt 2 lc rgb '#1f77b4' title 'ν = 0.45: φ_∞ = 0.8428 ± 0.0006'
unset multiplot
