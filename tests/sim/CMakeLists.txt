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
  ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0" TIMEOUT 900)
