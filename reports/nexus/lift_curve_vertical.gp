# C_L and C_N against angle of attack, vertical plate
# Written by aerobat report. Redraw from this directory with: gnuplot lift_curve_vertical.gp
set terminal svg size 800,500 dynamic noenhanced font 'sans,11' background '#ffffff'
set output 'lift_curve_vertical.svg'
set datafile separator ','
set title 'C_L and C_N against angle of attack, vertical plate'
set xlabel 'angle of attack a (deg)'
set ylabel 'coefficient (-)'
set grid
set key top left
set xrange [0:90]
plot 'lift_curve_vertical.csv' using (column(1)):(column(2)) skip 1 with lines lw 2 lc rgb '#1f77b4' title 'C_L, lifting line', \
     'lift_curve_vertical.csv' using (column(1)):(column(5)) skip 1 with lines lw 2 dt 2 lc rgb '#1f77b4' title 'k sin 2a, k = 1.07835787', \
     'lift_curve_vertical.csv' using (column(1)):(column(3)) skip 1 with lines lw 2 lc rgb '#d62728' title 'C_N, lifting line', \
     'lift_curve_vertical.csv' using (column(1)):(column(6)) skip 1 with lines lw 2 dt 2 lc rgb '#d62728' title 'k_F sin a, k_F = 2.15671574', \
     'lift_curve_vertical.csv' using (column(1)):(abs(column(11) - 1) < 1e-09 ? column(2) : NaN) skip 1 with points pt 7 ps 0.5 lc rgb '#ff7f0e' title 'regularised (resolution-dependent)', \
     'lift_curve_vertical.csv' using (column(1)):(abs(column(11) - 1) < 1e-09 ? column(3) : NaN) skip 1 with points pt 7 ps 0.5 lc rgb '#ff7f0e' notitle, \
     'lift_curve_vertical.csv' using (column(1)):(abs(column(11) - 2) < 1e-09 ? column(2) : NaN) skip 1 with points pt 6 ps 0.8 lc rgb '#9467bd' title 'resolution-dependent, Newton kept', \
     'lift_curve_vertical.csv' using (column(1)):(abs(column(11) - 3) < 1e-09 ? column(2) : NaN) skip 1 with points pt 2 ps 1 lc rgb '#000000' title 'not converged'
