#!/usr/bin/env bash
# Commands that read no bag load no ROS, Boost, OpenCV or VTK library, and commands that run no
# physics no MuJoCo (issue 21): the dynamic loader's own record (LD_DEBUG=files) of every file the
# process maps, dlopen'ed ones and exec'ed programs' included. A bag command must load rosbag
# through its plug-in and a locomote run libmujoco (so the check sees what is loaded on demand).
#   loaded_libraries.sh GAITTRUST GAIT_FILE [with-rosbag] [with-physics]
set -u
cli=$1 gait=$2
with_rosbag=0 with_physics=0
for flag in "${@:3}"; do
  case $flag in
    with-rosbag) with_rosbag=1 ;;
    with-physics) with_physics=1 ;;
    *) echo "unknown flag $flag" && exit 2 ;;
  esac
done
# console_bridge is not in the list since issue 22: urdfdom (URDF robots, linked by core) logs
# through it, so every command maps it with liburdfdom_model and libtinyxml (27 -> 30 objects,
# docs/performance.md); it no longer tells that ROS was loaded.
unwanted='lib(rosbag|roscpp|rostime|cpp_common|roslz4|boost_|opencv_|vtk|mujoco)'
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
    echo "ok: gaittrust $args maps $count shared objects, none of ROS, Boost, OpenCV, VTK, MuJoCo"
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
if [ $with_rosbag = 1 ]; then
  libs=$(loaded replay --bag /nonexistent.bag --pose-topic /p --phase-topic /ph --trust x)
  if printf '%s\n' "$libs" | grep -q librosbag_storage; then
    echo "ok: a bag command loads librosbag_storage (through the plug-in)"
  else
    echo "FAIL: a bag command did not load librosbag_storage: $(echo $libs)"
    fail=1
  fi
fi
if [ $with_physics = 1 ]; then
  out=$(mktemp -d)
  libs=$(loaded locomote --preset sidewind --cycles 0.05 --out "$out/run")
  if printf '%s\n' "$libs" | grep -q libmujoco && [ -f "$out/run/report.json" ]; then
    echo "ok: a locomote run loads libmujoco"
  else
    echo "FAIL: a locomote run did not load libmujoco (or wrote no report): $(echo $libs)"
    fail=1
  fi
  rm -rf "$out"
fi
exit $fail
