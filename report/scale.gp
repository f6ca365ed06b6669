# The scale study (twofacets scale, spec/algorithms.md Y6): per agent of the figures plan, each
# measure against the maze's side N, with its 95% band. `panels` is fig/scale-panels.gp from
# `twofacets scale tex`: n_S1, n_S2, labels_S1[], labels_S2[] and the datablocks $P1-$P6
# (side, then mean, low, high per agent): (a) S1 epochs after the change until re-adapted,
# (b) S2 share of runs that stepped onto the opened cell, (c) S2 epochs until they did,
# (d) S2 estimation error per step of the new path over the last 10 % of the epochs, (e) S1 and
# (f) S2 steps over the new shortest path in those epochs.
load dir.'/style.gp'
load panels
set style line 5 lc rgb '#8c564b' lw 2.2  # style.gp has four; the figures plan has five agents a scenario
set terminal cairolatex pdf input colortext size 16cm,16cm
set output out
set key top left Left reverse samplen 2 spacing 1.1 font ',7'
set xlabel 'side $N$ of the $N \times N$ maze' offset 0,0.6
set logscale x 2
set xtics (7, 15, 31, 63)
set xrange [6:70]
set style fill transparent solid 0.18 noborder
set multiplot layout 3,2 spacing 0.1,0.1 margins 0.08,0.98,0.06,0.96
set title 'a) S1: epochs after the change until re-adapted' offset 0,-0.6
set ylabel 'epochs' offset 1.5,0
plot for [i=1:n_S1] $P1 using 1:(column(3*i)):(column(3*i+1)) with filledcurves ls i notitle, \
     for [i=1:n_S1] $P1 using 1:(column(3*i-1)) with linespoints ls i pt 7 ps 0.4 title labels_S1[i]
set title 'b) S2: share of runs that stepped onto the short cut'
set ylabel 'share' offset 1.5,0
set yrange [0:1.05]
plot for [i=1:n_S2] $P2 using 1:(column(3*i)):(column(3*i+1)) with filledcurves ls i notitle, \
     for [i=1:n_S2] $P2 using 1:(column(3*i-1)) with linespoints ls i pt 7 ps 0.4 title labels_S2[i]
set autoscale y
set title 'c) S2: epochs after the change until then'
set ylabel 'epochs' offset 1.5,0
plot for [i=1:n_S2] $P3 using 1:(column(3*i)):(column(3*i+1)) with filledcurves ls i notitle, \
     for [i=1:n_S2] $P3 using 1:(column(3*i-1)) with linespoints ls i pt 7 ps 0.4 title labels_S2[i]
set title 'd) S2: final estimation error per step of the new path'
set ylabel 'error / step' offset 1.5,0
plot for [i=1:n_S2] $P4 using 1:(column(3*i)):(column(3*i+1)) with filledcurves ls i notitle, \
     for [i=1:n_S2] $P4 using 1:(column(3*i-1)) with linespoints ls i pt 7 ps 0.4 title labels_S2[i]
set title 'e) S1: final steps over the new shortest path'
set ylabel 'steps / shortest' offset 1.5,0
set logscale y
plot for [i=1:n_S1] $P5 using 1:(column(3*i)):(column(3*i+1)) with filledcurves ls i notitle, \
     for [i=1:n_S1] $P5 using 1:(column(3*i-1)) with linespoints ls i pt 7 ps 0.4 title labels_S1[i]
set title 'f) S2: final steps over the new shortest path'
plot for [i=1:n_S2] $P6 using 1:(column(3*i)):(column(3*i+1)) with filledcurves ls i notitle, \
     for [i=1:n_S2] $P6 using 1:(column(3*i-1)) with linespoints ls i pt 7 ps 0.4 title labels_S2[i]
unset multiplot
