#include "maze/slip_values.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>

#include "maze/optimal.hpp"

namespace twofacets {

namespace {

struct Outcome {
  int next;  // -1: the goal (terminal)
  double reward;
};

}  // namespace

std::vector<double> slipperyOptimalValues(const Maze& m, const Rewards& r, double gamma, double p) {
  // The free cells but the goal are the unknowns, numbered in cell order.
  std::vector<int> index(static_cast<std::size_t>(m.size()), -1);
  std::vector<int> cells;
  for (int s = 0; s < m.size(); ++s)
    if (m.isFree(s) && s != m.goal) {
      index[static_cast<std::size_t>(s)] = static_cast<int>(cells.size());
      cells.push_back(s);
    }
  const auto n = static_cast<Eigen::Index>(cells.size());
  std::vector<Outcome> moves(cells.size() * kActions);  // E2 for every (cell, executed action)
  for (std::size_t i = 0; i < cells.size(); ++i)
    for (int b = 0; b < kActions; ++b) {
      const int t = neighbour(m, cells[i], b);
      Outcome& o = moves[i * kActions + static_cast<std::size_t>(b)];
      if (t < 0) o = {static_cast<int>(i), r.bump};
      else if (t == m.goal) o = {-1, r.goal};
      else o = {index[static_cast<std::size_t>(t)], r.move};
    }
  auto prob = [&](int b, int a) { return (b == a ? 1.0 - p : 0.0) + p / kActions; };
  auto actionValue = [&](const Eigen::VectorXd& v, std::size_t i, int a) {
    double q = 0;
    for (int b = 0; b < kActions; ++b) {
      const Outcome& o = moves[i * kActions + static_cast<std::size_t>(b)];
      q += prob(b, a) * (o.reward + (o.next < 0 ? 0.0 : gamma * v[o.next]));
    }
    return q;
  };
  // Start from the deterministic maze's greedy policy: a move one step closer to the goal.
  const auto dist = distancesFrom(m, m.goal);
  std::vector<int> policy(cells.size(), 0);
  for (std::size_t i = 0; i < cells.size(); ++i)
    for (int a = 0; a < kActions; ++a) {
      const int t = neighbour(m, cells[i], a);
      const int d = dist[static_cast<std::size_t>(cells[i])];
      if (t >= 0 && d != kUnreachable && dist[static_cast<std::size_t>(t)] == d - 1) {
        policy[i] = a;
        break;
      }
    }
  Eigen::VectorXd v = Eigen::VectorXd::Zero(n);
  // Policy iteration ends after at most |A|^n improvements; in practice a handful. A policy
  // changes only where another action is better by more than rounding, so it cannot cycle.
  for (int round = 0; round < 10000; ++round) {
    Eigen::MatrixXd a = Eigen::MatrixXd::Identity(n, n);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n);
    for (std::size_t i = 0; i < cells.size(); ++i)
      for (int b = 0; b < kActions; ++b) {
        const Outcome& o = moves[i * kActions + static_cast<std::size_t>(b)];
        const double w = prob(b, policy[i]);
        rhs[static_cast<Eigen::Index>(i)] += w * o.reward;
        if (o.next >= 0) a(static_cast<Eigen::Index>(i), o.next) -= w * gamma;
      }
    v = a.partialPivLu().solve(rhs);
    bool changed = false;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const double current = actionValue(v, i, policy[i]);
      for (int b = 0; b < kActions; ++b) {
        const double q = actionValue(v, i, b);
        if (q > current + 1e-12 * (1.0 + std::fabs(current))) {
          policy[i] = b;
          changed = true;
          break;
        }
      }
    }
    if (!changed) {
      std::vector<double> out(static_cast<std::size_t>(m.size()), 0.0);
      for (std::size_t i = 0; i < cells.size(); ++i) out[static_cast<std::size_t>(cells[i])] = v[static_cast<Eigen::Index>(i)];
      return out;
    }
  }
  throw std::logic_error("slipperyOptimalValues: policy iteration did not settle");
}

}  // namespace twofacets
