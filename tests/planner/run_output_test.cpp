#include "planner/run_html.hpp"
#include "planner/run_json.hpp"
#include "planner/step_text.hpp"
#include "support/shipped_kitchen.hpp"

#include <gtest/gtest.h>

#include <sstream>

namespace saycan::planner {
namespace {

RunResult two_step_run() {
  RunResult run;
  run.instruction = "bring me <the> \"apple\"";
  run.mode = Mode::saycan;
  run.start = {1.2, 4.0, 1.57};
  const std::vector<std::string> skills = {"find an apple", "pick up the apple", "done"};
  StepRecord first;
  first.index = 1;
  first.rows =
      score_table(skills, std::vector<double>{0.7, 0.2, 0.1}, std::vector<double>{1.0, 0.3, 1.0}, Mode::saycan);
  first.chosen = "find an apple";
  first.ok = true;
  first.decision_ms = 12.5;
  first.duration_s = 2.25;
  first.base = {3.2, 2.1, -1.57};
  StepRecord second = first;
  second.index = 2;
  second.rows =
      score_table(skills, std::vector<double>{0.1, 0.8, 0.1}, std::vector<double>{0.9, 0.6, 1.0}, Mode::saycan);
  second.chosen = "pick up the apple";
  second.ok = false;
  second.reason = "cannot bring the gripper above the apple: goal unreachable (IK failed)";
  run.steps = {first, second};
  run.end = RunEnd::step_limit;
  run.message = "no 'done' within the step limit of 2";
  run.final_state.robot_at = "table";
  run.final_state.objects = {{"apple", "table"}};
  run.final_state.drawers_open = {{"drawer", false}};
  return run;
}

TEST(RunJson, HasTheShapeOfTheContract) {
  const auto j = to_json(two_step_run());
  EXPECT_EQ(j.at("instruction"), "bring me <the> \"apple\"");
  EXPECT_EQ(j.at("mode"), "saycan");
  EXPECT_EQ(j.at("done"), false);
  EXPECT_EQ(j.at("end"), "step limit");
  ASSERT_EQ(j.at("steps").size(), 2u);
  const auto& step = j.at("steps").at(1);
  EXPECT_EQ(step.at("skill"), "pick up the apple");
  EXPECT_EQ(step.at("ok"), false);
  EXPECT_EQ(step.at("reason"), "cannot bring the gripper above the apple: goal unreachable (IK failed)");
  EXPECT_EQ(step.at("decision_ms"), 12.5);
  ASSERT_EQ(step.at("scores").size(), 3u);
  const auto& row = step.at("scores").at(1);  // registry order
  EXPECT_EQ(row.at("skill"), "pick up the apple");
  EXPECT_DOUBLE_EQ(row.at("lm").get<double>(), 0.8);
  EXPECT_DOUBLE_EQ(row.at("affordance").get<double>(), 0.6);
  EXPECT_DOUBLE_EQ(row.at("combined").get<double>(), 0.48);
  EXPECT_EQ(row.at("rank"), 1);
  const auto& state = j.at("final_state");
  EXPECT_EQ(state.at("robot_at"), "table");
  EXPECT_TRUE(state.at("holding").is_null());
  EXPECT_EQ(state.at("drawer"), "closed");
  EXPECT_EQ(state.at("objects").at("apple"), "table");
}

TEST(RunResult, TellsTheFailedStepItEndedRightAfter) {
  auto run = two_step_run();  // the step limit, right after the failed grasp
  EXPECT_EQ(failed_step_count(run), 1);
  ASSERT_NE(failed_step_before_end(run), nullptr);
  EXPECT_EQ(failed_step_before_end(run)->chosen, "pick up the apple");
  EXPECT_EQ(to_json(run).at("steps_failed"), 1);
  EXPECT_EQ(to_json(run).at("ended_after_failure"), true);

  // "done" right after the failed grasp: the failure is the step before it.
  StepRecord done = run.steps[0];
  done.index = 3;
  done.chosen = "done";
  run.steps.push_back(done);
  run.end = RunEnd::done;
  ASSERT_NE(failed_step_before_end(run), nullptr);
  EXPECT_EQ(failed_step_before_end(run)->index, 2);
  EXPECT_EQ(failed_step_count(run), 1);

  run.steps[1].ok = true;
  EXPECT_EQ(failed_step_before_end(run), nullptr);
  EXPECT_EQ(failed_step_count(run), 0);
  EXPECT_EQ(to_json(run).at("ended_after_failure"), false);
  run.steps = {done};
  EXPECT_EQ(failed_step_before_end(run), nullptr);
  run.steps.clear();
  EXPECT_EQ(failed_step_before_end(run), nullptr);
  run.end = RunEnd::infeasible;
  EXPECT_EQ(failed_step_before_end(run), nullptr);
}

TEST(StepText, ALoweredValueSaysWhy) {
  StepRecord step = two_step_run().steps[1];
  step.rows =
      score_table(std::vector<std::string>{"find an apple", "pick up the apple", "done"},
                  std::vector<double>{0.1, 0.8, 0.1}, std::vector<double>{0.9, 0.6, 1.0}, Mode::saycan, {}, {0, 1, 2});
  const std::string text = step_text(step, Mode::saycan, 0);
  EXPECT_NE(text.find("0.300"), std::string::npos) << text;  // V 0.6 halved
  std::istringstream in(text);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 5u) << text;
  EXPECT_NE(lines[2].find("pick up the apple"), std::string::npos) << lines[2];
  EXPECT_NE(lines[2].find("failed here once: V halved"), std::string::npos) << lines[2];
  EXPECT_EQ(lines[3].find("failed here"), std::string::npos) << lines[3];  // find an apple
  EXPECT_NE(lines[4].find("done"), std::string::npos) << lines[4];
  EXPECT_NE(lines[4].find("failed here twice: ruled out"), std::string::npos) << lines[4];
  RunResult run = two_step_run();
  run.steps[1] = step;
  sim::Kitchen kitchen(test::shipped_robot(), test::shipped_scene());
  const std::string html = run_html(run, kitchen.scene(), layout_of(kitchen));
  EXPECT_NE(html.find("pick up the apple <em>(failed here once: V halved)</em>"), std::string::npos);
  EXPECT_NE(html.find("done <em>(failed here twice: ruled out)</em>"), std::string::npos);
}

TEST(StepText, BarsFillInEighths) {
  EXPECT_EQ(bar(0.0, 4), "    ");
  EXPECT_EQ(bar(1.0, 4), "████");
  EXPECT_EQ(bar(0.5, 4), "██  ");
  EXPECT_EQ(bar(1.0 / 32, 4), "▏   ");
  EXPECT_EQ(bar(7.0 / 32, 4), "▉   ");
  EXPECT_EQ(bar(2.0, 2), "██");
  EXPECT_EQ(bar(-1.0, 2), "  ");
  EXPECT_EQ(display_width(bar(0.3, 10)), 10u);
}

TEST(StepText, TopRowsAlignedWithTheChosenMarked) {
  const auto run = two_step_run();
  const std::string text = step_text(run.steps[1], Mode::saycan, 2);
  std::istringstream in(text);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 5u) << text;  // heading, column names, two rows, "... 1 more"
  EXPECT_NE(lines[0].find("step 2  pick up the apple: failed"), std::string::npos) << lines[0];
  EXPECT_NE(lines[0].find("IK failed"), std::string::npos);
  EXPECT_NE(lines[1].find("p_LM × V"), std::string::npos);
  EXPECT_EQ(lines[2].rfind("  ▶", 0), 0u) << lines[2];
  EXPECT_NE(lines[2].find("pick up the apple"), std::string::npos);
  EXPECT_EQ(lines[3].rfind("    ", 0), 0u);
  EXPECT_NE(lines[3].find("done"), std::string::npos);  // 0.1 after 0.48, before find's 0.09
  const auto last_number_at = [](const std::string& line) { return display_width(line.substr(0, line.rfind("0."))); };
  EXPECT_EQ(last_number_at(lines[2]), last_number_at(lines[3]));
  EXPECT_NE(lines[4].find("1 more"), std::string::npos);
  EXPECT_EQ(display_width(lines[1].substr(0, lines[1].find("skill"))),
            display_width(lines[2].substr(0, lines[2].find("pick up"))));
  std::istringstream all(step_text(run.steps[1], Mode::saycan, 0));
  std::size_t count = 0;
  for (std::string line; std::getline(all, line);) ++count;
  EXPECT_EQ(count, 5u);  // heading, column names, three rows
}

TEST(RunHtml, OnePageWithTheDrawingTheHeatMapAndATablePerStep) {
  sim::Kitchen kitchen(test::shipped_robot(), test::shipped_scene());
  const std::string html = run_html(two_step_run(), kitchen.scene(), layout_of(kitchen));
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(html.find("bring me &lt;the&gt; &quot;apple&quot;"), std::string::npos);
  EXPECT_EQ(html.find("<the>"), std::string::npos);
  EXPECT_NE(html.find("<svg"), std::string::npos);
  EXPECT_NE(html.find("far counter"), std::string::npos);
  EXPECT_NE(html.find("<polyline"), std::string::npos);
  EXPECT_NE(html.find("class=\"heat\""), std::string::npos);
  EXPECT_NE(html.find("Step 1: find an apple"), std::string::npos);
  EXPECT_NE(html.find("Step 2: pick up the apple"), std::string::npos);
  // Self-contained: nothing fetched from anywhere.
  EXPECT_EQ(html.find("src="), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
}

}  // namespace
}  // namespace saycan::planner
