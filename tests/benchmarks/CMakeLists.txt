# Speed is measured here and reported in docs/performance.md, never asserted in a test.
find_package(benchmark REQUIRED)
# Measured at the build type's own optimisation, not the test code's (tests/CMakeLists.txt).
set_directory_properties(PROPERTIES COMPILE_OPTIONS "")
add_executable(gaittrust_benchmarks bench_curve.cpp bench_chain_curve.cpp bench_replay.cpp
  bench_trust_table.cpp bench_graph_optimizer.cpp bench_json_readers.cpp)
target_link_libraries(gaittrust_benchmarks PRIVATE gaittrust::core benchmark::benchmark gaittrust_warnings)
# The graph optimiser's benchmarks read the shipped graphs in tests/data.
target_compile_definitions(gaittrust_benchmarks PRIVATE GAITTRUST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The Gait timing panel's per-frame cost (the workbench's TimingModel, in the GUI library).
target_sources(gaittrust_benchmarks PRIVATE bench_timing_design.cpp)
target_link_libraries(gaittrust_benchmarks PRIVATE gaittrust_gui_lib)
# The synthetic inputs of the whole-process replay measurements (replay_speed.sh).
add_executable(gaittrust_make_bench_data make_bench_data.cpp)
target_link_libraries(gaittrust_make_bench_data PRIVATE gaittrust::core gaittrust_warnings)
# Locomotion on MuJoCo (physics/): its own program, so the other benchmarks need no MuJoCo.
if(GAITTRUST_PHYSICS_FOUND)
  add_executable(gaittrust_physics_benchmarks bench_locomotion.cpp)
  target_link_libraries(gaittrust_physics_benchmarks PRIVATE gaittrust_physics benchmark::benchmark
    gaittrust_warnings)
endif()
