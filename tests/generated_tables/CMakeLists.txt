# `gaittrust trust --format cpp` output compiled for real: as C++11 (what a robot controller may
# use) and in a test that compares every lookup with the library's TrustTable::evaluate.
set(gen ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(gaits ${PROJECT_SOURCE_DIR}/assets/gaits)
add_custom_command(
  OUTPUT ${gen}/sidewind_step.hpp ${gen}/slither_smooth.hpp ${gen}/slither_empty.hpp
  COMMAND ${CMAKE_COMMAND} -E make_directory ${gen}
  COMMAND gaittrust trust --gait ${gaits}/sidewind.gait.json --threshold-deg 14.36 --format cpp --out ${gen}/sidewind_step.hpp
  COMMAND gaittrust trust --gait ${gaits}/slither.gait.json --smooth 2 8 --max-speed-deg-s 400 --format cpp --out ${gen}/slither_smooth.hpp
  COMMAND gaittrust trust --gait ${gaits}/slither.gait.json --threshold-deg 0.1 --format cpp --out ${gen}/slither_empty.hpp
  DEPENDS gaittrust ${gaits}/sidewind.gait.json ${gaits}/slither.gait.json
  COMMENT "Generating C++ trust tables with gaittrust")
add_custom_target(gaittrust_generated_tables DEPENDS ${gen}/sidewind_step.hpp ${gen}/slither_smooth.hpp ${gen}/slither_empty.hpp)

add_library(gaittrust_tables_cxx11 OBJECT tables_cxx11.cpp tables_empty_cxx11.cpp)
set_target_properties(gaittrust_tables_cxx11 PROPERTIES CXX_STANDARD 11 CXX_EXTENSIONS OFF)
target_include_directories(gaittrust_tables_cxx11 PRIVATE ${gen})
# -O0: nothing is inlined, so two headers' functions of the same name reach the linker, which
# kept one body for both (slither's smooth table answered for slither's empty one) while the
# emitted functions had external linkage (fixed 2026-12-22: they are static inline).
target_compile_options(gaittrust_tables_cxx11 PRIVATE -Wall -Wextra -Wpedantic -Werror -O0)
add_dependencies(gaittrust_tables_cxx11 gaittrust_generated_tables)

add_executable(gaittrust_generated_table_tests test_generated_tables.cpp $<TARGET_OBJECTS:gaittrust_tables_cxx11>)
target_include_directories(gaittrust_generated_table_tests PRIVATE ${gen})
target_link_libraries(gaittrust_generated_table_tests PRIVATE gaittrust::core GTest::gtest_main gaittrust_warnings)
target_compile_definitions(gaittrust_generated_table_tests PRIVATE GAITTRUST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(gaittrust_generated_table_tests gaittrust_generated_tables)
gaittrust_discover_tests(gaittrust_generated_table_tests LABEL unit)

# `gaittrust timing --format cpp` likewise: compiled as C++11 and compared knot by knot and
# lookup by lookup with the JSON table the same command writes.
set(timing_args --threshold-deg 20 --blur-px 5 --cycles-per-s 1)
add_custom_command(
  OUTPUT ${gen}/sidewind_timing.hpp ${gen}/sidewind.timing.json ${gen}/slither_timing.hpp
    ${gen}/sidewind_timing_fast.hpp ${gen}/sidewind_fast.timing.json
  COMMAND ${CMAKE_COMMAND} -E make_directory ${gen}
  COMMAND gaittrust timing --gait ${gaits}/sidewind.gait.json ${timing_args} --format cpp --out ${gen}/sidewind_timing.hpp
  COMMAND gaittrust timing --gait ${gaits}/sidewind.gait.json ${timing_args} --out ${gen}/sidewind.timing.json
  COMMAND gaittrust timing --gait ${gaits}/slither.gait.json --window 0.02 --max-speed-deg-s 25 --average-cycles-per-s 0.5 --format cpp --out ${gen}/slither_timing.hpp
  COMMAND gaittrust timing --gait ${gaits}/sidewind.gait.json --threshold-deg 20 --blur-px 5 --cycles-per-s 2 --format cpp --out ${gen}/sidewind_timing_fast.hpp
  COMMAND gaittrust timing --gait ${gaits}/sidewind.gait.json --threshold-deg 20 --blur-px 5 --cycles-per-s 2 --out ${gen}/sidewind_fast.timing.json
  DEPENDS gaittrust ${gaits}/sidewind.gait.json ${gaits}/slither.gait.json
  COMMENT "Generating C++ timing tables with gaittrust")
add_custom_target(gaittrust_generated_timings DEPENDS ${gen}/sidewind_timing.hpp ${gen}/sidewind.timing.json ${gen}/slither_timing.hpp
  ${gen}/sidewind_timing_fast.hpp ${gen}/sidewind_fast.timing.json)
# timings_fast_cxx11.cpp: a second sidewind table (another rate) in its own translation unit, at
# -O0 as the trust tables above, so each must keep its own lookups.
add_library(gaittrust_timings_cxx11 OBJECT timings_cxx11.cpp timings_fast_cxx11.cpp)
set_target_properties(gaittrust_timings_cxx11 PROPERTIES CXX_STANDARD 11 CXX_EXTENSIONS OFF)
target_include_directories(gaittrust_timings_cxx11 PRIVATE ${gen})
target_compile_options(gaittrust_timings_cxx11 PRIVATE -Wall -Wextra -Wpedantic -Werror -O0)
add_dependencies(gaittrust_timings_cxx11 gaittrust_generated_timings gaittrust_generated_tables)
add_executable(gaittrust_generated_timing_tests test_generated_timings.cpp $<TARGET_OBJECTS:gaittrust_timings_cxx11>)
target_link_libraries(gaittrust_generated_timing_tests PRIVATE gaittrust::core GTest::gtest_main gaittrust_warnings)
target_compile_definitions(gaittrust_generated_timing_tests PRIVATE GAITTRUST_GENERATED_DIR="${gen}")
gaittrust_discover_tests(gaittrust_generated_timing_tests LABEL unit)
