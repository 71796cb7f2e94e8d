// Phrasings files (skills/skill_phrasings.hpp): read in order, and each way a file can be wrong
// refused with its file, its line and the limit or type it broke.
#include "skills/builtin_skills.hpp"
#include "skills/skill_phrasings.hpp"
#include "support/shipped_kitchen.hpp"
#include "support/temp_dir.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <fstream>

using namespace saycan;
using ::testing::HasSubstr;

namespace {

class Phrasings : public ::testing::Test {
 protected:
  Phrasings() { skills::register_builtin_skills(registry_, test::shipped_scene()); }

  std::filesystem::path write(const std::string& text) {
    const auto file = dir_.path() / "skills.phrasings";
    std::ofstream(file, std::ios::binary) << text;
    return file;
  }

  std::string error(const std::filesystem::path& file) {
    try {
      skills::load_phrasings(file, registry_);
    } catch (const skills::PhrasingsError& e) {
      return e.what();
    }
    return "(no error)";
  }

  skills::SkillRegistry registry_;
  test::TempDir dir_;
};

TEST_F(Phrasings, ReadsEachSkillsRequestsInOrder) {
  const auto p =
      skills::load_phrasings(write("{\"phrasings\": {\"pick up the apple\": [\"grab the apple\", \"take the apple\"],\n"
                                   "               \"go to the table\": [\"head over to the table\"]}}"),
                             registry_);
  ASSERT_EQ(p.size(), 2u);
  const auto& apple = p[0].skill == "pick up the apple" ? p[0] : p[1];
  EXPECT_THAT(apple.requests, ::testing::ElementsAre("grab the apple", "take the apple"));
}

TEST_F(Phrasings, RefusesEachMistakeNamingItsLine) {
  EXPECT_THAT(error(write("{\"phrasings\": {\n\"fly to the moon\": [\"up we go\"]}}")),
              HasSubstr("skills.phrasings:2: unknown skill 'fly to the moon'"));
  EXPECT_THAT(error(write("{\"phrasings\": {\"go to the table\": []}}")), HasSubstr("non-empty array"));
  EXPECT_THAT(error(write("{\"phrasings\": {\"go to the table\": [\"go\",\n 7]}}")),
              HasSubstr(":2: a phrasing of 'go to the table' must be a non-empty string"));
  EXPECT_THAT(error(write("{\"skills\": []}")), HasSubstr("expected {\"phrasings\""));
  EXPECT_THAT(error(write("{\"phrasings\": {\n\"go to the table\": [\"go\"")),
              HasSubstr("skills.phrasings:2: invalid JSON"));
  EXPECT_THAT(error(write("{\"phrasings\": {\"go to the table\": [\"" + std::string(501, 'a') + "\"]}}")),
              HasSubstr("limit of 500 bytes"));
  // Values of the wrong type.
  EXPECT_THAT(error(write("[\"go to the table\"]")), HasSubstr("skills.phrasings:1: expected {\"phrasings\""));
  EXPECT_THAT(error(write("{\"phrasings\": [\"go to the table\"]}")),
              HasSubstr("skills.phrasings:1: expected {\"phrasings\""));
  EXPECT_THAT(error(write("{\"phrasings\": {\"go to the table\": \"go\"}}")),
              HasSubstr("the phrasings of 'go to the table' must be a non-empty array"));
  EXPECT_THAT(error(write("{\"phrasings\": {\"go to the table\": [{\"go\": 1}]}}")),
              HasSubstr("a phrasing of 'go to the table' must be a non-empty string"));
  EXPECT_THAT(error(write("{\"phrasings\": {\"go to the table\": [\"\"]}}")),
              HasSubstr("a phrasing of 'go to the table' must be a non-empty string"));
}

TEST_F(Phrasings, RefusesCountsPastTheirLimitsAndDeepNesting) {
  std::string many = "{\"phrasings\": {";
  for (std::size_t i = 0; i <= skills::kPhrasedSkills; ++i)
    many += (i ? ", \"" : "\"") + std::to_string(i) + "\": [\"go\"]";
  EXPECT_THAT(error(write(many + "}}")),
              HasSubstr("skills.phrasings:1: phrasings of 1001 skills, more than the limit of 1000"));
  std::string requests = "{\"phrasings\": {\"go to the table\": [";
  for (std::size_t i = 0; i <= skills::kPhrasingsPerSkill; ++i) requests += i ? ", \"go\"" : "\"go\"";
  EXPECT_THAT(error(write(requests + "]}}")),
              HasSubstr("501 phrasings of 'go to the table', more than the limit of 500"));
  const std::string deep =
      "{\"phrasings\": {\"go to the table\": " + std::string(100, '[') + std::string(100, ']') + "}}";
  EXPECT_THAT(
      error(write(deep)),
      HasSubstr("skills.phrasings: invalid JSON: arrays and objects nested more than 64 deep (the limit for JSON)"));
  // A number no double holds: nlohmann's out_of_range escaped the reader before.
  EXPECT_THAT(error(write("{\"phrasings\": {\"go to the table\": [1e999]}}")),
              HasSubstr("skills.phrasings: invalid JSON: number overflow parsing '1e999'"));
}

TEST_F(Phrasings, ParsesTextNamingTheFileItCameFrom) {
  EXPECT_EQ(
      skills::parse_phrasings("{\"phrasings\": {\"go to the table\": [\"go\"]}}", "mine.phrasings", registry_).size(),
      1u);
  try {
    skills::parse_phrasings("{\"phrasings\": {\n\"fly\": [\"up\"]}}", "mine.phrasings", registry_);
    ADD_FAILURE() << "read";
  } catch (const skills::PhrasingsError& e) {
    EXPECT_THAT(e.what(), HasSubstr("mine.phrasings:2: unknown skill 'fly'"));
  }
}

TEST_F(Phrasings, ReadsOnlyRegularFilesWithinTheSizeLimit) {
  EXPECT_THAT(error(dir_.path()), HasSubstr("not a regular file"));
  const auto fifo = dir_.path() / "fifo.phrasings";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_THAT(error(fifo), HasSubstr("not a regular file"));  // and does not block on it
  const std::string big =
      "{\"phrasings\": {\"go to the table\": [\"" + std::string(skills::kPhrasingsFileBytes, ' ') + "\"]}}";
  EXPECT_THAT(error(write(big)), HasSubstr("more than 1 MiB, the limit for a phrasings file"));
}

}  // namespace
