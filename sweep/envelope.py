"""Envelope study: the trim over a Mach x altitude grid, with the thermal-choking margin and the
unstable short-period root at each trim, and the FMU's reason where the trim fails.

Short-period root: estimated from the FMU by a short open-loop run (``sas_enabled = false``)
from the trim: an elevator pulse of ``pulse_rad`` for ``pulse_s``, then zero input, alpha sampled
every 0.01 s until ``fit_end_s`` or until |alpha - trim_alpha| exceeds ``linear_limit_rad`` (the
fast roots at high dynamic pressure reach it early; past it the vehicle soon leaves the envelope).
The samples from ``fit_start_s`` on are fitted by linear prediction (Prony's method):
d_alpha[k+n] = sum a_i d_alpha[k+n-i] by least squares, and the roots z of the characteristic
polynomial give s = ln(z) / dt; the unstable root is the one with the largest real part. Order 2
(``short_period_root``) fits the two short-period roots; order 3 (which can take up a bending
pair) must agree, ``sp_order_spread`` is their difference. At the default trim (Mach 8,
85 000 ft) this gives +1.757 /s; the linear model (manual, "Linear models"; ``linear_model``)
gives +1.772 /s. The TPS and structure updates are held off during this run
(``thermal_update_interval`` and ``structure_update_interval`` set to ``freeze_s``), so that the
fit sees the airframe at its initial wall alone. From the default start (the wall in equilibrium
with the trimmed flight) they matter little: with updates every 1 s the root moves by 4e-5 /s,
every 0.5 s by 4e-3 /s (measured at the default trim).
"""

import time
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import numpy.typing as npt

from . import choking
from .fmu import FmuRef, Instance, RunFailed, handle
from .rows import Row, failed_row, ok_row

FT = 0.3048
TRIM_OUTPUTS = ["trim_alpha", "trim_elevator", "trim_equivalence_ratio", "trim_residual", "trim_velocity"]
STEP_S = 0.01
MIN_FIT_POINTS = 30  # 0.3 s of samples


@dataclass(frozen=True)
class EnvelopeSpec:
    run_id: int
    mach: float
    altitude_ft: float
    pulse_rad: float = 1.0e-4
    pulse_s: float = 0.1
    freeze_s: float = 1000.0
    fit_start_s: float = 0.2
    fit_end_s: float = 3.0
    linear_limit_rad: float = 5.0e-3
    seed: int = 0  # the envelope has no random input; kept so every study's rows have a seed


def grid(
    machs: Sequence[float],
    altitudes_ft: Sequence[float],
    **kw: Any,  # noqa: ANN401  (EnvelopeSpec fields of several types)
) -> list[EnvelopeSpec]:
    """The grid's specs, altitude by altitude; `kw` sets the other EnvelopeSpec fields."""
    specs: list[EnvelopeSpec] = []
    for alt in altitudes_ft:
        for m in machs:
            specs.append(EnvelopeSpec(len(specs), float(m), float(alt), **kw))
    return specs


def prony_roots(x: npt.NDArray[np.float64], order: int, dt: float) -> npt.NDArray[np.complex128]:
    """Continuous-time roots (1/s) of an order-`order` linear-prediction fit of samples `x`."""
    rows = np.column_stack([x[order - 1 - i : len(x) - 1 - i] for i in range(order)])
    a = np.linalg.lstsq(rows, x[order:], rcond=None)[0]
    z = np.roots(np.r_[1.0, -a]).astype(complex)
    return np.log(z) / dt


def short_period_root(inst: Instance, spec: EnvelopeSpec, trim_alpha: float) -> tuple[float, float]:
    """Unstable short-period root (1/s) and the spread between the order-2 and order-3 fits."""
    vr_alpha = inst.vr["alpha"]
    vr_de = inst.vr["delta_elevator"]
    n = int(round(spec.fit_end_s / STEP_S))
    pulse_steps = int(round(spec.pulse_s / STEP_S))
    first = int(round(spec.fit_start_s / STEP_S))
    dalpha = []
    for k in range(n):
        inst.slave.setReal([vr_de], [spec.pulse_rad if k < pulse_steps else 0.0])
        inst.step(STEP_S)
        dalpha.append(inst.get_reals([vr_alpha])[0] - trim_alpha)
        if abs(dalpha[-1]) > spec.linear_limit_rad:
            dalpha.pop()
            break
    x = np.array(dalpha[first:])
    if len(x) < MIN_FIT_POINTS:
        raise RunFailed(
            f"the response left the linear range (|d alpha| > "
            f"{spec.linear_limit_rad} rad) before t = {spec.fit_start_s} s",
            inst.time,
        )
    r2, r3 = (float(np.max(prony_roots(x, order, STEP_S).real)) for order in (2, 3))
    return r2, abs(r3 - r2)


def run(ref: FmuRef, spec: EnvelopeSpec) -> Row:
    """One grid point: a row with the trim, its choking margin and short-period root, or the
    reason the trim fails."""
    t0 = time.perf_counter()
    h = handle(ref)
    params = {
        "trim_mach": spec.mach,
        "trim_altitude": spec.altitude_ft * FT,
        "sas_enabled": False,
        "thermal_update_interval": spec.freeze_s,
        "structure_update_interval": spec.freeze_s,
    }
    try:
        with h.instance(params) as inst:
            trim = inst.get(TRIM_OUTPUTS)
            y = inst.get(choking.OUTPUTS + ["dynamic_pressure"])
            choked = bool(inst.slave.getBoolean([inst.vr["combustor_choked"]])[0])
            regime = int(inst.slave.getInteger([inst.vr["inlet_regime"]])[0])
            results = {
                "alpha_deg": np.degrees(trim["trim_alpha"]),
                "elevator_deg": np.degrees(trim["trim_elevator"]),
                "equivalence_ratio": trim["trim_equivalence_ratio"],
                "trim_residual": trim["trim_residual"],
                "dynamic_pressure_psf": y["dynamic_pressure"] / 47.880258,
                "choking_margin": choking.margin(y),
                "combustor_exit_mach": y["combustor_exit_mach"],
                "combustor_choked": choked,
                "inlet_regime": regime,
            }
            try:
                root, spread = short_period_root(inst, spec, trim["trim_alpha"])
                results.update(short_period_root=root, sp_order_spread=spread, sp_note="")
            except RunFailed as e:
                results.update(
                    short_period_root=np.nan, sp_order_spread=np.nan, sp_note=f"t = {e.time:.2f} s: {e.reason}"
                )
    except RunFailed as e:
        return failed_row(spec, e.reason, wall_s=time.perf_counter() - t0)
    except Exception as e:  # noqa: BLE001  (a row, never a stopped study)
        return failed_row(spec, f"{type(e).__name__}: {e}", wall_s=time.perf_counter() - t0)
    return ok_row(spec, **results, wall_s=time.perf_counter() - t0)
