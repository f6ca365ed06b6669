#pragma once
// What a game file and a game claim must hold for a claim's number to mean what its statement
// says (issue 23; spec/algorithms.md W1, W9). A file or claim that breaks a premise is refused
// when read, at its file:line:col, naming the rule; nothing is played.
#include "studies/game/study.hpp"
#include "io/toml_table.hpp"

namespace twofacets::game {

// The game: no action strictly dominates the other (the best response would never depend on
// the opponent: nothing to coordinate on, W7), and each switch changes the opponent's strategy.
// `game` and `opponent` are the file's [game] and [opponent] tables.
void checkGamePremises(const GameSpec& g, const TomlTable& game, const TomlTable& opponent);

// A claim (`claim` its [[claim]] table): recoordination segments named once each, each starting
// at a switch that flips the best response (else there is nothing to re-coordinate to) and at
// least recoordination.run rounds long (else every switch is censored); payoff rounds inside one
// segment (the opponent's strategy does not change over them).
void checkClaimPremises(const GameClaim& c, const GameSpec& g, const TomlTable& claim);

}  // namespace twofacets::game
