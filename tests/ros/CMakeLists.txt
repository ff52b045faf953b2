# Trust tables loaded by the real ROS 1 tooling (Debian's python3-rosparam) and checked against the
# ROS 2 parameter-file rules (trust and timing tables). Exit 77 (rosparam not importable) counts as skipped.
add_test(NAME ros_parameter_files
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_rosparam_load.py
          $<TARGET_FILE:gaittrust> ${PROJECT_SOURCE_DIR}/assets/gaits/lateral_undulation.gait.json)
set_tests_properties(ros_parameter_files PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 60)

# rosbag input: bags written by Debian's python3-rosbag, read by replay, ate and rpe (skipped,
# 77, when the Python modules are missing or the CLI was built without rosbag support).
add_test(NAME ros_bag_input
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_bag_input.py
          $<TARGET_FILE:gaittrust> ${PROJECT_SOURCE_DIR}/tests/data
          ${PROJECT_SOURCE_DIR}/assets/gaits/lateral_undulation.gait.json)
set_tests_properties(ros_bag_input PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 240)

# curve --bag --joint-topic: JointState bags written by python3-rosbag from the lab snake's log
# must give the curve its CSV gives, byte for byte (skipped, 77, without the Python modules).
add_test(NAME ros_bag_joint_log
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_bag_joint_log.py
          $<TARGET_FILE:gaittrust> ${PROJECT_SOURCE_DIR}/tests/data)
set_tests_properties(ros_bag_joint_log PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)

# The gaittrust_gate node against a real rosmaster on a free port, fed by rospy.
if(TARGET gaittrust_gate)
  add_test(NAME ros_gate_node
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_gate_node.py
            $<TARGET_FILE:gaittrust_gate> $<TARGET_FILE:gaittrust>
            ${PROJECT_SOURCE_DIR}/assets/gaits/lateral_undulation.gait.json)
  set_tests_properties(ros_gate_node PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
  # `--help` answers without a rosmaster (before ros::init, which would wait for one): exit 0 and
  # the usage naming the parameters on stdout.
  add_test(NAME ros_gate_help
    COMMAND sh -c "out=$(timeout 10 \"$0\" --help) && printf '%s' \"$out\" | grep -q '~trust_file' && printf '%s' \"$out\" | grep -q '^usage: gaittrust_gate'"
            $<TARGET_FILE:gaittrust_gate>)
  set_tests_properties(ros_gate_help PROPERTIES TIMEOUT 30)
endif()

# The message decoding of the bag reader, without a bag (a build with rosbag support).
if(GAITTRUST_ROSBAG_FOUND)
  add_executable(gaittrust_bag_message_tests test_bag_messages.cpp
    ${PROJECT_SOURCE_DIR}/ros/bag/src/bag_messages.cpp)
  target_include_directories(gaittrust_bag_message_tests PRIVATE ${PROJECT_SOURCE_DIR}/ros/bag/src)
  target_link_libraries(gaittrust_bag_message_tests PRIVATE gaittrust::core GTest::gtest_main
    gaittrust_warnings)
  gtest_discover_tests(gaittrust_bag_message_tests DISCOVERY_TIMEOUT 60)
endif()
gaittrust_label_directory_tests(ros)
