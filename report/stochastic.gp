# The paper's Figure 8 in slippery mazes (issue 15 item 1, rule Y5): steps per epoch of each
# agent, mean over seeds with its 95% t band, one panel per (scenario, slip): rows the
# scenarios, columns the slips. `data` is the stochastic study's curves.csv
# (point,slip,scenario,agent,epoch,steps_mean,steps_low,steps_high,error_mean,error_low,error_high);
# `agents`, `labels` (words, '_' for a space), `scenarios` and `slips` come from the Makefile,
# which reads them from reproduce/stochastic.toml and report/legends.toml.
load dir.'/style.gp'
set terminal cairolatex pdf input colortext size 16cm,9cm
set output out
ns = words(scenarios)
np = words(slips)
na = words(agents)
# The rows of each panel and agent, one table file each beside the output.
rows(i, j, k) = sprintf('%s.%d.%d.%d.dat', out, i, j, k)
do for [i=1:ns] {
  do for [j=1:np] {
    do for [k=1:na] {
      set table rows(i, j, k)
      plot data using 5:6:7:8 with table if (strcol(3) eq word(scenarios, i) && strcol(2) eq word(slips, j) && strcol(4) eq word(agents, k))
      unset table
    }
  }
}
set datafile separator whitespace
set logscale y
set yrange [5:6000]
set xrange [0:200]
set xtics 80
set format y '$10^{%T}$'
set style fill transparent solid 0.22 noborder
set multiplot layout ns, np margins 0.08, 0.99, 0.14, 0.93 spacing 0.02, 0.08
do for [i=1:ns] {
  do for [j=1:np] {
    set title sprintf('%s, $p = %s$', word(scenarios, i), word(slips, j)) offset 0,-0.6
    if (j == 1) { set ylabel 'steps'; set format y '$10^{%T}$' } else { unset ylabel; set format y '' }
    if (i == ns) { set xlabel 'epoch'; set format x '%g' } else { unset xlabel; set format x '' }
    if (i == ns && j == 1) { set key inside top right samplen 1.2 spacing 1.0 } else { unset key }
    plot for [k=1:na] rows(i, j, k) using 1:3:4 with filledcurves ls k notitle, \
         for [k=1:na] rows(i, j, k) using 1:2 with lines ls k title (i == ns && j == 1 ? word(labels, k) : '')
  }
}
unset multiplot
