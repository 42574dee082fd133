"""Monte Carlo study: closed-loop runs (built-in autopilot, ``sas_enabled = true``) from the trim
through the FMU's own Dryden turbulence (``turbulence_intensity`` = the gust sigma,
``turbulence_seed`` = the run's seed) with uncertain dry mass, cg, TPS conductivities and
elevator effectiveness (uncertain.py says which vehicle.json keys each one changes).

The parameters of run i are drawn in the client from its seed (numpy PCG64 of
SeedSequence([seed, 0])) and written into its row; the turbulence is the FMU's, a function of
the seed alone. A row therefore replays alone (``python -m sweep replay``).

Distributions (1 sigma; our choice, stated so they can be changed): dry mass +-3 % (normal);
cg +-0.5 ft (normal); insulation conductivity lognormal with sigma ln 2 / 2 (a factor 2 at
2 sigma, as uncertain as the material data are); outer-skin conductivity lognormal
sigma 0.15; elevator effectiveness +-10 % (normal, clipped to [0.5, 1.5]).
"""

import time
from dataclasses import dataclass
from typing import Literal, overload

import numpy as np
import numpy.typing as npt

from . import uncertain
from .flight import fly
from .fmu import FmuRef, RunFailed, handle
from .rows import Row, failed_row, ok_row

FT = 0.3048
STEP_S = 0.01
MASS_SIGMA = 0.03
CG_SIGMA_FT = 0.5
K_INSULATION_SIGMA_LN = np.log(2.0) / 2.0
K_OUTER_SIGMA_LN = 0.15
ELEVATOR_SIGMA = 0.10
#: The applied elevator is clamped at the limit exactly; this only absorbs the rad->deg round trip.
SATURATION_TOLERANCE_DEG = 1e-9


@dataclass(frozen=True)
class MonteCarloSpec:
    run_id: int
    seed: int
    mach: float
    altitude_ft: float
    duration_s: float
    gust_sigma_m_s: float
    mass_scale: float
    cg_shift_ft: float
    k_insulation: float
    k_outer_skin: float
    elevator_effectiveness: float


def seeds(master_seed: int, n: int) -> list[int]:
    """Per-run seeds (uint32) of a study's master seed."""
    return [int(s) for s in np.random.SeedSequence(master_seed).generate_state(n)]


def draw(
    run_id: int, seed: int, mach: float, altitude_ft: float, duration_s: float, gust_sigma_m_s: float
) -> MonteCarloSpec:
    rng = np.random.Generator(np.random.PCG64(np.random.SeedSequence([seed, 0])))
    return MonteCarloSpec(
        run_id=run_id,
        seed=seed,
        mach=mach,
        altitude_ft=altitude_ft,
        duration_s=duration_s,
        gust_sigma_m_s=gust_sigma_m_s,
        mass_scale=float(1.0 + MASS_SIGMA * rng.standard_normal()),
        cg_shift_ft=float(CG_SIGMA_FT * rng.standard_normal()),
        k_insulation=float(np.exp(K_INSULATION_SIGMA_LN * rng.standard_normal())),
        k_outer_skin=float(np.exp(K_OUTER_SIGMA_LN * rng.standard_normal())),
        elevator_effectiveness=float(np.clip(1.0 + ELEVATOR_SIGMA * rng.standard_normal(), 0.5, 1.5)),
    )


def specs(
    master_seed: int,
    n: int,
    mach: float = 8.0,
    altitude_ft: float = 85000.0,
    duration_s: float = 60.0,
    gust_sigma_m_s: float = 1.0,
) -> list[MonteCarloSpec]:
    return [draw(i, s, mach, altitude_ft, duration_s, gust_sigma_m_s) for i, s in enumerate(seeds(master_seed, n))]


def fmu_seed(seed: int) -> int:
    """The run's uint32 seed as the FMU's Integer (int32) turbulence_seed: the same 32 bits (the
    FMU reads them back as unsigned)."""
    return seed - (1 << 32) if seed >= 1 << 31 else seed


@overload
def run(ref: FmuRef, spec: MonteCarloSpec, record: Literal[False] = False) -> Row: ...
@overload
def run(ref: FmuRef, spec: MonteCarloSpec, record: Literal[True]) -> tuple[Row, npt.NDArray[np.float64] | None]: ...
def run(ref: FmuRef, spec: MonteCarloSpec, record: bool = False) -> Row | tuple[Row, npt.NDArray[np.float64] | None]:
    """One closed-loop run: a row (ok, or failed with the FMU's reason: no trim, left the
    envelope). With `record`, (row, trace)."""
    t0 = time.perf_counter()
    h = handle(ref)
    trace = None
    try:
        cfg = uncertain.perturbed(
            h.base_config,
            spec.mass_scale,
            spec.cg_shift_ft,
            spec.k_insulation,
            spec.k_outer_skin,
            spec.elevator_effectiveness,
        )
        params = {
            "trim_mach": spec.mach,
            "trim_altitude": spec.altitude_ft * FT,
            "turbulence_intensity": spec.gust_sigma_m_s,
            "turbulence_seed": fmu_seed(spec.seed),
        }
        with h.instance(params, config=cfg) as inst:
            pre = inst.get(["trim_velocity", "trim_elevator", "cg_station", "mass"])
            results, reason, trace = fly(inst, spec.duration_s, STEP_S, record=record)
        limit = h.base_config["simulation"]["control_surface_limit_deg"]
        results.update(
            trim_elevator_deg=float(np.degrees(pre["trim_elevator"])),
            elevator_saturated=bool(results.get("max_abs_elevator_deg", 0.0) >= limit - SATURATION_TOLERANCE_DEG),
            cg_station_m=pre["cg_station"],
            mass_kg_per_m=pre["mass"],
            left_envelope=bool(reason),
            wall_s=time.perf_counter() - t0,
        )
        row = failed_row(spec, reason, **results) if reason else ok_row(spec, **results)
    except RunFailed as e:
        row = failed_row(spec, e.reason, left_envelope=False, wall_s=time.perf_counter() - t0)
    except Exception as e:  # noqa: BLE001  (a row, never a stopped study)
        row = failed_row(spec, f"{type(e).__name__}: {e}", left_envelope=False, wall_s=time.perf_counter() - t0)
    return (row, trace) if record else row
