# A panel of the report card's textbook mazes (reproduce/make/card.mk): the redrawn textbook
# panel, its agents from the generated fig/<picture>.gp loaded first, with the external agent as
# one more curve (the next line style: report/style.gp has four, so a fifth, black, is set here
# for a panel that already draws four), then drawn by
# report/textbook.gp exactly as the report draws it (same band, same axes). `data` holds the
# report's curves of the scenario and the agent's rows:
#   gnuplot -e "dir='...'; out='textbook-blocking-a.tex'; data='...'; cardagent='boltzmann_q'; agentlabel='...'" \
#     GEN/fig/textbook-blocking-a.gp report/card-textbook.gp
n = n + 1
eval sprintf("agent%d = cardagent", n)
eval sprintf("label%d = agentlabel", n)
set style line 5 lc rgb '#000000' lw 2.2
load dir.'/textbook.gp'
