#!/usr/bin/env python3
"""The chosen gait's rate at which its body, on MuJoCo over the run's duration, averages the
preset's speed at 0.25 cycle/s (scripts/optimise_experiment.sh with MATCH_SPEED=1). On physics the
distance per cycle changes with the rate, so scaling by the 1 cycle/s distances misses it (by 5 %
on the 8 s runs of docs/optimise.md). Scans 0.220 to 0.260 cycle/s in steps of 0.001 with
`gaittrust locomote --duration D` and prints the closest rate.
Usage: optimise_experiment_rate.py PRESET_GAIT CHOSEN_GAIT DURATION_S (G: the gaittrust program)."""
import os
import subprocess
import sys
import tempfile

G = os.environ.get("G", "build/app/gaittrust")


def speed_m_s(gait, rate, duration, out):
    """Average speed of `locomote`'s run: its distance per cycle x the rate."""
    r = subprocess.run([G, "locomote", "--gait", gait, "--cycles-per-s", "%.3f" % rate,
                        "--duration", duration, "--out", out],
                       capture_output=True, text=True, check=True)
    # "locomote: D m per cycle, ..." is the last line it prints
    return float((r.stdout + r.stderr).strip().splitlines()[-1].split()[1]) * rate


def main(preset, chosen, duration):
    with tempfile.TemporaryDirectory() as tmp:
        target = speed_m_s(preset, 0.25, duration, tmp)
        rates = [0.220 + 0.001 * i for i in range(41)]
        best = min(rates, key=lambda r: abs(speed_m_s(chosen, r, duration, tmp) - target))
    print("%.3f" % best)


if __name__ == "__main__":
    main(*sys.argv[1:4])
