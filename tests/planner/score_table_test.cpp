#include "planner/score_table.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace saycan::planner {
namespace {

const std::vector<std::string> kSkills = {"find an apple", "pick up the apple", "go to the user", "done"};

TEST(ScoreTable, CombinesByModeAndRanksFromOne) {
  const std::vector<double> lm = {0.1, 0.6, 0.2, 0.1}, v = {0.9, 0.1, 0.8, 1.0};
  const auto rows = score_table(kSkills, lm, v, Mode::saycan);
  ASSERT_EQ(rows.size(), kSkills.size());
  EXPECT_EQ(rows[0].skill, "find an apple");
  EXPECT_DOUBLE_EQ(rows[1].combined, 0.06);
  EXPECT_EQ(rows[2].rank, 1);  // 0.16
  EXPECT_EQ(rows[3].rank, 2);  // 0.10
  EXPECT_EQ(rows[0].rank, 3);  // 0.09
  EXPECT_EQ(rows[1].rank, 4);  // 0.06
  EXPECT_EQ(by_rank(rows).front()->skill, "go to the user");

  EXPECT_EQ(by_rank(score_table(kSkills, lm, v, Mode::no_affordance)).front()->skill, "pick up the apple");
  EXPECT_EQ(by_rank(score_table(kSkills, lm, v, Mode::affordance_only)).front()->skill, "done");
  EXPECT_DOUBLE_EQ(score_table(kSkills, lm, v, Mode::affordance_only)[1].combined, 0.1);
}

TEST(ScoreTable, TiesRankInRegistryOrder) {
  const std::vector<double> lm = {0.25, 0.25, 0.25, 0.25}, v = {0.5, 1.0, 1.0, 1.0};
  const auto rows = score_table(kSkills, lm, v, Mode::saycan);
  EXPECT_EQ(rows[1].rank, 1);
  EXPECT_EQ(rows[2].rank, 2);
  EXPECT_EQ(rows[3].rank, 3);
  EXPECT_EQ(rows[0].rank, 4);
  // Reordering the registry reorders the winners among equals, nothing else.
  const std::vector<std::string> reversed(kSkills.rbegin(), kSkills.rend());
  const std::vector<double> v_reversed(v.rbegin(), v.rend());
  EXPECT_EQ(by_rank(score_table(reversed, lm, v_reversed, Mode::saycan)).front()->skill, "done");
  const std::vector<double> all_equal(4, 0.0);
  EXPECT_EQ(by_rank(score_table(kSkills, all_equal, all_equal, Mode::saycan)).front()->skill, "find an apple");
}

TEST(ScoreTable, ExcludedRowsScoreZeroButKeepTheirNumbers) {
  const std::vector<double> lm = {0.1, 0.7, 0.1, 0.1}, v = {0.9, 0.9, 0.9, 0.9};
  const auto rows = score_table(kSkills, lm, v, Mode::saycan, {false, true, false, false});
  EXPECT_TRUE(rows[1].excluded);
  EXPECT_EQ(rows[1].combined, 0.0);
  EXPECT_EQ(rows[1].lm, 0.7);
  EXPECT_EQ(rows[1].rank, 4);
  EXPECT_EQ(rows[0].rank, 1);
}

TEST(ScoreTable, ObservedFailuresLowerVAndAreMarked) {
  const std::vector<double> lm = {0.1, 0.6, 0.2, 0.1}, v = {0.9, 0.9, 0.8, 1.0};
  const auto rows = score_table(kSkills, lm, v, Mode::saycan, {}, {0, 1, 0, 0});
  EXPECT_DOUBLE_EQ(rows[1].affordance, 0.45);
  EXPECT_DOUBLE_EQ(rows[1].combined, 0.6 * 0.45);
  EXPECT_EQ(rows[1].failures, 1);
  EXPECT_EQ(rows[1].rank, 1);  // 0.27 still beats 0.16
  EXPECT_EQ(failure_note(rows[1]), "failed here once: V halved");
  EXPECT_EQ(failure_note(rows[0]), "");
  EXPECT_DOUBLE_EQ(rows[0].affordance, 0.9);

  const auto twice = score_table(kSkills, lm, v, Mode::saycan, {}, {0, 2, 0, 0});
  EXPECT_EQ(twice[1].affordance, 0.0);
  EXPECT_EQ(twice[1].combined, 0.0);
  EXPECT_EQ(twice[1].lm, 0.6);
  EXPECT_EQ(twice[1].rank, 4);
  EXPECT_EQ(twice[2].rank, 1);
  EXPECT_EQ(failure_note(twice[1]), "failed here twice: ruled out");
  // The value function alone sees the lowered V too.
  EXPECT_EQ(by_rank(score_table(kSkills, lm, v, Mode::affordance_only, {}, {0, 0, 0, 1})).front()->skill,
            "find an apple");
}

TEST(ScoreTable, ARefusalRulesTheSkillOutAfterOneFailure) {
  const std::vector<double> lm = {0.1, 0.6, 0.2, 0.1}, v = {0.9, 0.9, 0.8, 1.0};
  const auto rows = score_table(kSkills, lm, v, Mode::saycan, {}, {0, 1, 0, 0}, {false, true, false, false});
  EXPECT_TRUE(rows[1].refused);
  EXPECT_EQ(rows[1].affordance, 0.0);
  EXPECT_EQ(rows[1].combined, 0.0);
  EXPECT_EQ(rows[1].lm, 0.6);
  EXPECT_EQ(rows[2].rank, 1);
  EXPECT_EQ(failure_note(rows[1]), "refused here: ruled out");
  EXPECT_THROW(score_table(kSkills, lm, v, Mode::saycan, {}, {0, 1, 0, 0}, {true}), std::invalid_argument);
}

TEST(ScoreTable, RefusesMismatchedOrNonFiniteScores) {
  const std::vector<double> three = {0.1, 0.2, 0.3}, four = {0.1, 0.2, 0.3, 0.4};
  EXPECT_THROW(score_table(kSkills, three, four, Mode::saycan), std::invalid_argument);
  EXPECT_THROW(score_table(kSkills, four, four, Mode::saycan, {true}), std::invalid_argument);
  EXPECT_THROW(score_table(kSkills, four, four, Mode::saycan, {}, {1, 0}), std::invalid_argument);
  EXPECT_THROW(score_table(kSkills, four, four, Mode::saycan, {}, {0, -1, 0, 0}), std::invalid_argument);
  const std::vector<double> nan = {0.1, std::nan(""), 0.3, 0.4};
  EXPECT_THROW(score_table(kSkills, nan, four, Mode::saycan), std::invalid_argument);
}

}  // namespace
}  // namespace saycan::planner
