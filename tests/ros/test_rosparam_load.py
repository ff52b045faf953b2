#!/usr/bin/python3
"""Trust and timing tables as ROS parameters, checked with the real ROS 1 tooling.

--format yaml is loaded with Debian's rosparam (rosparam.load_file) and marshalled as the
parameter server would (XML-RPC without None); every real value must arrive as a float and the
intervals as a list of dicts. --format ros2 is checked against the ROS 2 parameter-file rules
(ROS 2 is not packaged in Debian 12): one node key, one ros__parameters map, every value a scalar
or a flat array of one scalar type, no None.

Usage: test_rosparam_load.py GAITTRUST_CLI GAIT_FILE
"""
import json
import subprocess
import sys
import xmlrpc.client

try:
    import rosparam
    import yaml
except ImportError as e:  # CI installs python3-rosparam; a bare machine skips cleanly
    print(f"SKIP: rosparam or yaml not importable ({e}); install python3-rosparam python3-yaml")
    sys.exit(77)

CLI, GAIT = sys.argv[1], sys.argv[2]
RULES = {
    "threshold": ["--threshold-deg", "14"],
    "threshold_speed": ["--threshold-deg", "14", "--max-speed-deg-s", "300"],
    "window": ["--window", "0.05"],
    "window_speed": ["--window", "0.05", "--max-speed-deg-s", "400"],
    "smooth": ["--smooth", "10", "20", "--samples", "50"],
    "smooth_speed": ["--smooth", "10", "20", "--max-speed-deg-s", "300", "--samples", "50"],
    # A threshold below every deviation: a table with no intervals.
    "no_intervals": ["--threshold-deg", "0.001"],
}
REAL_RULE_KEYS = {"threshold_deg", "window", "full_deg", "zero_deg", "max_speed_deg_s"}
# Timing tables (gaittrust timing): a plain one, a slowed one, and one with a rate of 1 (which a
# YAML 1.1 reader takes for an integer unless written 1.0).
TIMINGS = {
    "timing_threshold": ["--threshold-deg", "14", "--max-speed-deg-s", "60", "--cycles-per-s", "1"],
    "timing_window": ["--window", "0.05", "--blur-px", "5", "--cycles-per-s", "0.5"],
    "timing_identity": ["--threshold-deg", "14", "--max-speed-deg-s", "100000",
                        "--cycles-per-s", "1"],
}
TIMING_REALS = ("base_cycles_per_s", "max_speed_deg_s", "cycle_time_s", "trusted_time_share")
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)


def cli(args, command="trust"):
    return subprocess.run([CLI, command, "--gait", GAIT] + args, check=True,
                          capture_output=True, text=True).stdout


def load_ros1(path, name):
    """rosparam.load_file into a namespace, then XML-RPC marshalling as the parameter server."""
    loaded = rosparam.load_file(path, default_namespace="/head_camera")
    check(len(loaded) == 1, f"{name}: one document")
    params, ns = loaded[0]
    check(ns.rstrip("/") == "/head_camera", f"{name}: namespace {ns}")
    try:
        xmlrpc.client.dumps((params,), allow_none=False)
    except TypeError as e:
        failures.append(f"{name}: XML-RPC marshalling failed: {e}")
    return params


def check_ros1(name, args, tmp):
    path = f"{tmp}/{name}.trust.yaml"
    with open(path, "w") as f:
        f.write(cli(args + ["--format", "yaml"]))
    params = load_ros1(path, name)
    rule = params["rule"]
    for key in REAL_RULE_KEYS & rule.keys():
        check(type(rule[key]) is float, f"{name}: rule.{key} is {type(rule[key]).__name__}")
    check(type(rule["samples"]) is int, f"{name}: rule.samples is an int")
    check(("max_speed_deg_s" in rule) == ("--max-speed-deg-s" in args),
          f"{name}: max_speed_deg_s present exactly when given")
    if params["kind"] == "step":
        check(type(params["default"]) is float, f"{name}: default is a float")
        ivs = params["intervals"]
        check(type(ivs) is list and all(type(iv) is dict for iv in ivs),
              f"{name}: intervals a list of dicts")
        for iv in ivs:
            for key in ("begin", "end", "trust"):
                check(type(iv[key]) is float, f"{name}: interval {key} is {type(iv[key]).__name__}")
        if name == "no_intervals":
            check(ivs == [], f"{name}: no intervals")
        else:
            check(len(ivs) > 0, f"{name}: some intervals")
    else:
        s = params["samples"]
        check(len(s) == 50 and all(type(x) is float for x in s), f"{name}: samples all floats")
    return params


def scalar_type(v):
    return type(v) if type(v) in (bool, int, float, str) else None


def flatten(prefix, value, out):
    """ROS 2 reads nested maps as dotted names."""
    if isinstance(value, dict):
        for k, v in value.items():
            flatten(f"{prefix}.{k}" if prefix else k, v, out)
    else:
        out[prefix] = value


def ros2_params(name, text, node):
    """The ROS 2 parameter-file rules; returns the parameters by dotted name."""
    doc = yaml.safe_load(text)
    check(isinstance(doc, dict) and list(doc) == [node], f"{name}: one node key {node}")
    top = doc[node]
    check(list(top) == ["ros__parameters"], f"{name}: one ros__parameters map")
    params = {}
    flatten("", top["ros__parameters"], params)
    for key, v in params.items():
        if isinstance(v, list):
            types = {scalar_type(x) for x in v}
            check(len(v) > 0 and len(types) == 1 and None not in types,
                  f"{name}: {key} a non-empty flat array of one scalar type: {v}")
        else:
            check(scalar_type(v) is not None, f"{name}: {key} a scalar, got {v!r}")
    return params


def check_ros2(name, args, ros1, node):
    extra = ["--ros2-node", node] if node else []
    params = ros2_params(name, cli(args + ["--format", "ros2"] + extra), node or "gaittrust_trust")
    for key in REAL_RULE_KEYS:
        if f"rule.{key}" in params:
            check(type(params[f"rule.{key}"]) is float, f"{name}: rule.{key} a double")
    # The same table as the ROS 1 file.
    if ros1["kind"] == "step":
        n = params["intervals.count"]
        check(n == len(ros1["intervals"]), f"{name}: intervals.count")
        for col, key in (("begin", "begin"), ("end", "end"), ("value", "trust")):
            got = params.get(f"intervals.{col}", [])
            check(got == [iv[key] for iv in ros1["intervals"]], f"{name}: intervals.{col}")
        check(type(params["default"]) is float, f"{name}: default a double")
    else:
        check(params["samples"] == ros1["samples"], f"{name}: samples")


def check_timing(name, args, tmp):
    path = f"{tmp}/{name}.timing.yaml"
    with open(path, "w") as f:
        f.write(cli(args + ["--format", "yaml"], "timing"))
    ros1 = load_ros1(path, name)
    check(ros1.get("format") == "gaittrust.timing/1", f"{name}: format")
    for key in TIMING_REALS:
        check(type(ros1.get(key)) is float, f"{name}: {key} is {type(ros1.get(key)).__name__}")
    knots = ros1.get("knots")
    check(type(knots) is list and len(knots) >= 2 and all(type(k) is dict for k in knots),
          f"{name}: knots a list of dicts")
    for k in knots or []:
        for key in ("phase", "time_s"):
            check(type(k.get(key)) is float, f"{name}: knot {key} is {type(k.get(key)).__name__}")
    check(knots[0] == {"phase": 0.0, "time_s": 0.0} and knots[-1]["phase"] == 1.0 and
          knots[-1]["time_s"] == ros1["cycle_time_s"], f"{name}: knots from (0, 0) to (1, T)")
    # The same table as JSON, number for number.
    js = json.loads(cli(args, "timing"))
    check(all(ros1[k] == js[k] for k in TIMING_REALS) and knots == js["knots"],
          f"{name}: the YAML holds the JSON's numbers")
    for node in (None, "/robot/timing"):
        extra = ["--ros2-node", node] if node else []
        params = ros2_params(name, cli(args + ["--format", "ros2"] + extra, "timing"),
                             node or "gaittrust_timing")
        check(params.get("knots.phase") == [k["phase"] for k in knots] and
              params.get("knots.time_s") == [k["time_s"] for k in knots],
              f"{name}: knots.phase and knots.time_s are the knots")
        check(all(type(params.get(k)) is float for k in TIMING_REALS), f"{name}: reals are doubles")
        check(not any(k.startswith("knots") and k not in ("knots.phase", "knots.time_s")
                      for k in params), f"{name}: knots only as two arrays")


def main():
    import tempfile
    with tempfile.TemporaryDirectory() as tmp:
        for name, args in RULES.items():
            ros1 = check_ros1(name, args, tmp)
            check_ros2(name, args, ros1, None)
            check_ros2(name, args, ros1, "/robot/trust_gate")
        for name, args in TIMINGS.items():
            check_timing(name, args, tmp)
    for f in failures:
        print("FAIL:", f)
    print(f"{len(RULES)} trust tables, {len(TIMINGS)} timing tables, {len(failures)} failures")
    return 1 if failures else 0


sys.exit(main())
