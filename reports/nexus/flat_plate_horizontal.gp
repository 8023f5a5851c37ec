# Normal force against angle, horizontal plate (AR 2.91), against flat-plate data
# Written by aerobat report. Redraw from this directory with: gnuplot flat_plate_horizontal.gp
set terminal svg size 800,500 dynamic noenhanced font 'sans,11' background '#ffffff'
set output 'flat_plate_horizontal.svg'
set datafile separator ','
set title 'Normal force against angle, horizontal plate (AR 2.91), against flat-plate data'
set xlabel 'angle of attack a (deg)'
set ylabel 'C_N (-)'
set grid
set key top left
set xrange [0:90]
plot 'flat_plate_horizontal.csv' using (column(1)):(column(2)) skip 1 with lines lw 2 lc rgb '#1f77b4' title 'lifting line', \
     'flat_plate_horizontal.csv' using (column(1)):(column(3)) skip 1 with lines lw 2 dt 2 lc rgb '#1f77b4' title 'fitted k_F sin a (thesis)', \
     'flat_plate_horizontal.csv' using (column(1)):(column(4)) skip 1 with lines lw 1 lc rgb '#7f7f7f' title 'thin airfoil 2 pi sin a (2-D)', \
     'flat_plate_horizontal.csv' using (column(1)):(column(5)) skip 1 with lines lw 2 lc rgb '#2ca02c' title 'Hoerner-Lindenberg, C_D90 = 1.98', \
     'flat_plate_horizontal.csv' using (column(1)):(column(6)) skip 1 with lines lw 2 lc rgb '#ff7f0e' title 'Cory & Tedrake 2008: 2 sin a', \
     'flat_plate_horizontal.csv' using (column(1)):(abs(column(7) - 1) < 1e-09 ? column(2) : NaN) skip 1 with points pt 7 ps 0.5 lc rgb '#ff7f0e' title 'regularised'
