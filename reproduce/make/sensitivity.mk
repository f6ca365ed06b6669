# The sensitivity study (spec/ambiguities.md's alternative readings; reproduce/sensitivity.toml):
# the claims under each reading, the post hoc combination, confirmed on fresh seeds. Included by
# Makefile.paper, as every study of src/studies/registry.cpp (gen/studies.mk).
SENS_PLAN := reproduce/sensitivity.toml
SENS_DIR  := $(RESULTS)/sensitivity

# A study folder reuses the points it holds; make reruns a study only when its inputs
# changed, so the old points are stale and the folder starts empty.
$(SENS_DIR)/readings.csv $(SENS_DIR)/table.csv $(SENS_DIR)/confirm.csv &: $(BIN) $(SENS_PLAN) $(PLAN) $(CLAIMS) $(SPEC_ALL) spec/ambiguities.md
	rm -rf $(SENS_DIR)
	$(BIN) sensitivity run --plan $(SENS_PLAN) --figures $(PLAN) --claims $(CLAIMS) --out $(SENS_DIR) $(STUDY_FLAGS)

$(GEN)/sensitivity.tex $(GEN)/sensitivity-table.tex $(GEN)/sensitivity-confirm.tex $(FIG)/sensitivity.csv &: \
    $(SENS_DIR)/readings.csv $(SENS_DIR)/table.csv $(SENS_DIR)/confirm.csv $(BIN)
	$(BIN) sensitivity tex --study $(SENS_DIR) --out $(GEN)

$(FIG)/plot-sensitivity.tex: $(FIG)/sensitivity.csv report/sensitivity.gp $(STYLE)
	$(VERIFY) $(FIG)/sensitivity.csv
	$(call GNUPLOT,plot-sensitivity,data='sensitivity.csv') $(abspath report/sensitivity.gp)

.PHONY: sensitivity
sensitivity: $(SENS_DIR)/table.csv
STUDY_TARGETS   += sensitivity
STUDY_FIGURES   += $(FIG)/plot-sensitivity.tex
STUDY_GENERATED += $(GEN)/sensitivity.tex $(GEN)/sensitivity-table.tex $(GEN)/sensitivity-confirm.tex
# The Discussion reads the confirmation's verdicts.
DISC_CONFIRM    := $(SENS_DIR)/confirm.csv
