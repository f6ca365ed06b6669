# Common look of the report's figures: vector output (cairolatex: lines as PDF, text typeset by
# LaTeX in the document's own font), one size for every panel, and the same colour for an
# agent's position in a legend in every figure. Callers set `out` (the .tex file to write).
set terminal cairolatex pdf input colortext size 8cm,5.6cm
set output out
set border 3 lw 0.8
set tics nomirror out scale 0.6
set grid ytics lw 0.4 lc rgb '#d0d0d0'
set style line 1 lc rgb '#1f5fa8' lw 2.2
set style line 2 lc rgb '#d0551b' lw 2.2
set style line 3 lc rgb '#2e8b3a' lw 2.2
set style line 4 lc rgb '#7b3fa0' lw 2.2
set datafile separator ','
