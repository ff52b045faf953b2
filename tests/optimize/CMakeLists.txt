# `gaittrust optimize` (issue 24, docs/optimise.md), label `unit`: the objectives' arithmetic on
# known tables, and the command as a user runs it through the front (a second each).
add_executable(gaittrust_optimize_tests test_trust_objectives.cpp test_motion_objectives.cpp
  test_optimize_cli.cpp test_batch_search.cpp)
gaittrust_unity(gaittrust_optimize_tests)
target_link_libraries(gaittrust_optimize_tests PRIVATE gaittrust_optimize gaittrust::core
  GTest::gtest_main gaittrust_warnings)
target_compile_definitions(gaittrust_optimize_tests PRIVATE GAITTRUST_CLI="$<TARGET_FILE:gaittrust>"
  GAITTRUST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(gaittrust_optimize_tests gaittrust gaittrust-optimize)
gaittrust_discover_tests(gaittrust_optimize_tests LABEL unit DISCOVERY_TIMEOUT 60)

# With physics objectives (label physics: MuJoCo runs, seconds each): only in a build with it.
if(GAITTRUST_PHYSICS_FOUND)
  add_executable(gaittrust_optimize_physics_tests test_optimize_physics_cli.cpp)
  target_link_libraries(gaittrust_optimize_physics_tests PRIVATE gaittrust::core
    nlohmann_json::nlohmann_json GTest::gtest_main gaittrust_warnings)
  target_compile_definitions(gaittrust_optimize_physics_tests PRIVATE
    GAITTRUST_CLI="$<TARGET_FILE:gaittrust>" GAITTRUST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(gaittrust_optimize_physics_tests gaittrust gaittrust-optimize gaittrust-physics)
  gaittrust_discover_tests(gaittrust_optimize_physics_tests LABEL physics DISCOVERY_TIMEOUT 60)
endif()
