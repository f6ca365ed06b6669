# The mazes, drawn from the spec files through the data `twofacets tex figures` exports
# (fig/maze-<M>.dat: col row kind share; kind 0 free, 1 block, 2 start, 3 goal; share = the
# cell's share of the shortest paths, M4 mean reading). Blocks are dark, cells on shortest
# paths shaded by that share; S is the start, G the goal. nmazes, mazeK, titleK: fig/mazes.gp.
load dir.'/style.gp'
set terminal cairolatex pdf input colortext size 16cm,5.8cm
set output out
unset border; unset tics; unset grid; unset key
set size ratio -1
set palette defined (0 '#ffffff', 1 '#8db8e6')
set cbrange [0:1]
unset colorbox
set datafile separator whitespace
set multiplot layout 1,nmazes
do for [k=1:nmazes] {
  f = value('maze'.k)
  set autoscale xy
  stats f using 1:2 nooutput
  cols = STATS_max_x + 1; rows = STATS_max_y + 1
  set title value('title'.k)
  set xrange [-0.5:cols - 0.5]
  set yrange [rows - 0.5:-0.5]
  unset arrow
  do for [i=0:cols] { set arrow from i - 0.5, -0.5 to i - 0.5, rows - 0.5 nohead lc rgb '#999999' lw 0.6 front }
  do for [i=0:rows] { set arrow from -0.5, i - 0.5 to cols - 0.5, i - 0.5 nohead lc rgb '#999999' lw 0.6 front }
  plot f using 1:2:($3 == 1 ? 0.0 : $4) with image pixels, \
       f using 1:2:($3 == 1 ? 0.5 : 1/0):(0.5) with boxxy fs solid 1.0 noborder fc rgb '#3a3a3a', \
       f using 1:2:($3 == 2 ? 'S' : $3 == 3 ? 'G' : '') with labels
}
unset multiplot
