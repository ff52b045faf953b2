# ROS 1 adapters, outside core (which stays ROS-free): the rosbag reader library linked into the
# CLI, and the gaittrust_gate node. Both use Debian 12's ROS 1 packages when CMake finds them
# (librosbag-storage-dev; libroscpp-dev with libsensor-msgs-dev); GAITTRUST_BUILD_ROS=OFF builds
# neither, and the CLI's --bag options then say it was built without rosbag support.
set(GAITTRUST_ROSBAG_FOUND OFF)
set(GAITTRUST_ROSCPP_FOUND OFF)
if(GAITTRUST_BUILD_ROS)
  # Debian's ROS 1 CMake files run ament's Python helpers, which need Debian's Python (with its
  # ament_package module), not whichever python3 comes first on PATH.
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(rosbag_storage QUIET NO_MODULE)
  find_package(roscpp_serialization QUIET NO_MODULE)
  if(rosbag_storage_FOUND AND roscpp_serialization_FOUND)
    set(GAITTRUST_ROSBAG_FOUND ON)
  endif()
  find_package(roscpp QUIET NO_MODULE)
  find_package(sensor_msgs QUIET NO_MODULE)
  find_package(geometry_msgs QUIET NO_MODULE)
  find_package(std_msgs QUIET NO_MODULE)
  if(roscpp_FOUND AND sensor_msgs_FOUND AND geometry_msgs_FOUND AND std_msgs_FOUND)
    set(GAITTRUST_ROSCPP_FOUND ON)
  endif()
endif()
message(STATUS "gaittrust: rosbag input ${GAITTRUST_ROSBAG_FOUND}, ROS node ${GAITTRUST_ROSCPP_FOUND}")
set(GAITTRUST_ROSBAG_FOUND ${GAITTRUST_ROSBAG_FOUND} PARENT_SCOPE)
set(GAITTRUST_ROSCPP_FOUND ${GAITTRUST_ROSCPP_FOUND} PARENT_SCOPE)

# The bag readers (bag/include/gaittrust/bag/bag_reader.hpp), always built. With rosbag_storage,
# the readers live in a plug-in (a MODULE, the only thing that links rosbag and its Boost) that
# the CLI loads with dlopen on its first bag read, so commands that read no bag load no ROS
# library (docs/performance.md). Without it they throw "built without rosbag support".
if(GAITTRUST_ROSBAG_FOUND)
  add_library(gaittrust_bag_rosbag MODULE bag/src/bag_reader_rosbag.cpp bag/src/bag_messages.cpp
    bag/src/bag_record_lengths.cpp bag/src/bag_plugin_entry.cpp)
  target_include_directories(gaittrust_bag_rosbag PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/bag/include)
  target_include_directories(gaittrust_bag_rosbag SYSTEM PRIVATE ${rosbag_storage_INCLUDE_DIRS}
    ${roscpp_serialization_INCLUDE_DIRS})
  target_link_libraries(gaittrust_bag_rosbag PRIVATE gaittrust::core ${rosbag_storage_LIBRARIES}
    ${roscpp_serialization_LIBRARIES} gaittrust_warnings)
  # Only the entry table is exported; core's copy inside stays the plug-in's own.
  set_target_properties(gaittrust_bag_rosbag PROPERTIES CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib/gaittrust)
  install(TARGETS gaittrust_bag_rosbag LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/gaittrust)

  file(RELATIVE_PATH plugin_dir_from_bindir ${CMAKE_INSTALL_FULL_BINDIR}
    ${CMAKE_INSTALL_FULL_LIBDIR}/gaittrust)
  add_library(gaittrust_bag STATIC bag/src/bag_reader_plugin.cpp)
  target_compile_definitions(gaittrust_bag PRIVATE
    GAITTRUST_BAG_PLUGIN_FROM_BINDIR="${plugin_dir_from_bindir}/$<TARGET_FILE_NAME:gaittrust_bag_rosbag>"
    GAITTRUST_BAG_PLUGIN_BUILD_PATH="$<TARGET_FILE:gaittrust_bag_rosbag>")
  target_link_libraries(gaittrust_bag PRIVATE ${CMAKE_DL_LIBS})
  # Programs that read bags need the plug-in built beside them.
  add_dependencies(gaittrust_bag gaittrust_bag_rosbag)
else()
  add_library(gaittrust_bag STATIC bag/src/bag_reader_none.cpp)
endif()
target_include_directories(gaittrust_bag PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/bag/include)
target_link_libraries(gaittrust_bag PUBLIC gaittrust::core PRIVATE gaittrust_warnings)

# The node that gates camera frames by the trust table (docs/ros.md).
if(GAITTRUST_ROSCPP_FOUND)
  # The decision (core, C++20) and the node (C++17: Debian's generated message headers use
  # std::allocator<void>::rebind, which C++20 removed).
  add_library(gaittrust_frame_gate STATIC gate/frame_gate.cpp)
  target_link_libraries(gaittrust_frame_gate PRIVATE gaittrust::core gaittrust_warnings)
  add_executable(gaittrust_gate gate/gaittrust_gate.cpp gate/gate_parameters.cpp)
  set_target_properties(gaittrust_gate PROPERTIES CXX_STANDARD 17)
  target_include_directories(gaittrust_gate SYSTEM PRIVATE ${roscpp_INCLUDE_DIRS}
    ${sensor_msgs_INCLUDE_DIRS} ${geometry_msgs_INCLUDE_DIRS} ${std_msgs_INCLUDE_DIRS})
  target_link_libraries(gaittrust_gate PRIVATE gaittrust_frame_gate ${roscpp_LIBRARIES}
    ${sensor_msgs_LIBRARIES} ${geometry_msgs_LIBRARIES} ${std_msgs_LIBRARIES} gaittrust_warnings)
  install(TARGETS gaittrust_gate RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
