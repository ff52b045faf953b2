# The simulation's parts as a library (gaittrust_sim): noise model, point map, frame schedule. No
# rendering, so no display needed.
add_executable(gaittrust_sim_unit_tests test_kinect_noise.cpp test_point_map.cpp
  test_frame_schedule.cpp test_simulation_report.cpp test_sampled_camera_path.cpp)
target_link_libraries(gaittrust_sim_unit_tests PRIVATE gaittrust_sim nlohmann_json::nlohmann_json
  GTest::gtest_main gaittrust_warnings)
target_compile_definitions(gaittrust_sim_unit_tests PRIVATE
  GAITTRUST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gaittrust_unity(gaittrust_sim_unit_tests)
gaittrust_discover_tests(gaittrust_sim_unit_tests LABEL sim)

# The simulated Kinect experiment, run for real: VTK needs an X display, so under xvfb-run.
add_executable(gaittrust_sim_tests test_simulation.cpp)
target_link_libraries(gaittrust_sim_tests PRIVATE gaittrust::core nlohmann_json::nlohmann_json
  GTest::gtest_main gaittrust_warnings)
target_compile_definitions(gaittrust_sim_tests PRIVATE
  GAITTRUST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  GAITTRUST_CLI="$<TARGET_FILE:gaittrust>")
add_dependencies(gaittrust_sim_tests gaittrust gaittrust-simulate)
# One ctest entry: the binary runs under one Xvfb (leak checks off for Mesa, as for the GUI tests).
add_test(NAME simulate_kinect_experiment
  COMMAND xvfb-run -a -s "-screen 0 1280x800x24" $<TARGET_FILE:gaittrust_sim_tests>)
set_tests_properties(simulate_kinect_experiment PROPERTIES
  ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0" TIMEOUT 900 LABELS "sim;slow")

# simulate --motion physics against locomote (both programs), under xvfb-run as above. Without
# MuJoCo it checks that --motion physics is refused.
add_executable(gaittrust_sim_physics_tests test_simulate_physics.cpp)
target_link_libraries(gaittrust_sim_physics_tests PRIVATE gaittrust::core nlohmann_json::nlohmann_json
  GTest::gtest_main gaittrust_warnings)
target_compile_definitions(gaittrust_sim_physics_tests PRIVATE
  GAITTRUST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  GAITTRUST_CLI="$<TARGET_FILE:gaittrust>"
  GAITTRUST_HAS_PHYSICS=$<BOOL:${GAITTRUST_PHYSICS_FOUND}>)
add_dependencies(gaittrust_sim_physics_tests gaittrust gaittrust-simulate gaittrust-physics)
add_test(NAME simulate_physics
  COMMAND xvfb-run -a -s "-screen 0 1280x800x24" $<TARGET_FILE:gaittrust_sim_physics_tests>)
set_tests_properties(simulate_physics PROPERTIES
  ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0" TIMEOUT 900 LABELS "sim;physics")
