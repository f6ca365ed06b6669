# The scale study (issue 15 item 3): the figures plan's agents on generated N x N mazes with the
# protocol scaled to the side (reproduce/scale.toml; spec/algorithms.md G4-G6, Y6), its claims
# (family "scale"), the report's section (3) and its figure. Included by Makefile.paper.
SCALE_PLAN := reproduce/scale.toml
SCALE_DIR  := $(RESULTS)/scale
# Each side has its own seeds in the plan: STUDY_SEEDS=test asks for its small set, any other
# value of STUDY_SEEDS leaves the plan's.
SCALE_FLAGS := $(if $(filter test,$(STUDY_SEEDS)),--seeds test) --threads $(JOBS)

# A study folder reuses the points it holds; make reruns the study only when its inputs
# changed, so the old points are stale and the folder starts empty (as for the other studies).
$(SCALE_DIR)/summary.csv $(SCALE_DIR)/claims.csv &: $(BIN) $(SCALE_PLAN) $(PLAN) $(CLAIMS) $(SPEC_ALL) spec/mazes/generator.toml
	rm -rf $(SCALE_DIR)
	$(BIN) scale run --plan $(SCALE_PLAN) --figures $(PLAN) --claims $(CLAIMS) --out $(SCALE_DIR) $(SCALE_FLAGS)

$(GEN)/scale.tex $(GEN)/scale-table.tex $(FIG)/scale-panels.gp &: $(SCALE_DIR)/summary.csv $(SCALE_DIR)/claims.csv \
    $(SCALE_PLAN) $(PLAN) report/legends.toml $(BIN)
	$(BIN) scale tex --plan $(SCALE_PLAN) --study $(SCALE_DIR) --figures $(PLAN) --legends report/legends.toml --out $(GEN)

# The panels file holds the data (from the sealed summary.csv, which `scale tex` checked).
$(FIG)/plot-scale.tex: $(FIG)/scale-panels.gp report/scale.gp $(STYLE)
	$(VERIFY) $(SCALE_DIR)/summary.csv
	$(call GNUPLOT,plot-scale,panels='scale-panels.gp') $(abspath report/scale.gp)

.PHONY: scale
scale: $(SCALE_DIR)/summary.csv
STUDY_FIGURES   += $(FIG)/plot-scale.tex
STUDY_GENERATED += $(GEN)/scale.tex $(GEN)/scale-table.tex
STUDY_TARGETS   += scale
