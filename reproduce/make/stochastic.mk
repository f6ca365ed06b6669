# The stochastic mazes (issue 15 item 1; reproduce/stochastic.toml, spec/algorithms.md E3, M3a,
# Y5): the figures plan's pairs at every slip, the claims at each, Figure 8 redrawn and the
# detectors' false alarms. Included by Makefile.paper.
STOCH_PLAN := reproduce/stochastic.toml
STOCH_DIR  := $(RESULTS)/stochastic
STOCH_AGENTS := $(shell sed -n '/^\[figure\]/,/^\[/s/^agents *= *\[\(.*\)\].*/\1/p' $(STOCH_PLAN) | tr -d '",')
STOCH_SLIPS  := $(shell sed -n 's/^slips *= *\[\(.*\)\].*/\1/p' $(STOCH_PLAN) | tr -d ',' | sed 's/\.0\( \|$$\)/\1/g')
STOCH_LABELS  = $(foreach a,$(STOCH_AGENTS),$(shell sed -n 's/^"$(a)" *= *'"'"'\([^'"'"']*\)'"'"'.*/\1/p' report/legends.toml | tr ' ' '_'))
STOCH_SCENARIOS := S1 S2

$(STOCH_DIR)/table.csv $(STOCH_DIR)/verdicts.csv $(STOCH_DIR)/alarms.csv $(STOCH_DIR)/curves.csv &: $(BIN) $(STOCH_PLAN) $(PLAN) $(CLAIMS) $(SPEC_ALL)
	rm -rf $(STOCH_DIR)
	$(BIN) stochastic run --plan $(STOCH_PLAN) --figures $(PLAN) --claims $(CLAIMS) --out $(STOCH_DIR) $(STUDY_FLAGS)

$(GEN)/stochastic.tex $(GEN)/stochastic-verdicts.tex $(GEN)/stochastic-counts.tex $(GEN)/stochastic-alarms.tex &: $(STOCH_DIR)/table.csv $(STOCH_DIR)/verdicts.csv $(STOCH_DIR)/alarms.csv $(BIN)
	$(BIN) stochastic tex --study $(STOCH_DIR) --out $(GEN)

$(FIG)/plot-stochastic.tex: $(STOCH_DIR)/curves.csv report/stochastic.gp $(STYLE) report/legends.toml
	$(VERIFY) $(STOCH_DIR)/curves.csv
	$(call GNUPLOT,plot-stochastic,data='$(abspath $(STOCH_DIR)/curves.csv)'; agents='$(STOCH_AGENTS)'; labels='$(STOCH_LABELS)'; scenarios='$(STOCH_SCENARIOS)'; slips='$(STOCH_SLIPS)') $(abspath report/stochastic.gp)

.PHONY: stochastic
stochastic: $(STOCH_DIR)/table.csv
STUDY_TARGETS   += stochastic
STUDY_FIGURES   += $(FIG)/plot-stochastic.tex
STUDY_GENERATED += $(GEN)/stochastic.tex $(GEN)/stochastic-verdicts.tex $(GEN)/stochastic-counts.tex $(GEN)/stochastic-alarms.tex
