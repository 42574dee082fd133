#!/usr/bin/env python3
"""The default scenario: the FMU's default experiment (a trimmed Mach 8, 85 000 ft cruise) with a
small elevator doublet on the `delta_elevator` input, simulated with fmpy in co-simulation.

    python scripts/scenario.py [path/to/HypersonicVehicle.fmu] [--out out/]

Writes out/default_scenario.csv and out/default_scenario.png.
"""

import argparse
import os
import pathlib
import sys
import xml.etree.ElementTree as ET
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np
import numpy.typing as npt

ROOT = pathlib.Path(__file__).resolve().parent.parent

#: Doublet: +1 deg for 1 s from t = 2 s, then -1 deg for 1 s (on top of the trim elevator).
DOUBLET_START_S = 2.0
DOUBLET_WIDTH_S = 1.0
DOUBLET_AMPLITUDE_RAD = np.deg2rad(1.0)


def fmu_inputs(xml: pathlib.Path = ROOT / "modelDescription.xml") -> list[str]:
    """The names of the FMU's inputs (causality="input"), in the XML's order."""
    # "name" is a required attribute of a ScalarVariable (FMI 2.0 schema).
    return [v.attrib["name"] for v in ET.parse(xml).getroot().iter("ScalarVariable") if v.get("causality") == "input"]


#: Every input of the FMU (all zero but the doublet), read from modelDescription.xml.
INPUTS = fmu_inputs()

#: Outputs recorded in the reference results and the plot.
REFERENCE_OUTPUTS = [
    "velocity",
    "altitude",
    "alpha",
    "flight_path_angle",
    "pitch_rate",
    "pitch_attitude",
    "mach",
    "dynamic_pressure",
    "elevator",
    "equivalence_ratio",
    "thrust",
    "lift",
    "drag",
    "pitching_moment",
    "eta_1",
    "eta_2",
    "eta_3",
    "omega_1",
    "accelerometer_nz",
    "fuel_remaining",
    "inlet_regime",
    "combustor_choked",
]


def default_experiment(fmu: str | os.PathLike[str]) -> tuple[float, float, float]:
    """The FMU's default experiment: start time, stop time and step size (s)."""
    from fmpy import read_model_description

    de = read_model_description(str(fmu)).defaultExperiment
    return float(de.startTime), float(de.stopTime), float(de.stepSize)


def doublet_input(start: float, stop: float) -> npt.NDArray[np.void]:
    """Input table for fmpy: piecewise-constant doublet (repeated times make the steps sharp)."""
    t1, t2, t3 = DOUBLET_START_S, DOUBLET_START_S + DOUBLET_WIDTH_S, DOUBLET_START_S + 2 * DOUBLET_WIDTH_S
    a = DOUBLET_AMPLITUDE_RAD
    times = [start, t1, t1, t2, t2, t3, t3, stop]
    values = [0.0, 0.0, a, a, -a, -a, 0.0, 0.0]
    table = np.zeros(len(times), dtype=[("time", np.float64)] + [(n, np.float64) for n in INPUTS])
    table["time"] = times
    table["delta_elevator"] = values
    return table


def simulate(
    fmu: str | os.PathLike[str],
    step: float | None = None,
    **kwargs: Any,  # noqa: ANN401  (fmpy.simulate_fmu's options; fmpy has no types)
) -> tuple[npt.NDArray[np.void], npt.NDArray[np.void], dict[str, float]]:
    """Runs the default scenario (communication step `step`, default: the default experiment's);
    returns (result, input table, reference options)."""
    from fmpy import simulate_fmu

    start, stop, default_step = default_experiment(fmu)
    step = default_step if step is None else step
    inputs = doublet_input(start, stop)
    result = simulate_fmu(
        str(fmu),
        fmi_type="CoSimulation",
        start_time=start,
        stop_time=stop,
        output_interval=step,
        input=inputs,
        output=REFERENCE_OUTPUTS,
        **kwargs,
    )
    opts = {"StartTime": start, "StopTime": stop, "StepSize": step, "RelTol": 1e-6}
    return result, inputs, opts


def to_csv(table: npt.NDArray[np.void], names: Sequence[str]) -> str:
    """CSV text with a time column and the named columns (cross-check format)."""
    cols = ["time"] + [n for n in names if n != "time"]
    lines = [",".join(f'"{c}"' for c in cols)]
    for row in table:
        lines.append(",".join(repr(float(row[c])) for c in cols))
    return "\n".join(lines) + "\n"


def plot(result: npt.NDArray[np.void], path: str | os.PathLike[str]) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = result["time"]
    panels: list[tuple[str, Callable[[npt.NDArray[np.float64]], npt.NDArray[np.float64]], str]] = [
        ("elevator", np.rad2deg, "elevator (deg)"),
        ("alpha", np.rad2deg, "alpha (deg)"),
        ("pitch_rate", np.rad2deg, "pitch rate (deg/s)"),
        ("altitude", lambda h: h / 0.3048, "altitude (ft)"),
        ("velocity", lambda v: v / 0.3048, "airspeed (ft/s)"),
        ("flight_path_angle", np.rad2deg, "flight-path angle (deg)"),
        ("thrust", lambda f: f * 0.3048 / 4.4482216152605, "thrust (lbf/ft)"),
        ("eta_1", lambda e: e / 0.3048, "eta_1 nose deflection (ft)"),
        ("accelerometer_nz", lambda n: n, "accelerometer n_z (g)"),
    ]
    fig, axes = plt.subplots(3, 3, figsize=(14, 9), sharex=True)
    for ax, (name, conv, label) in zip(axes.flat, panels):
        ax.plot(t, conv(result[name]))
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
    for ax in axes[-1]:
        ax.set_xlabel("time (s)")
    fig.suptitle("HypersonicVehicle: trimmed Mach 8, 85 000 ft cruise, 1 deg elevator doublet")
    fig.tight_layout()
    fig.savefig(path, dpi=90)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("fmu", nargs="?", default=str(ROOT / "dist" / "HypersonicVehicle.fmu"))
    ap.add_argument("--out", default=str(ROOT / "out"))
    args = ap.parse_args()
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    result, _, _ = simulate(args.fmu)
    (out / "default_scenario.csv").write_text(to_csv(result, REFERENCE_OUTPUTS))
    plot(result, out / "default_scenario.png")
    last = result[-1]
    print(
        f"t = {last['time']:.2f} s: Mach {last['mach']:.4f}, altitude {last['altitude'] / 0.3048:.1f} ft, "
        f"alpha {np.rad2deg(last['alpha']):.4f} deg"
    )
    print(f"wrote {out / 'default_scenario.csv'} and {out / 'default_scenario.png'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
