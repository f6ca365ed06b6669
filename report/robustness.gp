# The robustness study: for each claim, the share of generated maze triples (M1, M2, M3
# satisfying the S1/S2 constraints of the spec) in which it is reproduced, with its 95%
# interval, from `data` = shares.csv of `twofacets robustness`
# (claim,triples,reproduced,not_reproduced,inconclusive,share,ci_low,ci_high).
load dir.'/style.gp'
set terminal cairolatex pdf input colortext size 16cm,5.8cm
set output out
set yrange [0:1.05]
set ytics 0.25
set xrange [-0.7:*]
set ylabel 'share reproduced'
set xtics rotate by 90 right offset 0,0.2 scale 0
set boxwidth 0.7
set style fill solid 0.7 noborder
plot data using 0:(column('share')):(column('ci_low')):(column('ci_high')):xtic(1) \
       with boxerrorbars lc rgb '#1f5fa8' notitle
