#!/usr/bin/env python3
"""Reads `gaittrust ape|rpe ... --save_results F.zip` back the way evo's
file_interface.load_res_file does (zipfile + numpy.load) and checks evo's layout: info.json and
stats.json (json.dumps of evo's dicts, evo's key order), one .npy per array in evo's order, and
statistics that numpy recomputes from error_array. Usage: test_evo_result_zip.py GAITTRUST DATA."""
import io
import json
import os
import subprocess
import sys
import tempfile
import zipfile

try:
    import numpy as np
except ImportError:
    print("numpy is not installed (python3-numpy): skipped")
    sys.exit(77)

failures = 0
passes = 0


def check(ok, what):
    global failures, passes
    passes += 1 if ok else 0
    if not ok:
        failures += 1
        print("FAIL:", what)


def run(args):
    p = subprocess.run(args, capture_output=True, text=True)
    if p.returncode != 0:
        print(p.stdout, p.stderr)
    return p


def load(path):
    """evo's load_res_file, reduced to what it reads."""
    with zipfile.ZipFile(path) as archive:
        names = archive.namelist()
        info = json.loads(archive.read("info.json").decode("utf-8"))
        stats_text = archive.read("stats.json").decode("utf-8")
        arrays = {}
        for n in names:
            if n.endswith(".npy"):
                raw = archive.read(n)
                arrays[n[:-4]] = np.load(io.BytesIO(raw))
                again = io.BytesIO()
                np.save(again, arrays[n[:-4]])
                check(again.getvalue() == raw, f"{n}: the bytes np.save writes")
        bad = archive.testzip()
    return names, info, stats_text, arrays, bad


def check_stats(stats, error, label):
    want = {
        "rmse": float(np.sqrt(np.mean(np.power(error, 2)))),
        "mean": float(np.mean(error)),
        "median": float(np.median(error)),
        "std": float(np.std(error)),
        "min": float(np.min(error)),
        "max": float(np.max(error)),
        "sse": float(np.sum(np.power(error, 2))),
    }
    check(list(stats.keys()) == list(want.keys()), f"{label}: stats keys in evo's order: {list(stats)}")
    for k, v in want.items():
        check(abs(stats[k] - v) <= 1e-12 * max(1.0, abs(v)), f"{label}: {k} {stats[k]} vs numpy {v}")


def main():
    exe, data = sys.argv[1], sys.argv[2]
    gt = os.path.join(data, "freiburg1_xyz-groundtruth.txt")
    est = os.path.join(data, "freiburg1_xyz-rgbdslam.txt")
    tmp = tempfile.mkdtemp(prefix="gaittrust_evo_zip_")

    # APE, TUM form, SE(3) alignment.
    zpath = os.path.join(tmp, "ape.zip")
    p = run([exe, "ape", "tum", gt, est, "-a", "--save_results", zpath])
    check(p.returncode == 0, "ape tum exit 0")
    names, info, stats_text, arrays, bad = load(zpath)
    check(bad is None, "zip CRCs are right")
    check(names == ["info.json", "stats.json", "error_array.npy", "seconds_from_start.npy",
                    "timestamps.npy", "distances_from_start.npy", "distances.npy",
                    "alignment_transformation_sim3.npy"], f"ape zip entries: {names}")
    check(info == {"title": "APE w.r.t. translation part (m)\n(with SE(3) Umeyama alignment)",
                   "ref_name": gt, "est_name": est, "label": "APE (m)"}, f"info.json: {info}")
    check(list(info.keys()) == ["title", "ref_name", "est_name", "label"], "info.json key order")
    stats = json.loads(stats_text)
    # json.dumps of evo's dict, byte for byte (separators ', ' and ': ', Python float repr).
    check(stats_text == json.dumps(stats), f"stats.json is json.dumps' text: {stats_text}")
    err = arrays["error_array"]
    check(err.dtype == np.float64 and err.shape == (785,), f"error_array {err.dtype} {err.shape}")
    check(abs(stats["rmse"] - 0.013470) < 1e-6, f"rmse {stats['rmse']} (evo: 0.013470)")
    check_stats(stats, err, "ape")
    ts = arrays["timestamps"]
    check(ts.shape == (785,) and np.all(np.diff(ts) > 0), "timestamps: 785, increasing")
    check(np.allclose(arrays["seconds_from_start"], ts - ts[0], atol=1e-9), "seconds_from_start")
    check(arrays["distances"][0] == 0 and np.all(np.diff(arrays["distances"]) >= 0), "distances")
    check(arrays["distances_from_start"].shape == (785,), "distances_from_start")
    m = arrays["alignment_transformation_sim3"]
    check(m.shape == (4, 4) and np.allclose(m[3], [0, 0, 0, 1]), "alignment matrix shape")
    r = m[:3, :3]
    check(np.allclose(r @ r.T, np.eye(3), atol=1e-9) and abs(np.linalg.det(r) - 1) < 1e-9,
          "SE(3) alignment: a rotation")
    # The printed block shows the same numbers.
    for k in ("max", "mean", "median", "min", "rmse", "sse", "std"):
        check(f"{k:>10}\t{stats[k]:.6f}\n" in p.stdout, f"stdout has {k} as evo prints it")

    # Sim(3): the matrix carries the scale (cube root of det).
    zpath = os.path.join(tmp, "sim3.zip")
    check(run([exe, "ate", "tum", gt, est, "-a", "-s", "--save_results", zpath]).returncode == 0,
          "ate tum -a -s exit 0")
    _, info, stats_text, arrays, _ = load(zpath)
    s = np.cbrt(np.linalg.det(arrays["alignment_transformation_sim3"][:3, :3]))
    check(abs(s - 1.008001) < 1e-6, f"sim3 scale {s} (evo: 1.008001)")
    check(abs(json.loads(stats_text)["rmse"] - 0.013389) < 1e-6, "sim3 rmse (evo: 0.013389)")

    # RPE: the arrays start at the first pair's end.
    zpath = os.path.join(tmp, "rpe.zip")
    check(run([exe, "rpe", "tum", gt, est, "--save_results", zpath]).returncode == 0, "rpe exit 0")
    names, info, stats_text, arrays, _ = load(zpath)
    check(names == ["info.json", "stats.json", "error_array.npy", "seconds_from_start.npy",
                    "timestamps.npy", "distances_from_start.npy", "distances.npy"],
          f"rpe zip entries (no alignment without -a): {names}")
    check(info["label"] == "RPE (m)" and info["title"].startswith(
        "RPE w.r.t. translation part (m)\nfor delta = 1 (frames) using consecutive pairs\n(not aligned)"),
        f"rpe info {info}")
    check(arrays["error_array"].shape == (784,), "rpe: 784 pairs")
    check(arrays["seconds_from_start"][0] > 0, "rpe: seconds from the first pose, not the first end")
    check_stats(json.loads(stats_text), arrays["error_array"], "rpe")

    # KITTI: no time arrays.
    zpath = os.path.join(tmp, "kitti.zip")
    check(run([exe, "ape", "kitti", os.path.join(data, "KITTI_00_gt.txt"),
               os.path.join(data, "KITTI_00_ORB.txt"), "--save_results", zpath]).returncode == 0,
          "ape kitti exit 0")
    names, _, stats_text, arrays, _ = load(zpath)
    check(names == ["info.json", "stats.json", "error_array.npy"], f"kitti zip entries: {names}")
    check(arrays["error_array"].shape == (4541,), "kitti: 4541 poses")

    print(f"{passes} passed, {failures} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
