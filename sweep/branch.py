"""Branch study: one run to a saved point (a calm soak of ``soak_s`` at the trim, closed loop), its
FMU state serialized (fmi2GetFMUstate + fmi2SerializeFMUstate), then many branches started from it
on the workers (fmi2DeSerializeFMUstate + fmi2SetFMUstate), each with its own altitude command and
the FMU's own Dryden turbulence switched on at the branch time: ``turbulence_intensity`` and
``turbulence_seed`` (the branch's seed) are tunable, and set between steps they start the
turbulence afresh at that communication point, stationary, a function of the seed and the time
since the change alone (the manual's Using page). A few control runs re-fly the same branches
from t = 0 (soak and branch in one instance): their wall time against the branches' measures the
speed-up, and their results must equal the branches' bit for bit (column ``identical_to_branch``).

Vehicle: the default configuration (the saved state names its configuration, and a deserialized
state rebuilds the simulation from it), ``constant_mass = true`` as in the README's two-hour
cruise, so that a long soak does not run out of fuel (the tanks last about 35 minutes).
"""

import time
from dataclasses import dataclass
from typing import Literal, overload

import numpy as np
import numpy.typing as npt

from .flight import fly
from .fmu import FmuRef, Instance, RunFailed, Value, handle
from .montecarlo import STEP_S, fmu_seed
from .rows import Row, failed_row, ok_row

FT = 0.3048
SOAK_STEP_S = 1.0  # communication step of the soak (the FMU sub-steps at integrator_step inside)


@dataclass(frozen=True)
class BranchSpec:
    run_id: int
    seed: int
    mach: float
    altitude_ft: float
    soak_s: float
    branch_s: float
    gust_sigma_m_s: float
    command_delta_altitude_ft: float
    from_zero: bool  # a control run: soak and branch from t = 0 in one instance


def base_params(spec: BranchSpec) -> dict[str, Value]:
    return {"trim_mach": spec.mach, "trim_altitude": spec.altitude_ft * FT, "constant_mass": True}


def soak(inst: Instance, soak_s: float) -> None:
    """Flies the saved point's soak (no gust, no command) at SOAK_STEP_S steps."""
    for _ in range(int(round(soak_s / SOAK_STEP_S))):
        inst.step(SOAK_STEP_S)


def run_base(ref: FmuRef, spec: BranchSpec) -> tuple[bytes, float, float]:
    """The saved point: (serialized state bytes, soak wall time s, time at the saved point)."""
    h = handle(ref)
    t0 = time.perf_counter()
    with h.instance(base_params(spec)) as inst:
        soak(inst, spec.soak_s)
        state = inst.serialize()
        return state, time.perf_counter() - t0, inst.time


def _branch(
    inst: Instance, spec: BranchSpec, record: bool
) -> tuple[dict[str, float], str, npt.NDArray[np.float64] | None]:
    """The branch from inst's present point: the turbulence of the branch's seed on from here."""
    inst.set({"turbulence_seed": fmu_seed(spec.seed), "turbulence_intensity": spec.gust_sigma_m_s})
    return fly(inst, spec.branch_s, STEP_S, spec.command_delta_altitude_ft * FT, record)


@overload
def run(
    ref: FmuRef,
    spec: BranchSpec,
    state: bytes | None = None,
    state_time: float | None = None,
    record: Literal[False] = False,
) -> Row: ...
@overload
def run(
    ref: FmuRef, spec: BranchSpec, state: bytes | None = None, state_time: float | None = None, *, record: Literal[True]
) -> tuple[Row, npt.NDArray[np.float64] | None]: ...
def run(
    ref: FmuRef,
    spec: BranchSpec,
    state: bytes | None = None,
    state_time: float | None = None,
    record: bool = False,
) -> Row | tuple[Row, npt.NDArray[np.float64] | None]:
    """One branch: from the deserialized `state` at `state_time`, or (spec.from_zero) soaked
    from t = 0 in this instance. A row (with `record`, (row, trace))."""
    t0 = time.perf_counter()
    h = handle(ref)
    trace = None
    try:
        if spec.from_zero:
            with h.instance(base_params(spec)) as inst:
                soak(inst, spec.soak_s)
                t_ready = time.perf_counter()
                results, reason, trace = _branch(inst, spec, record)
        else:
            if state is None or state_time is None:
                raise ValueError("a branch not flown from t = 0 needs the saved state and its time")
            with h.instance({}, initialize=False) as inst:
                inst.restore(state, state_time)
                t_ready = time.perf_counter()
                results, reason, trace = _branch(inst, spec, record)
        t1 = time.perf_counter()
        results.update(wall_s=t1 - t0, wall_start_s=t_ready - t0, wall_branch_s=t1 - t_ready)
        row = failed_row(spec, reason, **results) if reason else ok_row(spec, **results)
    except RunFailed as e:
        row = failed_row(spec, e.reason, wall_s=time.perf_counter() - t0)
    except Exception as e:  # noqa: BLE001  (a row, never a stopped study)
        row = failed_row(spec, f"{type(e).__name__}: {e}", wall_s=time.perf_counter() - t0)
    return (row, trace) if record else row


def specs(
    master_seed: int,
    n: int,
    reruns: int,
    mach: float = 8.0,
    altitude_ft: float = 85000.0,
    soak_s: float = 7200.0,
    branch_s: float = 30.0,
    gust_sigma_m_s: float = 1.0,
    command_sigma_ft: float = 100.0,
) -> list[BranchSpec]:
    """n branches (seeded turbulence, altitude command drawn N(0, command_sigma_ft)) and `reruns`
    control runs from t = 0 that repeat the first `reruns` branches."""
    from .montecarlo import seeds

    out = []
    for i, s in enumerate(seeds(master_seed, n)):
        rng = np.random.Generator(np.random.PCG64(np.random.SeedSequence([s, 0])))
        out.append(
            BranchSpec(
                i,
                s,
                mach,
                altitude_ft,
                soak_s,
                branch_s,
                gust_sigma_m_s,
                float(np.round(command_sigma_ft * rng.standard_normal(), 1)),
                False,
            )
        )
    for k in range(min(reruns, n)):
        b = out[k]
        out.append(
            BranchSpec(
                n + k, b.seed, mach, altitude_ft, soak_s, branch_s, gust_sigma_m_s, b.command_delta_altitude_ft, True
            )
        )
    return out
