# One panel of a redrawn result figure: per-epoch `stat` (the mean unless set) of `metric` for
# each agent, with its 95% bootstrap band, from CURVESDIR/<scenario>/<agent>/curves.csv
# (written by `twofacets curves`: epoch,metric,stat,value,low,high). The panel's agents,
# legends, change epoch and cap come from the generated fig/<panel>.gp, loaded first:
#   gnuplot -e "curvesdir='...'; out='fig3.tex'" fig/fig3.gp report/curves.gp
# Steps are drawn on a log scale (the 5000-step cap and the optimum, 9-15 steps, are both on
# it); the dashed line is the boundary before the first epoch on the new maze.
if (!exists("stat")) stat = 'mean'
load dir.'/style.gp'
set xrange [1:epochs]
set xtics 40
set mxtics 2
set xlabel 'epoch'
if (metric eq 'steps') {
  set logscale y
  set yrange [5:2*cap]
  set ytics ('10' 10, '100' 100, '1000' 1000, sprintf('%d', cap) cap)
  set ylabel 'steps per epoch'
} else {
  set yrange [0:*]
  set ylabel 'estimation error'
}
if (change > 0) {
  set arrow 1 from change - 0.5, graph 0 to change - 0.5, graph 1 nohead dt 2 lw 1.2 lc rgb '#555555'
}
set key outside top center horizontal samplen 1.5 width 1
set style fill transparent solid 0.22 noborder
# The rows of this metric and statistic, one table file per agent beside the output (a NaN
# filter in `using` would break the lines between the interleaved rows of other statistics).
rows(k) = sprintf('%s.%d.dat', out, k)
do for [k=1:n] {
  set table rows(k)
  plot curvesdir.'/'.value('pair'.k).'/curves.csv' using 1:4:5:6 with table \
       if (strcol(2) eq metric && strcol(3) eq stat)
  unset table
}
set datafile separator whitespace
plot for [k=1:n] rows(k) using 1:3:4 with filledcurves ls k notitle, \
     for [k=1:n] rows(k) using 1:2 with lines ls k title value('label'.k)
