# Moment difference to the simple model against angle of attack
# Written by aerobat report. Redraw from this directory with: gnuplot fidelity_map_moment.gp
set terminal svg size 950,500 dynamic noenhanced font 'sans,11' background '#ffffff'
set output 'fidelity_map_moment.svg'
set datafile separator ','
set title 'Moment difference to the simple model against angle of attack'
set xlabel 'angle of attack a (deg)'
set ylabel '|M_variant - M_simple| (N m)'
set grid
set key outside right top
plot 'fidelity_map_by_alpha.csv' using (column(1)):(column(7)) skip 1 with linespoints lw 2 pt 7 ps 0.6 lc rgb '#1f77b4' title 'fs, max', \
     'fidelity_map_by_alpha.csv' using (column(1)):(column(8)) skip 1 with lines lw 2 dt 2 lc rgb '#1f77b4' title 'fs, RMS', \
     'fidelity_map_by_alpha.csv' using (column(1)):(column(11)) skip 1 with linespoints lw 2 pt 7 ps 0.6 lc rgb '#2ca02c' title 'fs_no_omega, max', \
     'fidelity_map_by_alpha.csv' using (column(1)):(column(12)) skip 1 with lines lw 2 dt 2 lc rgb '#2ca02c' title 'fs_no_omega, RMS', \
     'fidelity_map_by_alpha.csv' using (column(1)):(column(15)) skip 1 with linespoints lw 2 pt 7 ps 0.6 lc rgb '#d62728' title 'fs_no_wake, max', \
     'fidelity_map_by_alpha.csv' using (column(1)):(column(16)) skip 1 with lines lw 2 dt 2 lc rgb '#d62728' title 'fs_no_wake, RMS'
