"""The three studies end to end: specs, the runs (on a Dask client or serially), the results
file, the plots and the HTML page. Each returns its DataFrame (and the branch study its timing)."""

from __future__ import annotations

import pathlib
from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING

import numpy as np
import pandas as pd

from . import branch, envelope, montecarlo, report
from .engine import run_tasks
from .fmu import FmuRef
from .rows import Row, failed_row

if TYPE_CHECKING:
    from _typeshed import DataclassInstance
    from distributed import Client

#: Called with the number of runs done after each one (engine.run_tasks).
OnResult = Callable[[int], object] | None


class _Bound:
    """fn(ref, spec, **kw) as a picklable callable of spec (what client.map ships)."""

    def __init__(self, fn: Callable[..., Row], ref: FmuRef) -> None:
        self.fn, self.ref = fn, ref

    def __call__(self, spec: DataclassInstance, **kw: object) -> Row:
        return self.fn(self.ref, spec, **kw)


def _lost(spec: DataclassInstance, reason: str) -> Row:
    return failed_row(spec, reason)


def run_envelope(
    ref: FmuRef,
    client: Client | None,
    machs: Sequence[float],
    altitudes_ft: Sequence[float],
    on_result: OnResult = None,
) -> list[Row]:
    specs = envelope.grid(machs, altitudes_ft)
    return run_tasks(_Bound(envelope.run, ref), specs, client, "envelope", on_result, _lost)


def run_montecarlo(
    ref: FmuRef, client: Client | None, seed: int, n: int, on_result: OnResult = None, **kw: float
) -> list[Row]:
    specs = montecarlo.specs(seed, n, **kw)
    return run_tasks(_Bound(montecarlo.run, ref), specs, client, "montecarlo", on_result, _lost)


def run_branch(
    ref: FmuRef, client: Client | None, seed: int, n: int, reruns: int, on_result: OnResult = None, **kw: float
) -> tuple[list[Row], float, bytes, float]:
    """(rows, base_wall_s, state_bytes, state_time). The saved point is flown on a worker (or
    here without a client), its state sent once to every worker."""
    specs = branch.specs(seed, n, reruns, **kw)
    if client is None:
        state, base_wall, t_state = branch.run_base(ref, specs[0])
        state_arg = state
    else:
        state, base_wall, t_state = client.submit(branch.run_base, ref, specs[0], pure=False).result()
        state_arg = client.scatter(state, broadcast=True)
    rows = run_tasks(
        _Bound(branch.run, ref),
        specs,
        client,
        "branch",
        on_result,
        _lost,
        kwargs={"state": state_arg, "state_time": t_state},
    )
    return rows, base_wall, state, t_state


def envelope_report(rows: Sequence[Row], out: pathlib.Path, command: str, wall: float) -> pd.DataFrame:
    df = report.save_rows(rows, out, "envelope")
    report.envelope_maps(df, out / "envelope.png")
    ok = df[df.status == "ok"]
    summary = report.html_table(
        {
            "grid points": len(df),
            "trimmed": len(ok),
            "alpha range (deg)": f"{ok.alpha_deg.min():.2f} .. {ok.alpha_deg.max():.2f}" if len(ok) else "",
            "elevator range (deg)": f"{ok.elevator_deg.min():.1f} .. {ok.elevator_deg.max():.1f}" if len(ok) else "",
            "short-period root (1/s)": f"{ok.short_period_root.min():.2f} .. {ok.short_period_root.max():.2f}"
            if len(ok)
            else "",
        }
    ) + (
        "<p>Thermal-choking margin: 1 - (tau - 1)/(tau* - 1) from the combustor outputs "
        "(sweep/choking.py). Short-period root: growth rate fitted to an open-loop pulse "
        "response (sweep/envelope.py).</p>"
    )
    report.page(
        out,
        "envelope",
        "Trim envelope",
        command,
        wall,
        summary,
        ["envelope.png"],
        df,
        [
            "mach",
            "altitude_ft",
            "alpha_deg",
            "elevator_deg",
            "equivalence_ratio",
            "choking_margin",
            "short_period_root",
            "trim_residual",
            "sp_note",
        ],
    )
    return df


def montecarlo_report(rows: Sequence[Row], out: pathlib.Path, command: str, wall: float) -> pd.DataFrame:
    df = report.save_rows(rows, out, "montecarlo")
    m = df.iloc[0]
    report.montecarlo_figure(
        df,
        out / "montecarlo.png",
        f"{len(df)} closed-loop runs, Mach {m.mach:g}, {m.altitude_ft:g} ft, "
        f"{m.duration_s:g} s, Dryden sigma_w {m.gust_sigma_m_s:g} m/s",
    )
    ok = df.status == "ok"

    def pct(col: str, q: float) -> float:
        return float(np.nanpercentile(df[col], q)) if col in df else np.nan

    summary = report.html_table(
        {
            "runs": len(df),
            "left envelope or failed (%)": 100.0 * (~ok).mean(),
            "altitude excursion ft (median / 95 %)": f"{pct('max_abs_dh_ft', 50):.1f} / {pct('max_abs_dh_ft', 95):.1f}",
            "Mach excursion (median / 95 %)": f"{pct('max_abs_dmach', 50):.4f} / {pct('max_abs_dmach', 95):.4f}",
            "peak surface T K (median / max)": f"{pct('peak_surface_temperature_k', 50):.0f} / {pct('peak_surface_temperature_k', 100):.0f}",
            "omega_1 drop % (median)": f"{pct('omega1_drop_pct', 50):.3f}",
            "elevator reached its limit (runs)": int(df.elevator_saturated.fillna(False).astype(bool).sum())
            if "elevator_saturated" in df
            else 0,
        }
    )
    report.page(
        out,
        "montecarlo",
        "Monte Carlo",
        command,
        wall,
        summary,
        ["montecarlo.png"],
        df,
        [
            "seed",
            "mass_scale",
            "cg_shift_ft",
            "k_insulation",
            "k_outer_skin",
            "elevator_effectiveness",
            "max_abs_dh_ft",
            "max_abs_dmach",
            "peak_surface_temperature_k",
            "omega1_drop_pct",
            "t_end_s",
        ],
    )
    return df


def branch_summary(df: pd.DataFrame, base_wall: float) -> dict[str, float | str]:
    br = df[~df.from_zero]
    z = df[df.from_zero]
    identical = []
    compare = [c for c in df.columns if not c.startswith("wall_") and c not in ("run_id", "from_zero")]
    for _, r in z.iterrows():
        b = br[br.seed == r.seed].iloc[0]
        identical.append(all((pd.isna(r[c]) and pd.isna(b[c])) or r[c] == b[c] for c in compare))
    speedup = float(z.wall_s.median() / br.wall_s.median()) if len(z) else np.nan
    return {
        "soak wall (s)": base_wall,
        "branches": len(br),
        "branch wall median (s)": float(br.wall_s.median()),
        "of which deserialize (s)": float(br.wall_start_s.median()),
        "re-run from t=0 wall median (s)": float(z.wall_s.median()) if len(z) else np.nan,
        "speed-up per run": speedup,
        "re-runs identical to their branch": f"{sum(identical)}/{len(identical)}",
    }


def branch_report(
    rows: Sequence[Row], base_wall: float, out: pathlib.Path, command: str, wall: float
) -> tuple[pd.DataFrame, dict[str, float | str]]:
    df = report.save_rows(rows, out, "branch")
    info = branch_summary(df, base_wall)
    report.branch_figure(df, base_wall, out / "branch.png")
    report.page(
        out,
        "branch",
        "Branches from a saved state",
        command,
        wall,
        report.html_table(info),
        ["branch.png"],
        df,
        [
            "seed",
            "from_zero",
            "command_delta_altitude_ft",
            "soak_s",
            "branch_s",
            "max_abs_dh_ft",
            "final_dh_ft",
            "peak_surface_temperature_k",
            "wall_s",
            "wall_start_s",
        ],
    )
    return df, info
