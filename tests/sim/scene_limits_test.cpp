// A scene is read within limits: a FIFO is refused without blocking, JSON nested past the limit
// is refused naming it, and the check that no two objects overlap is near-linear (every pair
// took 20 s for 20,000 objects).
#include "sim/error.hpp"
#include "sim/scene.hpp"
#include "support/fifo.hpp"
#include "support/temp_dir.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

using namespace saycan::sim;
using saycan::test::Fifo;
using saycan::test::seconds_since;
using saycan::test::TempDir;

namespace {

nlohmann::json shipped_kitchen() {
  std::ifstream in(SAYCAN_MODELS_DIR "/scenes/kitchen.json");
  return nlohmann::json::parse(in);
}

std::string load_error(const std::filesystem::path& file) {
  try {
    Scene::load(file);
  } catch (const SimError& e) {
    EXPECT_NE(std::string(e.what()).find(file.filename().string()), std::string::npos)
        << "does not name the file: " << e.what();
    return e.what();
  }
  ADD_FAILURE() << "loaded " << file;
  return "";
}

// The kitchen with a large floor and `n` small boxes in a grid on one big table, none touching.
nlohmann::json crowded_kitchen(int n) {
  nlohmann::json scene = shipped_kitchen();
  const int side = static_cast<int>(std::ceil(std::sqrt(n)));
  const double pitch = 0.1, extent = side * pitch + 1.0;
  scene["floor"] = {{"min", {0.0, 0.0}}, {"max", {extent + 10.0, extent + 10.0}}};
  scene["locations"].push_back(
      {{"name", "long table"},
       {"kind", "table"},
       {"nav", {1.0, 1.0, 0.0}},
       {"surface", {{"min", {10.0, 10.0}}, {"max", {10.0 + extent, 10.0 + extent}}, {"height", 0.7}}}});
  for (int i = 0; i < n; ++i) {
    const double x = 10.5 + pitch * (i % side), y = 10.5 + pitch * (i / side);
    scene["objects"].push_back({{"name", "box " + std::to_string(i)},
                                {"category", "box"},
                                {"box", {0.05, 0.05, 0.05}},
                                {"mass", 0.1},
                                {"at", "long table"},
                                {"xy", {x, y}}});
  }
  return scene;
}

TEST(SceneLimits, AFifoIsRefusedWithoutBlocking) {
  TempDir dir;
  const Fifo fifo(dir / "scene.json");
  const auto start = std::chrono::steady_clock::now();
  EXPECT_NE(load_error(fifo.path()).find("a FIFO, not a regular file"), std::string::npos);
  EXPECT_LT(seconds_since(start), 3.0);
}

TEST(SceneLimits, ArraysNestedPastTheLimitAreRefusedNamingIt) {
  TempDir dir;
  const auto file = dir.write("deep.json", "{\"name\": " + std::string(100000, '[') + std::string(100000, ']') + "}");
  const auto start = std::chrono::steady_clock::now();
  EXPECT_NE(load_error(file).find("nested more than 64 deep (the limit for JSON)"), std::string::npos);
  EXPECT_LT(seconds_since(start), 5.0);
}

TEST(SceneLimits, TwentyThousandObjectsAreCheckedForOverlapsInLinearTime) {
  // Each pair, as before, took 20 s for these; the sweep takes a fraction of a second (the
  // JSON's parse included), so 10 s holds under sanitizers and a loaded machine.
  TempDir dir;
  const auto file = dir.write("crowded.json", crowded_kitchen(20000).dump());
  const auto start = std::chrono::steady_clock::now();
  const Scene scene = Scene::load(file);
  EXPECT_LT(seconds_since(start), 10.0);
  EXPECT_EQ(scene.objects().size(), 15u + 20000u);
}

TEST(SceneLimits, AnOverlapAmongManyObjectsIsStillFoundAndNamed) {
  nlohmann::json scene = crowded_kitchen(2000);
  // The last box moved onto the first one's corner.
  scene["objects"].back()["xy"] = {10.52, 10.53};
  TempDir dir;
  const std::string why = load_error(dir.write("overlap.json", scene.dump()));
  EXPECT_NE(why.find("'box 1999' overlaps 'box 0' on 'long table'"), std::string::npos) << why;
  EXPECT_NE(why.find("objects[2014]"), std::string::npos) << why;
}

}  // namespace
