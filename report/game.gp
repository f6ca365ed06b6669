# One panel of the coordination game's figure: the coordination rate per round (the share of
# seeds whose pair played the same action) for each agent, with its 95% band over seeds, from
# `data`, the study's rounds.csv (written by `twofacets game`: agent,round,payoff_mean,
# payoff_low,payoff_high,coordination_mean,coordination_low,coordination_high,detection_rate).
# The panel's agents, legends, rounds and switch rounds come from the generated fig/game-<p>.gp,
# loaded first:
#   gnuplot -e "dir='...'; out='game-a.tex'; data='...'" game-a.gp report/game.gp
# Dashed lines: the rounds at which the opponent switches its strategy.
load dir.'/style.gp'
set xrange [0:rounds]
set yrange [0:1.02]
set xtics rounds/4
set mxtics 2
set xlabel 'round'
set ylabel 'coordination rate'
do for [i=1:words(switches)] {
  set arrow i from word(switches, i)+0, graph 0 to word(switches, i)+0, graph 1 nohead dt 2 lw 1.2 lc rgb '#555555'
}
set key inside bottom right Left reverse samplen 1.5 spacing 1.1
set style fill transparent solid 0.22 noborder
rows(k) = sprintf('%s.%d.dat', out, k)
do for [k=1:n] {
  set table rows(k)
  plot data using 2:6:7:8 with table if (strcol(1) eq value('agent'.k))
  unset table
}
set datafile separator whitespace
plot for [k=1:n] rows(k) using 1:3:4 with filledcurves ls k notitle, \
     for [k=1:n] rows(k) using 1:2 with lines ls k lw 1.2 title value('label'.k)
