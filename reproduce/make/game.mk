# The coordination game (issue 15 item 2; spec/algorithms.md W1-W9), included by Makefile.paper:
# the study (every agent of reproduce/game.toml, 1000 seeds, or its test_seeds under
# STUDY_SEEDS=test), the report's LaTeX and the figure's two panels.
GAME_PLAN   := reproduce/game.toml
GAME_DIR    := $(RESULTS)/game
GAME_SPEC   := $(wildcard spec/games/*.toml)
GAME_PANELS := game-a game-b
GAME_FILES  := $(GAME_DIR)/rounds.csv $(GAME_DIR)/seeds.csv $(GAME_DIR)/claims.csv $(GAME_DIR)/manifest.json

$(GAME_FILES) &: $(BIN) $(GAME_PLAN) $(GAME_SPEC) $(SPEC_COMMON) $(wildcard spec/agents/*.toml)
	$(BIN) game run --plan $(GAME_PLAN) --out $(GAME_DIR) --replace $(STUDY_FLAGS) --power-replicates $(POWER_REPLICATES)

GAME_TEX := $(GEN)/game.tex $(GEN)/game-claims-table.tex $(GAME_PANELS:%=$(FIG)/%.gp)
$(GAME_TEX) &: $(GAME_FILES) $(GAME_PLAN) report/legends.toml $(BIN)
	$(BIN) game tex --plan $(GAME_PLAN) --legends report/legends.toml --study $(GAME_DIR) --out $(GEN)

define GAME_PANEL_RULE
$(FIG)/$(1).tex: $(FIG)/$(1).gp report/game.gp $(STYLE) $(GAME_DIR)/rounds.csv
	$(VERIFY) $(GAME_DIR)/rounds.csv
	$(call GNUPLOT,$(1),data='$(abspath $(GAME_DIR)/rounds.csv)') $(1).gp $(abspath report/game.gp)
endef
$(foreach p,$(GAME_PANELS),$(eval $(call GAME_PANEL_RULE,$(p))))

.PHONY: game
game: $(GAME_FILES)

STUDY_FIGURES   += $(GAME_PANELS:%=$(FIG)/%.tex)
STUDY_GENERATED += $(GEN)/game.tex $(GEN)/game-claims-table.tex
STUDY_TARGETS   += game
