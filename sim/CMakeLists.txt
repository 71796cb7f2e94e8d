# saycan_sim: the simulated robot and world (URDF model, kinematics, FCL collision world, OMPL
# motion planning, trajectories, the kitchen scene).
add_library(saycan_sim
  shape.cpp
  robot_model.cpp
  kinematic_chain.cpp
  ik_solver.cpp
  robot_bodies.cpp
  self_collision_matrix.cpp
  collision_world.cpp
)
target_include_directories(saycan_sim PUBLIC ${SAYCAN_SOURCE_ROOT} ${OMPL_INCLUDE_DIRS} ${urdfdom_INCLUDE_DIRS})
target_link_libraries(saycan_sim
  PUBLIC Eigen3::Eigen fcl ${OMPL_LIBRARIES} nlohmann_json::nlohmann_json
  PRIVATE ${urdfdom_LIBRARIES} ccd assimp::assimp)
