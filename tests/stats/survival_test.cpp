// src/stats/kaplan_meier.hpp and log_rank.hpp on the textbook's remission data and on samples
// worked by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <boost/math/distributions/normal.hpp>

#include "core/rng.hpp"
#include "stats/descriptive.hpp"
#include "stats/kaplan_meier.hpp"
#include "stats/log_rank.hpp"
#include "stats/mann_whitney.hpp"
#include "stats/z_test.hpp"

namespace twofacets::stats {
namespace {

// Remission times in weeks of the leukaemia trial of Freireich et al. (1963), as given by Gehan
// (1965) and used throughout Klein & Moeschberger (2003, Survival Analysis, 2nd ed., section 1.2
// and Table 4.1A) and Kleinbaum & Klein (2012, Survival Analysis: A Self-Learning Text, 3rd ed.,
// chapter 2). false: censored ("6+").
std::vector<SurvivalObservation> sixMp() {
  return {{6, true},   {6, true},   {6, true},   {6, false},  {7, true},   {9, false},  {10, true},
          {10, false}, {11, false}, {13, true},  {16, true},  {17, false}, {19, false}, {20, false},
          {22, true},  {23, true},  {25, false}, {32, false}, {32, false}, {34, false}, {35, false}};
}
std::vector<SurvivalObservation> placebo() {
  std::vector<SurvivalObservation> out;
  for (double t : {1, 1, 2, 2, 3, 4, 4, 5, 5, 8, 8, 8, 8, 11, 11, 12, 12, 15, 17, 22, 23}) out.push_back({t, true});
  return out;
}

TEST(KaplanMeier, TheSixMpGroupAsInKleinAndMoeschbergerTable4_1A) {
  // Table 4.1A: time, number at risk, deaths, S(t) and Greenwood's standard error (3 decimals).
  const auto km = kaplanMeier(sixMp());
  const std::vector<double> time{6, 7, 10, 13, 16, 22, 23}, atRisk{21, 17, 15, 12, 11, 7, 6},
      deaths{3, 1, 1, 1, 1, 1, 1}, survival{0.857, 0.807, 0.753, 0.690, 0.627, 0.538, 0.448},
      se{0.076, 0.087, 0.096, 0.107, 0.114, 0.128, 0.135};
  ASSERT_EQ(km.time, time);
  EXPECT_EQ(km.atRisk, atRisk);
  EXPECT_EQ(km.events, deaths);
  EXPECT_EQ(km.eventCount, 9u);
  EXPECT_EQ(km.subjects, 21u);
  for (std::size_t j = 0; j < time.size(); ++j) {
    EXPECT_NEAR(km.survival[j], survival[j], 5e-4) << time[j];
    EXPECT_NEAR(std::sqrt(km.variance[j]), se[j], 5e-4) << time[j];
  }
  EXPECT_DOUBLE_EQ(km.survival[0], 18.0 / 21.0);  // 1 - 3/21 exactly
  EXPECT_DOUBLE_EQ(km.survivalAt(5.9), 1.0);
  EXPECT_DOUBLE_EQ(km.survivalAt(6.0), km.survival[0]);
  EXPECT_DOUBLE_EQ(km.survivalAt(12.0), km.survival[2]);
  EXPECT_EQ(kaplanMeierMedian(km), 23.0);  // the 6-MP group's median remission, 23 weeks
  EXPECT_EQ(kaplanMeierMedian(kaplanMeier(placebo())), 8.0);
}

TEST(KaplanMeier, TheMedianIsUndefinedAboveOneHalf) {
  const std::vector<SurvivalObservation> s{{1, true}, {5, false}, {5, false}, {5, false}};
  EXPECT_TRUE(std::isnan(kaplanMeierMedian(kaplanMeier(s))));
}

TEST(RestrictedMean, WorkedByHand) {
  // Times 2, 3+ and 5, tau = 6. S = 1 on [0, 2), 2/3 on [2, 5) (3 at risk, one event at 2; the
  // censoring at 3 leaves one at risk at 5), 0 from 5. mu = 2 + 3 x 2/3 = 4.
  // Variance: A(2) = integral_2^6 S = 2, term A^2 d / (Y (Y - d)) = 4 / (3 x 2) = 2/3; at 5 the
  // curve ends (Y = d) and A(5) = 0: Var = 2/3.
  const std::vector<SurvivalObservation> s{{2, true}, {3, false}, {5, true}};
  const auto r = restrictedMean(kaplanMeier(s), 6.0);
  EXPECT_DOUBLE_EQ(r.value, 4.0);
  EXPECT_NEAR(r.variance, 2.0 / 3.0, 1e-15);
  EXPECT_EQ(r.horizon, 6.0);
  // A horizon before the first event: the whole area, tau.
  EXPECT_DOUBLE_EQ(restrictedMean(kaplanMeier(s), 1.5).value, 1.5);
  EXPECT_DOUBLE_EQ(restrictedMean(kaplanMeier(s), 1.5).variance, 0.0);
}

TEST(RestrictedMean, TheSixMpGroupUpTo23Weeks) {
  // The area under Table 4.1A's curve up to 23 weeks, by hand: 6 x 1 + 1 x 18/21 + 3 S(7)
  // + 3 S(10) + 3 S(13) + 6 S(16) + 1 S(22), with the exact products S(7) = 18/21 x 16/17, ...
  const double s6 = 18.0 / 21, s7 = s6 * 16 / 17, s10 = s7 * 14 / 15, s13 = s10 * 11 / 12, s16 = s13 * 10 / 11,
               s22 = s16 * 6 / 7;
  const double byHand = 6 + s6 + 3 * s7 + 3 * s10 + 3 * s13 + 6 * s16 + s22;
  const auto r = restrictedMean(kaplanMeier(sixMp()), 23.0);
  EXPECT_NEAR(r.value, byHand, 1e-12);
  EXPECT_NEAR(r.value, 17.909, 5e-4);
  // The placebo group is uncensored, so its RMST(23) is the mean of min(t, 23): 182 / 21.
  const auto p = restrictedMean(kaplanMeier(placebo()), 23.0);
  EXPECT_NEAR(p.value, 182.0 / 21.0, 1e-12);
}

TEST(RestrictedMean, CensoredOnlyAtTheHorizonIsThePlainMean) {
  // Adaptation epochs as the claims see them: 201 = never adapted by epoch 200 (censored at 201).
  Rng rng = makeStream(7, "stats", "rmst", 0);
  std::vector<double> values;
  for (int i = 0; i < 300; ++i) values.push_back(i % 4 == 0 ? 201.0 : 81.0 + static_cast<double>(uniformBelow(rng, 120)));
  const auto obs = censoredAtHorizon(values, 201.0);
  EXPECT_EQ(obs[0].time, 201.0);
  EXPECT_FALSE(obs[0].event);
  EXPECT_TRUE(obs[1].event);
  const auto r = restrictedMean(kaplanMeier(obs), 201.0);
  EXPECT_NEAR(r.value, mean(values), 1e-9);
  const double n = static_cast<double>(values.size());
  EXPECT_NEAR(r.variance, sampleVariance(values) * (n - 1) / (n * n), 1e-9);
}

TEST(RestrictedMean, NoEventHasNoVariance) {
  const auto obs = censoredAtHorizon(std::vector<double>{201, 201, 201}, 201.0);
  const auto km = kaplanMeier(obs);
  EXPECT_EQ(km.eventCount, 0u);
  const auto r = restrictedMean(km, 201.0);
  EXPECT_EQ(r.value, 201.0);
  EXPECT_EQ(r.variance, 0.0);
}

TEST(LogRank, TheRemissionDataAsInKleinbaumAndKleinChapter2) {
  // Kleinbaum & Klein: log-rank chi-square 16.793 (O - E = 9 - 19.25 for 6-MP, variance 6.257),
  // Wilcoxon (Gehan-Breslow) chi-square 13.458. 6-MP's remissions last longer: "greater".
  const auto treated = sixMp(), control = placebo();
  const auto lr = logRankTest(treated, control, Direction::greater, SurvivalWeight::logRank);
  EXPECT_EQ(lr.observed, 9.0);
  EXPECT_NEAR(lr.expected, 19.25, 5e-3);
  EXPECT_NEAR(lr.variance, 6.257, 5e-4);
  EXPECT_NEAR(lr.z * lr.z, 16.793, 5e-4);
  EXPECT_GT(lr.z, 0.0);
  EXPECT_NEAR(lr.p, boost::math::cdf(boost::math::complement(boost::math::normal(), std::sqrt(16.792940989216532))), 1e-9);
  const auto ge = logRankTest(treated, control, Direction::greater, SurvivalWeight::gehan);
  EXPECT_NEAR(ge.z * ge.z, 13.458, 5e-4);
  EXPECT_EQ(ge.score, 271.0);  // Gehan's W, which Mantel (1967) showed equals the Breslow-weighted score
  // The other direction reverses the sign and the tail.
  const auto less = logRankTest(treated, control, Direction::less, SurvivalWeight::logRank);
  EXPECT_DOUBLE_EQ(less.z, -lr.z);
  EXPECT_NEAR(less.p, 1.0 - lr.p, 1e-12);
}

TEST(LogRank, GehansScoreIsMannWhitneyWithCensoringTiedAtTheTop) {
  // With every censoring at one horizon above every event, Gehan's W = 2 (U - nx ny / 2).
  Rng rng = makeStream(11, "stats", "gehan", 0);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<double> x, y;
    for (int i = 0; i < 15 + trial; ++i) x.push_back(81.0 + static_cast<double>(uniformBelow(rng, 30)));
    for (int i = 0; i < 12 + trial; ++i) y.push_back(85.0 + static_cast<double>(uniformBelow(rng, 30)));
    const double tau = 105.0;
    std::vector<double> xc, yc;
    for (double v : x) xc.push_back(std::min(v, tau));
    for (double v : y) yc.push_back(std::min(v, tau));
    const auto g = logRankTest(censoredAtHorizon(x, tau), censoredAtHorizon(y, tau), Direction::greater,
                               SurvivalWeight::gehan);
    const auto mw = mannWhitneyTest(xc, yc, Direction::greater);
    EXPECT_NEAR(g.score, 2.0 * (mw.u - static_cast<double>(x.size() * y.size()) / 2.0), 1e-9) << trial;
  }
}

TEST(LogRank, NoEventIsNoEvidence) {
  const auto x = censoredAtHorizon(std::vector<double>{201, 201}, 201), y = censoredAtHorizon(std::vector<double>{201}, 201);
  const auto r = logRankTest(x, y, Direction::less, SurvivalWeight::logRank);
  EXPECT_EQ(r.p, 1.0);
  EXPECT_EQ(r.z, 0.0);
  EXPECT_EQ(r.variance, 0.0);
}

TEST(RmstTests, DifferenceAndBoundAgree) {
  RestrictedMean a{201, 150, 4}, b{201, 160, 5};  // se of the difference 3
  const auto r = rmstDifferenceTest(a, b, -5.0, Direction::less);  // H1: a - b < -5
  EXPECT_DOUBLE_EQ(r.estimate, -10.0);
  EXPECT_DOUBLE_EQ(r.se, 3.0);
  EXPECT_DOUBLE_EQ(r.z, -5.0 / 3.0);
  EXPECT_NEAR(r.p, boost::math::cdf(boost::math::normal(), -5.0 / 3.0), 1e-15);
  // The upper bound at level p lies exactly at the null value.
  EXPECT_NEAR(zConfidenceBound(r, r.p, Direction::less), -5.0, 1e-9);
  EXPECT_LT(zConfidenceBound(r, 0.1, Direction::less), -5.0);   // p = 0.048 < 0.1: rejects, bound beyond
  EXPECT_GT(zConfidenceBound(r, 0.01, Direction::less), -5.0);  // p > 0.01: does not
  const auto one = rmstTest(a, 140.0, Direction::greater);
  EXPECT_DOUBLE_EQ(one.z, 5.0);
  EXPECT_THROW(rmstDifferenceTest(a, RestrictedMean{200, 1, 1}, 0.0, Direction::less), std::invalid_argument);
}

}  // namespace
}  // namespace twofacets::stats
