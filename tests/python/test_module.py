"""The Python module against the command line and by properties (run by ctest with Debian's
/usr/bin/python3; PYTHONPATH holds build/python, GAITTRUST_CLI the command-line program)."""
import copy
import json
import math
import os
import subprocess
import sys
import tempfile
import unittest

import numpy as np

import gaittrust

CLI = os.environ["GAITTRUST_CLI"]
DATA = os.environ["GAITTRUST_TEST_DATA"]
GAITS = os.environ["GAITTRUST_GAITS"]


def gait_file(name):
    return os.path.join(GAITS, name + ".gait.json")


def cli(*args):
    return subprocess.run([CLI, *args], check=True, capture_output=True, text=True).stdout


class GaitTest(unittest.TestCase):
    def test_presets_match_the_cli(self):
        names = gaittrust.presets()
        self.assertIn("sidewind", names)
        for name in names:
            self.assertIn(name, cli("presets"))
            self.assertEqual(gaittrust.preset(name).name, name)
            self.assertEqual(gaittrust.read_gait(gait_file(name)), gaittrust.preset(name))

    def test_unknown_preset_is_an_input_error_naming_it(self):
        with self.assertRaises(gaittrust.InputError) as e:
            gaittrust.preset("frobnicate")
        self.assertIn("frobnicate", str(e.exception))
        self.assertIn("sidewind", str(e.exception))
        self.assertTrue(issubclass(gaittrust.InputError, ValueError))

    def test_set_checks_the_range_and_leaves_the_gait_unchanged(self):
        g = gaittrust.preset("sidewind")
        before = g.get("lateral.amplitude_rad")
        with self.assertRaises(gaittrust.InputError) as e:
            g.set("robot.joints", 1)
        self.assertIn("robot.joints", str(e.exception))
        with self.assertRaises(gaittrust.InputError):
            g.set("robot.joints", 10.5)
        with self.assertRaises(gaittrust.InputError):
            g.set("no.such_key", 1.0)
        self.assertEqual(g, gaittrust.preset("sidewind"))
        g.set("lateral.amplitude_rad", before + 0.1)
        self.assertAlmostEqual(g.get("lateral.amplitude_rad"), before + 0.1)
        self.assertIn("lateral.amplitude_rad", gaittrust.Gait.keys())

    def test_gait_file_round_trip_and_errors_name_file_and_line(self):
        g = gaittrust.preset("slither")
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "g.gait.json")
            gaittrust.write_gait(path, g)
            self.assertEqual(gaittrust.read_gait(path), g)
            self.assertEqual(gaittrust.parse_gait(g.to_json()), g)
            bad = os.path.join(d, "bad.gait.json")
            with open(bad, "w") as f:
                f.write('{\n  "format": "gaittrust.gait/1",\n  oops\n}\n')
            with self.assertRaises(gaittrust.InputError) as e:
                gaittrust.read_gait(bad)
            self.assertIn("bad.gait.json", str(e.exception))
            self.assertIn("line 3", str(e.exception))
            with self.assertRaises(gaittrust.OutputError):
                gaittrust.write_gait(os.path.join(d, "missing", "g.gait.json"), g)


class CurveTest(unittest.TestCase):
    def test_curve_equals_the_cli_csv(self):
        c = gaittrust.curve(gaittrust.preset("sidewind"), 200)
        rows = cli("curve", "--gait", gait_file("sidewind"), "--samples", "200").splitlines()
        self.assertEqual(rows[0], "phase,deviation_deg,angular_speed_deg_s")
        table = np.array([[float(x) for x in r.split(",")] for r in rows[1:]])
        self.assertEqual(table.shape, (200, 3))
        for k, column in enumerate(["phase", "deviation_deg", "angular_speed_deg_s"]):
            np.testing.assert_allclose(c[column], table[:, k], rtol=1e-9, atol=1e-9)

    def test_arrays_are_not_copies(self):
        c = gaittrust.curve(gaittrust.preset("sidewind"), 50)
        for a in c.values():
            self.assertFalse(a.flags.owndata)  # a view on the C++ buffer, kept alive by its base
            self.assertEqual(a.dtype, np.float64)

    def test_straight_snake_has_zero_deviation(self):
        g = gaittrust.preset("sidewind")
        g.set("lateral.amplitude_rad", 0.0)
        g.set("dorsal.amplitude_rad", 0.0)
        c = gaittrust.curve(g, 64)
        self.assertLess(np.max(np.abs(c["deviation_deg"])), 1e-9)

    def test_bad_samples(self):
        with self.assertRaises(gaittrust.InputError):
            gaittrust.curve(gaittrust.preset("sidewind"), 2)


class RobotTest(unittest.TestCase):
    URDF = os.path.join(DATA, "robots", "lab_snake.urdf")

    def sidewind_12(self):
        g = gaittrust.preset("sidewind")
        g.set("robot.joints", 12)
        return g

    def test_from_urdf_reads_the_chain_and_limits(self):
        r = gaittrust.Robot.from_urdf(self.URDF)
        self.assertEqual(r.joints, 12)
        self.assertEqual(r.joint_names[0], "joint_1")
        self.assertEqual(r.link_names[0], "module_0_in")
        self.assertEqual(r.max_joint_speed_rad_s, 2.5)
        self.assertEqual(r.max_joint_torque_nm, 2.5)
        self.assertIn("12 joints", repr(r))

    def test_curve_on_the_robot_equals_the_cli(self):
        g = self.sidewind_12()
        r = gaittrust.Robot.from_urdf(self.URDF, camera_axis="-z")
        c = gaittrust.curve(g, 100, robot=r)
        path = os.path.join(tempfile.mkdtemp(), "s12.gait.json")
        gaittrust.write_gait(path, g)
        rows = cli("curve", "--gait", path, "--robot", self.URDF, "--samples", "100").splitlines()
        table = np.array([[float(x) for x in row.split(",")] for row in rows[1:]])
        for k, column in enumerate(["phase", "deviation_deg", "angular_speed_deg_s"]):
            np.testing.assert_allclose(c[column], table[:, k], rtol=1e-12, atol=1e-12)
        builtin = gaittrust.curve(g, 100)
        self.assertGreater(np.max(np.abs(builtin["deviation_deg"] - c["deviation_deg"])), 1.0)
        t = gaittrust.trust_table(g, gaittrust.TrustRule(threshold_deg=20), robot=r)
        self.assertGreater(t.trusted_fraction(), 0.0)

    def test_errors_name_the_file_link_or_counts(self):
        with self.assertRaisesRegex(gaittrust.InputError, "tip link nowhere"):
            gaittrust.Robot.from_urdf(self.URDF, tip_link="nowhere")
        with self.assertRaisesRegex(gaittrust.InputError, "sideways"):
            gaittrust.Robot.from_urdf(self.URDF, camera_axis="sideways")
        with self.assertRaisesRegex(gaittrust.InputError, "12.*16"):
            gaittrust.curve(gaittrust.preset("sidewind"), 100,
                            robot=gaittrust.Robot.from_urdf(self.URDF))


class TrustTest(unittest.TestCase):
    def test_table_equals_the_cli_byte_for_byte(self):
        g = gaittrust.preset("slither")
        t = gaittrust.trust_table(g, gaittrust.TrustRule(threshold_deg=10.0))
        for fmt in ["json", "csv", "yaml", "ros2", "cpp"]:
            expected = cli("trust", "--gait", gait_file("slither"), "--threshold-deg", "10", "--format", fmt)
            self.assertEqual(t.format(fmt), expected, fmt)

    def test_evaluate_vectorised_and_round_trip(self):
        g = gaittrust.preset("sidewind")
        t = gaittrust.trust_table(g, gaittrust.TrustRule(full_deg=5.0, zero_deg=20.0))
        self.assertEqual(t.kind, "sampled")
        phases = np.linspace(-1.0, 2.0, 301)
        g_vec = t(phases)
        self.assertEqual(g_vec.shape, phases.shape)
        for p, v in zip(phases, g_vec):
            self.assertEqual(v, t.evaluate(float(p)))
            self.assertEqual(v, t.evaluate(float(p) + 1.0))  # periodic
        self.assertTrue(np.all((g_vec >= 0.0) & (g_vec <= 1.0)))
        with tempfile.TemporaryDirectory() as d:
            for ext in ["json", "csv", "yaml"]:
                path = os.path.join(d, "t." + ext)
                t.write(path)
                self.assertEqual(gaittrust.read_trust(path), t, ext)

    def test_rule_needs_exactly_one_kind(self):
        with self.assertRaises(gaittrust.InputError):
            gaittrust.TrustRule()
        with self.assertRaises(gaittrust.InputError):
            gaittrust.TrustRule(threshold_deg=5.0, window=0.1)
        with self.assertRaises(gaittrust.InputError):
            gaittrust.TrustRule(full_deg=5.0)
        with self.assertRaises(gaittrust.InputError):
            gaittrust.TrustRule(threshold_deg=-1.0)

    def test_bad_trust_text_names_source(self):
        with self.assertRaises(gaittrust.InputError) as e:
            gaittrust.parse_trust('{"format": "gaittrust.trust/1"}', "mine.json")
        self.assertIn("mine.json", str(e.exception))

    def test_yaml_alias_bomb_and_second_documents_are_input_errors(self):
        table = gaittrust.trust_table(gaittrust.preset("sidewind"),
                                      gaittrust.TrustRule(threshold_deg=15.0)).format("yaml")
        levels = "".join(
            "x-l%d: &l%d [%s]\n" % (k, k, ", ".join(['"lol"'] * 9 if k == 0 else ["*l%d" % (k - 1)] * 9))
            for k in range(9))
        for extra in [levels, "---\ngarbage: [\n", "---\na: 1\n"]:
            with self.assertRaises(gaittrust.InputError) as e:
                gaittrust.parse_trust(table + extra, "bomb.yaml")
            self.assertIn("bomb.yaml", str(e.exception))
            self.assertIn("line ", str(e.exception))


class MetricsTest(unittest.TestCase):
    gt = os.path.join(DATA, "freiburg1_xyz-groundtruth.txt")
    est = os.path.join(DATA, "freiburg1_xyz-rgbdslam.txt")

    def test_reference_numbers_from_files_and_arrays(self):
        # tests/data/README.md: evo 1.36.5, 786 pairs, SE(3) rmse 0.013473, Sim(3) 0.013394.
        for est, gt in [(self.est, self.gt),
                        (gaittrust.read_trajectory(self.est), gaittrust.read_trajectory(self.gt))]:
            r = gaittrust.ate(est, gt)
            self.assertEqual(r["pairs"], 786)
            self.assertAlmostEqual(r["rmse_m"], 0.013473, places=6)
            self.assertAlmostEqual(gaittrust.ate(est, gt, align="sim3")["rmse_m"], 0.013394, places=6)
            self.assertAlmostEqual(gaittrust.rpe(est, gt, align="none")["trans_rmse_m"], 0.005759,
                                   places=6)
        r = gaittrust.ate(self.est, self.gt)
        self.assertEqual(r["error_m"].shape, (788,))
        finite = r["error_m"][np.isfinite(r["error_m"])]
        self.assertEqual(finite.size, 786)
        self.assertAlmostEqual(math.sqrt(np.mean(finite ** 2)), r["rmse_m"], places=12)

    def test_bad_arrays(self):
        gt = gaittrust.read_trajectory(self.gt)
        with self.assertRaises(gaittrust.InputError):
            gaittrust.ate(np.zeros((5, 7)), gt)
        bad = gt.copy()
        bad[3, 2] = np.nan
        with self.assertRaises(gaittrust.InputError) as e:
            gaittrust.ate(bad, gt)
        self.assertIn("row 3", str(e.exception))
        with self.assertRaises(gaittrust.InputError):
            gaittrust.ate(gt, gt, align="affine")
        with self.assertRaises(gaittrust.InputError) as e:
            gaittrust.ate("/no/such/file.txt", gt)
        self.assertIn("/no/such/file.txt", str(e.exception))

    def test_too_few_associated_pairs_raise_as_the_cli_exits_2(self):
        gt = gaittrust.read_trajectory(self.gt)
        later = gt.copy()
        later[:, 0] += 1e6  # no stamp within max_dt_s of another
        two = gt[:2].copy()
        for align in ["none", "se3", "sim3"]:
            with self.assertRaises(gaittrust.InputError) as e:
                gaittrust.ate(later, gt, align=align)
            self.assertIn("associated pose pairs, got 0", str(e.exception))
            with self.assertRaises(gaittrust.InputError):
                gaittrust.rpe(later, gt, align=align)
        with self.assertRaises(gaittrust.InputError):
            gaittrust.ate(two, gt, align="se3")  # 2 pairs, 3 needed to align
        # Enough to align but not more than delta: the CLI's --delta error.
        with self.assertRaises(gaittrust.InputError) as e:
            gaittrust.rpe(gt[:5], gt, delta=5)
        self.assertIn("delta", str(e.exception))
        self.assertEqual(gaittrust.rpe(gt[:5], gt, delta=4)["pairs"], 1)


class SweepTest(unittest.TestCase):
    def test_grid_shape_and_values_equal_single_curves(self):
        g = gaittrust.preset("sidewind")
        amplitudes = np.array([0.2, 0.5, 0.8])
        lengths = np.array([0.05, 0.0639])
        r = gaittrust.sweep(g, {"lateral.amplitude_rad": amplitudes,
                                "robot.module_length_m": lengths}, threshold_deg=10.0, samples=200)
        self.assertEqual(r["max_deviation_deg"].shape, (3, 2))
        for i, a in enumerate(amplitudes):
            for j, length in enumerate(lengths):
                one = copy.copy(g)
                one.set("lateral.amplitude_rad", float(a))
                one.set("robot.module_length_m", float(length))
                dev = gaittrust.curve(one, 200)["deviation_deg"]
                self.assertAlmostEqual(r["max_deviation_deg"][i, j], dev.max(), places=9)
                self.assertAlmostEqual(r["min_deviation_deg"][i, j], dev.min(), places=9)
                self.assertAlmostEqual(r["trusted_fraction"][i, j], np.mean(dev <= 10.0), places=12)

    def test_bad_grid(self):
        g = gaittrust.preset("sidewind")
        with self.assertRaises(gaittrust.InputError):
            gaittrust.sweep(g, {})
        with self.assertRaises(gaittrust.InputError):
            gaittrust.sweep(g, {"lateral.amplitude_rad": np.array([[0.1, 0.2]])})
        with self.assertRaises(gaittrust.InputError):
            gaittrust.sweep(g, {"robot.joints": np.array([1.0])})

    def test_threads_out_of_range_raise_saying_the_range(self):
        g = gaittrust.preset("sidewind")
        grid = {"lateral.amplitude_rad": np.array([0.2, 0.4])}
        most = 4 * (os.cpu_count() or 1)
        for threads in [-1, -10**6, most + 1, 600, 10**6, 2**31 - 1, 10**12]:
            with self.assertRaises(gaittrust.InputError, msg=str(threads)) as e:
                gaittrust.sweep(g, grid, threshold_deg=10.0, samples=50, threads=threads)
            self.assertIn("1..%d" % most, str(e.exception))
        for threads in [0, 1, most]:
            r = gaittrust.sweep(g, grid, threshold_deg=10.0, samples=50, threads=threads)
            self.assertEqual(r["trusted_fraction"].shape, (2,))


class DocsTest(unittest.TestCase):
    def test_the_examples_in_docs_python_md_run(self):
        """From an empty folder, with none of the test's environment but PYTHONPATH (the blocks
        must not need tests/data or a variable), in a process of their own; a UserWarning is an error
        (the example's rule trusts some)."""
        doc = os.path.join(os.path.dirname(DATA), "..", "docs", "python.md")
        text = open(doc).read()
        blocks = [b.split("```", 1)[0] for b in text.split("```python\n")[1:]]
        self.assertGreaterEqual(len(blocks), 4)
        check = ("\nassert sweep['trusted_fraction'].shape == (5, 3)"
                 "\nassert ate['pairs'] == 400, ate['pairs']"
                 "\nassert table.trusted_fraction() > 0\n")
        env = {"PYTHONPATH": os.environ["PYTHONPATH"], "PATH": os.environ.get("PATH", "")}
        with tempfile.TemporaryDirectory() as d:
            r = subprocess.run([sys.executable, "-W", "error::UserWarning", "-c", "\n".join(blocks) + check],
                               cwd=d, env=env, capture_output=True, text=True)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertTrue(os.path.isfile(os.path.join(d, "sidewind.trust.yaml")))

    def test_a_table_that_trusts_nothing_warns_with_a_threshold_that_trusts_some(self):
        import re
        import warnings
        gait = gaittrust.preset("sidewind")
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            table = gaittrust.trust_table(gait, gaittrust.TrustRule(threshold_deg=10.0))
        self.assertEqual(table.trusted_fraction(), 0.0)
        self.assertEqual(len(caught), 1)
        message = str(caught[0].message)
        self.assertIn("least deviation is 14.01 deg", message)
        suggested = float(re.search(r"a threshold of ([0-9.]+) deg", message).group(1))
        with warnings.catch_warnings(record=True) as quiet:
            warnings.simplefilter("always")
            table = gaittrust.trust_table(gait, gaittrust.TrustRule(threshold_deg=suggested))
        self.assertGreater(table.trusted_fraction(), 0.0)
        self.assertEqual(quiet, [])
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            with self.assertRaises(UserWarning):
                gaittrust.trust_table(gait, gaittrust.TrustRule(threshold_deg=10.0))


class JointLogTest(unittest.TestCase):
    """joint_log_curve and fit_gait hold what `curve --joint-log` and `gait fit` write."""
    STATES = os.path.join(DATA, "robots", "lab_snake_states_sidewinding.csv")
    COMMANDS = os.path.join(DATA, "robots", "lab_snake_commands_sidewinding.csv")
    URDF = os.path.join(DATA, "robots", "lab_snake.urdf")

    def test_joint_log_curve_equals_the_cli(self):
        robot = gaittrust.Robot.from_urdf(self.URDF)
        c = gaittrust.joint_log_curve(self.STATES, robot=robot, bins=50)
        with tempfile.TemporaryDirectory() as d:
            out, series = os.path.join(d, "c.csv"), os.path.join(d, "s.csv")
            cli("curve", "--joint-log", self.STATES, "--robot", self.URDF, "--bins", "50",
                "--out", out, "--series", series)
            rows = [l.split(",") for l in open(out) if l[0].isdigit()]
            srows = [l.split(",") for l in open(series) if l[0].isdigit()]
        self.assertEqual(len(c["curve"]["deviation_deg"]), 50)
        self.assertEqual(len(rows), 50)
        dev = np.array([float(r[1]) for r in rows])
        np.testing.assert_allclose(c["curve"]["deviation_deg"], dev, atol=1e-4)
        self.assertEqual(len(c["series"]["time_s"]), len(srows))
        np.testing.assert_allclose(c["series"]["deviation_deg"],
                                   [float(r[2]) for r in srows], atol=1e-4)
        self.assertLess(c["window_s"][0], c["window_s"][1])
        self.assertAlmostEqual(c["period_s"], 2 * math.pi / 4, delta=0.01)

    def test_fit_gait_equals_the_cli_report(self):
        f = gaittrust.fit_gait(self.STATES, against=self.COMMANDS)
        with tempfile.TemporaryDirectory() as d:
            report = os.path.join(d, "r.json")
            cli("gait", "fit", "--joint-log", self.STATES, "--against", self.COMMANDS,
                "--report", report)
            doc = json.load(open(report))
        self.assertEqual(doc["window_s"], list(f["window_s"]))
        self.assertEqual(doc["t0_s"], f["t0_s"])
        self.assertEqual(len(f["joints"]), 12)
        for a, b in zip(doc["joints"], f["joints"]):
            self.assertEqual(a, b)
        # The lab servo (tau 0.25 s at 4 rad/s): gain 1 / sqrt(2), lag atan(1) / 4 s.
        ratios = [j["amplitude_ratio"] for j in f["joints"]]
        lags = [j["lag_s"] for j in f["joints"]]
        self.assertAlmostEqual(float(np.median(ratios)), 1 / math.sqrt(2), delta=0.03)
        self.assertAlmostEqual(float(np.median(lags)), math.atan(1.0) / 4, delta=0.02)
        self.assertIsInstance(f["gait"], gaittrust.Gait)
        self.assertAlmostEqual(f["gait"].cycles_per_s * 2 * math.pi, 4.0, delta=0.05)

    def test_a_bad_log_is_an_input_error_naming_it(self):
        with tempfile.TemporaryDirectory() as d:
            bad = os.path.join(d, "short.csv")
            with open(bad, "w") as f:
                f.write("0.1,0.2,0\n0.1,0.2,0.01\n")
            with self.assertRaises(gaittrust.InputError) as e:
                gaittrust.fit_gait(bad)
            self.assertIn("short.csv", str(e.exception))


if __name__ == "__main__":
    unittest.main(verbosity=2)
