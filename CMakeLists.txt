cmake_minimum_required(VERSION 3.25)
# C is enabled because Debian's VTK config needs it (its MPI::MPI_C target).
project(gaittrust VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GAITTRUST_BUILD_TESTS "Build the GoogleTest suite" ON)
option(GAITTRUST_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(GAITTRUST_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" OFF)
option(GAITTRUST_TEST_INSTALL "Test cmake --install with a find_package consumer" ON)
# The simulated Kinect experiment (VTK, OpenCV): the sanitizer stage of CI builds without it.
option(GAITTRUST_BUILD_PYTHON "Build the Python module (pybind11)" ON)
option(GAITTRUST_BUILD_SIMULATOR "Build gaittrust-simulate and its tests (VTK, OpenCV)" ON)
option(GAITTRUST_BUILD_ROS "ROS 1 rosbag input and the gaittrust_gate node, where Debian's ROS 1 is found" ON)
option(GAITTRUST_BUILD_PHYSICS "Locomotion physics (gaittrust locomote) on MuJoCo, where libmujoco-dev is found" ON)

include(GNUInstallDirs)

# ccache when present (CI installs it; a build without it is the same build, only colder).
find_program(GAITTRUST_CCACHE ccache)
if(GAITTRUST_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_C_COMPILER_LAUNCHER ${GAITTRUST_CCACHE})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${GAITTRUST_CCACHE})
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.9 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
if(GAITTRUST_BUILD_PYTHON)
  # Debian's python3 (its numpy is python3-numpy), not whichever python3 is first on PATH.
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python for the module and its tests")
  endif()
  find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
endif()

# Unity batches for core and the targets whose files share heavy header-only code (CLI11's
# function bodies, gtest, nlohmann/json, Eigen): compiling it once per batch instead of once per
# file. Measured (CPU s, g++ -O3): four cmd_*.cpp files 34.7 apart, 10.5 as one batch; four CLI
# test files 41 apart, 28 as one. OFF compiles file by file (faster rebuilds of one file;
# finding a compile error).
option(GAITTRUST_UNITY "Compile core, the CLI and the test executables in unity batches" ON)
function(gaittrust_unity target)
  if(GAITTRUST_UNITY)
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
    # In a batch a test file is no longer the main file, and GCC then warns that its test classes
    # derive from types of its anonymous namespace, as it would in a header.
    target_compile_options(${target} PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-subobject-linkage>)
  endif()
endfunction()

# Warnings for our own targets only.
add_library(gaittrust_warnings INTERFACE)
target_compile_options(gaittrust_warnings INTERFACE -Wall -Wextra -Wpedantic)

add_subdirectory(core)
add_subdirectory(render)
add_subdirectory(ros)
add_subdirectory(physics)
add_subdirectory(app)

if(GAITTRUST_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(GAITTRUST_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()

# Package config so robot code can find_package(gaittrust) and link gaittrust::core.
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/gaittrustConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/gaittrustConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/gaittrust)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/gaittrustConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(EXPORT gaittrustTargets NAMESPACE gaittrust:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/gaittrust)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/gaittrustConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/gaittrustConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/gaittrust)
install(DIRECTORY assets/gaits DESTINATION ${CMAKE_INSTALL_DATADIR}/gaittrust)
# The same for pkg-config users, next to the CMake package: lib/pkgconfig/gaittrust.pc, with the
# prefix found from the file's own place (${pcfiledir}), so `cmake --install --prefix P` works.
file(RELATIVE_PATH GAITTRUST_PC_TO_PREFIX /root/${CMAKE_INSTALL_LIBDIR}/pkgconfig /root)
configure_file(cmake/gaittrust.pc.in ${CMAKE_CURRENT_BINARY_DIR}/gaittrust.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/gaittrust.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
