# saycan_sim: the simulated robot and world (URDF model, kinematics, FCL collision world, OMPL
# motion planning, trajectories, the kitchen scene).
add_library(saycan_sim
  shape.cpp
  convex_hull.cpp
  hull_cache.cpp
  hull_excess.cpp
  robot_model.cpp
  xml_depth.cpp
  kinematic_chain.cpp
  ik_solver.cpp
  robot_bodies.cpp
  self_collision_matrix.cpp
  cache_dir.cpp
  robot_digest.cpp
  robot_identity.cpp
  self_collision_cache.cpp
  srdf.cpp
  robot_srdf.cpp
  collision_world.cpp
  json_reader.cpp
  regular_file.cpp
  binary_io.cpp
  finger_closure.cpp
  shape_distance.cpp
  robot_profile_check.cpp
  drawer_clearance.cpp
  drawer_placement.cpp
  gripper_reach.cpp
  robot.cpp
  scene.cpp
  rectangle_overlap.cpp
  plan_result.cpp
  motion_bound.cpp
  planner_factory.cpp
  ompl_solver.cpp
  arm_planner.cpp
  base_planner.cpp
  trajectory.cpp
  simulated_robot.cpp
  grasp_pose.cpp
  symbolic_state.cpp
  kitchen.cpp
)
target_include_directories(saycan_sim PUBLIC ${SAYCAN_SOURCE_ROOT} ${OMPL_INCLUDE_DIRS} ${urdfdom_INCLUDE_DIRS})
target_compile_definitions(saycan_sim PRIVATE SAYCAN_DEFAULT_MODELS_DIR="${SAYCAN_SOURCE_ROOT}/models")
target_link_libraries(saycan_sim
  PUBLIC saycan_base Eigen3::Eigen fcl ${OMPL_LIBRARIES} nlohmann_json::nlohmann_json
  PRIVATE ${urdfdom_LIBRARIES} tinyxml ccd assimp::assimp)

# libFuzzer targets for the files this part reads (scripts/fuzz; seeds in fuzz/corpus/).
if(SAYCAN_BUILD_FUZZERS)
  saycan_add_fuzzer(urdf_fuzzer SOURCES fuzz/urdf_fuzzer.cpp LIBRARIES saycan_sim)
  saycan_add_fuzzer(profile_fuzzer SOURCES fuzz/profile_fuzzer.cpp LIBRARIES saycan_sim)
  saycan_add_fuzzer(scene_fuzzer SOURCES fuzz/scene_fuzzer.cpp LIBRARIES saycan_sim)
  saycan_add_fuzzer(srdf_fuzzer SOURCES fuzz/srdf_fuzzer.cpp LIBRARIES saycan_sim)
  saycan_add_fuzzer(hull_fuzzer SOURCES fuzz/hull_fuzzer.cpp LIBRARIES saycan_sim)
endif()
