// The shipped instruction benchmarks: every instruction reads, its initial state sets up the
// kitchen, and the oracle finds a plan for it within the planner's step limit; the families
// have the sizes the benchmark promises.
#include "planner/benchmark_file.hpp"
#include "planner/oracle.hpp"
#include "planner/planner.hpp"
#include "skills/builtin_skills.hpp"
#include "support/shipped_kitchen.hpp"

#include <gtest/gtest.h>

#include <map>

using namespace saycan;
using saycan::test::shipped_robot;
using saycan::test::shipped_scene;

namespace {

const std::size_t kStepLimit = static_cast<std::size_t>(planner::PlannerOptions{}.step_limit);  // "done" included

class BenchInstructions : public ::testing::TestWithParam<const char*> {
 protected:
  static void SetUpTestSuite() {
    registry_ = new skills::SkillRegistry();
    skills::register_builtin_skills(*registry_, shipped_scene());
  }
  static void TearDownTestSuite() { delete registry_; }

  static std::vector<planner::BenchmarkInstruction> read() {
    return planner::read_benchmark(std::string(SAYCAN_BENCH_DIR "/") + GetParam(), shipped_scene());
  }

  static skills::SkillRegistry* registry_;
};

skills::SkillRegistry* BenchInstructions::registry_ = nullptr;

TEST_P(BenchInstructions, EachSetsUpTheKitchenAndHasAPlanWithinTheStepLimit) {
  const planner::Oracle oracle(*registry_);
  std::set<std::string> tasks;  // an instruction may repeat in another state
  for (const auto& b : read()) {
    SCOPED_TRACE(b.where + " " + b.id + ": " + b.instruction);
    sim::Kitchen kitchen(shipped_robot(), shipped_scene(), 7);
    ASSERT_NO_THROW(planner::set_up(kitchen, b));
    const auto start = kitchen.symbolic();
    EXPECT_EQ(start, planner::initial_state(b, planner::scene_state(shipped_scene())));
    EXPECT_TRUE(tasks.insert(b.instruction + " " + start.to_json().dump()).second) << "repeated instruction";
    EXPECT_FALSE(b.success.holds(start)) << "done before it starts";

    const auto answer = oracle.solve(start, b.success);
    ASSERT_TRUE(answer) << "no plan";
    EXPECT_LE(answer->plan.size(), kStepLimit) << answer->plan.size() << " steps";
    sim::SymbolicState s = start;
    for (const auto& step : answer->plan) ASSERT_TRUE(registry_->at(step).apply_ideal(s)) << step;
    EXPECT_TRUE(b.success.holds(s));
  }
}

INSTANTIATE_TEST_SUITE_P(Files, BenchInstructions, ::testing::Values("instructions.jsonl", "paraphrases.jsonl"),
                         [](const auto& info) { return std::string(info.param).substr(0, std::string(info.param).find('.')); });

std::map<std::string, int> families(const char* file) {
  std::map<std::string, int> n;
  for (const auto& b : planner::read_benchmark(std::string(SAYCAN_BENCH_DIR "/") + file, shipped_scene())) ++n[b.family];
  return n;
}

TEST(BenchFamilies, EveryFamilyHasFifteenInstructionsOrMore) {
  const auto n = families("instructions.jsonl");
  int total = 0;
  for (const char* f : {"nl_single", "nl_nouns", "nl_verbs", "structured", "embodiment", "crowd", "long_horizon", "drawer"}) {
    EXPECT_GE(n.count(f) ? n.at(f) : 0, 15) << f;
  }
  for (const auto& [family, count] : n) total += count;
  EXPECT_EQ(n.size(), 8u) << "a family outside ARCHITECTURE.md's eight";
  EXPECT_GE(total, 120);
}

TEST(BenchFamilies, FiftyParaphrasesOrMore) {
  const auto n = families("paraphrases.jsonl");
  EXPECT_EQ(n.size(), 1u);
  EXPECT_GE(n.count("paraphrase") ? n.at("paraphrase") : 0, 50);
}

TEST(BenchFamilies, NoParaphraseRepeatsABenchmarkInstruction) {
  std::set<std::string> bench;
  for (const auto& b : planner::read_benchmark(SAYCAN_BENCH_DIR "/instructions.jsonl", shipped_scene())) bench.insert(b.instruction);
  for (const auto& p : planner::read_benchmark(SAYCAN_BENCH_DIR "/paraphrases.jsonl", shipped_scene())) {
    EXPECT_EQ(bench.count(p.instruction), 0u) << p.where << ": " << p.instruction;
  }
}

}  // namespace
