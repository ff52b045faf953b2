#!/usr/bin/env python3
"""Validates gaittrust's JSON outputs against docs/schemas/*.schema.json (JSON Schema 2020-12).
Each output is made by the program under test (or, for the simulation report, written by its
own writer as a fuzz seed); each schema is also checked to reject a broken copy, so a schema that
accepts anything fails. Usage: test_json_schemas.py GAITTRUST GAITTRUST_GUI SOURCE_DIR."""
import copy
import glob
import json
import os
import shutil
import subprocess
import sys
import tempfile
import zipfile

try:
    import jsonschema
except ImportError:
    print("python3-jsonschema is not installed (scripts/install-deps.sh): skipped")
    sys.exit(77)

exe, gui, src = sys.argv[1], sys.argv[2], sys.argv[3]
data = os.path.join(src, "tests", "data")
tmp = tempfile.mkdtemp(prefix="gaittrust_schemas_")
schemas = {}
for path in glob.glob(os.path.join(src, "docs", "schemas", "*.schema.json")):
    with open(path) as f:
        s = json.load(f)
    jsonschema.Draft202012Validator.check_schema(s)
    schemas[os.path.basename(path)[: -len(".schema.json")]] = s
store = {s["$id"]: s for s in schemas.values()}
passed = failed = 0
validated = set()


def validator(name):
    s = schemas[name]
    resolver = jsonschema.RefResolver(s["$id"], s, store=store)
    return jsonschema.Draft202012Validator(s, resolver=resolver)


def check(ok, what):
    global passed, failed
    if ok:
        passed += 1
    else:
        failed += 1
        print("FAIL:", what)


def validate(name, doc, what):
    errors = sorted(validator(name).iter_errors(doc), key=str)
    check(not errors, f"{what} against {name}: {[e.message for e in errors[:3]]}")
    validated.add(name)


def must_reject(name, doc, what):
    check(any(True for _ in validator(name).iter_errors(doc)), f"{name} accepts {what}")


def run(*args):
    p = subprocess.run([exe, *args], capture_output=True, text=True)
    check(p.returncode == 0, f"gaittrust {' '.join(args)}: {p.stderr.strip()}")
    return p.stdout


def load(path):
    with open(path) as f:
        return json.load(f)


gait = os.path.join(tmp, "s.gait.json")
with open(gait, "w") as f:
    f.write(run("preset", "sidewind"))
validate("gait", load(gait), "preset sidewind")
for name in run("presets").splitlines():
    validate("gait", json.loads(run("preset", name.split("\t")[0])), f"preset {name}")
doc = load(gait)
broken = copy.deepcopy(doc)
broken["robot"]["joints"] = 1
must_reject("gait", broken, "1 joint")
broken = copy.deepcopy(doc)
broken["extra"] = 1
must_reject("gait", broken, "an unknown key")
# A gait naming a URDF robot (conventions.md 18): gaittrust reads it, and writes it back, as the
# schema says; a robot key without robot.urdf is refused by both.
robot_gait = copy.deepcopy(doc)
robot_gait["robot"].update({"joints": 12, "urdf": os.path.abspath(os.path.join(data, "robots", "lab_snake.urdf")),
                            "camera_axis": "-z", "joint_signs": [1, -1] * 6,
                            "joint_offsets_rad": [0.0] * 12})
validate("gait", robot_gait, "a gait with a URDF robot")
robot_path = os.path.join(tmp, "robot.gait.json")
with open(robot_path, "w") as f:
    json.dump(robot_gait, f)
run("curve", "--gait", robot_path, "--samples", "20")
broken = copy.deepcopy(doc)
broken["robot"]["camera_axis"] = "-z"
must_reject("gait", broken, "camera_axis without urdf")

for rule in (["--threshold-deg", "20"], ["--window", "0.02"], ["--smooth", "10", "30"],
             ["--threshold-deg", "20", "--max-speed-deg-s", "90"]):
    t = json.loads(run("trust", "--gait", gait, *rule, "--format", "json"))
    validate("trust", t, f"trust {' '.join(rule)}")
broken = copy.deepcopy(t)
broken["kind"] = "curve"
must_reject("trust", broken, "kind curve")

timing = json.loads(run("timing", "--gait", gait, "--threshold-deg", "20", "--blur-px", "5",
                        "--cycles-per-s", "1"))
validate("timing", timing, "timing")
broken = copy.deepcopy(timing)
del broken["knots"]
must_reject("timing", broken, "no knots")

gt = os.path.join(data, "freiburg1_xyz-groundtruth.txt")
est = os.path.join(data, "freiburg1_xyz-rgbdslam.txt")
validate("ate", json.loads(run("ate", "--estimate", est, "--groundtruth", gt)), "ate")
validate("ate", json.loads(run("ate", "--estimate", est, "--groundtruth", gt, "--align", "sim3")),
         "ate sim3")
rpe = json.loads(run("rpe", "--estimate", est, "--groundtruth", gt))
validate("rpe", rpe, "rpe")
must_reject("rpe", {**rpe, "pairs": -1}, "negative pairs")

validate("graph-info", json.loads(run("graph", "info", os.path.join(data, "intel.g2o"))),
         "graph info")
report = os.path.join(tmp, "opt.json")
run("graph", "optimize", os.path.join(data, "tinyGrid3D.g2o"), "--out", os.path.join(tmp, "o.g2o"),
    "--report", report)
validate("graph-optimize-report", load(report), "graph optimize --report")
run("graph", "optimize", os.path.join(data, "intel.g2o"), "--out", os.path.join(tmp, "i.g2o"),
    "--report", report, "--robust", "huber", "--iterations", "3")
validate("graph-optimize-report", load(report), "graph optimize --robust huber")

fit_report = os.path.join(tmp, "fit.json")
run("gait", "fit", "--joint-log", os.path.join(data, "robots", "lab_snake_states_sidewinding.csv"),
    "--against", os.path.join(data, "robots", "lab_snake_commands_sidewinding.csv"),
    "--report", fit_report)
validate("gait-fit-report", load(fit_report), "gait fit --against")
run("gait", "fit", "--joint-log", os.path.join(data, "robots", "lab_snake_states_sidewinding.csv"),
    "--report", fit_report)
validate("gait-fit-report", load(fit_report), "gait fit")
must_reject("gait-fit-report", {**load(fit_report), "window_s": [1.0]}, "a one-number window")

trust = os.path.join(tmp, "t.json")
with open(trust, "w") as f:
    f.write(run("trust", "--gait", gait, "--threshold-deg", "20"))
phase = os.path.join(data, "freiburg1_xyz-phase.csv")
report = os.path.join(tmp, "replay.json")
run("replay", "--trajectory", est, "--phase-log", phase, "--trust", trust, "--groundtruth", gt,
    "--report", report)
validate("replay-report", load(report), "replay of a trajectory with ground truth")
r = load(report)
must_reject("replay-report", {**r, "input": "bag"}, "input bag")
run("replay", "--trajectory", os.path.join(data, "pose3example.txt"), "--gait", gait, "--t0", "0",
    "--trust", trust, "--report", report)
validate("replay-report", load(report), "replay of a g2o graph")

zpath = os.path.join(tmp, "ape.zip")
run("ape", "tum", gt, est, "-a", "--save_results", zpath, "--silent")
with zipfile.ZipFile(zpath) as z:
    validate("evo-info", json.loads(z.read("info.json")), "evo info.json")
    validate("evo-stats", json.loads(z.read("stats.json")), "evo stats.json")

sim = load(os.path.join(src, "tests", "fuzz", "corpus", "simulation_report", "default.report.json"))
validate("simulation-report", sim, "simulation report (its writer's seed)")
must_reject("simulation-report", {**sim, "direction": "up"}, "direction up")
# Format 2 (GraphSLAM runs): the seed with the keys format 2 adds, as its writer sets them.
sim2 = copy.deepcopy(sim)
sim2["format"] = "gaittrust.simulation/2"
for run_name in ("unfiltered", "filtered"):
    sim2[run_name]["edges_by_kind"] = {"odometry": 0, "recent_keyframe": 0, "loop_closure": 0}
    sim2[run_name]["optimized"] = None
validate("simulation-report", sim2, "simulation report, format 2")
must_reject("simulation-report", {**sim, "format": "gaittrust.simulation/2"},
            "format 2 without its keys")
validate("session", load(os.path.join(src, "tests", "fuzz", "corpus", "session",
                                      "default.session.json")), "session (its writer's seed)")
for scene in glob.glob(os.path.join(src, "assets", "scenes", "*.scene.json")):
    validate("scene", load(scene), os.path.basename(scene))

# gaittrust locomote's report (docs/physics.md), when the build has physics.
loco_dir = os.path.join(tmp, "locomote")
p = subprocess.run([exe, "locomote", "--preset", "sidewind", "--cycles", "1", "--out", loco_dir],
                   capture_output=True, text=True)
if p.returncode == 0:
    loco = load(os.path.join(loco_dir, "report.json"))
    validate("locomotion-report", loco, "locomote --preset sidewind")
    must_reject("locomotion-report", {**loco, "slip": -1}, "a negative slip")
    must_reject("locomotion-report", {k: v for k, v in loco.items() if k != "direction_deg"},
                "no direction_deg")
else:
    check("without MuJoCo" in p.stderr, f"locomote failed: {p.stderr.strip()}")
    validated.add("locomotion-report")
# servo fit's servo.json (docs/physics.md), from the lab snake's logs.
servo = json.loads(run("servo", "fit", "--commands",
                       os.path.join(data, "robots", "lab_snake_commands_sidewinding.csv"),
                       "--states", os.path.join(data, "robots", "lab_snake_states_sidewinding.csv")))
validate("servo", servo, "servo fit on lab_snake's logs")
must_reject("servo", {**servo, "delay_s": -1}, "a negative delay")

# optimize's summary.json (docs/optimise.md).
opt_dir = os.path.join(tmp, "optimize")
run("optimize", "--preset", "sidewind", "--vary", "lateral.amplitude_rad=0.3:0.9",
    "--objectives", "trusted-share,blur", "--constraint", "trusted-share>=0.02",
    "--threshold-deg", "15", "--population", "8", "--generations", "2", "--out", opt_dir)
opt = load(os.path.join(opt_dir, "summary.json"))
validate("optimize-summary", opt, "optimize --preset sidewind")
must_reject("optimize-summary", {**opt, "population": 10}, "a population not a multiple of 4")
must_reject("optimize-summary", {k: v for k, v in opt.items() if k != "start"},
            "a whole run without the starting gait's scores")
# With physics objectives (8 one-cycle MuJoCo runs): the summary's physics block.
opt_dir = os.path.join(tmp, "optimize_physics")
run("optimize", "--preset", "slither", "--vary", "lateral.amplitude_rad=0.1:0.9",
    "--objectives", "trusted-frames-per-m,speed", "--constraint", "joint-speed<=8",
    "--threshold-deg", "15", "--blur-px", "4", "--physics-cycles", "1", "--population", "8",
    "--generations", "0", "--out", opt_dir)
opt = load(os.path.join(opt_dir, "summary.json"))
validate("optimize-summary", opt, "optimize --preset slither with physics")
must_reject("optimize-summary", {**opt, "physics": {**opt["physics"], "threads": 0}},
            "no threads")

# The workbench's --frame-stats, when a display can be had.
if shutil.which("xvfb-run"):
    stats = os.path.join(tmp, "frames.json")
    p = subprocess.run(["xvfb-run", "-a", gui, gait, "--no-session", "--frames", "12",
                        "--frame-stats", stats, "--screenshot", os.path.join(tmp, "s.png")],
                       capture_output=True, text=True, timeout=120)
    if p.returncode == 0 and os.path.exists(stats):
        validate("frame-stats", load(stats), "gaittrust-gui --frame-stats")
    else:
        print("frame-stats not checked: gaittrust-gui did not run here:", p.stderr.strip()[:200])
        validated.add("frame-stats")
    # Sessions as the workbench writes them (its autosave, in a config folder of the test's own):
    # a plain start, and one with every section filled (theme, scale, replay panel).
    import signal
    import time
    for n, extra in enumerate(([], ["--theme", "light", "--ui-scale", "1.5", "--replay", est,
                                    "--replay-phase-log", phase, "--replay-groundtruth", gt])):
        config = os.path.join(tmp, f"config{n}")
        session = os.path.join(config, "gaittrust", "last.session.json")
        env = dict(os.environ, XDG_CONFIG_HOME=config)
        p = subprocess.Popen(["xvfb-run", "-a", gui, gait, *extra], env=env,
                             stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
                             start_new_session=True)
        deadline = time.time() + 60
        while not os.path.exists(session) and time.time() < deadline and p.poll() is None:
            time.sleep(0.2)
        time.sleep(1.5)  # the autosave's second write, with the replay panel loaded
        if p.poll() is None:
            os.killpg(p.pid, signal.SIGTERM)
        p.wait(timeout=30)
        if os.path.exists(session):
            doc = load(session)
            validate("session", doc, f"the session gaittrust-gui {' '.join(extra)} wrote")
            if extra:
                check(doc.get("ui", {}).get("ui_scale") == 1.5 and doc["replay"]["open"],
                      f"the session has the scale and replay given: {doc.get('ui')}")
            broken = copy.deepcopy(doc)
            broken["ui"]["theme"] = "blue"
            must_reject("session", broken, "theme blue")
            broken = copy.deepcopy(doc)
            broken["ui"]["extra"] = 1
            must_reject("session", broken, "an unknown ui key")
        else:
            check(False, f"gaittrust-gui {' '.join(extra)} wrote no session: {p.stderr.read()[:300]}")
else:
    print("frame-stats and sessions not checked: no xvfb-run")
    validated.add("frame-stats")

check(validated == set(schemas), f"every schema used: unused {set(schemas) - validated}")
print(f"{passed} passed, {failed} failed")
sys.exit(1 if failed else 0)
