// The value function's inputs: the layout follows the scene, the state is read per object
// with the whole state shared, goals carry attributes rather than identities, and the scorer
// gives every skill the value the model gives its features.
#include "affordance/features.hpp"
#include "affordance/affordance_scorer.hpp"
#include "affordance/rollout_collector.hpp"
#include "skills/builtin_skills.hpp"
#include "support/shipped_kitchen.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace saycan;

namespace {

struct Shipped {
  const sim::Robot& robot = test::shipped_robot();
  const sim::Scene& scene = test::shipped_scene();
  skills::SkillRegistry registry;
  Shipped() { skills::register_builtin_skills(registry, scene); }
};

Shipped& shipped() {
  static Shipped s;
  return s;
}

TEST(Features, LayoutSizesMatchWhatIsProduced) {
  auto& s = shipped();
  const affordance::FeatureLayout layout(s.scene);
  sim::Kitchen kitchen(s.robot, s.scene);
  EXPECT_EQ(static_cast<int>(layout.state(kitchen, std::string("apple")).size()), layout.state_size());
  EXPECT_EQ(static_cast<int>(layout.state(kitchen, std::nullopt).size()), layout.state_size());
  for (const auto& e : s.registry.entries())
    EXPECT_EQ(static_cast<int>(layout.goal(e.skill->goal()).size()), layout.goal_size()) << e.skill->text();
  EXPECT_NE(layout.describe().find("categories=[cleaning,drink,fruit,snack,other]"), std::string::npos)
      << layout.describe();
}

TEST(Features, ASceneWithOtherVocabulariesHasAnotherLayout) {
  auto& s = shipped();
  auto json = nlohmann::json::parse(std::ifstream(SAYCAN_MODELS_DIR "/scenes/kitchen.json"));
  json["objects"][0]["category"] = "toy";
  const auto path = std::filesystem::temp_directory_path() / "saycan_features_other_scene.json";
  std::ofstream(path) << json.dump();
  const auto other = sim::Scene::load(path);
  EXPECT_NE(affordance::FeatureLayout(other).describe(), affordance::FeatureLayout(s.scene).describe());
  std::filesystem::remove(path);
}

TEST(Features, ObjectRowsShareTheWholeStateAndDifferInTheirOwn) {
  auto& s = shipped();
  const affordance::FeatureLayout layout(s.scene);
  sim::Kitchen kitchen(s.robot, s.scene);
  Eigen::MatrixXf rows;
  layout.states(kitchen, {std::string("apple"), std::string("orange"), std::nullopt}, rows);
  ASSERT_EQ(rows.rows(), 3);
  const auto apple = layout.state(kitchen, std::string("apple"));
  EXPECT_TRUE(rows.row(0).isApprox(Eigen::Map<const Eigen::RowVectorXf>(apple.data(), layout.state_size())));
  EXPECT_FALSE(rows.row(0).isApprox(rows.row(1)));  // the orange is on the table, the apple here
  // The row for no object is the whole state followed by zeros.
  const Eigen::RowVectorXf none = rows.row(2);
  int tail_zeros = 0;
  for (Eigen::Index i = none.size() - 1; i >= 0 && none[i] == 0.0f; --i) ++tail_zeros;
  EXPECT_GE(tail_zeros, 10);
}

TEST(Features, GoalsOfDifferentObjectsDifferByAttributesOnly) {
  auto& s = shipped();
  const affordance::FeatureLayout layout(s.scene);
  // Two cans of the same size and mass: nothing tells their picks apart but where they are.
  EXPECT_EQ(layout.goal(s.registry.at("pick up the coke can").goal()),
            layout.goal(s.registry.at("pick up the pepsi can").goal()));
  EXPECT_NE(layout.goal(s.registry.at("pick up the coke can").goal()),
            layout.goal(s.registry.at("pick up the apple").goal()));
  EXPECT_NE(layout.goal(s.registry.at("pick up the coke can").goal()),
            layout.goal(s.registry.at("find a coke can").goal()));
}

TEST(Features, CollectorRecordsWhatItWasAskedAndHoldsObjectsOut) {
  auto& s = shipped();
  const affordance::FeatureLayout layout(s.scene);
  affordance::CollectOptions options;
  options.rollouts = 60;
  options.threads = 2;
  options.excluded_objects = {"lime", "tea bottle"};
  std::vector<affordance::RolloutSample> samples;
  const auto report = affordance::collect_rollouts(
      s.robot, s.scene, s.registry, layout, options, [&](const affordance::RolloutSample& r) { samples.push_back(r); },
      [](long long) {});
  EXPECT_EQ(report.rollouts, 60);
  ASSERT_EQ(samples.size(), 60u);
  int successes = 0;
  for (const auto& r : samples) {
    ASSERT_EQ(static_cast<int>(r.state.size()), layout.state_size());
    ASSERT_EQ(static_cast<int>(r.goal.size()), layout.goal_size());
    const auto& goal = s.registry.entries().at(static_cast<std::size_t>(r.goal_id)).skill->goal();
    if (goal.object) {
      EXPECT_FALSE(options.excluded_objects.count(goal.object->name)) << goal.object->name;
    }
    EXPECT_EQ(r.goal, layout.goal(goal));
    successes += r.success ? 1 : 0;
  }
  EXPECT_EQ(successes, report.successes);
  EXPECT_GT(successes, 0);
  EXPECT_LT(successes, 60);
}

TEST(Features, CollectorDrawsPossibleSkillsTheShareItIsAsked) {
  auto& s = shipped();
  const affordance::FeatureLayout layout(s.scene);
  const auto successes = [&](double possible_share) {
    affordance::CollectOptions options;
    options.rollouts = 80;
    options.possible_share = possible_share;
    return affordance::collect_rollouts(
               s.robot, s.scene, s.registry, layout, options, [](const affordance::RolloutSample&) {}, [](long long) {})
        .successes;
  };
  // Drawn among all 53 skills, most cannot work where the kitchen stands; drawn among the
  // possible ones, most do.
  const auto any = successes(0.0), possible = successes(1.0);
  EXPECT_LT(any, 40);
  EXPECT_GT(possible, 50);
}

TEST(Features, ScorerGivesEverySkillItsModelValue) {
  auto& s = shipped();
  const affordance::FeatureLayout layout(s.scene);
  affordance::UvfaShape shape;
  shape.state_dim = layout.state_size();
  shape.goal_dim = layout.goal_size();
  shape.state_hidden = {16};
  shape.goal_hidden = {16};
  shape.embedding = 8;
  const affordance::UvfaModel model(shape, 3);
  affordance::AffordanceScorer scorer(model, layout, s.registry);
  sim::Kitchen kitchen(s.robot, s.scene, 4);
  kitchen.randomize();
  const Eigen::VectorXf values = scorer.score(kitchen);
  ASSERT_EQ(values.size(), static_cast<Eigen::Index>(s.registry.size()));
  for (std::size_t i = 0; i < s.registry.size(); ++i) {
    const auto& goal = s.registry.entries()[i].skill->goal();
    const auto st = layout.state(kitchen, affordance::FeatureLayout::object_of(goal));
    const auto g = layout.goal(goal);
    EXPECT_NEAR(values[static_cast<Eigen::Index>(i)],
                model.value(model.embed_state(st.data()), model.embed_goal(g.data())), 1e-5)
        << s.registry.entries()[i].skill->text();
  }
}

}  // namespace
