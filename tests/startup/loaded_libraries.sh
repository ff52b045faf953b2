#!/usr/bin/env bash
# Commands that read no bag load no ROS, Boost, OpenCV or VTK library (issue 21): the dynamic
# loader's own record (LD_DEBUG=files) of every file the process maps, dlopen'ed ones included.
# A bag command must load rosbag through its plug-in (so the check sees what dlopen brings).
set -u
cli=$1 gait=$2
# console_bridge is not in the list since issue 22: urdfdom (URDF robots, linked by core) logs
# through it, so every command maps it with liburdfdom_model and libtinyxml (27 -> 30 objects,
# docs/performance.md); it no longer tells that ROS was loaded.
unwanted='lib(rosbag|roscpp|rostime|cpp_common|roslz4|boost_|opencv_|vtk)'
fail=0
loaded() {  # the shared objects one run maps, one name a line
  LD_DEBUG=files "$cli" "$@" 2>&1 >/dev/null | sed -n 's/.*file=\([^ ;]*\).*/\1/p' | sort -u
}
for args in "--version" "trust --gait $gait --threshold-deg 15" "curve --gait $gait --samples 50"; do
  # shellcheck disable=SC2086
  libs=$(loaded $args)
  count=$(printf '%s\n' "$libs" | grep -c .)
  bad=$(printf '%s\n' "$libs" | grep -E "$unwanted")
  if [ -n "$bad" ]; then
    echo "FAIL: gaittrust $args loads: $(echo $bad)"
    fail=1
  else
    echo "ok: gaittrust $args maps $count shared objects, none of ROS, Boost, OpenCV, VTK"
  fi
done
# An MCAP file (a ROS 2 bag) is read by core's own reader: no plug-in, no ROS, even for --bag.
mcap="$(dirname "$(dirname "$(dirname "$gait")")")/tests/data/mcap/ros2_lab_snake.mcap"
libs=$(loaded curve --bag "$mcap" --joint-topic /joint_states --robot-topic /robot_description)
bad=$(printf '%s\n' "$libs" | grep -E "$unwanted|gaittrust_bag_rosbag")
if [ -n "$bad" ] || ! printf '%s\n' "$libs" | grep -q libzstd; then
  echo "FAIL: curve --bag FILE.mcap loads $(echo $bad) (or no libzstd)"
  fail=1
else
  echo "ok: curve --bag FILE.mcap maps no ROS library and no rosbag plug-in"
fi
if [ "${3:-}" = with-rosbag ]; then
  libs=$(loaded replay --bag /nonexistent.bag --pose-topic /p --phase-topic /ph --trust x)
  if printf '%s\n' "$libs" | grep -q librosbag_storage; then
    echo "ok: a bag command loads librosbag_storage (through the plug-in)"
  else
    echo "FAIL: a bag command did not load librosbag_storage: $(echo $libs)"
    fail=1
  fi
fi
exit $fail
