# Physical sanity of the locomotion model (issue 23 section 3, docs/physics.md), label `physics`:
# a few simulated seconds each, run by the suite stage of CI (not the sanitizer stage's -L unit).
add_executable(gaittrust_physics_tests test_physical_sanity.cpp test_locomote_cli.cpp
  test_body_model.cpp test_servo_fit.cpp test_locomotion_figure.cpp test_locomotion_cancel.cpp)
gaittrust_unity(gaittrust_physics_tests)
target_link_libraries(gaittrust_physics_tests PRIVATE gaittrust_physics gaittrust::core gaittrust::render
  nlohmann_json::nlohmann_json GTest::gtest_main gaittrust_warnings)
target_compile_definitions(gaittrust_physics_tests PRIVATE
  GAITTRUST_CLI="$<TARGET_FILE:gaittrust>" GAITTRUST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(gaittrust_physics_tests gaittrust)
# The cancel flag is set from another thread: ThreadSanitizer runs those (label threads).
gaittrust_discover_tests(gaittrust_physics_tests LABEL physics DISCOVERY_TIMEOUT 60
  THREADS "^LocomotionCancel[.]")
