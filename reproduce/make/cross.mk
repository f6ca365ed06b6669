# The cross-comparison (issue 14 item 3; reproduce/cross.toml): the textbook's learners on the
# paper's scenarios, with the paper's seeds (SEEDS) and protocol (epochs.csv), then the paper's
# claims with a learner in place of RBE, DAE or RB-DAE. Included by Makefile.paper
# (gen/studies.mk). The pairs are the plan's scenarios x learners, written by `twofacets cross
# plan` into $(GEN)/cross.mk (CROSS_PLAN_PAIRS); those the figures plan runs already are not run
# again.
CROSS_PLAN := reproduce/cross.toml
CROSS_DIR  := $(RESULTS)/cross

$(GEN)/cross.mk: $(BIN) $(CROSS_PLAN) $(SPEC_ALL)
	$(BIN) cross plan --plan $(CROSS_PLAN) --out $(GEN)
include $(GEN)/cross.mk

CROSS_PAIRS := $(filter-out $(TF_PAIRS),$(CROSS_PLAN_PAIRS))
define CROSS_PAIR_RULE
$(RESULTS)/$(1)/epochs.csv: $(BIN) $(SPEC_COMMON) spec/scenarios/$(call sc,$(1)).toml spec/agents/$(call ag,$(1)).toml
	$(BIN) run --scenario $(call sc,$(1)) --agent $(call ag,$(1)) --seeds $(SEEDS) --threads $(JOBS) --out $$(@D) --replace
endef
$(foreach p,$(CROSS_PAIRS),$(eval $(call CROSS_PAIR_RULE,$(p))))
CROSS_EPOCHS := $(CROSS_PAIRS:%=$(RESULTS)/%/epochs.csv)

$(CROSS_DIR)/cross.csv: $(EPOCHS) $(CROSS_EPOCHS) $(CROSS_PLAN) $(CLAIMS) spec/run.toml $(BIN)
	$(BIN) cross run --plan $(CROSS_PLAN) --results $(RESULTS) --claims $(CLAIMS) --out $(CROSS_DIR) \
	  --threads $(JOBS) --power-replicates $(POWER_REPLICATES)
$(GEN)/cross-table.tex: $(CROSS_DIR)/cross.csv $(RESULTS)/claims.csv $(CROSS_PLAN) $(BIN)
	$(BIN) cross tex --plan $(CROSS_PLAN) --study $(CROSS_DIR) --results $(RESULTS) --out $(GEN)

.PHONY: cross
cross: $(CROSS_DIR)/cross.csv
STUDY_TARGETS   += cross
STUDY_GENERATED += $(GEN)/cross-table.tex
