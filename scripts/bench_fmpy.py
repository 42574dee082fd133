#!/usr/bin/env python3
"""Times the packaged FMU through fmpy (a measurement, not a test: it asserts nothing).

    .venv/bin/python scripts/bench_fmpy.py [path/to/HypersonicVehicle.fmu] [--repeat N]

Reports
  * the per-call cost of fmi2DoStep (0.01 s, the default experiment's step) through
    fmpy.fmi2.FMU2Slave, next to the cost of a one-value fmi2GetReal (fmpy's per-call floor);
  * the real-time factor (simulated seconds per wall-clock second) of the default experiment,
    through a bare master loop and through fmpy.simulate_fmu (which also records the outputs).
"""

import argparse
import pathlib
import shutil
import statistics
import tempfile
import time
from collections.abc import Callable

from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave

ROOT = pathlib.Path(__file__).resolve().parent.parent
#: Steps between restores of the state after initialization (10 s of flight at 0.01 s).
STEPS_PER_RUN = 1000


def per_call(n: int, call: Callable[[], object]) -> float:
    """Median over batches of the wall time per call (s)."""
    times = []
    for _ in range(5):
        t0 = time.perf_counter()
        for _ in range(n):
            call()
        times.append((time.perf_counter() - t0) / n)
    return statistics.median(times)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("fmu", nargs="?", default=str(ROOT / "dist" / "HypersonicVehicle.fmu"))
    ap.add_argument("--repeat", type=int, default=3, help="runs of the default experiment")
    args = ap.parse_args()

    md = read_model_description(args.fmu)
    de = md.defaultExperiment
    start, stop, h = float(de.startTime), float(de.stopTime), float(de.stepSize)
    unzip = extract(args.fmu, tempfile.mkdtemp(prefix="hv_bench_"))
    try:
        slave = FMU2Slave(
            guid=md.guid, unzipDirectory=unzip, modelIdentifier=md.coSimulation.modelIdentifier, instanceName="bench"
        )
        slave.instantiate()
        slave.setupExperiment(startTime=start)
        slave.enterInitializationMode()
        slave.exitInitializationMode()
        initial = slave.getFMUstate()
        one_vr = [md.modelVariables[0].valueReference]

        # fmi2DoStep per call: STEPS_PER_RUN steps from the initial state, repeated.
        step_times = []
        for _ in range(5):
            slave.setFMUstate(initial)
            t = start
            t0 = time.perf_counter()
            for _ in range(STEPS_PER_RUN):
                slave.doStep(currentCommunicationPoint=t, communicationStepSize=h)
                t += h
            step_times.append((time.perf_counter() - t0) / STEPS_PER_RUN)
        do_step = statistics.median(step_times)
        get_one = per_call(10000, lambda: slave.getReal(one_vr))

        # Real-time factor of the default experiment through a bare master loop.
        n = round((stop - start) / h)
        loop_rtf = []
        for _ in range(args.repeat):
            slave.setFMUstate(initial)
            t0 = time.perf_counter()
            for i in range(n):
                slave.doStep(currentCommunicationPoint=start + i * h, communicationStepSize=h)
            loop_rtf.append((stop - start) / (time.perf_counter() - t0))
        slave.freeFMUstate(initial)
        slave.terminate()
        slave.freeInstance()
    finally:
        shutil.rmtree(unzip, ignore_errors=True)

    # ... and through fmpy.simulate_fmu (extract, instantiate, record every output each step).
    sim_rtf = []
    for _ in range(args.repeat):
        t0 = time.perf_counter()
        simulate_fmu(args.fmu, fmi_type="CoSimulation", output_interval=h)
        sim_rtf.append((stop - start) / (time.perf_counter() - t0))

    print(f"FMU: {args.fmu}")
    print(f"fmi2DoStep ({h} s) through FMU2Slave: {do_step * 1e6:.2f} us per call (median of 5 x {STEPS_PER_RUN})")
    print(f"fmi2GetReal (1 value) through FMU2Slave: {get_one * 1e6:.2f} us per call (fmpy's per-call floor)")
    print(
        f"default experiment ({stop - start:g} s, step {h} s): real-time factor "
        f"{statistics.median(loop_rtf):.0f} (bare master loop), "
        f"{statistics.median(sim_rtf):.0f} (fmpy.simulate_fmu incl. extraction and recording)"
    )


if __name__ == "__main__":
    main()
