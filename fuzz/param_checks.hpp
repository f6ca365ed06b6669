#pragma once
// What agentFromSettings and scenarioFromSettings promise of a value they return (the ranges
// src/config/params.cpp checks), shared by the preset, scenario and --set targets.
#include <cmath>

#include "config/params.hpp"
#include "fuzz/contract.hpp"

namespace twofacets::fuzz {

inline void checkAgent(const AgentParams& a) {
  const auto& t = a.temperature;
  require(std::isfinite(t.t0) && t.t0 > 0 && t.floor > 0 && t.floor <= t.t0, "temperature out of range");
  require(t.decay > 0 && t.decay <= 1, "temperature.decay out of (0, 1]");
  require(std::isfinite(a.qInit.low) && std::isfinite(a.qInit.high) && a.qInit.low <= a.qInit.high,
          "q_init.low > q_init.high");
  require(a.gamma >= 0 && a.gamma < 1, "learning.gamma out of [0, 1)");
  require(a.rate.initial > 0 && a.rate.initial <= 1 && a.rate.floor >= 0 && a.rate.floor <= a.rate.initial,
          "learning rate out of range");
  require(std::isfinite(a.recency.weight) && a.recency.weight >= 0, "recency.weight out of range");
  const auto& d = a.detector;
  require(d.alpha > 0 && d.alpha < 1, "detector.alpha out of (0, 1)");
  require(d.window >= 1 && d.window <= 64 && d.memory >= 1 && d.memory <= 1024,
          "detector window or memory out of range");
}

inline void checkScenario(const ScenarioParams& s) {
  require(!s.mazeBefore.empty(), "a scenario without a first maze");
  require(s.epochs >= 1 && s.cap >= 1, "epoch.count or epoch.cap below 1");
  require(s.changeEpoch >= 1 && s.changeEpoch <= s.epochs + 1, "maze.change_epoch out of [1, epochs + 1]");
  require(std::isfinite(s.rewards.move) && std::isfinite(s.rewards.bump) && std::isfinite(s.rewards.goal) &&
              s.rewards.goal > 0 && s.rewards.bump <= s.rewards.move && s.rewards.move <= 0,
          "rewards out of range");
}

}  // namespace twofacets::fuzz
