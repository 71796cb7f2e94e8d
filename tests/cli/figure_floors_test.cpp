#include "cli/figure_floors.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace saycan::cli {
namespace {

FigureFloors floors_of(const std::vector<std::string>& words) {
  return FigureFloors(Args(words, {min_option("plan_success")}));
}

const nlohmann::json kFigures = nlohmann::json::parse(R"({
  "plan_success": 0.91, "seeds": 1, "mode": "saycan", "top1_bench": null,
  "families": {"drawer": {"plan_success": 0.5, "n": 16}, "crowd": {"plan_success": 1.0, "n": 16}},
  "failures": [{"id": "long-05", "seed": 1}]
})");

// The message of what `check` throws, and whether it was a usage error.
std::pair<std::string, bool> failure(const FigureFloors& floors) {
  try {
    floors.check(kFigures);
  } catch (const UsageError& e) {
    return {e.what(), true};
  } catch (const std::runtime_error& e) {
    return {e.what(), false};
  }
  return {"", false};
}

TEST(FigureFloors, PassesFiguresAtOrAboveTheirFloors) {
  EXPECT_NO_THROW(floors_of({}).check(kFigures));
  EXPECT_NO_THROW(floors_of({"--min", "plan_success=0.91", "--min=families.crowd.plan_success=1", "--min", "seeds=-2"})
                      .check(kFigures));
}

TEST(FigureFloors, NamesEveryFigureBelowItsFloorWithItsValueAndTheFloor) {
  const auto [message, usage] =
      failure(floors_of({"--min", "plan_success=0.95", "--min", "families.crowd.plan_success=0.5", "--min",
                         "families.drawer.plan_success=0.75"}));
  EXPECT_FALSE(usage);
  EXPECT_EQ(message,
            "plan_success is 0.91, below its floor 0.95; families.drawer.plan_success is 0.5, below its floor 0.75");
}

TEST(FigureFloors, AFigureNotMeasuredFallsShort) {
  const auto [message, usage] = failure(floors_of({"--min", "top1_bench=0.9"}));
  EXPECT_FALSE(usage);
  EXPECT_EQ(message, "top1_bench was not measured, its floor is 0.9");
}

TEST(FigureFloors, AnUnknownKeyListsTheFigures) {
  for (const char* key : {"plan", "families.drawer", "families.pantry.plan_success", "mode", "failures.0.seed"}) {
    const auto [message, usage] = failure(floors_of({"--min", std::string(key) + "=0.5"}));
    EXPECT_TRUE(usage) << key;
    EXPECT_EQ(message, "option --min: no figure '" + std::string(key) +
                           "'; the figures are families.crowd.n, families.crowd.plan_success, families.drawer.n, "
                           "families.drawer.plan_success, plan_success, seeds")
        << key;
  }
}

TEST(FigureFloors, RefusesAFloorThatIsNotKeyEqualsNumberBeforeAnyFigure) {
  for (const char* given : {"plan_success", "=0.9", "plan_success=", "plan_success=high", "plan_success=0.9x",
                            "plan_success=nan", "plan_success=inf"}) {
    try {
      floors_of({"--min", given});
      ADD_FAILURE() << given << " was taken";
    } catch (const UsageError& e) {
      EXPECT_EQ(std::string(e.what()), "option --min expects KEY=NUMBER, got '" + std::string(given) + "'");
    }
  }
}

TEST(FigureFloors, HelpNamesTheCommandsExampleKey) {
  EXPECT_EQ(options_help({min_option("auc_seen")}),
            "  --min KEY=VALUE  exit 1 when the figure KEY of --json (nested members joined by dots, e.g.\n"
            "                   auc_seen) is below VALUE; repeatable\n");
}

TEST(Args, KeepsEveryValueOfARepeatedOption) {
  const Args args({"--min", "a=1", "--seed", "3", "--min=b=2"}, {min_option("a"), {"seed", "S", "the seed"}});
  EXPECT_EQ(args.values("min"), (std::vector<std::string>{"a=1", "b=2"}));
  EXPECT_EQ(args.value("min"), "b=2");
  EXPECT_TRUE(args.values("model").empty());
}

}  // namespace
}  // namespace saycan::cli
