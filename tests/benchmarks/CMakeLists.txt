# Speed is measured here and reported in docs/performance.md, never asserted in a test.
find_package(benchmark REQUIRED)
add_executable(gaittrust_benchmarks bench_curve.cpp)
target_link_libraries(gaittrust_benchmarks PRIVATE gaittrust::core benchmark::benchmark gaittrust_warnings)
