"""README.md's short tour, every shell line as a new user types it, in an empty folder with the
files the tour assumes made first (est.tum, gt.tum, graph.g2o, graph.stamps from tests/data; run.bag
with Debian's python3-rosbag), then README's Python block there. Skipped, and said: the
gaittrust_gate line (it needs a running ROS master); the simulate line when the simulator was not
built; the bag lines when rosbag is not importable or the CLI has no rosbag support; the Python
block when the module was not built. The workbench line runs under xvfb-run and must still be
running after a few seconds (it is interactive); it is then stopped.

usage: test_readme_tour.py SOURCE_DIR BUILD_DIR"""
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time

SOURCE, BUILD = sys.argv[1], sys.argv[2]
CLI = os.path.join(BUILD, "app", "gaittrust")
GUI = os.path.join(BUILD, "app", "gaittrust-gui")
DATA = os.path.join(SOURCE, "tests", "data")
failures = []


def tour_lines():
    text = open(os.path.join(SOURCE, "README.md"), encoding="utf-8").read()
    section = text.split("## A short tour", 1)[1]
    block = re.search(r"```sh\n(.*?)```", section, re.S).group(1)
    lines, joined = [], ""
    for raw in block.splitlines():
        joined += raw[:-1] + " " if raw.endswith("\\") else raw
        if not raw.endswith("\\"):
            lines.append(joined.strip())
            joined = ""
    python = re.search(r"```python\n(.*?)```", section, re.S).group(1)
    return lines, python


def write_bag(path):
    """/odom (nav_msgs/Odometry) and /tf (map -> camera) of the estimate, /vicon/pose
    (geometry_msgs/PoseStamped) of the ground truth, /snake/phase (std_msgs/Float64)."""
    import rosbag
    import rospy
    from geometry_msgs.msg import PoseStamped, TransformStamped
    from nav_msgs.msg import Odometry
    from std_msgs.msg import Float64
    from tf2_msgs.msg import TFMessage

    def rows(name):
        for line in open(os.path.join(DATA, name)):
            if line.strip() and not line.startswith("#"):
                yield line.split()

    with rosbag.Bag(path, "w") as bag:
        for r in rows("freiburg1_xyz-rgbdslam.txt"):
            t = rospy.Time.from_sec(float(r[0]))
            x, y, z, qx, qy, qz, qw = map(float, r[1:])
            odom = Odometry()
            odom.header.stamp, odom.header.frame_id, odom.child_frame_id = t, "map", "camera"
            p = odom.pose.pose
            p.position.x, p.position.y, p.position.z = x, y, z
            p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w = qx, qy, qz, qw
            bag.write("/odom", odom, t=t)
            ts = TransformStamped()
            ts.header.stamp, ts.header.frame_id, ts.child_frame_id = t, "map", "camera"
            ts.transform.translation.x, ts.transform.translation.y = x, y
            ts.transform.translation.z = z
            ts.transform.rotation = p.orientation
            bag.write("/tf", TFMessage([ts]), t=t)
        for r in rows("freiburg1_xyz-groundtruth.txt"):
            t = rospy.Time.from_sec(float(r[0]))
            x, y, z, qx, qy, qz, qw = map(float, r[1:])
            m = PoseStamped()
            m.header.stamp, m.header.frame_id = t, "world"
            m.pose.position.x, m.pose.position.y, m.pose.position.z = x, y, z
            o = m.pose.orientation
            o.x, o.y, o.z, o.w = qx, qy, qz, qw
            bag.write("/vicon/pose", m, t=t)
        for line in open(os.path.join(DATA, "freiburg1_xyz-phase.csv")):
            if line[0].isdigit():
                ts, ph = line.strip().split(",")
                bag.write("/snake/phase", Float64(float(ph)), t=rospy.Time.from_sec(float(ts)))


def make_inputs(d):
    shutil.copy(os.path.join(DATA, "freiburg1_xyz-rgbdslam.txt"), os.path.join(d, "est.tum"))
    shutil.copy(os.path.join(DATA, "freiburg1_xyz-groundtruth.txt"), os.path.join(d, "gt.tum"))
    # A pose graph of the estimate (vertices and sequential edges) and its vertex times: a TUM
    # file whose k-th row is the k-th vertex.
    subprocess.run([CLI, "graph", "convert", "est.tum", "--out", "graph.g2o"], cwd=d, check=True)
    shutil.copy(os.path.join(d, "est.tum"), os.path.join(d, "graph.stamps"))
    try:
        write_bag(os.path.join(d, "run.bag"))
        return True
    except ImportError as e:
        print("note: no run.bag (%s): the bag lines are skipped" % e)
        return False


def run_workbench(line, d, env):
    cmd = line.split("#", 1)[0].replace("build/app/gaittrust-gui", GUI)
    p = subprocess.Popen(["xvfb-run", "-a", "bash", "-c", cmd], cwd=d, env=env,
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, start_new_session=True)
    try:
        time.sleep(6)
        if p.poll() is not None:
            out, err = p.communicate()
            failures.append("%s: ended with %d: %s" % (line, p.returncode, err.decode()[-500:]))
        else:
            print("ok   %s (still running after 6 s, stopped)" % line)
    finally:
        if p.poll() is None:
            os.killpg(p.pid, signal.SIGTERM)
            try:
                p.wait(5)
            except subprocess.TimeoutExpired:
                os.killpg(p.pid, signal.SIGKILL)
                p.wait()


def main():
    lines, python = tour_lines()
    if len(lines) < 15:
        print("expected the tour's lines, got %d" % len(lines), file=sys.stderr)
        return 1
    have_simulator = os.path.exists(os.path.join(BUILD, "app", "gaittrust-simulate"))
    with tempfile.TemporaryDirectory() as d:
        env = dict(os.environ, HOME=d, XDG_CONFIG_HOME=os.path.join(d, ".config"))
        env.pop("DISPLAY", None)
        have_bag = make_inputs(d)
        probe = subprocess.run([CLI, "ate", "--bag", "run.bag", "--pose-topic", "/odom",
                                "--groundtruth", "gt.tum"], cwd=d, capture_output=True, text=True)
        if "without rosbag support" in probe.stderr:
            have_bag = False
            print("note: this gaittrust has no rosbag support: the bag lines are skipped")
        for line in lines:
            if line.startswith("G="):
                continue
            if line.startswith("build/ros/gaittrust_gate"):
                print("skip %s (needs a running ROS master)" % line)
                continue
            if "--bag" in line and not have_bag:
                print("skip %s (no bag)" % line)
                continue
            if " simulate " in line and not have_simulator:
                print("skip %s (built without the simulator)" % line)
                continue
            if line.startswith("build/app/gaittrust-gui"):
                run_workbench(line, d, env)
                continue
            r = subprocess.run(["bash", "-c", "G='%s'; %s" % (CLI, line)], cwd=d, env=env,
                               capture_output=True, text=True, timeout=900)
            if r.returncode != 0:
                failures.append("%s: exit %d: %s" % (line, r.returncode, r.stderr[-800:]))
                print("FAIL %s\n%s" % (line, r.stderr[-800:]), file=sys.stderr)
            else:
                print("ok   %s" % line)
        # What the tour says it writes.
        made = ["sidewind.gait.json", "dev.csv", "sidewind.trust.json", "sidewind_trust.hpp",
                "sweep.csv", "r.zip", "r.png", "f.g2o", "fig.png"]
        if have_simulator:
            made.append(os.path.join("sim", "report.json"))
        for name in made:
            if not os.path.isfile(os.path.join(d, name)):
                failures.append("the tour did not write " + name)
        module = os.path.join(BUILD, "python")
        if os.path.isdir(os.path.join(module)) and any(
                f.startswith("gaittrust") for f in os.listdir(module)):
            r = subprocess.run([sys.executable, "-c", python], cwd=d,
                               env=dict(env, PYTHONPATH=module), capture_output=True, text=True)
            if r.returncode != 0:
                failures.append("README's Python block: " + r.stderr[-800:])
            elif not os.path.isfile(os.path.join(d, "sidewind.trust.yaml")):
                failures.append("README's Python block wrote no sidewind.trust.yaml")
            else:
                print("ok   README's Python block")
        else:
            print("skip README's Python block (no module in %s)" % module)
    for f in failures:
        print("FAIL:", f, file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
