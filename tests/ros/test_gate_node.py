#!/usr/bin/python3
"""gaittrust_gate against a real ROS 1 master (Debian's rosmaster on a free port), fed by rospy.

Two nodes at once, in their own namespaces: one takes the phase from the `phase` topic (a step
table read from YAML), one from the gait file and a start time (a sampled table read from CSV, so G
takes values between 0 and 1). The test publishes images and phases and checks, frame by frame,
which frames come out on image_out, the G published on `trust` for every frame, the covariance
scale 1/G on `covariance_scale` with the image's stamp, and camera_info_out. Every wait is for a
condition (connections made, messages counted), with a deadline, never a fixed sleep; the master
and the nodes are stopped however the test ends. Also: a node given a trust file that does not
read exits 2 naming the file.

Usage: test_gate_node.py GAITTRUST_GATE GAITTRUST_CLI GAIT_FILE
"""
import json
import math
import os
import socket
import subprocess
import sys
import tempfile
import threading
import time

try:
    import rosgraph
    import rospy
    from geometry_msgs.msg import Vector3Stamped
    from sensor_msgs.msg import CameraInfo, Image
    from std_msgs.msg import Float64
except ImportError as e:
    print(f"SKIP: rospy or message modules not importable ({e}); install python3-rospy "
          "python3-sensor-msgs python3-geometry-msgs")
    sys.exit(77)

NODE, CLI, GAIT = sys.argv[1], sys.argv[2], sys.argv[3]
DEADLINE_S = 30.0  # per wait; the whole test normally takes a few seconds
failures = []
procs = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what, flush=True)


def wait_for(cond, what, timeout=DEADLINE_S):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if cond():
            return True
        time.sleep(0.01)
    failures.append(f"timed out waiting for {what}")
    print("FAIL: timed out waiting for", what, flush=True)
    return False


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def start_master(tmp):
    for _ in range(5):
        port = free_port()
        uri = f"http://127.0.0.1:{port}/"
        log = open(os.path.join(tmp, f"master-{port}.log"), "w")
        p = subprocess.Popen(["/usr/bin/python3", "-c", "import rosmaster; rosmaster.rosmaster_main()",
                              "--core", "-p", str(port)],
                             stdout=log, stderr=subprocess.STDOUT)
        procs.append(p)
        end = time.monotonic() + DEADLINE_S
        while time.monotonic() < end and p.poll() is None:
            if rosgraph.is_master_online(master_uri=uri):
                return uri
            time.sleep(0.05)
        p.kill()  # the port was taken meanwhile, or the master did not come up: another port
    raise RuntimeError("rosmaster did not start")


def start_node(tmp, name, params):
    args = [NODE, f"__ns:=/{name}", f"__name:=gate"] + [f"_{k}:={v}" for k, v in params.items()]
    log = open(os.path.join(tmp, f"{name}.log"), "w")
    p = subprocess.Popen(args, stdout=log, stderr=subprocess.STDOUT)
    procs.append(p)
    return p


def table_g(table):
    """G at a phase, as formats.md defines the table."""
    if table["kind"] == "sampled":
        s = table["samples"]

        def g(phase):
            x = (phase % 1.0) * len(s)
            i = min(int(x), len(s) - 1)
            f = x - i
            return (1 - f) * s[i] + f * s[(i + 1) % len(s)]
        return g

    def g(phase):
        p = phase % 1.0
        for iv in table["intervals"]:
            b, e = iv["begin"], iv["end"]
            if (b <= p < e) if b <= e else (p >= b or p < e):
                return iv.get("trust", 1.0)
        return table.get("default", 0.0)
    return g


class Io:
    """The test's side of one node: publishers to it, recorders of what it publishes."""

    def __init__(self, ns, with_phase):
        self.lock = threading.Lock()
        self.images, self.trust, self.scales, self.infos = [], [], [], []
        self.pub_image = rospy.Publisher(f"/{ns}/image_in", Image, queue_size=100)
        self.pub_info = rospy.Publisher(f"/{ns}/camera_info_in", CameraInfo, queue_size=1,
                                        latch=True)
        self.pub_phase = (rospy.Publisher(f"/{ns}/phase", Float64, queue_size=10)
                          if with_phase else None)
        rec = lambda store: (lambda m: self._add(store, m))
        self.subs = [rospy.Subscriber(f"/{ns}/image_out", Image, rec(self.images)),
                     rospy.Subscriber(f"/{ns}/trust", Float64, rec(self.trust)),
                     rospy.Subscriber(f"/{ns}/covariance_scale", Vector3Stamped, rec(self.scales)),
                     rospy.Subscriber(f"/{ns}/camera_info_out", CameraInfo, rec(self.infos))]
        self.sent = 0

    def _add(self, store, m):
        with self.lock:
            store.append(m)

    def connected(self):
        pubs = [self.pub_image, self.pub_info] + ([self.pub_phase] if self.pub_phase else [])
        return (all(p.get_num_connections() > 0 for p in pubs) and
                all(s.get_num_connections() > 0 for s in self.subs))

    def send(self, frame_id, stamp):
        m = Image()
        m.header.stamp, m.header.frame_id = stamp, frame_id
        m.height, m.width, m.encoding, m.step, m.data = 1, 2, "mono8", 2, bytes([1, 2])
        self.pub_image.publish(m)
        self.sent += 1

    def processed(self):
        """Wait until the node has judged every frame sent (one `trust` message each)."""
        return wait_for(lambda: len(self.trust) >= self.sent, f"{self.sent} trust messages")

    def received(self, store, frame_id):
        return wait_for(lambda: any(m.header.frame_id == frame_id for m in list(store)),
                        f"{frame_id} on an output")


def run_topic_mode(io, g):
    """Phases alternating between trusted and untrusted; each is adopted (a probe frame shows
    its G on `trust`) before three test frames go out under it."""
    phases = [0.0, 0.5, 0.25, 0.75, 0.1, 0.9, 0.6, 0.35]
    trusted = [p for p in (i / 200 for i in range(200)) if g(p) > 0]
    untrusted = [p for p in (i / 200 for i in range(200)) if g(p) == 0]
    check(trusted and untrusted, "the step table has trusted and untrusted phases")
    plan = []  # (phase, G) of the test frames
    for k in range(6):
        p = (trusted if k % 2 == 0 else untrusted)[(k * 37) % len(trusted if k % 2 == 0
                                                                else untrusted)]
        io.pub_phase.publish(Float64(p + 3.0 * k))  # in cycles: the fraction counts
        adopted = False
        for _ in range(200):
            io.send("probe", rospy.Time.now())
            if not io.processed():
                return
            if abs(io.trust[-1].data - g(p)) < 1e-12:
                adopted = True
                break
        check(adopted, f"phase {p} adopted")
        for j in range(3):
            fid = f"topic_{k}_{j}"
            io.send(fid, rospy.Time.now())
            plan.append((fid, p, g(p), io.sent - 1))
        io.processed()  # judged before the next phase goes out
    io.pub_phase.publish(Float64(trusted[0]))
    while True:  # the last frame, trusted, marks the end of the outputs
        io.send("end", rospy.Time.now())
        io.processed()
        if io.trust[-1].data > 0 or failures:
            break
    io.received(io.images, "end")
    io.received(io.scales, "end")
    out = {m.header.frame_id for m in io.images}
    for fid, p, gp, index in plan:
        check(abs(io.trust[index].data - gp) < 1e-12,
              f"topic mode {fid}: trust {io.trust[index].data} expected {gp}")
        check((fid in out) == (gp > 0), f"topic mode {fid} at phase {p} (G {gp}): "
              f"{'missing' if gp > 0 else 'passed'}")
    check(out - {f for f, *_ in plan} <= {"probe", "end"}, f"topic mode: unknown frames {out}")
    return len(plan)


def run_gait_mode(io, g, omega, t0_s):
    stamp = lambda phase, cycle: rospy.Time.from_sec(t0_s + (cycle + phase) * 2 * math.pi / omega)
    phase_of = lambda t: ((t.to_sec() - t0_s) * omega / (2 * math.pi)) % 1.0
    trusted = max((i / 400 for i in range(400)), key=g)
    # Warm up until camera_info has reached the node (a passed frame brings one out).
    for _ in range(200):
        io.send("warmup", stamp(trusted, 0))
        io.processed()
        end = time.monotonic() + 0.5
        while not io.infos and time.monotonic() < end:
            time.sleep(0.01)
        if io.infos:
            break
    check(io.infos, "camera_info reached the node")
    plan = []
    for k in range(60):
        t = stamp(k / 60 + 1e-4, 2 + k // 20)
        fid = f"gait_{k}"
        io.send(fid, t)
        p = phase_of(t)
        plan.append((fid, t, p, g(p), io.sent - 1))
        if k % 5 == 4:
            io.processed()  # in batches, within the node's queues
    io.send("end", stamp(trusted, 9))
    io.processed()
    io.received(io.images, "end")
    io.received(io.scales, "end")
    wait_for(lambda: any(m.header.stamp == stamp(trusted, 9) for m in list(io.infos)),
             "camera_info of the last frame")
    out = {m.header.frame_id: m for m in io.images}
    scales = {m.header.frame_id: m for m in io.scales}
    info_stamps = {m.header.stamp for m in io.infos}
    passed = 0
    for fid, t, p, gp, index in plan:
        # A phase this close to where G turns 0 would be a coin toss in the last bit: not judged.
        edge = (g(p - 1e-9) > 0) != (g(p + 1e-9) > 0)
        check(abs(io.trust[index].data - gp) < 1e-9,
              f"gait mode {fid}: trust {io.trust[index].data} expected {gp}")
        if edge:
            continue
        check((fid in out) == (gp > 0), f"gait mode {fid} at phase {p:.6f} (G {gp}): "
              f"{'missing' if gp > 0 else 'passed'}")
        if gp > 0 and fid in out:
            passed += 1
            s = scales.get(fid)
            check(s is not None and s.header.stamp == t and abs(s.vector.x - 1 / gp) < 1e-9 *
                  (1 / gp) and abs(s.vector.y - gp) < 1e-9,
                  f"gait mode {fid}: covariance scale 1/G = {1 / gp}, got {s and s.vector}")
            check(t in info_stamps, f"gait mode {fid}: camera_info with the image's stamp")
    check(0 < passed < len(plan), f"gait mode: some frames pass, some not ({passed})")
    check(any(0 < gp < 1 for *_, gp, _ in plan), "gait mode: G strictly between 0 and 1 somewhere")
    check(len(scales) == len(out), "one covariance_scale per passed frame")
    return len(plan)


def main():
    with tempfile.TemporaryDirectory() as tmp:
        os.environ.update({"ROS_HOME": tmp, "ROS_LOG_DIR": tmp, "ROS_HOSTNAME": "127.0.0.1"})
        os.environ.pop("ROS_IP", None)
        step_yaml = os.path.join(tmp, "step.trust.yaml")
        sampled_csv = os.path.join(tmp, "sampled.trust.csv")
        subprocess.run([CLI, "trust", "--gait", GAIT, "--window", "0.2", "--out", step_yaml],
                       check=True)
        subprocess.run([CLI, "trust", "--gait", GAIT, "--smooth", "10", "20", "--samples", "200",
                        "--out", sampled_csv], check=True)
        step = json.loads(subprocess.run([CLI, "trust", "--gait", GAIT, "--window", "0.2"],
                                         check=True, capture_output=True, text=True).stdout)
        sampled = json.loads(subprocess.run(
            [CLI, "trust", "--gait", GAIT, "--smooth", "10", "20", "--samples", "200"],
            check=True, capture_output=True, text=True).stdout)
        with open(GAIT) as f:
            omega = json.load(f)["temporal_freq_rad_s"]
        t0_s = 1000.25
        try:
            uri = start_master(tmp)
            os.environ["ROS_MASTER_URI"] = uri
            start_node(tmp, "by_topic", {"trust_file": step_yaml, "phase_timeout_s": 0.0,
                                         "queue_size": 100})
            start_node(tmp, "by_gait", {"trust_file": sampled_csv, "gait_file": GAIT,
                                        "t0_s": t0_s, "queue_size": 100})
            bad = start_node(tmp, "bad", {"trust_file": os.path.join(tmp, "missing.trust.json")})
            # A YAML alias bomb (anchors referencing anchors) as the trust table: exit 2 at once.
            bomb_yaml = os.path.join(tmp, "bomb.trust.yaml")
            with open(step_yaml) as f, open(bomb_yaml, "w") as out:
                out.write(f.read() + "".join(
                    "x-l%d: &l%d [%s]\n" % (k, k, ", ".join(
                        ['"lol"'] * 9 if k == 0 else ["*l%d" % (k - 1)] * 9)) for k in range(9)))
            bomb = start_node(tmp, "bomb", {"trust_file": bomb_yaml})
            # Every private parameter checked at start: exit 2 naming it (each in its own
            # namespace, all at once).
            bad_params = [
                ("t0_s", {"gait_file": GAIT}),  # missing with a gait
                ("t0_s", {"gait_file": GAIT, "t0_s": "abc"}),
                ("t0_s", {"gait_file": GAIT, "t0_s": "nan"}),
                ("t0_s", {"gait_file": GAIT, "t0_s": "inf"}),
                ("t0_s", {"gait_file": GAIT, "t0_s": "-inf"}),
                ("t0_s", {"gait_file": GAIT, "t0_s": "1e300"}),
                ("t0_s", {"gait_file": GAIT, "t0_s": "-2e12"}),
                ("t0_s", {"gait_file": GAIT, "t0_s": "true"}),
                ("t0_s", {"t0_s": "5"}),  # without a gait: the topic gives the phase
                ("phase_timeout_s", {"phase_timeout_s": "-1"}),
                ("phase_timeout_s", {"phase_timeout_s": "nan"}),
                ("phase_timeout_s", {"phase_timeout_s": "inf"}),
                ("phase_timeout_s", {"phase_timeout_s": "abc"}),
                ("phase_timeout_s", {"gait_file": GAIT, "t0_s": "0", "phase_timeout_s": "2"}),
                ("queue_size", {"queue_size": "-5"}),
                ("queue_size", {"queue_size": "0"}),
                ("queue_size", {"queue_size": "2.5"}),
                ("queue_size", {"queue_size": "abc"}),
                ("queue_size", {"queue_size": "1000000000"}),
                ("gait_file", {"gait_file": "7", "t0_s": "0"}),
                ("trust_file", {"trust_file": "3"}),
                ("queue_sise", {"queue_sise": "3"}),  # misspelt: unknown
            ]
            bad_nodes = []
            for i, (name, params) in enumerate(bad_params):
                params = {"trust_file": step_yaml, **params}
                bad_nodes.append((name, params, f"badparam{i}",
                                  start_node(tmp, f"badparam{i}", params)))
            for name, params, ns, p in bad_nodes:
                try:
                    code = p.wait(timeout=DEADLINE_S)
                except subprocess.TimeoutExpired:
                    code = None
                with open(os.path.join(tmp, f"{ns}.log")) as f:
                    log = f.read()
                check(code == 2 and f"~{name}:" in log,
                      f"parameters {params}: exit 2 naming ~{name}, got {code}: {log[-300:]}")
            rospy.init_node("gate_test", anonymous=True, disable_signals=True)
            a, b = Io("by_topic", True), Io("by_gait", False)
            if wait_for(lambda: a.connected() and b.connected(), "the nodes' connections"):
                b.pub_info.publish(CameraInfo(width=2, height=1, distortion_model="plumb_bob"))
                n_a = run_topic_mode(a, table_g(step))
                n_b = run_gait_mode(b, table_g(sampled), omega, t0_s)
                print(f"topic mode: {n_a} frames, gait mode: {n_b} frames")
            try:
                rc = bad.wait(timeout=DEADLINE_S)
            except subprocess.TimeoutExpired:
                rc = None
            with open(os.path.join(tmp, "bad.log")) as f:
                log = f.read()
            check(rc == 2 and "missing.trust.json" in log,
                  f"a trust file that does not read: exit 2 naming it, got {rc}: {log[-300:]}")
            try:
                rc = bomb.wait(timeout=DEADLINE_S)
            except subprocess.TimeoutExpired:
                rc = None
            with open(os.path.join(tmp, "bomb.log")) as f:
                log = f.read()
            check(rc == 2 and "bomb.trust.yaml" in log and "aliases" in log,
                  f"a YAML alias bomb: exit 2 naming the file and the aliases, got {rc}: {log[-300:]}")
        finally:
            rospy.signal_shutdown("test done")
            for p in reversed(procs):
                if p.poll() is None:
                    p.terminate()
            for p in procs:
                try:
                    p.wait(timeout=10)
                except subprocess.TimeoutExpired:
                    p.kill()
                    p.wait()
            if failures:
                for name in ("by_topic", "by_gait"):
                    with open(os.path.join(tmp, f"{name}.log")) as f:
                        print(f"--- {name} log:\n" + f.read()[-2000:])
    print(f"{len(failures)} failures")
    return 1 if failures else 0


sys.exit(main())
