# The mechanism grid (issue 13 item 3; reproduce/mechanism.toml): temperature floor x gamma, the
# claims and the probe at each point. Included by Makefile.paper (gen/studies.mk).
MECH_PLAN := reproduce/mechanism.toml
MECH_DIR  := $(RESULTS)/mechanism

$(MECH_DIR)/grid.csv $(MECH_DIR)/pairs.csv &: $(BIN) $(MECH_PLAN) $(PLAN) $(CLAIMS) $(SPEC_ALL)
	rm -rf $(MECH_DIR)
	$(BIN) mechanism run --plan $(MECH_PLAN) --figures $(PLAN) --claims $(CLAIMS) --out $(MECH_DIR) $(STUDY_FLAGS)

$(GEN)/mechanism.tex $(FIG)/mechanism.csv $(FIG)/mechanism-panels.gp &: $(MECH_DIR)/grid.csv $(MECH_DIR)/pairs.csv $(BIN)
	$(BIN) mechanism tex --study $(MECH_DIR) --out $(GEN)

$(FIG)/plot-mechanism.tex: $(FIG)/mechanism.csv $(FIG)/mechanism-panels.gp report/mechanism.gp $(STYLE)
	$(VERIFY) $(FIG)/mechanism.csv
	$(call GNUPLOT,plot-mechanism,data='mechanism.csv'; panels='mechanism-panels.gp') $(abspath report/mechanism.gp)

.PHONY: mechanism
mechanism: $(MECH_DIR)/grid.csv
STUDY_TARGETS   += mechanism
STUDY_FIGURES   += $(FIG)/plot-mechanism.tex
STUDY_GENERATED += $(GEN)/mechanism.tex
