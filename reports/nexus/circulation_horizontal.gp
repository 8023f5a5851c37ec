# Circulation G/V along the span, horizontal plate
# Written by aerobat report. Redraw from this directory with: gnuplot circulation_horizontal.gp
set terminal svg size 900,500 dynamic noenhanced font 'sans,11' background '#ffffff'
set output 'circulation_horizontal.svg'
set datafile separator ','
set title 'Circulation G/V along the span, horizontal plate'
set xlabel 'span coordinate y in B (m)'
set ylabel 'G / V (m)'
set grid
set key outside right top
plot 'circulation_horizontal.csv' using (column(3)):(abs(column(1) - 10) < 1e-09 ? column(5) : NaN) skip 1 with lines lw 2 lc rgb '#1f77b4' title '10 deg', \
     'circulation_horizontal.csv' using (column(3)):(abs(column(1) - 30) < 1e-09 ? column(5) : NaN) skip 1 with lines lw 2 lc rgb '#2ca02c' title '30 deg', \
     'circulation_horizontal.csv' using (column(3)):(abs(column(1) - 50) < 1e-09 ? column(5) : NaN) skip 1 with linespoints lw 2 lc rgb '#d62728' dt 2 pt 7 ps 0.5 title '50 deg, regularised', \
     'circulation_horizontal.csv' using (column(3)):(abs(column(1) - 70) < 1e-09 ? column(5) : NaN) skip 1 with linespoints lw 2 lc rgb '#9467bd' dt 2 pt 7 ps 0.5 title '70 deg, regularised'
