# The textbook's changing mazes (issue 14 item 4; reproduce/textbook.toml): the blocking and
# shortcut mazes of Sutton & Barto's Figures 8.4 and 8.5, their runs (steps.csv per pair), the
# curves, the report's section and its panels. Included by Makefile.paper (gen/studies.mk).
TB_PLAN       := reproduce/textbook.toml
TB_CURVES_DIR := $(RESULTS)/textbook

# The plan, read once by `twofacets textbook plan` into $(GEN)/textbook.mk: its pairs, seeds and
# pictures (and fig/textbook-*.gp, the panels' variables).
$(GEN)/textbook.mk: $(BIN) $(TB_PLAN) report/legends.toml $(SPEC_ALL)
	$(BIN) textbook plan --plan $(TB_PLAN) --legends report/legends.toml --out $(GEN)
include $(GEN)/textbook.mk

TB_RUN_SEEDS := $(if $(filter test,$(TEXTBOOK_SEEDS)),$(TB_TEST_SEEDS),$(if $(TEXTBOOK_SEEDS),$(TEXTBOOK_SEEDS),$(TB_SEEDS)))
define TB_PAIR_RULES
$(RESULTS)/$(1)/steps.csv: $(BIN) $(SPEC_COMMON) spec/scenarios/$(call sc,$(1)).toml spec/agents/$(call ag,$(1)).toml
	$(BIN) run --scenario $(call sc,$(1)) --agent $(call ag,$(1)) --seeds $(TB_RUN_SEEDS) --threads $(JOBS) --out $$(@D) --replace
endef
$(foreach p,$(TB_PAIRS),$(eval $(call TB_PAIR_RULES,$(p))))
# The claims of the textbook family read these too (Makefile.paper's claims and aa rules).
TB_STEPS     := $(TB_PAIRS:%=$(RESULTS)/%/steps.csv)
TB_MANIFESTS := $(TB_PAIRS:%=$(RESULTS)/%/manifest.json)
# The curves of every scenario at once (one small command; each file sealed with the plan and
# the steps files it was made from).
TB_CURVES    := $(TB_SCENARIOS:%=$(TB_CURVES_DIR)/%.csv)
$(TB_CURVES) &: $(TB_STEPS) $(TB_PLAN) $(SPEC_ALL) $(BIN)
	$(BIN) textbook run --plan $(TB_PLAN) --results $(RESULTS) --out $(TB_CURVES_DIR)

# The section: run counts, seeds and a paragraph per figure, and each figure's body.
TB_TEX := $(GEN)/textbook.tex $(TB_FIGURE_FILES:%=$(GEN)/%)
$(TB_TEX) &: $(TB_CURVES) $(TB_STEPS) $(TB_PLAN) report/legends.toml $(BIN)
	$(BIN) textbook tex --plan $(TB_PLAN) --legends report/legends.toml --results $(RESULTS) --study $(TB_CURVES_DIR) --out $(GEN)

# The panels: fig/<picture>.gp (from the plan step) and its scenario's curves.
define TB_PICTURE_RULE
$(FIG)/$(1).tex: $(GEN)/textbook.mk report/textbook.gp $(STYLE) $(TB_CURVES_DIR)/$(TB_PICTURE_SCENARIO.$(1)).csv
	$(VERIFY) $(TB_CURVES_DIR)/$(TB_PICTURE_SCENARIO.$(1)).csv
	$(call GNUPLOT,$(1),data='$(abspath $(TB_CURVES_DIR)/$(TB_PICTURE_SCENARIO.$(1)).csv)') $(1).gp $(abspath report/textbook.gp)
endef
$(foreach p,$(TB_PICTURES),$(eval $(call TB_PICTURE_RULE,$(p))))

.PHONY: textbook
textbook: $(TB_CURVES)
STUDY_TARGETS   += textbook
STUDY_FIGURES   += $(TB_PICTURES:%=$(FIG)/%.tex)
STUDY_GENERATED += $(TB_TEX)
