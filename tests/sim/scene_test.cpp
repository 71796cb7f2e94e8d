#include "sim/scene.hpp"

#include "sim/error.hpp"
#include "support/shipped_kitchen.hpp"
#include "support/temp_dir.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <string>

using namespace saycan::sim;
namespace fs = std::filesystem;

namespace {

const fs::path kKitchen = fs::path(SAYCAN_MODELS_DIR) / "scenes" / "kitchen.json";

// Half extents of an upright shape about its origin, from FCL's bounds of its geometry rather
// than through the loader's, so that the test does not inherit a loader mistake.
Eigen::Vector3d half_extents_here(const Shape& s) {
  s.geometry->computeLocalAABB();
  const auto& box = s.geometry->aabb_local;
  return 0.5 * (box.max_ - box.min_);
}

struct Box3 {
  Eigen::Vector3d min, max;
  bool overlaps(const Box3& o) const { return ((min.array() < o.max.array()) && (o.min.array() < max.array())).all(); }
};

Box3 aabb(const Shape& shape, const Eigen::Vector3d& centre) {
  const Eigen::Vector3d h = half_extents_here(shape);
  return {centre - h, centre + h};
}

class SceneTest : public ::testing::Test {
 protected:
  static const Scene& kitchen() { return saycan::test::shipped_scene(); }
};

TEST_F(SceneTest, KitchenHasTheFifteenObjectsByCategory) {
  std::map<std::string, std::set<std::string>> by_category;
  for (const auto& o : kitchen().objects()) by_category[o.category].insert(o.name);
  ASSERT_EQ(kitchen().objects().size(), 15u);
  const std::map<std::string, std::set<std::string>> expected = {
      {"drink", {"coke can", "pepsi can", "7up can", "redbull can", "water bottle", "tea bottle"}},
      {"fruit", {"apple", "orange", "lime"}},
      {"snack", {"kettle chips", "jalapeno chips", "rice chips", "energy bar", "rxbar blueberry"}},
      {"cleaning", {"sponge"}},
  };
  EXPECT_EQ(by_category, expected);
  EXPECT_EQ(kitchen().name(), "kitchen");
}

TEST_F(SceneTest, KitchenHasTheFiveLocations) {
  std::map<std::string, std::string> kinds;
  for (const auto& l : kitchen().locations()) kinds[l.name] = l.kind;
  const std::map<std::string, std::string> expected = {{"close counter", "counter"},
                                                       {"far counter", "counter"},
                                                       {"table", "table"},
                                                       {"user", "person"},
                                                       {"trash can", "bin"}};
  EXPECT_EQ(kinds, expected);
  EXPECT_EQ(kitchen().locations().size(), 5u);  // no duplicates hidden by the map
  EXPECT_EQ(kitchen().start_location(), "close counter");
  // Things can be put down on counters and the table only.
  for (const auto& l : kitchen().locations()) {
    EXPECT_EQ(l.surface.has_value(), l.kind == "counter" || l.kind == "table") << l.name;
  }
}

TEST_F(SceneTest, EveryObjectStandsOnItsSurface) {
  for (const auto& o : kitchen().objects()) {
    SCOPED_TRACE(o.name);
    const auto& loc = kitchen().location(o.place);
    ASSERT_TRUE(loc.surface.has_value());
    const Surface& s = *loc.surface;
    const Eigen::Vector3d h = half_extents_here(o.shape);
    EXPECT_NEAR(o.height(), 2.0 * h.z(), 1e-12);
    const Eigen::Vector3d p = o.pose.translation();
    // Resting on the surface: neither sunk into it nor floating above it.
    EXPECT_NEAR(p.z(), s.height + h.z(), 2e-3);
    EXPECT_GE(p.z() - h.z(), s.height - 1e-9);
    // The whole footprint, not only the centre, is on the surface, so nothing overhangs.
    EXPECT_TRUE(s.contains(p.head<2>() - h.head<2>()) && s.contains(p.head<2>() + h.head<2>()))
        << "footprint " << (p.head<2>() - h.head<2>()).transpose() << " .. " << (p.head<2>() + h.head<2>()).transpose();
    // Upright, as the grasp poses assume.
    EXPECT_TRUE(o.pose.linear().isIdentity(1e-12));
  }
}

// The furniture in the kitchen is axis-aligned, so disjoint bounding boxes mean no contact:
// an object starting in collision would make every plan from the start fail.
TEST_F(SceneTest, NoObjectIntersectsFurnitureOrAnotherObject) {
  const auto& objects = kitchen().objects();
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const Box3 box = aabb(objects[i].shape, objects[i].pose.translation());
    for (const auto& f : kitchen().furniture()) {
      for (const auto& s : f.shapes) {
        ASSERT_TRUE(s.origin.linear().isIdentity(1e-12)) << f.name;
        EXPECT_FALSE(box.overlaps(aabb(s.shape, s.origin.translation()))) << objects[i].name << " in " << f.name;
      }
    }
    for (std::size_t k = i + 1; k < objects.size(); ++k) {
      EXPECT_FALSE(box.overlaps(aabb(objects[k].shape, objects[k].pose.translation())))
          << objects[i].name << " and " << objects[k].name;
    }
  }
}

TEST_F(SceneTest, UnknownNamesThrowNamingThem) {
  try {
    kitchen().location("nowhere");
    ADD_FAILURE() << "no throw";
  } catch (const SimError& e) {
    EXPECT_NE(std::string(e.what()).find("'nowhere'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("close counter"), std::string::npos) << "lists the known names: " << e.what();
  }
  try {
    kitchen().object("nothing");
    ADD_FAILURE() << "no throw";
  } catch (const SimError& e) {
    EXPECT_NE(std::string(e.what()).find("'nothing'"), std::string::npos) << e.what();
  }
  EXPECT_EQ(&kitchen().object("apple"), &kitchen().objects()[6]);
}

TEST_F(SceneTest, ApproachPutsEachObjectStraightAhead) {
  for (const auto& o : kitchen().objects()) {
    SCOPED_TRACE(o.name);
    const auto& loc = kitchen().location(o.place);
    const BasePose pose = kitchen().approach_pose(loc, o.pose.translation().head<2>());
    EXPECT_DOUBLE_EQ(pose.theta, loc.nav.theta);
    const Eigen::Vector3d in_base = pose.isometry().inverse() * o.pose.translation();
    EXPECT_NEAR(in_base.y(), 0.0, 1e-9);
    EXPECT_GT(in_base.x(), 0.3);  // ahead, across the edge
    // Only slid along the edge: as far from the surface as the navigation pose.
    const Eigen::Vector3d shift = loc.nav.isometry().inverse() * Eigen::Vector3d(pose.x, pose.y, 0.0);
    EXPECT_NEAR(shift.x(), 0.0, 1e-9);
  }
}

TEST_F(SceneTest, ApproachIsClampedToTheSurface) {
  const auto& counter = kitchen().location("close counter");  // surface x in [0.45, 1.95], facing +y
  const BasePose right = kitchen().approach_pose(counter, {3.0, 4.6});
  EXPECT_NEAR(right.x, 1.95, 1e-4);
  EXPECT_NEAR(right.y, counter.nav.y, 1e-4);
  const BasePose left = kitchen().approach_pose(counter, {-2.0, 4.6});
  EXPECT_NEAR(left.x, 0.45, 1e-4);
  EXPECT_NEAR(left.y, counter.nav.y, 1e-4);

  const auto& table = kitchen().location("table");  // facing -y, surface x in [2.65, 3.75]
  EXPECT_NEAR(kitchen().approach_pose(table, {9.0, 1.4}).x, 3.75, 1e-4);
  EXPECT_NEAR(kitchen().approach_pose(table, {3.5, 1.4}).x, 3.5, 1e-4);

  const auto& user = kitchen().location("user");  // no surface: the navigation pose
  const BasePose at_user = kitchen().approach_pose(user, {5.0, 5.0});
  EXPECT_EQ(at_user.x, user.nav.x);
  EXPECT_EQ(at_user.y, user.nav.y);
  EXPECT_EQ(at_user.theta, user.nav.theta);
}

// Variants of the real kitchen, written to a private temp folder.
class SceneValidationTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::ifstream in(kKitchen);
    kitchen_ = nlohmann::json::parse(in);
  }

  fs::path write(const std::string& text, const std::string& name = "variant_kitchen.json") const {
    return dir_.write(name, text);
  }

  // The message of the SimError loading `file` throws, after checking that it names the file.
  static std::string load_error(const fs::path& file) {
    try {
      Scene::load(file);
      ADD_FAILURE() << "loaded " << file;
    } catch (const SimError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(file.filename().string()), std::string::npos) << "does not name the file: " << what;
      return what;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "not a SimError: " << e.what();
    }
    return {};
  }

  std::string load_error(const std::function<void(nlohmann::json&)>& mutate) const {
    nlohmann::json j = kitchen_;
    mutate(j);
    return load_error(write(j.dump(2)));
  }

  saycan::test::TempDir dir_;
  nlohmann::json kitchen_;
};

#define EXPECT_CONTAINS(text, part)                                                           \
  do {                                                                                        \
    const std::string text_ = (text);                                                         \
    EXPECT_NE(text_.find(part), std::string::npos) << "'" << (part) << "' not in: " << text_; \
  } while (0)

TEST_F(SceneValidationTest, TheUnchangedCopyLoads) {
  // Guards the other cases: they must fail because of their mutation, not the copy.
  EXPECT_EQ(Scene::load(write(kitchen_.dump())).objects().size(), 15u);
}

TEST_F(SceneValidationTest, UnknownKeyInAnObject) {
  const auto what = load_error([](auto& j) { j["objects"][2]["colour"] = "green"; });
  EXPECT_CONTAINS(what, "objects[2]");
  EXPECT_CONTAINS(what, "'colour'");
}

TEST_F(SceneValidationTest, UnknownKeyInAFurnitureShape) {
  const auto what = load_error([](auto& j) { j["furniture"][6]["shapes"][1]["rotation"] = 0.3; });
  EXPECT_CONTAINS(what, "furniture[6].shapes[1]");
  EXPECT_CONTAINS(what, "'rotation'");
}

TEST_F(SceneValidationTest, OverlappingObjectsNameBoth) {
  // The pepsi can 3 cm from the coke can on the close counter; both are 6.6 cm wide.
  const auto what = load_error([](auto& j) { j["objects"][1]["xy"] = {0.83, 4.58}; });
  EXPECT_CONTAINS(what, "coke can");
  EXPECT_CONTAINS(what, "pepsi can");
  EXPECT_CONTAINS(what, "objects[1]");
}

TEST_F(SceneValidationTest, MovedObjectsAreCheckedOnTheirNewSurface) {
  // Overlap is judged among the objects of one surface, whichever order they are listed in.
  nlohmann::json j = kitchen_;
  j["objects"][2]["at"] = "close counter";
  j["objects"][2]["xy"] = {1.8, 4.8};
  j["objects"][3]["at"] = "table";
  j["objects"][3]["xy"] = {3.0, 1.6};                    // the orange's spot, but the orange comes later
  EXPECT_THROW(Scene::load(write(j.dump())), SimError);  // guard: that spot is taken
  j["objects"][3]["xy"] = {3.6, 1.2};
  EXPECT_EQ(Scene::load(write(j.dump())).object("7up can").place, "close counter");
}

TEST_F(SceneValidationTest, PlacedAtAMissingLocation) {
  const auto what = load_error([](auto& j) { j["objects"][0]["at"] = "garage"; });
  EXPECT_CONTAINS(what, "objects[0]");
  EXPECT_CONTAINS(what, "'garage'");
}

TEST_F(SceneValidationTest, PlacedAtALocationWithoutSurface) {
  const auto what = load_error([](auto& j) { j["objects"][4]["at"] = "user"; });
  EXPECT_CONTAINS(what, "objects[4]");
  EXPECT_CONTAINS(what, "'user'");
}

TEST_F(SceneValidationTest, PlacedOffItsSurface) {
  const auto what = load_error([](auto& j) { j["objects"][7]["xy"] = {3.0, 2.5}; });
  EXPECT_CONTAINS(what, "objects[7].xy");
}

TEST_F(SceneValidationTest, DuplicateObjectName) {
  const auto what = load_error([](auto& j) { j["objects"][5]["name"] = "coke can"; });
  EXPECT_CONTAINS(what, "objects[5]");
  EXPECT_CONTAINS(what, "'coke can'");
}

TEST_F(SceneValidationTest, ObjectNamedLikeFurniture) {
  // Objects and furniture share the collision world, where names must be unique.
  const auto what = load_error([](auto& j) { j["objects"][5]["name"] = "table"; });
  EXPECT_CONTAINS(what, "objects[5]");
  EXPECT_CONTAINS(what, "'table'");
}

TEST_F(SceneValidationTest, DuplicateLocation) {
  const auto what = load_error([](auto& j) { j["locations"][4]["name"] = "user"; });
  EXPECT_CONTAINS(what, "locations[4]");
  EXPECT_CONTAINS(what, "'user'");
}

TEST_F(SceneValidationTest, MissingRequiredKey) {
  const auto what = load_error([](auto& j) { j["objects"][3].erase("mass"); });
  EXPECT_CONTAINS(what, "objects[3]");
  EXPECT_CONTAINS(what, "'mass'");
  const auto no_nav = load_error([](auto& j) { j["locations"][2].erase("nav"); });
  EXPECT_CONTAINS(no_nav, "locations[2]");
  EXPECT_CONTAINS(no_nav, "'nav'");
  const auto no_objects = load_error([](auto& j) { j.erase("objects"); });
  EXPECT_CONTAINS(no_objects, "'objects'");
}

TEST_F(SceneValidationTest, NegativeSizes) {
  const auto box = load_error([](auto& j) { j["objects"][9]["box"] = {0.16, -0.06, 0.22}; });
  EXPECT_CONTAINS(box, "objects[9]");
  const auto cylinder = load_error([](auto& j) { j["objects"][0]["cylinder"] = {-0.033, 0.122}; });
  EXPECT_CONTAINS(cylinder, "objects[0]");
  const auto sphere = load_error([](auto& j) { j["objects"][6]["sphere"] = -0.04; });
  EXPECT_CONTAINS(sphere, "objects[6]");
  const auto furniture = load_error([](auto& j) { j["furniture"][4]["shapes"][0]["box"] = {1.6, 0.6, -0.9}; });
  EXPECT_CONTAINS(furniture, "furniture[4].shapes[0]");
  const auto mass = load_error([](auto& j) { j["objects"][1]["mass"] = -0.37; });
  EXPECT_CONTAINS(mass, "objects[1].mass");
  const auto height = load_error([](auto& j) { j["locations"][0]["surface"]["height"] = -0.9; });
  EXPECT_CONTAINS(height, "locations[0].surface.height");
}

TEST_F(SceneValidationTest, WrongShapesAndTypes) {
  EXPECT_CONTAINS(load_error([](auto& j) { j["objects"][6]["box"] = {0.1, 0.1, 0.1}; }), "objects[6]");  // two shapes
  EXPECT_CONTAINS(load_error([](auto& j) { j["objects"][6].erase("sphere"); }), "objects[6]");           // none
  EXPECT_CONTAINS(load_error([](auto& j) { j["objects"][0]["xy"] = {0.8, 4.58, 0.0}; }), "objects[0].xy");
  EXPECT_CONTAINS(load_error([](auto& j) { j["objects"][0]["mass"] = "heavy"; }), "objects[0].mass");
  EXPECT_CONTAINS(load_error([](auto& j) { j["objects"][0]["name"] = 7; }), "objects[0].name");
  EXPECT_CONTAINS(load_error([](auto& j) { j["objects"] = {{"name", "x"}}; }), "objects");
  EXPECT_CONTAINS(load_error([](auto& j) { j["locations"][1]["nav"][2] = nullptr; }), "locations[1].nav[2]");
  EXPECT_CONTAINS(load_error([](auto& j) { j["start"] = "garden"; }), "'garden'");
  EXPECT_CONTAINS(load_error([](auto& j) { j["floor"]["max"] = {-1.0, 5.0}; }), "floor");
  EXPECT_FALSE(load_error([](auto& j) { j = nlohmann::json::array(); }).empty());
}

TEST_F(SceneValidationTest, NoLocationsAndNoStart) {
  // The start defaults to the first location; with none there is nothing to default to.
  const auto what = load_error([](auto& j) {
    j.erase("start");
    j["locations"] = nlohmann::json::array();
    j["objects"] = nlohmann::json::array();
  });
  EXPECT_CONTAINS(what, "locations");
}

TEST_F(SceneValidationTest, NotJson) {
  EXPECT_FALSE(load_error(write("{\"name\": \"kitchen\", \"floor\": ", "broken.json")).empty());
  EXPECT_FALSE(load_error(write("", "empty.json")).empty());
}

TEST_F(SceneValidationTest, NumberTooLargeForADouble) {
  // nlohmann reports this as out_of_range, not parse_error; it must still become a SimError.
  std::string text = kitchen_.dump();
  const std::string mass = "\"mass\":0.37";
  ASSERT_NE(text.find(mass), std::string::npos);
  text.replace(text.find(mass), mass.size(), "\"mass\":1e999");
  EXPECT_FALSE(load_error(write(text, "huge.json")).empty());
}

TEST_F(SceneValidationTest, MissingFile) {
  EXPECT_FALSE(load_error(dir_ / "no_such_kitchen.json").empty());
  EXPECT_FALSE(load_error(dir_.path()).empty());  // a folder is not a file either
}

}  // namespace
