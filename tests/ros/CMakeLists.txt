# Trust tables loaded by the real ROS 1 tooling (Debian's python3-rosparam) and checked against the
# ROS 2 parameter-file rules. Exit 77 (rosparam not importable) counts as skipped.
add_test(NAME ros_parameter_files
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_rosparam_load.py
          $<TARGET_FILE:gaittrust> ${PROJECT_SOURCE_DIR}/assets/gaits/lateral_undulation.gait.json)
set_tests_properties(ros_parameter_files PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 60)
