add_executable(gaittrust_unit_tests
  test_conventions.cpp
  test_trust.cpp
  test_parameter_registry.cpp
  test_trust_rule_codec.cpp
  test_sweep.cpp
  test_io_errors.cpp
  test_roundtrip.cpp
  test_cli.cpp
  test_metrics.cpp
  test_pose_graph.cpp
  test_gating.cpp
  test_graph_gating.cpp
  test_graph_optimizer.cpp
  test_motion_model.cpp
  test_recorded_curve.cpp
  test_replay_inputs.cpp
  test_command_outputs.cpp
  test_tokens.cpp
  test_bounded_reads.cpp
  test_build_without_physics.cpp
  test_scene_file.cpp
  test_atomic_file.cpp
  test_timing_design.cpp test_timing_file.cpp
  test_timing_fine_limit.cpp test_servo_feasible_timing.cpp
  test_reader_strictness.cpp
  test_output_safety.cpp
  test_ros_parameter_files.cpp
  test_replay_optimization.cpp
  test_evo_metrics.cpp
  test_evo_cli.cpp
  test_ply_binary.cpp
  test_curve_spikes.cpp
  test_yaml_documents.cpp
  test_first_use.cpp
  test_robot_chain.cpp
  test_joint_log.cpp
  test_urdf_robot.cpp
  test_cli_robot.cpp
  test_mcap_reader.cpp
  test_cli_mcap.cpp

  test_builtin_urdf.cpp
  test_gait_fit.cpp
)
target_link_libraries(gaittrust_unit_tests PRIVATE gaittrust::core nlohmann_json::nlohmann_json GTest::gtest_main gaittrust_warnings)
# The tokenizer test reads core's private io/tokens.hpp.
target_include_directories(gaittrust_unit_tests PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
target_compile_definitions(gaittrust_unit_tests PRIVATE
  GAITTRUST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  GAITTRUST_CLI="$<TARGET_FILE:gaittrust>"
  GAITTRUST_PROJECT_VERSION="${PROJECT_VERSION}"
  GAITTRUST_HAVE_SIMULATOR=$<BOOL:${GAITTRUST_BUILD_SIMULATOR}>
  GAITTRUST_HAVE_PHYSICS=$<BOOL:${GAITTRUST_PHYSICS_FOUND}>)
# The help test runs `gaittrust simulate --help`, which runs gaittrust-simulate.
add_dependencies(gaittrust_unit_tests gaittrust)
if(GAITTRUST_BUILD_SIMULATOR)
  add_dependencies(gaittrust_unit_tests gaittrust-simulate)
endif()
gaittrust_unity(gaittrust_unit_tests)
gaittrust_discover_tests(gaittrust_unit_tests LABEL unit DISCOVERY_TIMEOUT 60)

# Code that runs threads, small enough for CI's ThreadSanitizer build (docs/testing.md).
add_executable(gaittrust_thread_tests test_sweep_threads.cpp)
target_link_libraries(gaittrust_thread_tests PRIVATE gaittrust::core GTest::gtest_main gaittrust_warnings)
gaittrust_discover_tests(gaittrust_thread_tests LABEL unit THREADS ".")
