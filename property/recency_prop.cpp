// X1-X3 (explore/recency.hpp): the recency values of RBE, the literal table and the fast one.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <ostream>
#include <string>
#include <vector>

#include "explore/recency.hpp"
#include "generators.hpp"

namespace twofacets {
namespace {

// One operation on a recency table: choose a in s, end the epoch, or read the row of s.
struct Op {
  enum Kind { Choose, EndEpoch, Read } kind;
  int s;
  int a;
};
void showValue(const Op& op, std::ostream& os) {
  if (op.kind == Op::Choose) os << "choose(" << op.s << "," << op.a << ")";
  else if (op.kind == Op::EndEpoch) os << "endEpoch";
  else os << "read(" << op.s << ")";
}

struct Script {
  int states;
  RecencyScope scope;
  double decay;
  std::vector<Op> ops;
};
void showValue(const Script& sc, std::ostream& os) {
  os << sc.states << " states, " << toString(sc.scope) << ", decay " << sc.decay << ", ops";
  for (const auto& op : sc.ops) {
    os << " ";
    showValue(op, os);
  }
}

rc::Gen<Op> genOp(int states) {
  const auto choose = rc::gen::map(
      rc::gen::pair(rc::gen::inRange(0, states), rc::gen::inRange(0, kActions)),
      [](const std::pair<int, int>& p) { return Op{Op::Choose, p.first, p.second}; });
  const auto read = rc::gen::map(rc::gen::inRange(0, states), [](int s) { return Op{Op::Read, s, 0}; });
  return rc::gen::weightedOneOf<Op>(
      {{8, choose}, {2, rc::gen::just(Op{Op::EndEpoch, 0, 0})}, {3, read}});
}

rc::Gen<Script> genScript() {
  return rc::gen::mapcat(rc::gen::inRange(1, 7), [](int states) {
    return rc::gen::map(
        rc::gen::tuple(rc::gen::element(RecencyScope::Global, RecencyScope::State),
                       rc::gen::weightedOneOf<double>({{3, rc::gen::element(0.0, 0.8, 1.0, 0.5)},
                                                       {2, prop::genReal(0.0, 1.0)}}),
                       rc::gen::container<std::vector<Op>>(genOp(states))),
        [states](const std::tuple<RecencyScope, double, std::vector<Op>>& t) {
          return Script{states, std::get<0>(t), std::get<1>(t), std::get<2>(t)};
        });
  });
}

bool inScope(RecencyScope scope, int chosenState, int s) {
  return scope == RecencyScope::Global || s == chosenState;
}

}  // namespace

RC_GTEST_PROP(Recency, AfterEveryStepTheChosenPairIsZeroAndEveryOtherPairInScopeGrewByExactlyOne, ()) {
  const Script sc = *genScript();
  RecencyTable table(sc.states, sc.scope, sc.decay);
  for (const auto& op : sc.ops) {
    if (op.kind == Op::EndEpoch) table.endEpoch();
    if (op.kind != Op::Choose) continue;
    const RecencyTable before = table;
    table.choose(op.s, op.a);
    RC_ASSERT(table.value(op.s, op.a) == 0.0);
    RC_ASSERT(table.count(op.s, op.a) == 0);
    for (int s = 0; s < sc.states; ++s)
      for (int a = 0; a < kActions; ++a) {
        if (s == op.s && a == op.a) continue;
        const std::int64_t grown = inScope(sc.scope, op.s, s) ? 1 : 0;
        RC_ASSERT(table.count(s, a) == before.count(s, a) + grown);
        RC_ASSERT(table.decayed(s, a) == before.decayed(s, a));
      }
  }
}

RC_GTEST_PROP(Recency, TheEndOfAnEpochMultipliesEveryRByTheDecay, ()) {
  const Script sc = *genScript();
  RecencyTable table(sc.states, sc.scope, sc.decay);
  for (const auto& op : sc.ops) {
    if (op.kind == Op::Choose) table.choose(op.s, op.a);
    if (op.kind != Op::EndEpoch) continue;
    const RecencyTable before = table;
    table.endEpoch();
    for (int s = 0; s < sc.states; ++s)
      for (int a = 0; a < kActions; ++a) {
        RC_ASSERT(table.value(s, a) == sc.decay * before.value(s, a));
        RC_ASSERT(table.count(s, a) == 0);
      }
  }
}

RC_GTEST_PROP(Recency, TheFastRecencyEqualsTheTableExactlyOnAnyActionSequence, ()) {
  // Rows are read only where the script says so, so that the fast table's lazy replay of
  // missed epoch ends is exercised over runs of several epochs; every row is compared at the end.
  const Script sc = *genScript();
  Recency fast(sc.states, sc.scope, sc.decay);
  RecencyTable table(sc.states, sc.scope, sc.decay);
  int epochs = 0;
  for (const auto& op : sc.ops) {
    switch (op.kind) {
      case Op::Choose:
        fast.choose(op.s, op.a);
        table.choose(op.s, op.a);
        break;
      case Op::EndEpoch:
        fast.endEpoch();
        table.endEpoch();
        ++epochs;
        break;
      case Op::Read: {
        const auto row = fast.row(op.s);
        for (int a = 0; a < kActions; ++a) RC_ASSERT(row[static_cast<std::size_t>(a)] == table.value(op.s, a));
        break;
      }
    }
  }
  for (int s = 0; s < sc.states; ++s)
    for (int a = 0; a < kActions; ++a) RC_ASSERT(fast.value(s, a) == table.value(s, a));
  RC_CLASSIFY(epochs >= 2, "several epochs");
  RC_TAG(std::string(toString(sc.scope)));
}

}  // namespace twofacets
