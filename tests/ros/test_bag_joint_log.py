#!/usr/bin/python3
"""`curve --bag B --joint-topic T`: joint logs from ROS 1 bags written by Debian's python3-rosbag.

The lab snake's measured sidewinding log (tests/data/robots, 12 joints at about 100 Hz) goes into
a bag as sensor_msgs/JointState: the first message in the URDF's joint order, every later one in
a shuffled order, with an extra joint the robot does not have, received out of stamp order. The
same rows (stamps rebuilt from their digits, so both sides hold the same doubles) are written as a
CSV joint log. Every bag form must give, byte for byte, what the CSV gives: with --robot (joints
mapped by name onto the URDF's), with --joints NAME,... and the built-in chain, with --series.
With --robot-topic, the URDF from the bag (std_msgs/String, the last message) gives the same.
Then the errors: a joint the robot has and the bag lacks, a message whose positions do not match
its names, a wrong topic type, --time-column with --bag, --bag without --joint-topic: exit 2,
naming what is wrong, nothing written.

Usage: test_bag_joint_log.py GAITTRUST_CLI TESTS_DATA_DIR
"""
import os
import random
import subprocess
import sys
import tempfile

try:
    import rosbag
    import rospy
    from sensor_msgs.msg import JointState
    from std_msgs.msg import Float64, String
except ImportError as e:
    print(f"SKIP: rosbag or message modules not importable ({e}); install python3-rosbag "
          "python3-sensor-msgs python3-std-msgs")
    sys.exit(77)

CLI, DATA = sys.argv[1], sys.argv[2]
URDF = os.path.join(DATA, "robots", "lab_snake.urdf")
LOG = os.path.join(DATA, "robots", "lab_snake_states_sidewinding.csv")
NAMES = [f"joint_{j}" for j in range(1, 13)]  # the URDF's revolute joints, head to tip
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what, flush=True)


def run(args):
    return subprocess.run([CLI] + args, capture_output=True, text=True, timeout=120)


def read_log():
    """[(sec, nsec, [angle texts])]: the log's rows, time in the last column."""
    rows = []
    with open(LOG) as f:
        for line in f:
            cells = line.strip().split(",")
            sec, _, frac = cells[-1].partition(".")
            rows.append((int(sec), int((frac + "000000000")[:9]), cells[:-1]))
    return rows


def write_csv(path, rows):
    # sec + nsec * 1e-9 in doubles, as the bag reader computes a stamp; repr round-trips it.
    with open(path, "w") as f:
        f.write("time," + ",".join(NAMES) + "\n")
        for sec, nsec, angles in rows:
            f.write(repr(float(sec) + float(nsec) * 1e-9) + "," + ",".join(angles) + "\n")


def write_bag(path, rows, drop=None, bad_message=None):
    rng = random.Random(7)
    with open(URDF) as f:
        urdf = f.read()
    with rosbag.Bag(path, "w") as bag:
        bag.write("/robot_description", String("<robot name='old'/>"), t=rospy.Time(1))
        bag.write("/robot_description", String(urdf), t=rospy.Time(2))  # the last one holds
        for k, (sec, nsec, angles) in enumerate(rows):
            m = JointState()
            m.header.stamp = rospy.Time(sec, nsec)
            pairs = list(zip(NAMES, map(float, angles))) + [("gripper", 0.25)]
            if k > 0:
                rng.shuffle(pairs)
            pairs = [p for p in pairs if p[0] != drop]
            m.name = [n for n, _ in pairs]
            m.position = [a for _, a in pairs]
            m.velocity = [0.0] * len(pairs)
            if k == bad_message:
                m.position = m.position[:-1]
            # Received out of stamp order (pairs swapped): the stamp places the row.
            t = m.header.stamp + rospy.Duration(0, 20000000 if k % 2 == 0 else 0)
            bag.write("/joint_states", m, t=t)
            bag.write("/phase", Float64(0.5), t=t)


def same_outputs(bag_args, csv_args, tmp, what):
    outs = []
    for args in (bag_args, csv_args):
        series = os.path.join(tmp, f"series_{len(outs)}.csv")
        r = run(["curve"] + args + ["--series", series])
        check(r.returncode == 0, f"{what}: exit {r.returncode}: {r.stderr.strip()}")
        with open(series) if os.path.exists(series) else open(os.devnull) as f:
            outs.append((r.stdout, f.read(), r.stderr))
    check(outs[0][0] == outs[1][0] and len(outs[0][0]) > 1000,
          f"{what}: the bag's curve equals the CSV's ({len(outs[0][0])} and {len(outs[1][0])} "
          "characters)")
    check(outs[0][1] == outs[1][1] and outs[0][1].count("\n") > 1000,
          f"{what}: the bag's series equals the CSV's")
    check("messages " in outs[0][2] and "/joint_states" in outs[0][2],
          f"{what}: the summary names the topic and the messages: {outs[0][2].strip()}")


def error(args, out, needle, what):
    r = run(["curve"] + args + ["--out", out])
    check(r.returncode == 2, f"{what}: exit 2 expected, got {r.returncode}: {r.stderr.strip()}")
    check(needle in r.stderr, f"{what}: the message says '{needle}': {r.stderr.strip()}")
    check(not os.path.exists(out), f"{what}: nothing written")


def main():
    rows = read_log()
    with tempfile.TemporaryDirectory() as tmp:
        csv, bag = os.path.join(tmp, "log.csv"), os.path.join(tmp, "log.bag")
        write_csv(csv, rows)
        write_bag(bag, rows)
        topic = ["--bag", bag, "--joint-topic", "/joint_states"]
        same_outputs(topic + ["--robot", URDF], ["--joint-log", csv, "--robot", URDF], tmp,
                     "--robot")
        same_outputs(topic + ["--robot-topic", "/robot_description"],
                     ["--joint-log", csv, "--robot", URDF], tmp, "--robot-topic")
        same_outputs(topic + ["--joints", ",".join(NAMES), "--period", "1.5"],
                     ["--joint-log", csv, "--period", "1.5"], tmp, "--joints, built-in chain")
        out = os.path.join(tmp, "out.csv")
        dropped = os.path.join(tmp, "dropped.bag")
        write_bag(dropped, rows, drop="joint_7")
        error(["--bag", dropped, "--joint-topic", "/joint_states", "--robot", URDF], out,
              "joint_7", "a robot joint missing from the bag")
        bad = os.path.join(tmp, "bad.bag")
        write_bag(bad, rows, bad_message=40)
        # Message 40 in stamp order is message 41 in receive order (the pairs are swapped).
        error(["--bag", bad, "--joint-topic", "joint_states", "--robot", URDF], out,
              "message 41: expected one position per joint name", "positions not one per name")
        error(topic[:2] + ["--joint-topic", "/phase"], out, "sensor_msgs/JointState",
              "a Float64 topic")
        error(topic[:2] + ["--joint-topic", "/none"], out, "/none", "a missing topic")
        error(topic + ["--time-column", "1"], out, "--time-column", "--time-column with --bag")
        error(topic + ["--robot-topic", "/phase"], out, "expected std_msgs/String",
              "--robot-topic on a Float64 topic")
        error(["--bag", bag], out, "--joint-topic", "--bag without --joint-topic")
        error(topic + ["--joints", "joint_1,joint_99"], out, "joint_99", "--joints naming none")
        error(["--bag", csv, "--joint-topic", "/joint_states"], out, csv, "a CSV as the bag")
    if failures:
        print(f"{len(failures)} failure(s)")
        sys.exit(1)
    print("bag joint logs: all checks passed")


main()
