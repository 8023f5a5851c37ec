# Success rate against initial error (robustness)
# Written by aerobat report. Redraw from this directory with: gnuplot montecarlo_robustness_success.gp
set terminal svg size 800,500 dynamic noenhanced font 'sans,11' background '#ffffff'
set output 'montecarlo_robustness_success.svg'
set datafile separator ','
set title 'Success rate against initial error (robustness)'
set xlabel 'initial error, fraction of the campaign''s maximum'
set ylabel 'success rate (95 % Wilson interval)'
set grid
set key bottom left
set xrange [0:1]
set yrange [0:1.05]
set datafile separator ','
plot 'montecarlo_robustness_success.csv' every ::1 using ($1==1?$2:1/0):3:4:5 with yerrorlines pt 7 title 'position', \
     'montecarlo_robustness_success.csv' every ::1 using ($1==2?$2:1/0):3:4:5 with yerrorlines pt 7 title 'velocity', \
     'montecarlo_robustness_success.csv' every ::1 using ($1==3?$2:1/0):3:4:5 with yerrorlines pt 7 title 'attitude', \
     'montecarlo_robustness_success.csv' every ::1 using ($1==4?$2:1/0):3:4:5 with yerrorlines pt 7 title 'combined (largest)'
