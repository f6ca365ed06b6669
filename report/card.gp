# A panel of the report card (reproduce/make/card.mk): the redrawn figure's panel, its pairs
# from the generated fig/<panel>.gp loaded first, with the external agent as one more curve, then
# drawn by report/curves.gp exactly as the report draws it (same bands, same axes):
#   gnuplot -e "dir='...'; out='fig3.tex'; curvesdir='...'; scenario='S1'; agent='boltzmann_q'; agentlabel='...'" \
#     GEN/fig/fig3.gp report/card.gp
n = n + 1
eval sprintf("pair%d = '%s/%s'", n, scenario, agent)
eval sprintf("label%d = agentlabel", n)
load dir.'/curves.gp'
