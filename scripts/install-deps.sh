#!/usr/bin/env bash
# Installs the Debian 12 packages gaittrust builds and tests with, if any is missing.
set -euo pipefail
packages=(
  build-essential cmake pkg-config git ccache ninja-build
  libeigen3-dev nlohmann-json3-dev libcli11-dev libyaml-cpp-dev libceres-dev
  python3-rosparam python3-rosmaster python3-rospy python3-numpy python3-yaml
  pybind11-dev python3-dev python3-dask python3-distributed
  python3-jsonschema
  libroscpp-dev librosbag-storage-dev libstd-msgs-dev libsensor-msgs-dev libgeometry-msgs-dev
  python3-rosbag python3-std-msgs python3-sensor-msgs python3-geometry-msgs python3-nav-msgs
  python3-tf2-msgs
  liburdfdom-dev libmujoco-dev libpagmo-dev
  libzstd-dev liblz4-dev python3-zstandard python3-lz4
  libgtest-dev libgmock-dev libbenchmark-dev
  clang libclang-rt-14-dev
  libimgui-dev libglfw3-dev libgl-dev libstb-dev fonts-dejavu-core
  xvfb xauth libgl1-mesa-dri xdotool
  libglib2.0-dev dbus-daemon
)
# The simulated Kinect experiment (VTK rendering, OpenCV odometry), installed with their
# recommended packages: VTK's CMake package refers to several of them (MPI, HDF5, ...).
with_recommends=(libvtk9-dev libopencv-dev)
missing=() missing_rec=()
installed() { dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q "install ok installed"; }
for p in "${packages[@]}"; do installed "$p" || missing+=("$p"); done
for p in "${with_recommends[@]}"; do installed "$p" || missing_rec+=("$p"); done
if [ ${#missing[@]} -eq 0 ] && [ ${#missing_rec[@]} -eq 0 ]; then
  exit 0
fi
echo "Installing: ${missing[*]} ${missing_rec[*]}" >&2
sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
if [ ${#missing[@]} -gt 0 ]; then
  $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
if [ ${#missing_rec[@]} -gt 0 ]; then
  $sudo apt-get install -y -qq "${missing_rec[@]}"
fi
