# The per-seed distributions behind each claim's verdict (issue 21 item 8): for a censored time
# (estimand rmst) the Kaplan-Meier curves of the share of seeds not yet adapted, for the others
# the empirical distribution function of the per-seed summaries; first agent solid, second
# dashed, a threshold claim's threshold dotted. `data` is fig/claims-views.csv (panel,group,x,y)
# and `panels` fig/claims-views-panels.gp (npanels, ptitle[], pkind[], pgroups[], pthreshold[],
# pxmin[], pxmax[], glabel[]), both from `twofacets tex claims`.
load dir.'/style.gp'
load panels
cols = 5
rows = int(ceil(npanels / real(cols)))
set terminal cairolatex pdf input colortext size 16cm,(2.9 * rows + 0.3)cm
set output out
set multiplot layout rows,cols spacing 0.05,0.07 margins 0.05,0.99,0.03,0.98
set key samplen 1.2 spacing 0.8 noautotitle
set tics
set grid ytics
set yrange [0:1.02]
set ytics 0,0.5,1
set format x '%.3g'
do for [k=1:npanels] {
  set title ptitle[k].(pkind[k] == 1 ? ' (K-M)' : ' (ECDF)') offset 0,-0.9
  set ylabel (pkind[k] == 1 ? '$S(t)$' : '$F$') offset 2.2,0
  unset arrow
  set xrange [pxmin[k]:pxmax[k]]
  set xtics pxmin[k], (pxmax[k] - pxmin[k]) / 2.0, pxmax[k]
  if (pkind[k] == 1) { set key bottom left } else { set key bottom right }
  if (pthreshold[k] == pthreshold[k]) {
    set arrow from first pthreshold[k], graph 0 to first pthreshold[k], graph 1 nohead dt 3 lc rgb '#606060'
  }
  if (pgroups[k] >= 2) {
    plot data using (column('panel') == k && column('group') == 1 ? column('x') : NaN):'y' with steps ls 1 lw 1.4 title glabel[2*k-1], \
         data using (column('panel') == k && column('group') == 2 ? column('x') : NaN):'y' with steps ls 2 lw 1.4 dt 2 title glabel[2*k]
  } else {
    plot data using (column('panel') == k && column('group') == 1 ? column('x') : NaN):'y' with steps ls 1 lw 1.4 title glabel[2*k-1]
  }
}
unset multiplot
