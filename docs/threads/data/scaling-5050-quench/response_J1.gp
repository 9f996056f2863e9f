# the response above J1, log-log
# Written by bijam with its data in response_J1.dat; restyle freely, then redraw with
#   gnuplot response_J1.gp
# run in this folder.
if (!exists("outfile")) outfile = 'response_J1.png'
set encoding utf8
if (strstrt(' ' . GPVAL_TERMINALS . ' ', ' pngcairo ') > 0) {
  set terminal pngcairo size 1300,560 enhanced font 'sans,12'
} else {
  set terminal png size 1300,560 enhanced
}
set output outfile
set datafile missing 'NaN'
set grid front lc rgb '#c8c8c8'
set key top left box font ',10'
set autoscale xfix
set offsets graph 0.03, graph 0.03, 0, 0
set logscale xy
set format x '10^{%L}'
set format y '10^{%L}'
set xlabel 'φ - φ_{J1}'
set multiplot layout 1,2 title 'δ = 0.7143, X_S = 0.3378 (f_n = 0.5), harmonic'
f_P_quench(x) = exp(-8.70136011 + 1.03958418 * (log(x) - -7.70163107))
set title 'P'
set ylabel 'P'
plot 'response_J1.dat' index 0 using 1:2 with points pt 7 ps 0.6 lc rgb '#1f77b4' title 'quench', \
     f_P_quench(x) with lines lw 2 lc rgb '#1f77b4' title 'slope 1.040 ± 0.004 (24 runs, N ≥ 1024)'
f_Z_quench(x) = exp(-1.5917932 + 0.539338874 * (log(x) - -5.55241652))
set title 'Z_{backbone} - Z_{iso}'
set ylabel 'Z_{backbone} - Z_{iso}'
plot 'response_J1.dat' index 1 using 1:2 with points pt 7 ps 0.6 lc rgb '#1f77b4' title 'quench', \
     f_Z_quench(x) with lines lw 2 lc rgb '#1f77b4' title 'slope 0.539 ± 0.003 (24 runs, N ≥ 1024)'
unset multiplot
