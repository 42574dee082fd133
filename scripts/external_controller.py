#!/usr/bin/env python3
"""Closing the loop with your own controller: the built-in autopilot switched off
(`sas_enabled = false`) and a pitch/altitude/speed controller written here in Python, run by a
hand-written master loop over fmpy's FMU2Slave at 100 Hz, commanding a 100 ft climb.

    python scripts/external_controller.py [path/to/HypersonicVehicle.fmu] [--seconds 60] [--plot out/x.png]

The controller is a copy of the FMU's own control law, to show the plumbing: read the outputs
(alpha, pitch rate, flight-path angle, altitude, velocity, the trim values), compute
delta_elevator and delta_equivalence_ratio, write them as inputs, step. Replace `controller()`
with your own, or connect your controller FMU the same way.
"""

import argparse
import os
import pathlib
import shutil
import sys
from collections.abc import Mapping

import numpy as np
import numpy.typing as npt

ROOT = pathlib.Path(__file__).resolve().parent.parent

#: Gains (same meaning and values as the FMU's sas_k_* parameters, see the README).
K_Q, K_ALPHA, K_GAMMA, K_H, K_H_I, K_V, K_V_I = 1.6, 3.2, 3.0, 2.0e-5, 3.0e-7, 0.013, 6.5e-4
GAMMA_LIMIT = np.deg2rad(2.0)
H_INTEGRATOR_BAND_M = 10.0  # conditional integration, as the FMU's autopilot
CLIMB_FT = 100.0


def controller(
    y: Mapping[str, float],
    trim: Mapping[str, float],
    integ: dict[str, float],
    h_cmd: float,
    v_cmd: float,
    dt: float,
) -> tuple[float, float]:
    """Increments on the trim controls from the measured outputs `y`; updates `integ`."""
    h_err, v_err = h_cmd - y["altitude"], v_cmd - y["velocity"]
    integ["h"] += np.clip(h_err, -H_INTEGRATOR_BAND_M, H_INTEGRATOR_BAND_M) * dt
    integ["v"] += v_err * dt
    gamma_cmd = np.clip(K_H * h_err + K_H_I * integ["h"], -GAMMA_LIMIT, GAMMA_LIMIT)
    d_elevator = (
        K_Q * y["pitch_rate"]
        + K_ALPHA * (y["alpha"] - trim["trim_alpha"])
        + K_GAMMA * (y["flight_path_angle"] - gamma_cmd)
    )
    d_phi = K_V * v_err + K_V_I * integ["v"]
    return d_elevator, d_phi


def run(
    fmu: str | os.PathLike[str], seconds: float, dt: float = 0.01
) -> tuple[npt.NDArray[np.float64], list[str], float]:
    """The closed loop for `seconds` at step `dt`: rows of time and the outputs `names`, the
    names, and the altitude command (m)."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    md = read_model_description(str(fmu))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    unzipdir = extract(str(fmu))
    try:
        s = FMU2Slave(
            guid=md.guid, unzipDirectory=unzipdir, modelIdentifier=md.coSimulation.modelIdentifier, instanceName="plant"
        )
        s.instantiate()
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()
        s.setBoolean([vr["sas_enabled"]], [False])
        s.exitInitializationMode()
        names = [
            "alpha",
            "pitch_rate",
            "flight_path_angle",
            "altitude",
            "velocity",
            "elevator",
            "equivalence_ratio",
            "eta_1",
        ]
        trim_names = ["trim_alpha", "trim_velocity"]
        trim = dict(zip(trim_names, s.getReal([vr[n] for n in trim_names])))
        y = dict(zip(names, s.getReal([vr[n] for n in names])))
        h_cmd = y["altitude"] + CLIMB_FT * 0.3048
        integ = {"h": 0.0, "v": 0.0}
        rows = []
        t = 0.0
        for k in range(int(round(seconds / dt))):
            d_e, d_phi = controller(y, trim, integ, h_cmd, trim["trim_velocity"], dt)
            s.setReal([vr["delta_elevator"], vr["delta_equivalence_ratio"]], [d_e, d_phi])
            s.doStep(currentCommunicationPoint=t, communicationStepSize=dt)
            t = (k + 1) * dt
            y = dict(zip(names, s.getReal([vr[n] for n in names])))
            rows.append([t] + [y[n] for n in names])
        s.terminate()
        s.freeInstance()
    finally:
        shutil.rmtree(unzipdir, ignore_errors=True)
    return np.array(rows), names, h_cmd


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("fmu", nargs="?", default=str(ROOT / "dist" / "HypersonicVehicle.fmu"))
    ap.add_argument("--seconds", type=float, default=60.0)
    ap.add_argument("--plot", default=None)
    args = ap.parse_args()
    data, names, h_cmd = run(args.fmu, args.seconds)
    h = data[:, 1 + names.index("altitude")]
    print(f"altitude change after {args.seconds:.0f} s: {(h[-1] - h[0]) / 0.3048:.1f} ft (commanded {CLIMB_FT:.0f} ft)")
    if args.plot:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(2, 2, figsize=(11, 7), sharex=True)
        t = data[:, 0]
        ax[0, 0].plot(t, (h - h[0]) / 0.3048)
        ax[0, 0].set_ylabel("altitude change (ft)")
        ax[0, 1].plot(t, np.rad2deg(data[:, 1 + names.index("elevator")]))
        ax[0, 1].set_ylabel("elevator (deg)")
        ax[1, 0].plot(t, np.rad2deg(data[:, 1 + names.index("alpha")]))
        ax[1, 0].set_ylabel("alpha (deg)")
        ax[1, 1].plot(t, data[:, 1 + names.index("equivalence_ratio")])
        ax[1, 1].set_ylabel("equivalence ratio")
        for a in ax[1]:
            a.set_xlabel("time (s)")
        for a in ax.flat:
            a.grid(True, alpha=0.3)
        fig.suptitle("External controller in a Python master loop: 100 ft climb command")
        fig.tight_layout()
        fig.savefig(args.plot, dpi=80)
    return 0


if __name__ == "__main__":
    sys.exit(main())
