# Elliptic AR 8 wing, flat-plate law: lifting line against the scalar equation
# Written by aerobat report. Redraw from this directory with: gnuplot elliptic_check.gp
set terminal svg size 800,500 dynamic noenhanced font 'sans,11' background '#ffffff'
set output 'elliptic_check.svg'
set datafile separator ','
set title 'Elliptic AR 8 wing, flat-plate law: lifting line against the scalar equation'
set xlabel 'angle of attack a (deg)'
set ylabel 'C_L (-)'
set grid
set key top right
set xrange [0:90]
plot 'elliptic_check.csv' using (column(1)):(column(3)) skip 1 with lines lw 3 lc rgb '#7f7f7f' title 'scalar equation', \
     'elliptic_check.csv' using (column(1)):(column(2)) skip 1 with points pt 7 ps 0.6 lc rgb '#1f77b4' title 'lifting line (aerobat)'
