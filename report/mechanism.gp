# The mechanism study (twofacets mechanism, spec/algorithms.md Y3-Y4) as heat maps over the
# temperature floor (x) and gamma (y): the claims reproduced at each point, then for each
# (scenario, agent whose floor the grid varies) the mean post-change steps per epoch over the
# new maze's shortest path. `data` is fig/mechanism.csv (panel,x,y,value) and `panels`
# fig/mechanism-panels.gp (npanels, nfloors, ngammas, ptitle[], the tics, claims_max), both from
# `twofacets mechanism tex`; each cell is labelled with its value, so no colour bar is needed.
load dir.'/style.gp'
load panels
set terminal cairolatex pdf input colortext size 16cm,16cm
set output out
unset grid
unset colorbox
set border 0
set tics scale 0
set xrange [-0.5:nfloors - 0.5]
set yrange [-0.5:ngammas - 0.5]
set xlabel 'floor' offset 0,0.8
set ylabel '$\gamma$' offset 1.5,0
set style fill solid 1.0 noborder
rows = int(ceil((npanels) / 3.0))
set multiplot layout rows,3 spacing 0.09,0.11 margins 0.08,0.98,0.05,0.95
do for [k=1:npanels] {
  set title ptitle[k] offset 0,-0.6
  if (k == 1) {
    unset logscale cb
    set cbrange [0:claims_max]
    set palette defined (0 '#f7f4f9', 1 '#5aa469')
  } else {
    set logscale cb
    set cbrange [1:30]
    set palette defined (0 '#f7fbff', 1 '#d9765f')
  }
  plot data using (column('panel') == k ? column('x') : NaN):(column('y')):(0.5):(0.5):(column('value')) \
         with boxxyerror fc palette notitle, \
       data using (column('panel') == k ? column('x') : NaN):(column('y')):(sprintf('%.3g', column('value'))) \
         with labels notitle
}
unset multiplot
