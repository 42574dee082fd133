#!/usr/bin/env python3
"""The closed loop of HypersonicVehicle (sas_enabled = false) and HypersonicAutopilot in each FMI
master this project tests, for one 100 ft climb command at Mach 8, 85 000 ft; and the vehicle's
built-in autopilot for comparison. Each run returns (t, altitude change in m, Mach) sampled at
the communication points.

    python scripts/closed_loop.py [--seconds 60] [--step 0.01] [--repeat 3] [--halve]
        [--plot docs/closed_loop.png] [--summary docs/manual/generated/closed_loop.md]

--summary writes the deterministic figures (climb, Mach, the differences between masters) as
the manual's table; the wall times vary from run to run and are printed only.

Needs dist/HypersonicVehicle.fmu, dist/HypersonicAutopilot.fmu, dist/HypersonicClosedLoop.ssp
and dist/OspSystemStructure.xml (packaging/build_fmu.py, then packaging/build_autopilot_fmu.py).
"""

import argparse
import os
import pathlib
import shutil
import sys
import tempfile
import time
from collections.abc import Callable, Mapping, Sequence
from typing import Any

import numpy as np
import numpy.typing as npt

import system_descriptions as system

ROOT = pathlib.Path(__file__).resolve().parent.parent
DIST = ROOT / "dist"

VEHICLE = DIST / "HypersonicVehicle.fmu"
AUTOPILOT = DIST / "HypersonicAutopilot.fmu"
SSP = DIST / "HypersonicClosedLoop.ssp"
OSP = DIST / "OspSystemStructure.xml"
#: The FMI 3.0 FMUs of the same libraries (packaging/fmi3_package.py).
VEHICLE3 = DIST / "fmi3" / "HypersonicVehicle.fmu"
AUTOPILOT3 = DIST / "fmi3" / "HypersonicAutopilot.fmu"
#: The vehicle's default trim_altitude (85 000 ft), from which the altitude changes are counted.
TRIM_ALTITUDE_M = 25908.0
#: A master's run: time (s), altitude change from the trim altitude (m), Mach, per communication point.
Run = tuple[npt.NDArray[np.float64], npt.NDArray[np.float64], npt.NDArray[np.float64]]


class Slave:
    """One FMU through fmpy's FMU2Slave, or FMU3Slave for an FMI 3.0 FMU, variables by name."""

    def __init__(self, fmu: str | os.PathLike[str], name: str) -> None:
        from fmpy import extract, read_model_description
        from fmpy.fmi2 import FMU2Slave
        from fmpy.fmi3 import FMU3Slave

        md = read_model_description(str(fmu))
        self.fmi3 = md.fmiVersion.startswith("3")
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.dir = extract(str(fmu))
        self.fmu: Any = (FMU3Slave if self.fmi3 else FMU2Slave)(
            guid=md.guid, unzipDirectory=self.dir, instanceName=name, modelIdentifier=md.coSimulation.modelIdentifier
        )
        self.fmu.instantiate()
        if not self.fmi3:
            self.fmu.setupExperiment(startTime=0.0)

    def initialize(self) -> None:
        """Initialization from t = 0 (FMI 3.0 takes the start time on entering it)."""
        if self.fmi3:
            self.fmu.enterInitializationMode(startTime=0.0)
        else:
            self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()

    def step(self, t: float, h: float) -> None:
        self.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)

    def set(self, values: Mapping[str, system.Setting]) -> None:
        reals = {k: v for k, v in values.items() if not isinstance(v, bool)}
        bools = {k: v for k, v in values.items() if isinstance(v, bool)}
        set_real = self.fmu.setFloat64 if self.fmi3 else self.fmu.setReal
        if reals:
            set_real([self.vr[k] for k in reals], list(reals.values()))
        if bools:
            self.fmu.setBoolean([self.vr[k] for k in bools], list(bools.values()))

    def get(self, names: Sequence[str]) -> dict[str, float]:
        get_real = self.fmu.getFloat64 if self.fmi3 else self.fmu.getReal
        return dict(zip(names, get_real([self.vr[n] for n in names])))

    def free(self) -> None:
        self.fmu.terminate()
        self.fmu.freeInstance()
        shutil.rmtree(self.dir, ignore_errors=True)


def settings(component: str) -> dict[str, system.Setting]:
    """The closed loop's settings of `component` ("vehicle" or "autopilot"), by variable."""
    trim = system.vehicle_trim(VEHICLE)
    return {n: v for (c, n), v in system.parameters(trim).items() if c == component}


def builtin(seconds: float, step: float) -> Run:
    """The vehicle alone, its built-in autopilot on, the climb commanded by its input."""
    v = Slave(VEHICLE, "vehicle")
    v.initialize()
    v.set({"command_delta_altitude": system.CLIMB_M})
    rows = [(0.0, *v.get(["altitude", "mach"]).values())]
    n = int(round(seconds / step))
    for k in range(n):
        v.step(k * step, step)
        rows.append(((k + 1) * step, *v.get(["altitude", "mach"]).values()))
    v.free()
    return _result(rows)


def fmpy_loop(seconds: float, step: float, vehicle: pathlib.Path = VEHICLE, autopilot: pathlib.Path = AUTOPILOT) -> Run:
    """A Jacobi master written on fmpy: read every output, write every input, step both (the
    FMI 2.0 FMUs, or the FMI 3.0 ones, `VEHICLE3` and `AUTOPILOT3`)."""
    v, a = Slave(vehicle, "vehicle"), Slave(autopilot, "autopilot")
    v.set(settings("vehicle"))
    a.set(settings("autopilot"))
    for s in (v, a):
        s.initialize()
    y = v.get(system.MEASURED + ["mach"])
    rows = [(0.0, y["altitude"], y["mach"])]
    n = int(round(seconds / step))
    for k in range(n):
        a.set({m: y[m] for m in system.MEASURED})
        v.set(a.get(system.CONTROLS))
        for s in (v, a):
            s.step(k * step, step)
        y = v.get(system.MEASURED + ["mach"])
        rows.append(((k + 1) * step, y["altitude"], y["mach"]))
    v.free()
    a.free()
    return _result(rows)


def libcosim(seconds: float, step: float) -> Run:
    """libcosimpy on dist/OspSystemStructure.xml (its fixed-step algorithm, step from the file;
    libcosim counts time in nanoseconds and initializes on the first step)."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.WARNING)

    structure = OSP
    if abs(step - system.STEP_S) > 1e-12:  # the same structure at another step
        tmp = pathlib.Path(tempfile.mkdtemp())
        for f in (VEHICLE, AUTOPILOT):
            os.symlink(f, tmp / f.name)
        structure = tmp / OSP.name
        structure.write_text(
            OSP.read_text().replace(f'"{system.STEP_S}"', f'"{step}"').replace(f">{system.STEP_S}<", f">{step}<")
        )
    ex = CosimExecution.from_osp_config_file(str(structure))
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    index = {i.name.decode(): i.index for i in ex.slave_infos()}
    vid = index["vehicle"]
    vr = {v.name.decode(): v.reference for v in ex.slave_variables(vid)}
    refs = [vr["altitude"], vr["mach"]]
    ex.step(1)  # initialization happens on the first step
    rows = [(step, *obs.last_real_values(vid, refs))]
    n = int(round(seconds / step))
    for k in range(1, n):
        ex.step(1)
        rows.append(((k + 1) * step, *obs.last_real_values(vid, refs)))
    return _result(rows)


def ecos(seconds: float, step: float) -> Run:
    """ecospy on dist/HypersonicClosedLoop.ssp, stepped one step at a time (step_until
    accumulates time and stops one step short)."""
    from ecospy import EcosSimulation

    rows: list[tuple[float, float, float]] = []
    with EcosSimulation(ssp_path=str(SSP), step_size=step) as sim:
        sim.init(parameter_set=system.PARAMETER_SET)  # without it the SSP values are not set
        rows.append((0.0, sim.get_real("vehicle::altitude"), sim.get_real("vehicle::mach")))
        for k in range(int(round(seconds / step))):
            sim.step()
            rows.append(((k + 1) * step, sim.get_real("vehicle::altitude"), sim.get_real("vehicle::mach")))
        sim.terminate()
    return _result(rows)


def container(seconds: float, step: float) -> Run:
    """fmucontainer -sequential (fmu-manipulation-toolbox) from scripts/system_descriptions.py's
    description, simulated by fmpy (the container is one FMU)."""
    import subprocess

    from fmpy import simulate_fmu

    tmp = pathlib.Path(tempfile.mkdtemp())
    try:
        for f in (VEHICLE, AUTOPILOT):
            shutil.copy(f, tmp / f.name)
        (tmp / "closed_loop.csv").write_text(system.container_csv(system.vehicle_trim(VEHICLE)))
        exe = pathlib.Path(sys.executable).parent / "fmucontainer"
        subprocess.run(
            [str(exe), "-container", f"closed_loop.csv:{step}", "-fmu-directory", str(tmp), "-sequential"],
            check=True,
            capture_output=True,
        )
        r = simulate_fmu(
            str(tmp / "closed_loop.fmu"),
            stop_time=seconds,
            step_size=step,
            output_interval=step,
            output=["altitude", "mach"],
        )
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return _result([tuple(x) for x in r])


def _result(rows: Sequence[Sequence[float]]) -> Run:
    """(t, altitude change from the trim altitude in m, Mach)."""
    r = np.array(rows, dtype=float)
    if r[0, 1] == 0.0:
        # ecos and fmucontainer go on after a failed fmi2Instantiate and read every output as 0.
        raise RuntimeError(
            "the vehicle's altitude reads 0: its instance did not start (ecos: "
            "ecospy.lib.EcosLib.set_log_level('debug') shows the FMU's message)"
        )
    return r[:, 0], r[:, 1] - TRIM_ALTITUDE_M, r[:, 2]


def deviation(run: Run, ref: Run) -> float:
    """Largest altitude difference (m) of `run` from `ref`, `ref` interpolated to its times."""
    t, dh, _ = run
    return float(np.max(np.abs(dh - np.interp(t, ref[0], ref[1]))))


MASTERS: dict[str, Callable[[float, float], Run]] = {
    "built-in autopilot": builtin,
    "fmpy loop": fmpy_loop,
    "libcosimpy": libcosim,
    "ecospy": ecos,
    "fmucontainer -sequential": container,
}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--seconds", type=float, default=60.0)
    ap.add_argument("--step", type=float, default=0.01)
    ap.add_argument(
        "--repeat", type=int, default=1, help="run each master this many times and report the median wall time"
    )
    ap.add_argument(
        "--halve", action="store_true", help="also run at half the step: the deviations from the built-in autopilot"
    )
    ap.add_argument("--plot", default=None)
    ap.add_argument("--summary", default=None, help="write the figures as a markdown table")
    args = ap.parse_args()
    runs: dict[str, Run] = {}
    walls: dict[str, list[float]] = {}
    for name, f in MASTERS.items():
        walls[name] = []
        for _ in range(args.repeat):
            t0 = time.perf_counter()
            runs[name] = f(args.seconds, args.step)
            walls[name].append(time.perf_counter() - t0)
        t, dh, mach = runs[name]
        print(
            f"{name:26s} wall {np.median(walls[name]):6.2f} s (median of {args.repeat}: "
            f"{' '.join(f'{w:.2f}' for w in walls[name])})  dh(end) {dh[-1] / 0.3048:8.3f} ft  "
            f"max |Mach - 8| {np.max(np.abs(mach - 8.0)):.5f}"
        )
    ref = runs["built-in autopilot"]
    half: dict[str, Run] = {}
    if args.halve:
        half = {name: f(args.seconds, args.step / 2) for name, f in MASTERS.items()}
    for name, run in runs.items():
        line = f"{name:26s} max |dh - built-in| {deviation(run, ref):.4e} m at h = {args.step}"
        if half:
            d = deviation(half[name], half["built-in autopilot"])
            line += f", {d:.4e} m at h/2 (ratio {d / max(deviation(run, ref), 1e-300):.3f})"
        print(line)
    pairs = [("fmucontainer -sequential", "fmpy loop"), ("ecospy", "libcosimpy"), ("libcosimpy", "fmpy loop")]
    for a, b in pairs:
        print(f"{a} vs {b}: max |dh difference| {deviation(runs[a], runs[b]):.3e} m")
    if args.plot:
        plot(runs, args.plot)
    if args.summary:
        pathlib.Path(args.summary).write_text(summary(args, runs, half, pairs))
    return 0


def summary(
    args: argparse.Namespace, runs: Mapping[str, Run], half: Mapping[str, Run], pairs: Sequence[tuple[str, str]]
) -> str:
    """The figures of a run that do not depend on the machine, as markdown."""
    ref = runs["built-in autopilot"]
    h = args.step
    head = (
        f"| master | altitude change at {args.seconds:g} s (ft) | max abs(Mach - 8) | "
        f"max abs(dh - built-in) at h = {h:g} s (m) |"
    )
    if half:
        head += f" same at h = {h / 2:g} s (m) | ratio |"
    lines = [
        "<!-- Generated by scripts/closed_loop.py --summary (scripts/docs.sh); do not edit. -->",
        "",
        head,
        "|" + "---|" * (head.count("|") - 1),
    ]
    for name, (t, dh, mach) in runs.items():
        d = deviation(runs[name], ref)
        row = f"| {name} | {dh[-1] / 0.3048:.3f} | {np.max(np.abs(mach - 8.0)):.5f} | {d:.3e} |"
        if half:
            dd = deviation(half[name], half["built-in autopilot"])
            row += f" {dd:.3e} | {dd / d:.3f} |" if d > 0 else f" {dd:.3e} | |"
        lines.append(row)
    lines += ["", "| masters compared | max abs(dh difference) (m) |", "|---|---|"]
    lines += [f"| {a} against {b} | {deviation(runs[a], runs[b]):.3e} |" for a, b in pairs]
    return "\n".join(lines) + "\n"


def plot(runs: Mapping[str, Run], path: str | os.PathLike[str]) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(2, 1, figsize=(9, 6.5), sharex=True)
    styles = ["-", "--", "-.", ":", (0, (5, 1))]
    for (name, (t, dh, mach)), ls in zip(runs.items(), styles):
        ax[0].plot(t, dh / 0.3048, linestyle=ls, label=name)
        ax[1].plot(t, mach, linestyle=ls, label=name)
    ax[0].set_ylabel("altitude change (ft)")
    ax[1].set_ylabel("Mach")
    ax[1].set_xlabel("time (s)")
    for a in ax:
        a.grid(True, alpha=0.3)
    ax[0].legend()
    fig.suptitle("HypersonicVehicle + HypersonicAutopilot FMUs: 100 ft climb at Mach 8, 85 000 ft")
    fig.tight_layout()
    fig.savefig(path, dpi=80)


if __name__ == "__main__":
    sys.exit(main())
