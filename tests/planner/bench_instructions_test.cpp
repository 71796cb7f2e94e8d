// The shipped instruction benchmarks: every instruction reads, its initial state sets up the
// kitchen, and the oracle finds a plan for it within the step limit it is run with; the families
// and classes have the sizes the benchmark promises.
#include "planner/benchmark_file.hpp"
#include "planner/oracle.hpp"
#include "planner/planner.hpp"
#include "skills/builtin_skills.hpp"
#include "support/shipped_kitchen.hpp"

#include <gtest/gtest.h>

#include <cctype>
#include <map>
#include <set>

using namespace saycan;
using saycan::test::shipped_robot;
using saycan::test::shipped_scene;

namespace {

struct BenchFile {
  const char* name;
  std::size_t step_limit;  // "done" included
};

// instructions.jsonl and paraphrases.jsonl keep within 12 steps, the planner's limit when they were
// written; wild.jsonl asks for three objects at once, 13 steps at least, within today's default.
const std::size_t kDefaultLimit = static_cast<std::size_t>(planner::PlannerOptions{}.step_limit);
const BenchFile kFiles[] = {{"instructions.jsonl", 12}, {"paraphrases.jsonl", 12}, {"wild.jsonl", kDefaultLimit}};

class BenchInstructions : public ::testing::TestWithParam<BenchFile> {
 protected:
  static void SetUpTestSuite() {
    registry_ = new skills::SkillRegistry();
    skills::register_builtin_skills(*registry_, shipped_scene());
  }
  static void TearDownTestSuite() { delete registry_; }

  static std::vector<planner::BenchmarkInstruction> read() {
    return planner::read_benchmark(std::string(SAYCAN_BENCH_DIR "/") + GetParam().name, shipped_scene());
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
    EXPECT_LE(answer->plan.size(), GetParam().step_limit) << answer->plan.size() << " steps";
    sim::SymbolicState s = start;
    for (const auto& step : answer->plan) ASSERT_TRUE(registry_->at(step).apply_ideal(s)) << step;
    EXPECT_TRUE(b.success.holds(s));
  }
}

INSTANTIATE_TEST_SUITE_P(Files, BenchInstructions, ::testing::ValuesIn(kFiles), [](const auto& info) {
  return std::string(info.param.name).substr(0, std::string(info.param.name).find('.'));
});

std::map<std::string, int> families(const char* file) {
  std::map<std::string, int> n;
  for (const auto& b : planner::read_benchmark(std::string(SAYCAN_BENCH_DIR "/") + file, shipped_scene()))
    ++n[b.family];
  return n;
}

TEST(BenchFamilies, EveryFamilyHasFifteenInstructionsOrMore) {
  const auto n = families("instructions.jsonl");
  int total = 0;
  for (const char* f :
       {"nl_single", "nl_nouns", "nl_verbs", "structured", "embodiment", "crowd", "long_horizon", "drawer"}) {
    EXPECT_GE(n.count(f) ? n.at(f) : 0, 15) << f;
  }
  for (const auto& [family, count] : n) total += count;
  EXPECT_EQ(n.size(), 8u) << "a family outside docs/architecture.md's eight";
  EXPECT_GE(total, 120);
}

TEST(BenchFamilies, FiftyParaphrasesOrMore) {
  const auto n = families("paraphrases.jsonl");
  EXPECT_EQ(n.size(), 1u);
  EXPECT_GE(n.count("paraphrase") ? n.at("paraphrase") : 0, 50);
}

TEST(BenchFamilies, NoParaphraseRepeatsABenchmarkInstruction) {
  std::set<std::string> bench;
  for (const auto& b : planner::read_benchmark(SAYCAN_BENCH_DIR "/instructions.jsonl", shipped_scene()))
    bench.insert(b.instruction);
  for (const auto& p : planner::read_benchmark(SAYCAN_BENCH_DIR "/paraphrases.jsonl", shipped_scene())) {
    EXPECT_EQ(bench.count(p.instruction), 0u) << p.where << ": " << p.instruction;
  }
}

// Lower case, every run of characters that are neither letters nor digits one space: "Bring me
// the pepsi!" and "bring me the Pepsi" are one instruction.
std::string folded(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (std::isalnum(static_cast<unsigned char>(c))) {
      out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    } else if (!out.empty() && out.back() != ' ') {
      out += ' ';
    }
  }
  if (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

TEST(BenchClasses, WildHasThirteenOfEachClassOrMore) {
  const std::set<std::string> classes = {"start_location", "other_names", "misspelling", "verbs",   "common_sense",
                                         "negation",       "source",      "quantities",  "framing", "ending"};
  const std::set<std::string> families = {"nl_single",  "nl_nouns", "nl_verbs",     "structured",
                                          "embodiment", "crowd",    "long_horizon", "drawer"};
  std::map<std::string, int> n;
  int total = 0;
  for (const auto& b : planner::read_benchmark(SAYCAN_BENCH_DIR "/wild.jsonl", shipped_scene())) {
    EXPECT_EQ(classes.count(b.instruction_class), 1u) << b.where << ": class '" << b.instruction_class << "'";
    EXPECT_EQ(families.count(b.family), 1u) << b.where << ": family '" << b.family << "'";
    EXPECT_EQ(b.id.rfind("wild-" + b.instruction_class + "-", 0), 0u) << b.where << ": id " << b.id;
    ++n[b.instruction_class];
    ++total;
  }
  for (const auto& c : classes) EXPECT_GE(n[c], 13) << c;
  EXPECT_GE(total, 130);
}

TEST(BenchClasses, NoWildInstructionRepeatsAnotherBenchmarks) {
  std::set<std::string> others;
  for (const char* file : {SAYCAN_BENCH_DIR "/instructions.jsonl", SAYCAN_BENCH_DIR "/paraphrases.jsonl"}) {
    for (const auto& b : planner::read_benchmark(file, shipped_scene())) others.insert(folded(b.instruction));
  }
  for (const auto& w : planner::read_benchmark(SAYCAN_BENCH_DIR "/wild.jsonl", shipped_scene())) {
    EXPECT_EQ(others.count(folded(w.instruction)), 0u) << w.where << ": " << w.id;
  }
}

}  // namespace
