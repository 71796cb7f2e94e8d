// Benchmark files: read strictly with errors that name the line and the field, and initial
// states that set a kitchen up exactly as they say.
#include "planner/benchmark_file.hpp"
#include "planner/benchmark_error.hpp"
#include "skills/builtin_skills.hpp"
#include "support/shipped_kitchen.hpp"
#include "support/temp_dir.hpp"

#include <gtest/gtest.h>

using namespace saycan;
using saycan::test::shipped_robot;
using saycan::test::shipped_scene;

namespace {

const std::string kGood =
    R"({"id": "a", "family": "nl_nouns", "instruction": "bring me a fruit", "success": {"some": {"category": "fruit", "at": "user"}}})"
    "\n\n"
    R"({"id": "b", "family": "embodiment", "class": "start_location", "instruction": "put it down", "initial": {"robot_at": "table", "holding": "apple", "objects": {"lime": "far counter", "coke can": "trash can"}, "drawer": "open"}, "success": {"at": ["apple", "table"]}})"
    "\n";

class BenchmarkFileTest : public ::testing::Test {
 protected:
  std::vector<planner::BenchmarkInstruction> read(const std::string& content) {
    return planner::read_benchmark(dir_.write("bench.jsonl", content), shipped_scene());
  }
  std::string error_of(const std::string& content) {
    try {
      read(content);
    } catch (const planner::BenchmarkError& e) {
      const std::string what = e.what();
      const std::string prefix = (dir_ / "bench.jsonl").string();
      return what.rfind(prefix, 0) == 0 ? "bench.jsonl" + what.substr(prefix.size()) : what;
    }
    return "no error";
  }
  // A one-line file whose instruction has these members after its id.
  std::string line(const std::string& members) { return R"({"id": "x", )" + members + "}\n"; }

  test::TempDir dir_;
};

TEST_F(BenchmarkFileTest, ReadsEveryField) {
  const auto b = read(kGood);
  ASSERT_EQ(b.size(), 2u);
  EXPECT_EQ(b[0].id, "a");
  EXPECT_EQ(b[0].family, "nl_nouns");
  EXPECT_EQ(b[0].instruction, "bring me a fruit");
  EXPECT_EQ(b[0].instruction_class, "");
  EXPECT_EQ(b[1].instruction_class, "start_location");
  EXPECT_FALSE(b[0].initial.robot_at);
  EXPECT_EQ(b[0].where, (dir_ / "bench.jsonl").string() + ":1");
  EXPECT_EQ(b[1].where, (dir_ / "bench.jsonl").string() + ":3");
  EXPECT_EQ(b[1].initial.robot_at, "table");
  EXPECT_EQ(b[1].initial.holding, "apple");
  EXPECT_EQ(b[1].initial.objects,
            (std::map<std::string, std::string>{{"lime", "far counter"}, {"coke can", "trash can"}}));
  EXPECT_EQ(b[1].initial.drawer_open, true);
}

TEST_F(BenchmarkFileTest, AClassIsReadWhenGiven) {
  const auto b = read(
      kGood +
      R"({"id": "c", "family": "wave", "class": "plugged_direct", "instruction": "wave to the user", "success": {"did": "wave to the user"}})"
      "\n");
  EXPECT_EQ(b[0].instruction_class, "");
  EXPECT_EQ(b[2].instruction_class, "plugged_direct");
}

TEST_F(BenchmarkFileTest, ADidOfASkillTheRegistryLacksIsAnErrorNamingTheLine) {
  const auto b = read(
      kGood +
      R"({"id": "c", "family": "wave", "instruction": "wave", "success": {"any": [{"did": "find an apple"}, {"did": "wave to the user"}]}})"
      "\n");
  skills::SkillRegistry registry;
  skills::register_builtin_skills(registry, shipped_scene());
  try {
    planner::check_skills(b, registry);
    FAIL() << "no error";
  } catch (const planner::BenchmarkError& e) {
    EXPECT_EQ(std::string(e.what()),
              (dir_ / "bench.jsonl").string() +
                  ":4: success: did: no skill 'wave to the user' (a plugged-in skill needs its plugin: --plugins DIR)");
  }
  std::vector<planner::BenchmarkInstruction> known(b.begin(), b.begin() + 2);
  EXPECT_NO_THROW(planner::check_skills(known, registry));
}

TEST_F(BenchmarkFileTest, InitialStateOverridesTheScene) {
  const auto b = read(kGood);
  const auto scene = planner::scene_state(shipped_scene());
  EXPECT_EQ(planner::initial_state(b[0], scene), scene);
  const auto s = planner::initial_state(b[1], scene);
  EXPECT_EQ(s.robot_at, "table");
  EXPECT_EQ(s.holding, "apple");
  EXPECT_EQ(s.objects.at("apple"), "gripper");
  EXPECT_EQ(s.objects.at("lime"), "far counter");
  EXPECT_EQ(s.objects.at("coke can"), "trash can");
  EXPECT_EQ(s.objects.at("orange"), "table");
  EXPECT_TRUE(s.drawers_open.at("drawer"));
}

TEST_F(BenchmarkFileTest, TheScenesStateIsAFreshKitchens) {
  sim::Kitchen k(shipped_robot(), shipped_scene());
  EXPECT_EQ(planner::scene_state(shipped_scene()), k.symbolic());
}

TEST_F(BenchmarkFileTest, SetsAKitchenUp) {
  const auto b = read(kGood);
  sim::Kitchen k(shipped_robot(), shipped_scene());
  planner::set_up(k, b[1]);
  EXPECT_EQ(k.symbolic(), planner::initial_state(b[1], planner::scene_state(shipped_scene())));
  EXPECT_FALSE(k.world().in_collision(k.sim().state()));
}

TEST_F(BenchmarkFileTest, ASetUpThatCannotBeIsAnError) {
  const auto b = read(line(
      R"("family": "f", "instruction": "i", "initial": {"holding": "kettle chips"}, "success": {"holding": null})"));
  sim::Kitchen k(shipped_robot(), shipped_scene());
  k.hold("apple");
  try {
    planner::set_up(k, b[0]);
    FAIL() << "no error";
  } catch (const planner::BenchmarkError& e) {
    EXPECT_EQ(std::string(e.what()), b[0].where + ": initial: the gripper cannot hold the kettle chips there");
  }
}

TEST_F(BenchmarkFileTest, FileErrors) {
  EXPECT_THROW(planner::read_benchmark(dir_ / "missing.jsonl", shipped_scene()), planner::BenchmarkError);
  EXPECT_EQ(error_of("\n  \n"), "bench.jsonl: holds no instruction");
  EXPECT_EQ(error_of(kGood + "{\"id\": \"c\", \n"),
            "bench.jsonl:4: invalid JSON at column 13: syntax error while parsing object key - unexpected end of "
            "input; expected string literal");
  EXPECT_EQ(error_of(kGood + "[1, 2]\n"), "bench.jsonl:4: expected an object");
}

TEST_F(BenchmarkFileTest, FieldErrorsNameTheLine) {
  const std::string ok = R"("family": "f", "instruction": "i", "success": {"robot_at": "table"})";
  EXPECT_EQ(error_of(kGood + line(ok + R"(, "note": "x")")),
            "bench.jsonl:4: unknown key 'note' (known: id, family, class, instruction, initial, success)");
  EXPECT_EQ(error_of(line(ok + R"(, "class": "")")), "bench.jsonl:1: class: expected a non-empty string");
  EXPECT_EQ(error_of(line(R"("family": "f", "instruction": "i")")), "bench.jsonl:1: missing key 'success'");
  EXPECT_EQ(error_of(line(R"("family": "f", "instruction": " ", "success": {"robot_at": "table"})")),
            "bench.jsonl:1: instruction: expected a non-empty string");
  EXPECT_EQ(error_of(line(R"("family": 3, "instruction": "i", "success": {"robot_at": "table"})")),
            "bench.jsonl:1: family: expected a string");
  EXPECT_EQ(error_of(line(ok + R"(, "class": "")")), "bench.jsonl:1: class: expected a non-empty string");
  EXPECT_EQ(error_of(line(ok + R"(, "class": ["negation"])")), "bench.jsonl:1: class: expected a string");
  EXPECT_EQ(error_of(kGood + R"({"id": "a", )" + ok + "}\n"), "bench.jsonl:4: id: 'a' is already the id of line 1");
  EXPECT_EQ(error_of(line(ok + R"(, "initial": {"robot": "table"})")),
            "bench.jsonl:1: initial: unknown key 'robot' (known: robot_at, holding, objects, drawer)");
  EXPECT_EQ(error_of(line(ok + R"(, "initial": {"robot_at": "drawer"})"))
                .rfind("bench.jsonl:1: initial.robot_at: unknown location 'drawer'", 0),
            0u);
  EXPECT_EQ(error_of(line(ok + R"(, "initial": {"objects": {"aple": "table"}})"))
                .rfind("bench.jsonl:1: initial.objects.aple: unknown object 'aple'", 0),
            0u);
  EXPECT_EQ(error_of(line(ok + R"(, "initial": {"objects": {"apple": "sink"}})"))
                .rfind("bench.jsonl:1: initial.objects.apple: unknown place 'sink'", 0),
            0u);
  EXPECT_EQ(error_of(line(ok + R"(, "initial": {"objects": {"apple": "gripper"}})")),
            "bench.jsonl:1: initial.objects.apple: an object is put in the gripper with \"holding\"");
  EXPECT_EQ(error_of(line(ok + R"(, "initial": {"holding": "apple", "objects": {"apple": "table"}})")),
            "bench.jsonl:1: initial.objects.apple: the apple is held (initial.holding)");
  EXPECT_EQ(error_of(line(ok + R"(, "initial": {"objects": ["apple"]})")),
            "bench.jsonl:1: initial.objects: expected an object {\"object\": \"place\", ...}");
  EXPECT_EQ(error_of(line(ok + R"(, "initial": {"drawer": "half"})")),
            "bench.jsonl:1: initial.drawer: expected \"open\" or \"closed\", got 'half'");
  EXPECT_EQ(error_of(line(R"("family": "f", "instruction": "i", "success": {"at": ["apple"]})")),
            "bench.jsonl:1: success.at: expected [\"object\", \"place\"]");
}

}  // namespace
