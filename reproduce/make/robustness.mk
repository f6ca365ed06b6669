# The robustness study (reproduce/robustness.toml): the claims on generated (M1, M2, M3) triples
# and the share of triples reproducing each claim. Included by Makefile.paper (gen/studies.mk).
ROB_PLAN := reproduce/robustness.toml
ROB_DIR  := $(RESULTS)/robustness

$(ROB_DIR)/shares.csv: $(BIN) $(ROB_PLAN) $(PLAN) $(CLAIMS) $(SPEC_ALL)
	rm -rf $(ROB_DIR)
	$(BIN) robustness run --plan $(ROB_PLAN) --figures $(PLAN) --claims $(CLAIMS) --out $(ROB_DIR) \
	  $(if $(ROB_TRIPLES),--triples $(ROB_TRIPLES)) $(STUDY_FLAGS)

$(GEN)/robustness.tex: $(ROB_DIR)/shares.csv $(BIN)
	$(BIN) robustness tex --study $(ROB_DIR) --out $(GEN)

$(FIG)/plot-robustness.tex: $(ROB_DIR)/shares.csv report/robustness.gp $(STYLE)
	$(VERIFY) $(ROB_DIR)/shares.csv
	$(call GNUPLOT,plot-robustness,data='$(abspath $(ROB_DIR)/shares.csv)') $(abspath report/robustness.gp)

.PHONY: robustness
robustness: $(ROB_DIR)/shares.csv
STUDY_TARGETS   += robustness
STUDY_FIGURES   += $(FIG)/plot-robustness.tex
STUDY_GENERATED += $(GEN)/robustness.tex
# The Discussion reads the shares.
DISC_SHARES     := $(ROB_DIR)/shares.csv
