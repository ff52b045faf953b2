# What a command maps at start: no ROS, Boost, OpenCV or VTK unless it reads a bag, no MuJoCo
# unless it runs physics.
set(rosbag_arg "")
if(GAITTRUST_ROSBAG_FOUND)
  set(rosbag_arg with-rosbag)
endif()
set(physics_arg "")
if(GAITTRUST_PHYSICS_FOUND)
  set(physics_arg with-physics)
endif()
add_test(NAME startup_loaded_libraries
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/loaded_libraries.sh $<TARGET_FILE:gaittrust>
          ${PROJECT_SOURCE_DIR}/assets/gaits/sidewind.gait.json ${rosbag_arg} ${physics_arg})
set_tests_properties(startup_loaded_libraries PROPERTIES LABELS unit TIMEOUT 60)
