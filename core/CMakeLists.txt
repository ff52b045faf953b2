# gaittrust_core: no window, no OpenGL, no file dialog (architecture.md).
set(GAITTRUST_LOOKUP_HEADER ${CMAKE_CURRENT_SOURCE_DIR}/include/gaittrust/trust/trust_lookup.hpp)
# The cpp trust-table writer embeds trust_lookup.hpp verbatim, so the emitted header stands alone.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${GAITTRUST_LOOKUP_HEADER})
file(READ ${GAITTRUST_LOOKUP_HEADER} GAITTRUST_LOOKUP_SOURCE)
configure_file(src/io/trust_lookup_source.cpp.in
  ${CMAKE_CURRENT_BINARY_DIR}/generated/trust_lookup_source.cpp @ONLY)
# The cpp timing-table writer embeds timing_lookup.hpp the same way.
set(GAITTRUST_TIMING_LOOKUP_HEADER ${CMAKE_CURRENT_SOURCE_DIR}/include/gaittrust/timing/timing_lookup.hpp)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${GAITTRUST_TIMING_LOOKUP_HEADER})
file(READ ${GAITTRUST_TIMING_LOOKUP_HEADER} GAITTRUST_TIMING_LOOKUP_SOURCE)
configure_file(src/io/timing_lookup_source.cpp.in
  ${CMAKE_CURRENT_BINARY_DIR}/generated/timing_lookup_source.cpp @ONLY)
# <gaittrust/version.hpp> carries the top-level project(VERSION) to the code.
configure_file(src/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/include/gaittrust/version.hpp
  @ONLY)

add_library(gaittrust_core
  src/error.cpp
  src/model/gait.cpp
  src/model/presets.cpp
  src/model/kinematics.cpp
  src/model/virtual_chassis.cpp
  src/model/pose.cpp
  src/model/curve.cpp
  src/model/robot_chain.cpp
  src/model/chain_curve.cpp
  src/model/curve_kernel.cpp
  src/model/curve_spikes.cpp
  src/trust/trust.cpp
  src/trust/untrusted_table.cpp
  src/trust/intervals.cpp
  src/model/parameter_registry.cpp
  src/trust/rule_parameters.cpp
  src/timing/timing_parameters.cpp
  src/trust/sweep.cpp
  src/timing/timing.cpp
  src/timing/timing_table.cpp src/timing/timing_design.cpp src/text/key_value_line.cpp src/io/timing_file.cpp src/io/timing_file_cpp.cpp src/io/timing_file_yaml.cpp ${CMAKE_CURRENT_BINARY_DIR}/generated/timing_lookup_source.cpp
  src/timing/timing_settings.cpp
  src/timing/joint_speed_need.cpp src/timing/servo_feasible_timing.cpp src/timing/timing_servo_check.cpp
  src/slam/trajectory.cpp
  src/slam/metrics.cpp
  src/slam/evo_metrics.cpp
  src/text/python_float.cpp
  src/text/npy_array.cpp
  src/text/zip_archive.cpp
  src/io/evo_result_file.cpp
  src/io/trajectory_file.cpp
  src/slam/pose_graph.cpp
  src/io/g2o_file.cpp
  src/slam/phase_log.cpp
  src/slam/gating.cpp
  src/slam/vertex_trajectory.cpp
  src/slam/graph_algebra.cpp
  src/slam/graph_gating.cpp
  src/slam/replay.cpp
  src/slam/graph_optimizer.cpp
  src/io/g2o_line_numbers.cpp
  src/io/optimization_json.cpp
  src/io/replay_inputs.cpp
  src/sim/motion_model.cpp
  src/sim/scene.cpp
  src/sim/simulation_folder.cpp
  src/io/simulation_report_file.cpp
  src/io/metrics_json.cpp
  src/io/replay_report.cpp
  src/io/scene_file.cpp
  src/io/phase_log_file.cpp
  src/io/vertex_stamps.cpp
  src/io/point_cloud_file.cpp
  src/text/atomic_file.cpp
  src/text/output_path.cpp
  src/text/live_temporaries.cpp
  src/text/text_file.cpp
  src/text/number_format.cpp
  src/text/tokens.cpp
  src/text/json_reader.cpp
  src/text/nesting_limit.cpp
  src/io/gait_file.cpp
  src/io/session_file.cpp
  src/io/trust_rule_codec.cpp
  src/io/trust_document.cpp
  src/io/table_file.cpp
  src/io/trust_file.cpp
  src/io/trust_file_csv.cpp
  src/io/trust_file_yaml.cpp
  src/text/yaml_document.cpp
  src/io/trust_file_cpp.cpp
  src/text/cpp_identifier.cpp
  src/io/curve_csv.cpp
  src/slam/recorded_curve.cpp
  src/slam/joint_log_curve.cpp
  src/slam/gait_fit.cpp
  src/io/recorded_curve_csv.cpp
  src/io/joint_log_file.cpp
  src/io/joint_log_curve_csv.cpp
  src/io/urdf_robot.cpp
  src/io/bag_topic_rows.cpp
  src/io/mcap_file.cpp
  src/io/ros2_messages.cpp
  src/io/mcap_topics.cpp

  src/io/builtin_urdf.cpp
  src/io/gait_fit_report.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/generated/trust_lookup_source.cpp
)
add_library(gaittrust::core ALIAS gaittrust_core)
gaittrust_unity(gaittrust_core)
set_target_properties(gaittrust_core PROPERTIES EXPORT_NAME core POSITION_INDEPENDENT_CODE ON)
target_include_directories(gaittrust_core
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
         $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# Ceres (Levenberg-Marquardt, sparse Cholesky) is private: no public header names it. A static
# core still hands it to consumers' links, so the package config finds it too.
find_package(Ceres 2.1 REQUIRED)
# urdfdom (URDF robots, io/urdf_robot.cpp only) is private the same way.
find_package(urdfdom REQUIRED)
# zstd and lz4 (MCAP chunks, io/mcap_file.cpp only) are private too; Debian's libzstd-dev and
# liblz4-dev, linked by name so a static core hands consumers plain -lzstd -llz4.
find_library(GAITTRUST_ZSTD_LIBRARY zstd REQUIRED)
find_library(GAITTRUST_LZ4_LIBRARY lz4 REQUIRED)
target_link_libraries(gaittrust_core
  PUBLIC Eigen3::Eigen Threads::Threads
  PRIVATE nlohmann_json::nlohmann_json yaml-cpp Ceres::ceres urdfdom::urdfdom_model zstd lz4
          $<BUILD_INTERFACE:gaittrust_warnings>)
target_compile_features(gaittrust_core PUBLIC cxx_std_20)

# The curve kernel alone gets fast-math: GCC calls libmvec's vector sin/cos only under
# __FAST_MATH__ (docs/performance.md). Readers that validate input never see it.
set_source_files_properties(src/model/curve_kernel.cpp PROPERTIES
  COMPILE_OPTIONS "-O3;-ffast-math;-fopenmp-simd;$<$<CXX_COMPILER_ID:Clang>:-Wno-pass-failed>")

install(TARGETS gaittrust_core EXPORT gaittrustTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/generated/include/gaittrust/version.hpp
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/gaittrust)
# gaittrust_vision is not installed (only the simulation uses it), so neither is its header.
install(DIRECTORY include/gaittrust DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  PATTERN vision EXCLUDE)

# RGB-D visual odometry for the simulated Kinect experiment: a library of its own, so
# gaittrust::core users need no OpenCV.
if(GAITTRUST_BUILD_SIMULATOR)
find_package(OpenCV REQUIRED COMPONENTS core features2d calib3d)
add_library(gaittrust_vision STATIC src/vision/visual_odometry.cpp)
target_include_directories(gaittrust_vision PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(gaittrust_vision PUBLIC Eigen3::Eigen PRIVATE ${OpenCV_LIBS} gaittrust_warnings)
target_compile_features(gaittrust_vision PUBLIC cxx_std_20)
endif()
