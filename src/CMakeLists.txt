# kpmp_core: the C++ planning kernel. Static and position-independent; the
# shared library in capi/ wraps it and exports only the C ABI.
add_library(kpmp_core STATIC
  scene/json_reader.cpp
  scene/reasoning_fields.cpp
  scene/scene_parser.cpp
  scene/scene_validator.cpp
  scene/shape.cpp
  scene/goal_json.cpp
  scene/uncertainty_json.cpp
  physics/shapes.cpp
  physics/goal_pose.cpp
  robot/robot_model.cpp
  robot/robot_kinds.cpp
  robot/disc_robot.cpp
  robot/car_robot.cpp
  robot/arm_kinematics.cpp
  robot/arm_robot.cpp
  world/scene_geometry.cpp
  world/physics_world.cpp
  world/sleepers.cpp
  world/box_grid.cpp
  world/rest_index.cpp
  world/contact_order.cpp
  world/reach.cpp
  knowledge/ontology.cpp
  knowledge/ontology_merge.cpp
  knowledge/ontology_individual.cpp
  knowledge/vocabulary_check.cpp
  knowledge/manipulation_knowledge.cpp
  knowledge/reasoner.cpp
  knowledge/reasoner_occupancy.cpp
  knowledge/reasoner_neighbours.cpp
  knowledge/reasoner_aim.cpp
  knowledge/routes.cpp
  planning/push_state_space.cpp
  planning/objects_state_space.cpp
  planning/seeded_samplers.cpp
  planning/problem.cpp
  planning/propagator.cpp
  planning/step.cpp
  planning/straggler_aimed_sampler.cpp
  planning/robust_worlds.cpp
  planning/target_aimed_sampler.cpp
  planning/validity_checker.cpp
  planning/goal.cpp
  planning/planner_table.cpp
  loading/loaded_scene.cpp
  loading/live_state.cpp
  loading/settle_start.cpp
  paths/path_figures.cpp
  paths/replay.cpp
  checks/replay_check.cpp
  paths/path_simulator.cpp
  shortcut/shortcut.cpp
  session/planner_session.cpp
  session/planner_settings.cpp
  session/session_path.cpp
  session/place_stages.cpp
  session/robust_planning.cpp
  robustness/plan_judge.cpp
  session/slice_gate.cpp
  session/sliced_query.cpp
  session/exit_drain.cpp
  session/background_release.cpp
  execution/closed_loop.cpp
  execution/back_off.cpp
  paths/tree_path.cpp
  checks/execution_check.cpp
  robustness/drawn_world.cpp
  robustness/robustness.cpp
  checks/result_json.cpp
  report/knowledge_json.cpp
  report/solution_json.cpp
  report/scene_json.cpp
  report/physics_json.cpp
  report/robustness_json.cpp
)
target_include_directories(kpmp_core
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/include
  SYSTEM PUBLIC ${OMPL_INCLUDE_DIRS})
target_link_libraries(kpmp_core PUBLIC box2d::box2d Eigen3::Eigen nlohmann_json::nlohmann_json
                                       ${KPMP_OMPL_LIBRARY} PkgConfig::SERD)
# Bit-reproducible arithmetic: no fused multiply-add contraction.
target_compile_options(kpmp_core PRIVATE -Wall -Wextra -ffp-contract=off)
