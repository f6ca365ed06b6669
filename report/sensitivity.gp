# The sensitivity study as a heat map: one row per claim (C1 on top), one column per reading
# of the ambiguity register (the defaults first, the best combination last), coloured by the
# verdict. `data` is fig/sensitivity.csv from `twofacets sensitivity tex` (1 reproduced,
# 0 inconclusive, -1 not reproduced; headers LaTeX-escaped).
load dir.'/style.gp'
set terminal cairolatex pdf input colortext size 16cm,13cm
set output out
unset grid
set border 0
set tics scale 0
set xtics rotate by 90 right offset 0,0.3
set ytics offset 0.5,0
set palette maxcolors 3
set palette defined (-1 '#d9765f', 0 '#d8d8d8', 1 '#5aa469')
set cbrange [-1.5:1.5]
unset colorbox
set key outside top center horizontal samplen 1 width 2
set style fill solid 1.0 noborder
# White lines between the cells, so a row or a column can be followed by eye.
stats data matrix rowheaders columnheaders using 3 nooutput
do for [i=0:STATS_size_x] { set arrow from i - 0.5, graph 0 to i - 0.5, graph 1 nohead lc rgb '#ffffff' lw 1.2 front }
do for [j=0:STATS_size_y] { set arrow from graph 0, first j - 0.5 to graph 1, first j - 0.5 nohead lc rgb '#ffffff' lw 1.2 front }
plot data matrix rowheaders columnheaders using 1:2:3 with image pixels notitle, \
     NaN with boxes fc rgb '#5aa469' title 'reproduced', \
     NaN with boxes fc rgb '#d8d8d8' title 'inconclusive', \
     NaN with boxes fc rgb '#d9765f' title 'not reproduced'
