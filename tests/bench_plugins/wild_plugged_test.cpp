// bench/wild_plugged.jsonl, the requests for skills plugged in after training: read with the
// bench plugin directory loaded, each sets the kitchen up, is not done before it starts and
// has a plan within the planner's step limit whose ideal effects, and the skills they did,
// satisfy it; both classes are large enough and ask for every plugged-in skill.
#include "planner/benchmark_error.hpp"
#include "planner/benchmark_file.hpp"
#include "planner/oracle.hpp"
#include "skills/builtin_skills.hpp"
#include "skills/plugin_loader.hpp"
#include "skills/skill_phrasings.hpp"
#include "support/shipped_kitchen.hpp"

#include <gtest/gtest.h>

#include <cctype>
#include <map>
#include <set>

using namespace saycan;
using saycan::test::shipped_robot;
using saycan::test::shipped_scene;

namespace {

constexpr std::size_t kStepLimit = 12;  // the planner's, "done" included
const std::string kFile = SAYCAN_BENCH_DIR "/wild_plugged.jsonl";
const std::set<std::string> kPlugged = {"wipe the table",         "empty the trash can", "wave to the user",
                                        "shake the water bottle", "weigh the orange",    "sweep the floor"};

class WildPlugged : public ::testing::Test {
 protected:
  void SetUp() override {
    skills::register_builtin_skills(registry_, shipped_scene());
    skills::load_plugin_directory(SAYCAN_BENCH_PLUGIN_DIR, registry_, shipped_scene());
  }
  skills::SkillRegistry registry_;
};

TEST_F(WildPlugged, EachSetsUpTheKitchenAndHasAPlanThatDoesWhatItAsks) {
  const auto instructions = planner::read_benchmark(kFile, shipped_scene());
  ASSERT_NO_THROW(planner::check_skills(instructions, registry_));
  const planner::Oracle oracle(registry_);
  for (const auto& b : instructions) {
    SCOPED_TRACE(b.where + " " + b.id + ": " + b.instruction);
    EXPECT_EQ(b.id.rfind("wild-plugged-", 0), 0u);
    sim::Kitchen kitchen(shipped_robot(), shipped_scene(), 7);
    ASSERT_NO_THROW(planner::set_up(kitchen, b));
    const auto start = kitchen.symbolic();
    EXPECT_FALSE(b.success.holds(start)) << "done before it starts";

    const auto answer = oracle.solve(start, b.success);
    ASSERT_TRUE(answer) << "no plan";
    EXPECT_LE(answer->plan.size(), kStepLimit) << answer->plan.size() << " steps";
    sim::SymbolicState s = start;
    std::set<std::string> did;
    for (const auto& step : answer->plan) {
      ASSERT_TRUE(registry_.at(step).apply_ideal(s)) << step;
      did.insert(step);
    }
    EXPECT_TRUE(b.success.holds(s, did));
    // Every request is for a plugged-in skill, and its plan uses it.
    ASSERT_EQ(b.success.skills().size(), 1u);
    EXPECT_EQ(kPlugged.count(*b.success.skills().begin()), 1u);
  }
}

TEST_F(WildPlugged, BothClassesHoldTwelveOrMoreAndAskForEverySkill) {
  std::map<std::string, std::set<std::string>> skills_by_class;
  std::map<std::string, int> n;
  for (const auto& b : planner::read_benchmark(kFile, shipped_scene())) {
    ++n[b.instruction_class];
    skills_by_class[b.instruction_class].insert(b.success.skills().begin(), b.success.skills().end());
  }
  EXPECT_EQ(n.size(), 2u);
  EXPECT_GE(n["plugged_direct"], 12);
  EXPECT_GE(n["plugged_paraphrased"], 12);
  EXPECT_EQ(skills_by_class["plugged_direct"], kPlugged);
  EXPECT_EQ(skills_by_class["plugged_paraphrased"], kPlugged);
}

// Case, punctuation and spacing dropped.
std::string normalised(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (std::isalnum(static_cast<unsigned char>(c))) {
      out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    } else if (c == ' ' && !out.empty() && out.back() != ' ') {
      out += ' ';
    }
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

TEST_F(WildPlugged, NoRequestOfTheTestSetIsAPhrasingOrInTheDevelopmentSet) {
  std::set<std::string> test_set;
  for (const auto& b : planner::read_benchmark(kFile, shipped_scene())) test_set.insert(normalised(b.instruction));
  std::size_t phrasings = 0;
  for (const auto& file : skills::plugin_files(SAYCAN_BENCH_PLUGIN_DIR, ".phrasings")) {
    for (const auto& p : skills::load_phrasings(file, registry_)) {
      for (const auto& request : p.requests) {
        ++phrasings;
        EXPECT_EQ(test_set.count(normalised(request)), 0u) << file << ": " << request;
      }
    }
  }
  EXPECT_GE(phrasings, 30u);
  for (const auto& b : planner::read_benchmark(SAYCAN_BENCH_DIR "/plugged_dev.jsonl", shipped_scene())) {
    if (b.success.skills().size() == 1 && *b.success.skills().begin() == b.instruction)
      continue;  // the skill's own text
    EXPECT_EQ(test_set.count(normalised(b.instruction)), 0u) << b.id;
  }
}

TEST(WildPluggedWithoutPlugins, IsRefusedNamingTheSkillAndTheOption) {
  skills::SkillRegistry builtin;
  skills::register_builtin_skills(builtin, shipped_scene());
  try {
    planner::check_skills(planner::read_benchmark(kFile, shipped_scene()), builtin);
    FAIL() << "no error";
  } catch (const planner::BenchmarkError& e) {
    EXPECT_NE(std::string(e.what()).find("wild_plugged.jsonl:1: success: did: no skill 'wipe the table'"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("--plugins DIR"), std::string::npos) << e.what();
  }
}

}  // namespace
