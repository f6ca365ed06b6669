# One panel of the redrawing of Sutton & Barto's Figures 8.4 and 8.5: the mean cumulative reward
# (goals reached) against time steps for each agent, with its 95% band over seeds, from `data`,
# the scenario's curves (written by `twofacets textbook run`:
# scenario,agent,first_seed,last_seed,step,mean,low,high). The panel's agents, legends, budget and
# change step come from the generated fig/<picture>.gp, loaded first:
#   gnuplot -e "dir='...'; out='textbook-blocking-a.tex'; data='...'" textbook-blocking-a.gp report/textbook.gp
# Both panels of a figure share the y range (the highest band of any agent on the scenario), so
# they can be read against each other; the dashed line is the step after which the maze changes.
load dir.'/style.gp'
stats data using 8 nooutput
set xrange [0:budget]
set yrange [0:1.05*STATS_max]
set xtics budget/3
set mxtics 2
set xlabel 'time steps'
set ylabel 'cumulative reward'
if (change > 0) {
  set arrow 1 from change, graph 0 to change, graph 1 nohead dt 2 lw 1.2 lc rgb '#555555'
}
set key inside top left Left reverse samplen 1.5 spacing 1.1
set style fill transparent solid 0.22 noborder
# The rows of each agent, one table file per agent beside the output.
rows(k) = sprintf('%s.%d.dat', out, k)
do for [k=1:n] {
  set table rows(k)
  plot data using 5:6:7:8 with table if (strcol(2) eq value('agent'.k))
  unset table
}
set datafile separator whitespace
plot for [k=1:n] rows(k) using 1:3:4 with filledcurves ls k notitle, \
     for [k=1:n] rows(k) using 1:2 with lines ls k title value('label'.k)
