"""gaittrust.optimize against `gaittrust optimize`'s files, by the front's properties, and the
client= path (optimize and sweep) through a client that runs each task in this process from a
pickled copy, as a Dask worker would get it (test_dask.py runs a real LocalCluster). Run by ctest
with Debian's /usr/bin/python3; PYTHONPATH holds build/python, GAITTRUST_CLI the command line."""
import csv
import os
import pickle
import subprocess
import sys
import tempfile
import unittest

import numpy as np

import gaittrust

CLI = os.environ["GAITTRUST_CLI"]

VARY = {"lateral.amplitude_rad": (0.3, 0.9), "dorsal.amplitude_rad": (0.3, 0.9)}
CLI_VARY = ["--vary", "lateral.amplitude_rad=0.3:0.9", "--vary", "dorsal.amplitude_rad=0.3:0.9"]


def sidewind_front(**kw):
    args = dict(vary=VARY, objectives=["trusted-share", "blur"], constraints=["trusted-share>=0.02"],
                rule=gaittrust.TrustRule(threshold_deg=15.0), population=20, generations=9, seed=3)
    args.update(kw)
    return gaittrust.optimize(gaittrust.preset("sidewind"), **args)


def write_four_joint_urdf(path):
    links = "".join('<link name="m%d"/>' % k for k in range(1, 5))
    joints = "".join(
        '<joint name="j%d" type="revolute"><parent link="m%d"/><child link="m%d"/>'
        '<origin xyz="0 0 -0.064"/><axis xyz="%s"/>'
        '<limit lower="-1.5" upper="1.5" effort="2" velocity="3"/></joint>'
        % (k, k, k + 1, "1 0 0" if k % 2 == 0 else "0 1 0") for k in range(4))
    with open(path, "w") as f:
        f.write('<robot name="snake"><link name="m0"><visual><geometry><box size="0.05 0.05 0.06"/>'
                '</geometry></visual></link>' + links + joints + "</robot>")


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


class PickleClient:
    """Client.map/gather/nthreads as Dask has them, each task run here on pickled copies of the
    callable and its argument (what a worker unpickles); records the parts of every map."""

    def __init__(self, threads):
        self.threads = threads
        self.calls = []

    def nthreads(self):
        return {"tcp://a": self.threads - 1, "tcp://b": 1}

    def map(self, task, parts, pure=True):
        assert pure is False
        self.calls.append([len(p) for p in parts])
        task = pickle.loads(pickle.dumps(task))
        return [task(pickle.loads(pickle.dumps(p))) for p in parts]

    def gather(self, futures):
        return futures


def assert_same_front(test, a, b):
    test.assertEqual(a["keys"], b["keys"])
    test.assertEqual(a["objectives"], b["objectives"])
    for column in a["keys"] + a["objectives"]:
        np.testing.assert_array_equal(a[column], b[column], err_msg=column)
    test.assertEqual(a["gaits"], b["gaits"])
    test.assertEqual(sorted(a["all"]), sorted(b["all"]))
    for column, values in a["all"].items():
        np.testing.assert_array_equal(values, b["all"][column], err_msg=column)


class OptimizeTest(unittest.TestCase):
    def test_front_equals_the_cli_pareto_csv_and_all_csv(self):
        front = sidewind_front()
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "front")
            subprocess.run([CLI, "optimize", "--preset", "sidewind", *CLI_VARY,
                            "--objectives", "trusted-share,blur", "--constraint", "trusted-share>=0.02",
                            "--threshold-deg", "15", "--population", "20", "--generations", "9",
                            "--seed", "3", "--out", out], check=True, capture_output=True)
            rows = read_csv(os.path.join(out, "pareto.csv"))
            self.assertGreater(len(rows), 1)
            self.assertEqual(front["keys"], list(VARY))
            self.assertEqual(front["objectives"], ["trusted_share", "blur_px"])
            self.assertEqual(list(rows[0]), front["keys"] + front["objectives"] + ["gait_file"])
            self.assertEqual(len(front["gaits"]), len(rows))
            for i, row in enumerate(rows):
                for column in front["keys"] + front["objectives"]:
                    self.assertEqual(float(row[column]), front[column][i], (i, column))
                self.assertEqual(gaittrust.read_gait(os.path.join(out, row["gait_file"])),
                                 front["gaits"][i])
            every = read_csv(os.path.join(out, "all.csv"))
            self.assertEqual(len(every), 20 * 10)
            self.assertEqual(len(front["all"]["feasible"]), len(every))
            self.assertEqual(front["all"]["feasible"].dtype, np.bool_)
            for i, row in enumerate(every):
                self.assertEqual(row["feasible"] == "1", front["all"]["feasible"][i], i)
                for column in front["keys"] + ["trusted_share", "max_window", "blur_px"]:
                    self.assertEqual(float(row[column]), front["all"][column][i], (i, column))

    def test_front_is_non_dominated_and_the_start_never_beats_it(self):
        front = sidewind_front()
        f = np.column_stack([-front["trusted_share"], front["blur_px"]])  # both minimised
        all_f = np.column_stack([-front["all"]["trusted_share"], front["all"]["blur_px"]])
        feasible = front["all"]["feasible"]
        self.assertTrue(np.all(front["trusted_share"] >= 0.02))
        for row in f:
            dominated = np.all(all_f[feasible] <= row, axis=1) & np.any(all_f[feasible] < row, axis=1)
            self.assertFalse(dominated.any(), row)
        # The starting gait is the first evaluation: the preset's own values.
        start = gaittrust.preset("sidewind")
        for key in VARY:
            self.assertEqual(front["all"][key][0], start.get(key))
        self.assertTrue(np.any(np.all(f <= all_f[0], axis=1)))
        # Each row's gait reproduces its share through trust_table, as `gaittrust trust` does.
        rule = gaittrust.TrustRule(threshold_deg=15.0)
        for gait, share in zip(front["gaits"], front["trusted_share"]):
            table = gaittrust.trust_table(gait, rule)
            self.assertAlmostEqual(sum(e - b if e > b else e - b + 1 for b, e, _ in table.intervals),
                                   share, places=12)

    def test_bad_input_is_an_input_error_naming_it(self):
        cases = [
            (dict(vary={"lateral.amplitud_rad": (0.3, 0.9)}), "lateral.amplitud_rad"),
            (dict(vary={"lateral.amplitude_rad": (0.6, 0.6)}), "LO < HI"),
            (dict(vary={"lateral.amplitude_rad": (0.3,)}), "(LO, HI)"),
            (dict(vary={"robot.joints": (4.5, 20)}), "expected an integer"),
            (dict(vary={"lateral.amplitude_rad": (0.7, 0.9)}), "starting gait"),
            (dict(constraints=["blur<=4", "blur>=10"]), "constraints"),
            (dict(objectives=["speedy"]), "speedy"),
            (dict(population=10), "multiple of 4"),
            (dict(seed=-1), "seed"),
            (dict(exposure_s=0.0), "exposure_s"),
            (dict(client=object()), "dask.distributed Client"),
            (dict(objectives=["trusted-share"], client=PickleClient(2)), "two or more objectives"),
        ]
        for kw, needle in cases:
            with self.assertRaises(gaittrust.InputError, msg=str(kw)) as e:
                sidewind_front(**kw)
            self.assertIn(needle, str(e.exception), kw)

    def test_one_objective_runs_the_genetic_algorithm(self):
        front = sidewind_front(objectives=["max-window"], constraints=[], generations=4)
        self.assertEqual(len(front["max_window"]), 1)
        self.assertEqual(front["max_window"][0], np.nanmax(front["all"]["max_window"]))


class ClientTest(unittest.TestCase):
    def test_optimize_through_pickles_gives_the_local_front(self):
        client = PickleClient(3)
        assert_same_front(self, sidewind_front(client=client), sidewind_front())
        # The first population, then each generation's offspring, a part per worker thread.
        self.assertEqual(client.calls, [[7, 7, 6]] * 10)

    def test_task_scores_rows_as_the_search_does(self):
        front = sidewind_front()
        task = pickle.loads(pickle.dumps(self._task()))
        rows = np.column_stack([front["all"][k] for k in front["keys"]])[:12]
        scores = task(rows)
        # valid, violation, then all's measured columns: trusted_share, max_window, blur_px.
        self.assertEqual(scores.shape, (12, 5))
        np.testing.assert_array_equal(scores[:, 2], front["all"]["trusted_share"][:12])
        np.testing.assert_array_equal(scores[:, 4], front["all"]["blur_px"][:12])
        with self.assertRaises(gaittrust.InputError):
            task(rows[:, :1])

    def _task(self):
        client = PickleClient(2)
        captured = []
        original = client.map

        def keep(task, parts, pure=True):
            captured.append(task)
            return original(task, parts, pure)
        client.map = keep
        sidewind_front(client=client, generations=0)
        self.assertIsInstance(captured[0], gaittrust.OptimizeTask)
        return captured[0]

    def test_sweep_through_pickles_gives_the_local_grid(self):
        g = gaittrust.preset("sidewind")
        grid = {"lateral.amplitude_rad": np.linspace(0.2, 1.0, 5),
                "dorsal.amplitude_rad": np.linspace(0.0, 0.4, 3)}
        local = gaittrust.sweep(g, grid, threshold_deg=15.0, samples=400)
        client = PickleClient(2)
        spread = gaittrust.sweep(g, grid, threshold_deg=15.0, samples=400, client=client)
        self.assertEqual(client.calls, [[2, 2]])  # two parts, each of both keys
        for name in local:
            self.assertEqual(spread[name].shape, (5, 3))
            np.testing.assert_array_equal(spread[name], local[name], err_msg=name)
        # Fewer values on the first key than threads: a part per value.
        client = PickleClient(4)
        two = gaittrust.sweep(g, {"lateral.amplitude_rad": np.array([0.4, 0.8])}, threshold_deg=15.0,
                              samples=400, client=client)
        self.assertEqual(client.calls, [[1, 1]])
        np.testing.assert_array_equal(
            two["trusted_fraction"],
            gaittrust.sweep(g, {"lateral.amplitude_rad": np.array([0.4, 0.8])}, threshold_deg=15.0,
                            samples=400)["trusted_fraction"])
        with self.assertRaises(gaittrust.InputError):
            gaittrust.sweep(g, grid, threshold_deg=15.0, client=object())
        with self.assertRaises(gaittrust.InputError):
            gaittrust.sweep(g, {}, threshold_deg=15.0, client=PickleClient(2))

    def test_import_loads_pagmo_only_when_optimize_is_used(self):
        # pagmo2 takes about 0.25 s to load: `import gaittrust` must not pay it.
        code = ("import gaittrust\n"
                "maps = lambda: open('/proc/self/maps').read()\n"
                "assert 'libpagmo' not in maps(), 'pagmo loaded by import gaittrust'\n"
                "from gaittrust import optimize\n"
                "assert 'libpagmo' in maps()\n"
                "assert gaittrust.OptimizeTask.__module__ == '_gaittrust_optimize'\n")
        r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
        self.assertEqual(r.returncode, 0, r.stderr)
        with self.assertRaises(AttributeError):
            gaittrust.no_such_name

    def test_a_urdf_robot_travels_in_the_task(self):
        with tempfile.TemporaryDirectory() as d:
            urdf = os.path.join(d, "snake.urdf")
            write_four_joint_urdf(urdf)
            robot = gaittrust.Robot.from_urdf(urdf)
            four = gaittrust.preset("sidewind")
            four.set("robot.joints", robot.joints)
            gaittrust.write_gait(os.path.join(d, "four.gait.json"), four)
            kw = dict(vary={"lateral.amplitude_rad": (0.2, 1.2)}, objectives=["trusted-share", "blur"],
                      rule=gaittrust.TrustRule(threshold_deg=20.0), population=12, generations=5)
            local = gaittrust.optimize(four, robot=robot, **kw)
            out = os.path.join(d, "front")
            subprocess.run([CLI, "optimize", "--gait", os.path.join(d, "four.gait.json"), "--robot", urdf,
                            "--vary", "lateral.amplitude_rad=0.2:1.2", "--objectives", "trusted-share,blur",
                            "--threshold-deg", "20", "--population", "12", "--generations", "5",
                            "--out", out], check=True, capture_output=True)
            rows = read_csv(os.path.join(out, "all.csv"))
            np.testing.assert_array_equal([float(r["blur_px"] or "nan") for r in rows],
                                          local["all"]["blur_px"])
            copy = pickle.loads(pickle.dumps(robot))
            self.assertEqual((copy.name, copy.joints, copy.link_names),
                             (robot.name, robot.joints, robot.link_names))
        # The workers parse the robot from the pickle: the file is gone by now.
        assert_same_front(self, gaittrust.optimize(four, robot=robot, client=PickleClient(2), **kw), local)
        chain = gaittrust.optimize(four, **kw)
        self.assertFalse(np.array_equal(chain["all"]["blur_px"], local["all"]["blur_px"]))

    def test_a_physics_objective_through_the_client_is_the_cli_front(self):
        # Frames per metre and speed are a MuJoCo run per gait (2 cycles, as locomote --cycles 2
        # runs it); joint-speed, constrained only (3 of the 16 gaits miss it), is a measured
        # column too. 16 evaluations, a few seconds.
        kw = dict(vary=VARY, objectives=["trusted-frames-per-m", "speed"],
                  constraints=["trusted-share>=0.02", "joint-speed<=5"],
                  rule=gaittrust.TrustRule(threshold_deg=15.0), population=8, generations=1, seed=2,
                  physics_cycles=2)
        client = PickleClient(3)
        try:
            spread = gaittrust.optimize(gaittrust.preset("sidewind"), client=client, **kw)
        except gaittrust.InputError as e:
            if "physics library" not in str(e):
                raise
            self.skipTest("a build without physics")
        self.assertEqual(client.calls, [[3, 3, 2]] * 2)
        self.assertEqual(spread["objectives"], ["trusted_frames_per_m", "distance_m_per_cycle"])
        self.assertEqual(sorted(spread["all"]), sorted(
            list(VARY) + ["trusted_share", "max_window", "distance_m_per_cycle",
                          "trusted_frames_per_m", "joint_speed_rad_s", "feasible"]))
        self.assertGreater(len(spread["gaits"]), 1)
        self.assertFalse(spread["all"]["feasible"].all())
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "front")
            subprocess.run([CLI, "optimize", "--preset", "sidewind", *CLI_VARY,
                            "--objectives", "trusted-frames-per-m,speed",
                            "--constraint", "trusted-share>=0.02", "--constraint", "joint-speed<=5",
                            "--threshold-deg", "15",
                            "--population", "8", "--generations", "1", "--seed", "2",
                            "--physics-cycles", "2", "--threads", "2", "--out", out],
                           check=True, capture_output=True)
            rows = read_csv(os.path.join(out, "pareto.csv"))
            every = read_csv(os.path.join(out, "all.csv"))
        self.assertEqual(len(spread["gaits"]), len(rows))
        for i, row in enumerate(rows):
            for column in spread["keys"] + spread["objectives"]:
                self.assertEqual(float(row[column]), spread[column][i], (i, column))
        self.assertEqual(len(every), 16)
        for i, row in enumerate(every):
            self.assertEqual(row["feasible"] == "1", spread["all"]["feasible"][i], i)
            for column in spread["all"]:
                if column != "feasible":
                    self.assertEqual(float(row[column] or "nan"), spread["all"][column][i],
                                     (i, column))
        # The gaits moved, and differently: a front of physics numbers, not of zeros.
        speeds = spread["all"]["distance_m_per_cycle"]
        self.assertGreater(np.nanmax(speeds), 0.1)
        self.assertGreater(len(set(speeds[~np.isnan(speeds)])), 8)
        # The local run on threads gives the same front and evaluations.
        assert_same_front(self, gaittrust.optimize(gaittrust.preset("sidewind"), threads=2, **kw),
                          spread)
        for bad, needle in [(dict(physics_cycles=0.0), "physics_cycles"), (dict(fps=-1.0), "fps"),
                            (dict(blur_px=0.0), "blur_px"), (dict(threads=0), "threads")]:
            with self.assertRaises(gaittrust.InputError, msg=str(bad)) as e:
                gaittrust.optimize(gaittrust.preset("sidewind"), **dict(kw, **bad))
            self.assertIn(needle, str(e.exception), bad)

    def test_gait_pickles_as_its_file(self):
        g = gaittrust.preset("slither")
        g.set("lateral.amplitude_rad", 0.4321)
        self.assertEqual(pickle.loads(pickle.dumps(g)), g)


if __name__ == "__main__":
    unittest.main()
