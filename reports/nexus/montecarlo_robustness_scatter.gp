# Initial errors of every run (robustness)
# Written by aerobat report. Redraw from this directory with: gnuplot montecarlo_robustness_scatter.gp
set terminal svg size 800,500 dynamic noenhanced font 'sans,11' background '#ffffff'
set output 'montecarlo_robustness_scatter.svg'
set datafile separator ','
set title 'Initial errors of every run (robustness)'
set xlabel 'initial velocity error (m/s)'
set ylabel 'initial attitude error (deg)'
set grid
set key outside right
plot 'montecarlo_robustness_runs.csv' using (column(3)):(abs(column(1) - 1) < 1e-09 ? column(4) : NaN) skip 1 with points pt 7 ps 0.5 lc rgb '#2ca02c' title 'succeeded', \
     'montecarlo_robustness_runs.csv' using (column(3)):(abs(column(1) - 0) < 1e-09 ? column(4) : NaN) skip 1 with points pt 2 ps 0.8 lc rgb '#d62728' title 'failed'
