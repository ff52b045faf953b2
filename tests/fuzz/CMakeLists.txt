# libFuzzer targets for the readers (configure with CXX=clang++ -DGAITTRUST_BUILD_FUZZERS=ON;
# .ci/run builds them and runs each briefly on the seed corpus in corpus/).
foreach(target fuzz_gait_reader fuzz_trust_reader fuzz_trajectory_reader fuzz_g2o_reader
    fuzz_phase_log_reader fuzz_vertex_stamps_reader fuzz_ply_reader fuzz_scene_reader
    fuzz_session_reader fuzz_simulation_report_reader fuzz_urdf_reader fuzz_joint_log_reader
    fuzz_mcap_reader)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE gaittrust::core)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
