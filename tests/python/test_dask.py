"""optimize(client=) and sweep(client=) on a real Dask cluster: a LocalCluster of 2 worker
processes of one thread each (Debian's python3-distributed), which import gaittrust from
PYTHONPATH as a real cluster's workers must. The same front and the same sweep as the local run
for the same seed, to the bit. One cluster for the class: its start is most of the run time."""
import os
import tempfile
import time
import unittest

import numpy as np
from dask.distributed import Client, LocalCluster, get_task_stream

import gaittrust


def sidewind_front(client=None):
    return gaittrust.optimize(
        gaittrust.preset("sidewind"),
        vary={"lateral.amplitude_rad": (0.3, 0.9), "dorsal.amplitude_rad": (0.3, 0.9)},
        objectives=["trusted-share", "blur"], constraints=["trusted-share>=0.02"],
        rule=gaittrust.TrustRule(threshold_deg=15.0), population=20, generations=9, seed=5,
        client=client)


class DaskTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.scratch = tempfile.TemporaryDirectory()
        begin = time.monotonic()
        cls.cluster = LocalCluster(n_workers=2, threads_per_worker=1, dashboard_address=None,
                                   local_directory=cls.scratch.name)
        cls.client = Client(cls.cluster)
        print("LocalCluster up in %.1f s" % (time.monotonic() - begin))

    @classmethod
    def tearDownClass(cls):
        cls.client.close()
        cls.cluster.close()
        cls.scratch.cleanup()

    def test_optimize_on_the_cluster_gives_the_local_front(self):
        self.assertEqual(sum(self.client.nthreads().values()), 2)
        local = sidewind_front()
        begin = time.monotonic()
        with get_task_stream(client=self.client) as stream:
            spread = sidewind_front(self.client)
        print("optimize on the cluster: %.2f s" % (time.monotonic() - begin))
        # The first population, then each generation's offspring, each cut in two: one part on
        # each worker.
        self.assertEqual(len(stream.data), 10 * 2)
        self.assertEqual(len({t["worker"] for t in stream.data}), 2)
        self.assertGreater(len(local["gaits"]), 1)
        for column in local["keys"] + local["objectives"]:
            np.testing.assert_array_equal(spread[column], local[column], err_msg=column)
        self.assertEqual(spread["gaits"], local["gaits"])
        for column, values in local["all"].items():
            np.testing.assert_array_equal(spread["all"][column], values, err_msg=column)

    def test_sweep_on_the_cluster_gives_the_local_grid(self):
        g = gaittrust.preset("sidewind")
        grid = {"lateral.amplitude_rad": np.linspace(0.2, 1.0, 9),
                "temporal_freq_rad_s": np.linspace(1.0, 7.0, 4)}
        local = gaittrust.sweep(g, grid, threshold_deg=15.0, samples=500)
        spread = gaittrust.sweep(g, grid, threshold_deg=15.0, samples=500, client=self.client)
        for name, values in local.items():
            self.assertEqual(spread[name].shape, (9, 4))
            np.testing.assert_array_equal(spread[name], values, err_msg=name)

    def test_a_worker_error_comes_back_as_the_input_error(self):
        g = gaittrust.preset("sidewind")
        with self.assertRaises(gaittrust.InputError) as e:
            gaittrust.sweep(g, {"lateral.amplitude_rad": np.array([0.5, 1e6])}, threshold_deg=15.0,
                            client=self.client)
        self.assertIn("lateral.amplitude_rad", str(e.exception))


if __name__ == "__main__":
    unittest.main()
