"""A closed-loop flight of one FMU instance through the FMU's own turbulence and an altitude
command, reduced to the statistics the Monte Carlo and branch studies report."""

import re

import numpy as np
import numpy.typing as npt

from .fmu import Instance, RunFailed

FT = 0.3048
N_STATIONS = 10
TRACE = [
    "altitude",
    "mach",
    "alpha",
    "elevator",
    "equivalence_ratio",
    "omega_1",
    "load_factor",
    "pitch_rate",
    "velocity",
]
SURFACE = [f"surface_temperature_{i}" for i in range(1, N_STATIONS + 1)]
STRUCTURE = [f"structure_temperature_{i}" for i in range(1, N_STATIONS + 1)]


def fly(
    inst: Instance, duration_s: float, dt: float, command_delta_altitude_m: float = 0.0, record: bool = False
) -> tuple[dict[str, float], str, npt.NDArray[np.float64] | None]:
    """Steps `inst` for `duration_s` from inst.time through the FMU's own turbulence (when it is
    on; the gust input gust_vertical_velocity is left at 0), the altitude set-point moved by
    `command_delta_altitude_m`. The gust rms reported is that of the FMU's
    turbulence_vertical_velocity the vehicle met.

    Returns (results, reason, trace): the statistics (over the part flown), the FMU's reason if a
    step failed (the vehicle left the envelope) else "", and with `record` the outputs of every
    step (array: time, TRACE, SURFACE) for bit-for-bit comparisons.
    """
    names = TRACE + SURFACE + STRUCTURE + ["turbulence_vertical_velocity"]
    vrs = [inst.vr[n] for n in names]
    vr_in = [inst.vr["gust_vertical_velocity"], inst.vr["command_delta_altitude"]]
    n = int(round(duration_s / dt))
    y0 = dict(zip(names, inst.get_reals(vrs)))
    rows = []
    reason = ""
    inst.slave.setReal(vr_in, [0.0, command_delta_altitude_m])
    for _ in range(n):
        try:
            inst.step(dt)
        except RunFailed as e:
            reason = e.reason
            break
        rows.append([inst.time] + inst.get_reals(vrs))
    a = np.array(rows) if rows else np.empty((0, len(names) + 1))
    col = {name: a[:, i + 1] for i, name in enumerate(names)}
    results = {"t_end_s": float(a[-1, 0]) if len(a) else float(inst.time)}
    if len(a):
        surf = np.column_stack([col[s] for s in SURFACE])
        results.update(
            max_abs_dh_ft=float(np.max(np.abs(col["altitude"] - y0["altitude"])) / FT),
            final_dh_ft=float((col["altitude"][-1] - y0["altitude"]) / FT),
            max_abs_dmach=float(np.max(np.abs(col["mach"] - y0["mach"]))),
            max_abs_dalpha_deg=float(np.degrees(np.max(np.abs(col["alpha"] - y0["alpha"])))),
            max_abs_elevator_deg=float(np.degrees(np.max(np.abs(col["elevator"])))),
            max_equivalence_ratio=float(np.max(col["equivalence_ratio"])),
            max_abs_dnz=float(np.max(np.abs(col["load_factor"] - y0["load_factor"]))),
            peak_surface_temperature_k=float(np.max(surf)),
            peak_surface_station=int(np.argmax(np.max(surf, axis=0)) + 1),
            peak_structure_temperature_k=float(max(np.max(col[s]) for s in STRUCTURE)),
            omega1_start=float(y0["omega_1"]),
            omega1_drop_pct=float(100.0 * (y0["omega_1"] - col["omega_1"][-1]) / y0["omega_1"]),
            gust_rms_m_s=float(np.sqrt(np.mean(col["turbulence_vertical_velocity"] ** 2))),
        )
    trace = a[:, : 1 + len(TRACE) + len(SURFACE)] if record else None
    return results, reason, trace


_PREFIXES = [r"^fmi2DoStep stopped at t = [^:]*: ", r"^initialization failed: "]


def reason_class(reason: str) -> str:
    """A short class of a failure reason (for counting): its first and last clauses, without the
    time and the numbers."""
    r = reason
    for p in _PREFIXES:
        r = re.sub(p, "", r)
    r = r.split(";")[0]
    parts = [p.strip() for p in r.split(":") if p.strip()]
    short = parts[0] if len(parts) == 1 else f"{parts[0]}: {parts[-1]}"
    return re.sub(r"[-+]?\d[\d.e+-]*", "#", short)
