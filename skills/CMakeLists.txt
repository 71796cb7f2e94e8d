# saycan_skills: the skill interface, the built-in families, the registry, plugins and manifests.
add_library(saycan_skills
  skill.cpp
  skill_registry.cpp
  kitchen_layout.cpp
  execution.cpp
  navigation_skills.cpp
  pick_skill.cpp
  put_down_skill.cpp
  drawer_skill.cpp
  builtin_skills.cpp
  skill_sampler.cpp
)
target_link_libraries(saycan_skills PUBLIC saycan_sim)
