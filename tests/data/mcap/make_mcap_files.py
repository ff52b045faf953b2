#!/usr/bin/python3
"""Writes the MCAP test files (ROS 2 bags) of tests/data/mcap, by hand from the MCAP
specification (github.com/foxglove/mcap, website/docs/spec) and the ROS 2 CDR rules: no MCAP
library is involved, so the reader is checked against the specification, not against one
writer's habits. Chunks are uncompressed, zstd (Debian's python3-zstandard) or lz4 frames
(python3-lz4); CRCs are written (chunk records, data section, summary).

  ros2_lab_snake.mcap  zstd chunks: /robot_description (std_msgs/msg/String, the lab snake's
                       URDF) and /joint_states (sensor_msgs/msg/JointState) from the lab snake's
                       measured sidewinding log (tests/data/robots): the first message in the
                       URDF's joint order, later ones shuffled with an extra "gripper" joint,
                       logged out of stamp order
  ros2_fr1_xyz.mcap    lz4 chunks: the fr1/xyz RGBDSLAM estimate as /est/pose (PoseStamped) and
                       /tf (TFMessage, among other transforms), the ground truth as /groundtruth
                       (nav_msgs/msg/Odometry)
  ros2_small_be.mcap   big-endian CDR, no chunks (records at the top level) and one uncompressed
                       chunk, every type with a few messages of known values
  ros2_schema_mismatch.mcap  a JointState whose schema says float32[] position
  ros2_compressible_zstd.mcap  a 4 MiB string in one zstd chunk of a few hundred bytes
  ../../fuzz/corpus/mcap/*.mcap  small seeds of fuzz_mcap_reader (one without chunks or CRCs)

Run from anywhere: /usr/bin/python3 tests/data/mcap/make_mcap_files.py
"""
import os
import random
import struct
import zlib

import lz4.frame
import zstandard

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.dirname(HERE)
MAGIC = b"\x89MCAP0\r\n"
SEP = "\n" + "=" * 80 + "\n"

# The ros2msg schema texts, as rosbag2 stores them: the type's fields, then each nested type's.
TIME = "MSG: builtin_interfaces/Time\n# seconds\nint32 sec\n\n# nanoseconds\nuint32 nanosec\n"
HEADER = ("MSG: std_msgs/Header\n# Standard metadata\nbuiltin_interfaces/Time stamp\n\n"
          "string frame_id\n")
POINT = "MSG: geometry_msgs/Point\nfloat64 x\nfloat64 y\nfloat64 z\n"
VECTOR3 = "MSG: geometry_msgs/Vector3\nfloat64 x\nfloat64 y\nfloat64 z\n"
QUAT = "MSG: geometry_msgs/Quaternion\nfloat64 x 0\nfloat64 y 0\nfloat64 z 0\nfloat64 w 1\n"
POSE = "MSG: geometry_msgs/Pose\nPoint position\nQuaternion orientation\n"


def schema(main, *nested):
    return SEP.join([main] + list(nested))


JOINT_STATE_FIELDS = ("# The state of a set of joints\nstd_msgs/Header header\n\nstring[] name\n"
                      "float64[] position\nfloat64[] velocity\nfloat64[] effort\n")
SCHEMAS = {
    "sensor_msgs/msg/JointState": schema(JOINT_STATE_FIELDS, HEADER, TIME),
    "geometry_msgs/msg/PoseStamped": schema("std_msgs/Header header\nPose pose\n", HEADER, TIME,
                                            POSE, POINT, QUAT),
    "nav_msgs/msg/Odometry": schema(
        "std_msgs/Header header\nstring child_frame_id\ngeometry_msgs/PoseWithCovariance pose\n"
        "geometry_msgs/TwistWithCovariance twist\n", HEADER, TIME,
        "MSG: geometry_msgs/PoseWithCovariance\nPose pose\nfloat64[36] covariance\n", POSE,
        POINT, QUAT,
        "MSG: geometry_msgs/TwistWithCovariance\nTwist twist\nfloat64[36] covariance\n",
        "MSG: geometry_msgs/Twist\nVector3  linear\nVector3  angular\n", VECTOR3),
    "tf2_msgs/msg/TFMessage": schema(
        "geometry_msgs/TransformStamped[] transforms\n",
        "MSG: geometry_msgs/TransformStamped\nstd_msgs/Header header\nstring child_frame_id\n"
        "Transform transform\n", HEADER, TIME,
        "MSG: geometry_msgs/Transform\nVector3 translation\nQuaternion rotation\n", VECTOR3, QUAT),
    "std_msgs/msg/String": "# a string\nstring data\n",
}


class Cdr:
    """CDR (XCDR1): a 4-byte encapsulation header, primitives aligned to their size from its
    end, strings with their NUL, sequences as a count then elements (aligned only if any)."""

    def __init__(self, big=False):
        self.big = big
        self.b = bytearray(b"\x00\x00\x00\x00" if big else b"\x00\x01\x00\x00")

    def _num(self, fmt, size, v):
        self.b += b"\x00" * ((size - (len(self.b) - 4) % size) % size)
        self.b += struct.pack((">" if self.big else "<") + fmt, v)

    def u32(self, v):
        self._num("I", 4, v)

    def i32(self, v):
        self._num("i", 4, v)

    def f64(self, v):
        self._num("d", 8, v)

    def string(self, s):
        data = s.encode() + b"\x00"
        self.u32(len(data))
        self.b += data

    def f64_seq(self, values):
        self.u32(len(values))
        for v in values:
            self.f64(v)

    def header(self, sec, nsec, frame):
        self.i32(sec)
        self.u32(nsec)
        self.string(frame)

    def pose(self, p):
        for v in p:
            self.f64(v)

    def done(self, pad=True):
        if pad:  # writers pad the message to 4 bytes
            self.b += b"\x00" * ((4 - len(self.b) % 4) % 4)
        return bytes(self.b)


def joint_state(sec, nsec, names, positions, big=False):
    c = Cdr(big)
    c.header(sec, nsec, "")
    c.u32(len(names))
    for n in names:
        c.string(n)
    c.f64_seq(positions)
    c.f64_seq([0.0] * len(names))
    c.f64_seq([])
    return c.done()


def pose_stamped(sec, nsec, frame, pose, big=False):
    c = Cdr(big)
    c.header(sec, nsec, frame)
    c.pose(pose)
    return c.done()


def odometry(sec, nsec, frame, child, pose, big=False):
    c = Cdr(big)
    c.header(sec, nsec, frame)
    c.string(child)
    c.pose(pose)
    for _ in range(36 + 6 + 36):
        c.f64(0.0)
    return c.done()


def tf_message(transforms, big=False):
    c = Cdr(big)
    c.u32(len(transforms))
    for sec, nsec, parent, child, pose in transforms:
        c.header(sec, nsec, parent)
        c.string(child)
        c.pose(pose)
    return c.done()


def string_message(text, big=False):
    c = Cdr(big)
    c.string(text)
    return c.done(pad=False)


def record(op, content):
    return bytes([op]) + struct.pack("<Q", len(content)) + content


def mstr(s):
    data = s.encode() if isinstance(s, str) else s
    return struct.pack("<I", len(data)) + data


class Writer:
    def __init__(self, compression=None, chunk_bytes=1 << 16):
        self.out = bytearray(MAGIC + record(0x01, mstr("ros2") + mstr("gaittrust tests")))
        self.compression, self.chunk_bytes = compression, chunk_bytes
        self.chunk, self.index = bytearray(), {}
        self.schemas, self.channels, self.summary = {}, {}, []
        self.times = []

    def _put(self, rec, log_time=None, channel=None):
        if self.compression is None:
            self.out += rec
            return
        if channel is not None:
            self.index.setdefault(channel, []).append((log_time, len(self.chunk)))
            self.times.append(log_time)
        self.chunk += rec
        if len(self.chunk) >= self.chunk_bytes:
            self.flush()

    def flush(self):
        if not self.chunk:
            return
        raw = bytes(self.chunk)
        stored = {"": raw, "zstd": zstandard.ZstdCompressor().compress(raw) if raw else raw,
                  "lz4": lz4.frame.compress(raw)}[self.compression]
        times = self.times or [0]
        content = (struct.pack("<QQQI", min(times), max(times), len(raw), zlib.crc32(raw))
                   + mstr(self.compression) + struct.pack("<Q", len(stored)) + stored)
        self.out += record(0x06, content)
        for channel, entries in self.index.items():  # Message Index records: read past
            tuples = b"".join(struct.pack("<QQ", t, o) for t, o in entries)
            self.out += record(0x07, struct.pack("<H", channel) + struct.pack("<I", len(tuples))
                               + tuples)
        self.chunk, self.index, self.times = bytearray(), {}, []

    def channel(self, topic, type_name, text=None):
        if type_name not in self.schemas:
            sid = len(self.schemas) + 1
            self.schemas[type_name] = sid
            rec = record(0x03, struct.pack("<H", sid) + mstr(type_name) + mstr("ros2msg")
                         + mstr(text or SCHEMAS[type_name]))
            self._put(rec)
            self.summary.append(rec)
        cid = len(self.channels)
        self.channels[topic] = cid
        meta = mstr("offered_qos_profiles") + mstr("")
        rec = record(0x04, struct.pack("<HH", cid, self.schemas[type_name]) + mstr(topic)
                     + mstr("cdr") + struct.pack("<I", len(meta)) + meta)
        self._put(rec)
        self.summary.append(rec)
        return cid

    def message(self, cid, seq, log_time, data):
        self._put(record(0x05, struct.pack("<HIQQ", cid, seq, log_time, log_time) + data),
                  log_time, cid)

    def close(self, path, crcs=True):
        self.flush()
        self.out += record(0x0F, struct.pack("<I", zlib.crc32(bytes(self.out)) if crcs else 0))
        summary_start = len(self.out)
        for rec in self.summary:
            self.out += rec
        footer_head = bytes([0x02]) + struct.pack("<Q", 20) + struct.pack("<QQ", summary_start, 0)
        crc = zlib.crc32(bytes(self.out[summary_start:]) + footer_head) if crcs else 0
        self.out += footer_head + struct.pack("<I", crc) + MAGIC
        with open(path, "wb") as f:
            f.write(self.out)


def stamp(text):
    sec, _, frac = text.partition(".")
    return int(sec), int((frac + "000000000")[:9])


def rows(path):
    with open(path) as f:
        for line in f:
            if line.strip() and not line.startswith("#"):
                yield line.split()


def lab_snake():
    w = Writer("zstd")
    with open(os.path.join(DATA, "robots", "lab_snake.urdf")) as f:
        urdf = f.read()
    desc = w.channel("/robot_description", "std_msgs/msg/String")
    w.message(desc, 0, 1, string_message(urdf))
    joints = w.channel("/joint_states", "sensor_msgs/msg/JointState")
    names = [f"joint_{j}" for j in range(1, 13)]
    rng = random.Random(7)
    with open(os.path.join(DATA, "robots", "lab_snake_states_sidewinding.csv")) as f:
        for k, line in enumerate(f):
            cells = line.strip().split(",")
            sec, nsec = stamp(cells[-1])
            pairs = list(zip(names, map(float, cells[:-1]))) + [("gripper", 0.25)]
            if k > 0:
                rng.shuffle(pairs)
            log_time = sec * 10**9 + nsec + (20000000 if k % 2 == 0 else 0)
            w.message(joints, k, log_time,
                      joint_state(sec, nsec, [n for n, _ in pairs], [a for _, a in pairs]))
    w.close(os.path.join(HERE, "ros2_lab_snake.mcap"))


def fr1_xyz():
    w = Writer("lz4")
    est = w.channel("/est/pose", "geometry_msgs/msg/PoseStamped")
    tf = w.channel("/tf", "tf2_msgs/msg/TFMessage")
    gt = w.channel("/groundtruth", "nav_msgs/msg/Odometry")
    messages = []
    for r in rows(os.path.join(DATA, "freiburg1_xyz-rgbdslam.txt")):
        sec, nsec = stamp(r[0])
        p = list(map(float, r[1:]))
        t = sec * 10**9 + nsec
        messages.append((t + 30000000, est, pose_stamped(sec, nsec, "world", p)))
        moved = [7.0] + p[1:]
        messages.append((t, tf, tf_message([(sec, nsec, "world", "base", moved),
                                            (sec, nsec, "/world", "/camera", p),
                                            (sec, nsec, "base", "camera", moved)])))
    for r in rows(os.path.join(DATA, "freiburg1_xyz-groundtruth.txt")):
        sec, nsec = stamp(r[0])
        messages.append((sec * 10**9 + nsec, gt,
                         odometry(sec, nsec, "world", "camera", list(map(float, r[1:])))))
    messages.sort(key=lambda m: m[0])
    for k, (t, cid, data) in enumerate(messages):
        w.message(cid, k, t, data)
    w.close(os.path.join(HERE, "ros2_fr1_xyz.mcap"))


def small_be():
    """Top-level records first, then one uncompressed chunk: known values, big-endian CDR."""
    w = Writer(None)
    js = w.channel("/joint_states", "sensor_msgs/msg/JointState")
    for k in range(3):
        w.message(js, k, 100 + k,
                  joint_state(10 + k, 250000000, ["a", "bb", "ccc"],
                              [0.5 * k, -0.25, 1.0 + k], big=True))
    ps = w.channel("/pose", "geometry_msgs/msg/PoseStamped")
    w.message(ps, 3, 200, pose_stamped(20, 5, "/map", [1, 2, 3, 0, 0, 0, 2], big=True))
    w.message(ps, 4, 201, pose_stamped(21, 0, "map", [4, 5, 6, 0, 0, 1, 0], big=True))
    w.compression = ""
    od = w.channel("/odom", "nav_msgs/msg/Odometry")
    w.message(od, 5, 300, odometry(30, 0, "odom", "base", [1, 0, 0, 0, 0, 0, 1], big=True))
    w.message(od, 6, 301, odometry(31, 0, "odom", "base", [2, 0, 0, 0, 0, 0, 1], big=True))
    tf = w.channel("/tf", "tf2_msgs/msg/TFMessage")
    w.message(tf, 7, 400, tf_message([(40, 0, "map", "odom", [0, 0, 9, 0, 0, 0, 1]),
                                      (40, 0, "odom", "base", [3, 0, 0, 0, 0, 0, 1])], big=True))
    st = w.channel("/text", "std_msgs/msg/String")
    w.message(st, 8, 500, string_message("first", big=True))
    w.message(st, 9, 501, string_message("<robot name=\"x\"/>", big=True))
    w.close(os.path.join(HERE, "ros2_small_be.mcap"))


def schema_mismatch():
    w = Writer("")
    text = schema(JOINT_STATE_FIELDS.replace("float64[] position", "float32[] position"),
                  HEADER, TIME)
    js = w.channel("/joint_states", "sensor_msgs/msg/JointState", text)
    w.message(js, 0, 1, joint_state(1, 0, ["a"], [0.0]))
    w.message(js, 1, 2, joint_state(2, 0, ["a"], [0.1]))
    w.close(os.path.join(HERE, "ros2_schema_mismatch.mcap"))


def compressible():
    """One chunk 5000 times smaller compressed (a black camera image compresses so): read."""
    w = Writer("zstd", chunk_bytes=1 << 30)
    st = w.channel("/robot_description", "std_msgs/msg/String")
    w.message(st, 0, 1, string_message("a" * (4 << 20)))
    w.close(os.path.join(HERE, "ros2_compressible_zstd.mcap"))


def fuzz_seeds():
    """Small files of each compression for the fuzz target's corpus (tests/fuzz/corpus/mcap)."""
    folder = os.path.join(DATA, "..", "fuzz", "corpus", "mcap")
    os.makedirs(folder, exist_ok=True)
    for compression in (None, "", "zstd", "lz4"):
        w = Writer(compression)
        js = w.channel("/joint_states", "sensor_msgs/msg/JointState")
        for k in range(4):
            w.message(js, k, k, joint_state(k, 0, ["a", "b"], [0.1 * k, -0.1 * k]))
        tf = w.channel("/tf", "tf2_msgs/msg/TFMessage")
        w.message(tf, 4, 4, tf_message([(1, 0, "map", "base", [1, 2, 3, 0, 0, 0, 1])]))
        od = w.channel("/odom", "nav_msgs/msg/Odometry")
        w.message(od, 5, 5, odometry(1, 0, "odom", "base", [1, 2, 3, 0, 0, 0, 1]))
        st = w.channel("/robot_description", "std_msgs/msg/String")
        w.message(st, 6, 6, string_message("<robot/>"))
        # Without chunks, without CRCs (0: not checked), so mutations reach the CDR decoders.
        name = "records_no_crc" if compression is None else f"chunks_{compression or 'none'}"
        w.close(os.path.join(folder, name + ".mcap"), crcs=compression is not None)


lab_snake()
fr1_xyz()
small_be()
schema_mismatch()
compressible()
fuzz_seeds()
