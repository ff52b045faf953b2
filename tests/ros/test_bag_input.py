#!/usr/bin/python3
"""rosbag input of replay, ate and rpe, with bags written by Debian's python3-rosbag.

The fr1/xyz RGBDSLAM estimate, its ground truth and the synthetic phase log (tests/data) go into
one bag, each pose type on its own topic (PoseStamped, PoseWithCovarianceStamped, Odometry, tf
among other transforms), the phase as std_msgs/Float64 at its receive time and as a stamped
message. Every bag form must give the numbers the text files give. Then the errors: a missing
topic, a wrong type, tf without or with unknown frames, and damaged or truncated bags exit 2
naming the bag and the topic, never with a crash.

Usage: test_bag_input.py GAITTRUST_CLI TESTS_DATA_DIR GAIT_FILE
"""
import json
import os
import random
import subprocess
import sys
import tempfile

try:
    import genpy
    import genpy.dynamic
    import rosbag
    import rospy
    from geometry_msgs.msg import PoseStamped, PoseWithCovarianceStamped, TransformStamped
    from nav_msgs.msg import Odometry
    from std_msgs.msg import Float64
    from tf2_msgs.msg import TFMessage
except ImportError as e:
    print(f"SKIP: rosbag or message modules not importable ({e}); install python3-rosbag "
          "python3-geometry-msgs python3-nav-msgs python3-tf2-msgs")
    sys.exit(77)

CLI, DATA, GAIT = sys.argv[1], sys.argv[2], sys.argv[3]
EST = os.path.join(DATA, "freiburg1_xyz-rgbdslam.txt")
GT = os.path.join(DATA, "freiburg1_xyz-groundtruth.txt")
PHASE = os.path.join(DATA, "freiburg1_xyz-phase.csv")
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what, flush=True)


def run(args):
    return subprocess.run([CLI] + args, capture_output=True, text=True, timeout=120)


def stamp(text):
    """A ROS time from the file's decimal text, digit for digit (no float rounding)."""
    sec, _, frac = text.partition(".")
    return rospy.Time(int(sec), int((frac + "000000000")[:9]))


def rows(path):
    with open(path) as f:
        for line in f:
            if line.strip() and not line.startswith("#"):
                yield line.split()


def write_bag(path, compression="none"):
    PhaseStamped = genpy.dynamic.generate_dynamic(
        "gaittrust_test/PhaseStamped",
        "Header header\nfloat64 phase\n" + "=" * 80 + "\nMSG: std_msgs/Header\n"
        "uint32 seq\ntime stamp\nstring frame_id\n")["gaittrust_test/PhaseStamped"]
    with rosbag.Bag(path, "w", compression=compression) as bag:
        for r in rows(EST):
            t = stamp(r[0])
            x, y, z, qx, qy, qz, qw = map(float, r[1:])
            p = PoseStamped()
            p.header.stamp, p.header.frame_id = t, "world"
            p.pose.position.x, p.pose.position.y, p.pose.position.z = x, y, z
            o = p.pose.orientation
            o.x, o.y, o.z, o.w = qx, qy, qz, qw
            # Received a little late, and out of stamp order: the stamp places the pose.
            bag.write("/est/pose", p, t=t + rospy.Duration(0, 30000000))
            c = PoseWithCovarianceStamped()
            c.header = p.header
            c.pose.pose = p.pose
            bag.write("/est/pose_cov", c, t=t)
            odom = Odometry()
            odom.header, odom.child_frame_id = p.header, "camera"
            odom.pose.pose = p.pose
            bag.write("/est/odom", odom, t=t)
            tf = TFMessage()
            for parent, child in (("world", "base"), ("/world", "/camera"), ("base", "camera")):
                ts = TransformStamped()
                ts.header.stamp, ts.header.frame_id, ts.child_frame_id = t, parent, child
                ts.transform.translation.x = x if child.endswith("camera") else 7.0
                ts.transform.translation.y, ts.transform.translation.z = y, z
                ts.transform.rotation = o
                tf.transforms.append(ts)
            bag.write("/tf", tf, t=t)
        for r in rows(GT):
            t = stamp(r[0])
            x, y, z, qx, qy, qz, qw = map(float, r[1:])
            odom = Odometry()
            odom.header.stamp = t
            odom.pose.pose.position.x, odom.pose.pose.position.y = x, y
            odom.pose.pose.position.z = z
            o = odom.pose.pose.orientation
            o.x, o.y, o.z, o.w = qx, qy, qz, qw
            bag.write("/groundtruth", odom, t=t)
        with open(PHASE) as f:
            for line in f:
                if line[0].isdigit():
                    ts, ph = line.strip().split(",")
                    bag.write("/gait/phase", Float64(float(ph)), t=stamp(ts))
                    m = PhaseStamped()
                    m.header.stamp, m.phase = stamp(ts), float(ph) + 3.0  # cycles: fraction used
                    bag.write("/gait/phase_stamped", m, t=stamp(ts) + rospy.Duration(0.5))


def same_json(a, b, what):
    """Equal structure and numbers to 1e-12 relative (stamps rebuilt from digits can differ
    from the text files' by one unit in the last place)."""
    def close(x, y):
        if isinstance(x, dict):
            return isinstance(y, dict) and x.keys() == y.keys() and all(close(x[k], y[k]) for k in x)
        if isinstance(x, list):
            return isinstance(y, list) and len(x) == len(y) and all(map(close, x, y))
        if isinstance(x, float) or isinstance(y, float):
            return abs(x - y) <= 1e-12 * max(1.0, abs(x), abs(y))
        return x == y
    check(close(a, b), f"{what}: {json.dumps(a)[:300]} vs {json.dumps(b)[:300]}")


def ok_json(args, what):
    r = run(args)
    check(r.returncode == 0, f"{what}: exit {r.returncode}: {r.stderr.strip()}")
    try:
        return json.loads(r.stdout)
    except ValueError:
        return None


def error(args, bag, topic, what):
    r = run(args)
    check(r.returncode == 2, f"{what}: exit 2 expected, got {r.returncode}: {r.stderr.strip()}")
    check(bag in r.stderr and topic in r.stderr,
          f"{what}: the message names the bag and the topic {topic}: {r.stderr.strip()}")
    return r.stderr


def bag_records(data):
    """(offset, header length, data length offset, {field name: value offset}) of each record."""
    off = data.index(b"\n") + 1
    while off + 4 <= len(data):
        hlen = int.from_bytes(data[off:off + 4], "little")
        fields, at = {}, off + 4
        while at + 4 <= off + 4 + hlen:
            flen = int.from_bytes(data[at:at + 4], "little")
            field = data[at + 4:at + 4 + flen]
            name = field.split(b"=", 1)[0]
            fields[name] = at + 4 + len(name) + 1
            at += 4 + flen
        dlen_at = off + 4 + hlen
        yield off, dlen_at, fields
        off = dlen_at + 4 + int.from_bytes(data[dlen_at:dlen_at + 4], "little")


def limited_memory():
    import resource
    resource.setrlimit(resource.RLIMIT_AS, (3 << 30, 3 << 30))


def huge_lengths(tmp):
    """Every length field of every record (header, data, a chunk's size) set to 0xfffffff0, in a
    plain and a compressed bag, read under a 3 GiB address-space limit: rosbag would reserve
    4 GiB and end on Buffer::ensureCapacity's assertion. Exit 2 naming the bag, the topic and
    the record's byte offset."""
    huge = (0xFFFFFFF0).to_bytes(4, "little")
    for compression in ("none", "bz2", "lz4"):
        src = os.path.join(tmp, f"lengths_{compression}.bag")
        write_bag(src, compression)
        with open(src, "rb") as f:
            data = f.read()
        cases = []
        for off, dlen_at, fields in bag_records(data):
            cases += [(f"header length at {off}", off), (f"data length at {off}", dlen_at)]
            if fields.get(b"op") is not None and data[fields[b"op"]] == 5 and b"size" in fields:
                cases.append((f"chunk size at {off}", fields[b"size"]))
        for name, at in cases:
            b = bytearray(data)
            b[at:at + 4] = huge
            path = os.path.join(tmp, "huge.bag")
            with open(path, "wb") as f:
                f.write(b)
            r = subprocess.run([CLI, "ate", "--bag", path, "--pose-topic", "/est/pose",
                                "--groundtruth", GT], capture_output=True, text=True, timeout=120,
                               preexec_fn=limited_memory)
            what = f"{compression} bag, {name} 0xfffffff0"
            check(r.returncode == 2, f"{what}: exit 2 expected, got {r.returncode}: "
                  f"{r.stderr.strip()[:300]}")
            check(path in r.stderr and "/est/pose" in r.stderr and "byte" in r.stderr,
                  f"{what}: names the bag, the topic and the byte: {r.stderr.strip()[:300]}")


def main():
    with tempfile.TemporaryDirectory() as tmp:
        bag = os.path.join(tmp, "fr1_xyz.bag")
        write_bag(bag)
        global TRUST
        TRUST = os.path.join(tmp, "trust.yaml")
        r = run(["trust", "--gait", GAIT, "--window", "0.3", "--out", TRUST])
        check(r.returncode == 0, f"trust table: {r.stderr}")
        probe = run(["ate", "--bag", bag, "--pose-topic", "/est/pose", "--groundtruth", GT])
        if "built without rosbag support" in probe.stderr:
            check(probe.returncode == 2, "without rosbag support: exit 2")
            print("SKIP: this gaittrust was built without rosbag support")
            return 77 if not failures else 1
        # ate / rpe: every pose type, the file on the other side or both from the bag.
        files_ate = ok_json(["ate", "--estimate", EST, "--groundtruth", GT], "ate files")
        check(files_ate is not None and abs(files_ate["rmse_m"] - 0.013473) < 5e-7,
              f"ate files: the reference rmse 0.013473: {files_ate}")
        forms = {
            "PoseStamped": ["--pose-topic", "/est/pose"],
            "PoseWithCovarianceStamped": ["--pose-topic", "est/pose_cov"],
            "Odometry": ["--pose-topic", "/est/odom"],
            "tf": ["--pose-topic", "/tf", "--frames", "world", "camera"],
        }
        for name, args in forms.items():
            got = ok_json(["ate", "--bag", bag] + args + ["--groundtruth", GT], f"ate {name}")
            same_json(got, files_ate, f"ate --bag {name}")
        both = ok_json(["ate", "--bag", bag, "--pose-topic", "/est/pose", "--groundtruth-topic",
                        "/groundtruth"], "ate both from the bag")
        same_json(both, files_ate, "ate, both from the bag")
        gt_bag = ok_json(["ate", "--estimate", EST, "--bag", bag, "--groundtruth-topic",
                          "/groundtruth", "--align", "sim3"], "ate gt from the bag")
        same_json(gt_bag, ok_json(["ate", "--estimate", EST, "--groundtruth", GT, "--align",
                                   "sim3"], "ate sim3 files"), "ate sim3, ground truth from bag")
        same_json(ok_json(["rpe", "--bag", bag, "--pose-topic", "/tf", "--frames", "/world",
                           "/camera", "--groundtruth-topic", "/groundtruth", "--delta", "5"],
                          "rpe bag"),
                  ok_json(["rpe", "--estimate", EST, "--groundtruth", GT, "--delta", "5"],
                          "rpe files"), "rpe --bag")
        # replay: the trajectory and the phase from the bag, the report as with the files.
        files_replay = ok_json(["replay", "--trajectory", EST, "--phase-log", PHASE, "--trust",
                                TRUST, "--groundtruth", GT], "replay files")
        check(files_replay is not None and 0 < files_replay["after"]["vertices"] <
              files_replay["before"]["vertices"], f"replay keeps some poses: {files_replay}")
        for phase in ("/gait/phase", "/gait/phase_stamped"):
            got = ok_json(["replay", "--bag", bag, "--pose-topic", "/est/odom", "--phase-topic",
                           phase, "--trust", TRUST, "--groundtruth", GT], f"replay {phase}")
            same_json(got, files_replay, f"replay --bag --phase-topic {phase}")
        got = ok_json(["replay", "--bag", bag, "--pose-topic", "/est/pose", "--phase-log", PHASE,
                       "--trust", TRUST], "replay bag + phase log")
        check(got is not None and got["after"] == files_replay["after"],
              "replay --bag with --phase-log keeps the same poses")
        # Errors: exit 2 naming the bag and the topic.
        error(["ate", "--bag", bag, "--pose-topic", "/nope", "--groundtruth", GT], bag, "/nope",
              "missing topic")
        error(["replay", "--bag", bag, "--pose-topic", "/est/pose", "--phase-topic", "/nophase",
               "--trust", TRUST], bag, "/nophase", "missing phase topic")
        e = error(["ate", "--bag", bag, "--pose-topic", "/gait/phase", "--groundtruth", GT], bag,
                  "/gait/phase", "a Float64 as poses")
        check("std_msgs/Float64" in e, f"the wrong type is named: {e}")
        error(["replay", "--bag", bag, "--pose-topic", "/est/pose", "--phase-topic", "/est/pose",
               "--trust", TRUST], bag, "/est/pose", "poses as the phase")
        error(["ate", "--bag", bag, "--pose-topic", "/tf", "--groundtruth", GT], bag, "/tf",
              "tf without --frames")
        e = error(["ate", "--bag", bag, "--pose-topic", "/tf", "--frames", "map", "camera",
                   "--groundtruth", GT], bag, "/tf", "tf with unknown frames")
        check("world -> camera" in e, f"the frames present are listed: {e}")
        with open(bag, "rb") as f:
            data = f.read()
        damaged = {"empty": b"", "text": b"not a bag\n", "header only": data[:13]}
        for n in (100, 4096, len(data) // 3, len(data) // 2, len(data) - 200, len(data) - 1):
            damaged[f"truncated to {n} bytes"] = data[:n]
        flipped = bytearray(data)
        for i in range(len(data) // 2, len(data) // 2 + 64):
            flipped[i] ^= 0x5A
        damaged["64 bytes flipped mid-bag"] = bytes(flipped)
        # Bytes changed at random places (seeded): a length in a record header that points past
        # its chunk made rosbag_storage read out of bounds before the reader checked them.
        rng = random.Random(7)
        for k in range(12):
            b = bytearray(data)
            for _ in range(rng.choice([1, 8, 64])):
                b[rng.randrange(len(b))] = rng.randrange(256)
            damaged[f"random bytes changed ({k})"] = bytes(b)
        for name, content in damaged.items():
            path = os.path.join(tmp, "damaged.bag")
            with open(path, "wb") as f:
                f.write(content)
            r = run(["ate", "--bag", path, "--pose-topic", "/est/pose", "--groundtruth", GT])
            # A change may land in data and still read; anything but exit 0 or 2 is a defect.
            if not name.startswith(("empty", "text", "header", "truncated")) and r.returncode == 0:
                continue
            check(r.returncode == 2, f"{name}: exit 2 expected, got {r.returncode}: "
                  f"{r.stderr.strip()[:300]}")
            check(path in r.stderr and "/est/pose" in r.stderr,
                  f"{name}: names the bag and the topic: {r.stderr.strip()[:300]}")
        huge_lengths(tmp)
        r = run(["ate", "--bag", os.path.join(tmp, "missing.bag"), "--pose-topic", "/p",
                 "--groundtruth", GT])
        check(r.returncode == 2 and "missing.bag" in r.stderr, f"missing bag: {r.stderr}")
    print(f"{len(failures)} failures")
    return 1 if failures else 0


sys.exit(main())
