# The change detector's false-positive rate against its nominal level alpha, for the
# calibrated test and the test as printed in the paper's Figure 7 (spec/ambiguities.md A6),
# from `data`: the concatenated output of `twofacets calibrate` (variant,alpha,window,trials,
# rejections,rate,ci_low,ci_high), with 95% Clopper-Pearson bars. A calibrated test lies on
# the diagonal.
load dir.'/style.gp'
set logscale xy
set xrange [0.0007:0.3]
set yrange [0.0005:1]
set xlabel 'nominal level $\alpha$'
set ylabel 'false-positive rate'
set xtics ('0.001' 0.001, '0.01' 0.01, '0.1' 0.1)
set ytics ('0.001' 0.001, '0.01' 0.01, '0.1' 0.1, '1' 1)
set key outside top center horizontal samplen 1.5 width 1
sel(v, x) = strcol(1) eq v ? x : NaN
plot x with lines dt 2 lc rgb '#777777' title 'nominal ($= \alpha$)', \
     data using (sel('calibrated', $2)):6:7:8 with yerrorlines ls 1 pt 7 ps 0.5 title 'calibrated', \
     data using (sel('as-printed', $2)):6:7:8 with yerrorlines ls 2 pt 5 ps 0.5 title 'as printed'
