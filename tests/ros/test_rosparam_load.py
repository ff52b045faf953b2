#!/usr/bin/python3
"""Trust tables as ROS parameters, checked with the real ROS 1 tooling.

--format yaml is loaded with Debian's rosparam (rosparam.load_file) and marshalled as the
parameter server would (XML-RPC without None); every real value must arrive as a float and the
intervals as a list of dicts. --format ros2 is checked against the ROS 2 parameter-file rules
(ROS 2 is not packaged in Debian 12): one node key, one ros__parameters map, every value a scalar
or a flat array of one scalar type, no None.

Usage: test_rosparam_load.py GAITTRUST_CLI GAIT_FILE
"""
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
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)


def cli(args):
    return subprocess.run([CLI, "trust", "--gait", GAIT] + args, check=True,
                          capture_output=True, text=True).stdout


def check_ros1(name, args, tmp):
    path = f"{tmp}/{name}.trust.yaml"
    with open(path, "w") as f:
        f.write(cli(args + ["--format", "yaml"]))
    loaded = rosparam.load_file(path, default_namespace="/head_camera_trust")
    check(len(loaded) == 1, f"{name}: one document")
    params, ns = loaded[0]
    check(ns.rstrip("/") == "/head_camera_trust", f"{name}: namespace {ns}")
    # What rosparam's upload does: the parameter server's XML-RPC refuses None.
    try:
        xmlrpc.client.dumps((params,), allow_none=False)
    except TypeError as e:
        failures.append(f"{name}: XML-RPC marshalling failed: {e}")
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


def check_ros2(name, args, ros1, node):
    extra = ["--ros2-node", node] if node else []
    doc = yaml.safe_load(cli(args + ["--format", "ros2"] + extra))
    node = node or "gaittrust_trust"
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


def main():
    import tempfile
    with tempfile.TemporaryDirectory() as tmp:
        for name, args in RULES.items():
            ros1 = check_ros1(name, args, tmp)
            check_ros2(name, args, ros1, None)
            check_ros2(name, args, ros1, "/robot/trust_gate")
    for f in failures:
        print("FAIL:", f)
    print(f"{len(RULES)} tables, {len(failures)} failures")
    return 1 if failures else 0


sys.exit(main())
