#!/usr/bin/env python3
"""Benchmark of the sweep tool: Monte Carlo runs per second against the number of LocalCluster
workers (1, 2), and the branching speed-up (a branch from a deserialized saved state against a
re-run from t = 0), medians of --repeats repetitions measured in the same run.

    .venv/bin/python scripts/bench_sweep.py [--runs 16] [--duration 5] [--soak 600] [--repeats 3]

Measures, never asserts: the numbers depend on the machine and its load (on the project's 2-core
machine, shared, the 2-worker figure is at most twice the 1-worker one).
"""

import argparse
import os
import pathlib
import statistics
import time

from sweep import studies
from sweep.engine import close, connect
from sweep.fmu import FmuRef

ROOT = pathlib.Path(__file__).resolve().parent.parent
os.environ.setdefault("SWEEP_NO_BAR", "1")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--fmu", default=str(ROOT / "dist" / "HypersonicVehicle.fmu"))
    ap.add_argument("--runs", type=int, default=16, help="Monte Carlo runs per repetition")
    ap.add_argument("--duration", type=float, default=5.0, help="s of flight per run")
    ap.add_argument("--soak", type=float, default=600.0, help="s of soak before the branches")
    ap.add_argument("--branch", type=float, default=5.0, help="s of flight per branch")
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args()
    ref = FmuRef.of(args.fmu)
    print(f"Monte Carlo: {args.runs} runs of {args.duration:g} s, median of {args.repeats}")
    rates = {}
    for workers in (1, 2):
        client = connect(None, workers, ref)
        try:
            studies.run_montecarlo(ref, client, 0, workers, duration_s=1.0)  # warm the workers
            walls = []
            for rep in range(args.repeats):
                t0 = time.perf_counter()
                studies.run_montecarlo(ref, client, 100 + rep, args.runs, duration_s=args.duration)
                walls.append(time.perf_counter() - t0)
        finally:
            close(client)
        rates[workers] = args.runs / statistics.median(walls)
        print(f"  {workers} worker(s): {rates[workers]:.2f} runs/s (walls {', '.join(f'{w:.1f}' for w in walls)} s)")
    print(f"  2 workers / 1 worker: {rates[2] / rates[1]:.2f}")

    print(f"Branching: soak {args.soak:g} s, branches of {args.branch:g} s")
    client = connect(None, 2, ref)
    try:
        rows, base_wall, _, _ = studies.run_branch(
            ref, client, 1, 2 * args.repeats, args.repeats, soak_s=args.soak, branch_s=args.branch
        )
    finally:
        close(client)
    import pandas as pd

    info = studies.branch_summary(pd.DataFrame.from_records(rows), base_wall)
    for k, v in info.items():
        print(f"  {k}: {v:.3f}" if isinstance(v, float) else f"  {k}: {v}")


if __name__ == "__main__":
    main()
