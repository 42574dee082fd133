"""Results files, PNG plots and the one HTML page of a study (templates/study.html, Jinja2)."""

import pathlib
from collections.abc import Mapping, Sequence

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
from jinja2 import Environment, FileSystemLoader, select_autoescape  # noqa: E402

from .flight import reason_class  # noqa: E402
from .rows import Row  # noqa: E402

TEMPLATES = Environment(
    loader=FileSystemLoader(pathlib.Path(__file__).parent / "templates"), autoescape=select_autoescape(["html"])
)


def save_rows(rows: Sequence[Row], out_dir: pathlib.Path, name: str) -> pd.DataFrame:
    """Rows as a DataFrame sorted by run_id, written to out_dir/name.parquet."""
    df = pd.DataFrame.from_records(rows).sort_values("run_id").reset_index(drop=True)
    out_dir.mkdir(parents=True, exist_ok=True)
    df.to_parquet(out_dir / f"{name}.parquet", index=False)
    return df


def failure_table(df: pd.DataFrame) -> pd.DataFrame:
    failed = df[df.status != "ok"]
    if failed.empty:
        return pd.DataFrame({"reason": [], "runs": []})
    classes = failed.reason.map(reason_class)
    return classes.value_counts().rename_axis("reason").reset_index(name="runs")


def _without_empty_columns(df: pd.DataFrame) -> tuple[pd.DataFrame, list[str]]:
    """df without the columns that hold no value in any row; and their names."""
    empty = [c for c in df.columns if df[c].isna().all()]
    return df.drop(columns=empty), empty


def page(
    out_dir: pathlib.Path,
    name: str,
    title: str,
    command: str,
    wall_s: float,
    summary_html: str,
    images: Sequence[str],
    df: pd.DataFrame,
    columns: Sequence[str],
) -> None:
    """Writes out_dir/name.html: the command, the run time, a summary, the figures, the failures
    and the table of runs (`columns` of df, less those without any value)."""
    failed_rows = df[df.status != "ok"]
    runs, dropped = _without_empty_columns(df[["run_id", *columns, "status"]])
    failed_cols = [c for c in ["run_id", *columns[:4], "reason"] if c in failed_rows]
    failed_table, _ = _without_empty_columns(failed_rows[failed_cols])
    text = TEMPLATES.get_template("study.html").render(
        title=title,
        command=command,
        wall_s=wall_s,
        name=name,
        runs=len(df),
        ok=int((df.status == "ok").sum()),
        failed=len(failed_rows),
        summary_html=summary_html,
        images=images,
        failures_html=failure_table(df).to_html(index=False),
        failed_runs_html=failed_table.to_html(index=False),
        dropped=dropped,
        runs_html=runs.to_html(index=False, float_format=lambda x: f"{x:.5g}"),
    )
    (out_dir / f"{name}.html").write_text(text)


def envelope_maps(df: pd.DataFrame, path: pathlib.Path) -> None:
    """Maps over the Mach x altitude grid; failed trims marked with the class of their reason."""
    machs = np.sort(df.mach.unique())
    alts = np.sort(df.altitude_ft.unique())
    panels = [
        ("alpha_deg", "trim alpha (deg)", "coolwarm"),
        ("elevator_deg", "trim elevator (deg)", "viridis"),
        ("equivalence_ratio", "trim equivalence ratio", "viridis"),
        ("choking_margin", "thermal-choking margin (heat fraction left)", "magma"),
        ("short_period_root", "unstable short-period root (1/s)", "plasma"),
    ]
    fig, axes = plt.subplots(2, 3, figsize=(16, 9), constrained_layout=True)
    ok = df.status == "ok"
    for ax, (col, label, cmap) in zip(axes.flat, panels):
        z = np.full((len(alts), len(machs)), np.nan)
        for _, r in df[ok].iterrows():
            z[np.searchsorted(alts, r.altitude_ft), np.searchsorted(machs, r.mach)] = r[col]
        m = ax.pcolormesh(machs, alts / 1000, z, shading="nearest", cmap=cmap)
        fig.colorbar(m, ax=ax)
        for _, r in df[~ok].iterrows():
            ax.plot(r.mach, r.altitude_ft / 1000, "kx", ms=6)
        ax.set(title=label, xlabel="Mach", ylabel="altitude (kft)")
    ax = axes.flat[5]
    classes = df[~ok].reason.map(reason_class)
    for k, cls in enumerate(sorted(classes.unique())):
        sel = df[~ok][classes == cls]
        ax.plot(sel.mach, sel.altitude_ft / 1000, "x^sdv<>"[k % 7], ms=8, label=cls[:70])
    ax.plot(df[ok].mach, df[ok].altitude_ft / 1000, ".", color="0.6", label="trimmed")
    ax.set(
        title="where the trim fails (x on the maps)",
        xlabel="Mach",
        ylabel="altitude (kft)",
        xlim=(machs[0] - 0.5, machs[-1] + 0.5),
        ylim=(alts[0] / 1000 - 3, alts[-1] / 1000 + 3),
    )
    handles, labels = ax.get_legend_handles_labels()
    fig.legend(handles, labels, fontsize=8, ncol=2, loc="outside lower center")
    fig.savefig(path, dpi=90)
    plt.close(fig)


def montecarlo_figure(df: pd.DataFrame, path: pathlib.Path, title: str) -> None:
    ok = df.status == "ok"
    fig, axes = plt.subplots(2, 3, figsize=(16, 9), constrained_layout=True)
    for ax, (col, label) in zip(
        axes.flat,
        [
            ("max_abs_dh_ft", "largest altitude excursion (ft)"),
            ("max_abs_dmach", "largest Mach excursion"),
            ("peak_surface_temperature_k", "peak TPS surface temperature (K)"),
            ("omega1_drop_pct", "omega_1 drop over the run (%; < 0: rises as fuel burns)"),
        ],
    ):
        values = df[col].dropna() if col in df else pd.Series(dtype=float)
        if len(values):
            bins = np.histogram_bin_edges(values, bins=25)
            ax.hist(df.loc[ok, col].dropna(), bins=bins, color="C0", label="stayed in the envelope")
            if df.loc[~ok, col].notna().any():
                ax.hist(
                    df.loc[~ok, col].dropna(),
                    bins=bins,
                    color="C3",
                    alpha=0.7,
                    label="left it (up to the step that failed)",
                )
            ax.legend(fontsize=8)
        else:
            ax.text(0.5, 0.5, f"no values of {col}", ha="center", va="center", transform=ax.transAxes)
        ax.set(xlabel=label, ylabel="runs")
    ax = axes.flat[4]
    if "max_abs_dh_ft" in df:
        sc = ax.scatter(df.elevator_effectiveness, df.max_abs_dh_ft, c=df.cg_shift_ft, s=14, cmap="coolwarm")
        fig.colorbar(sc, ax=ax, label="cg shift (ft, aft +)")
        sat = df.get("elevator_saturated", pd.Series(False, index=df.index)).fillna(False).astype(bool)
        if sat.any():
            ax.plot(
                df.elevator_effectiveness[sat],
                df.max_abs_dh_ft[sat],
                "ko",
                mfc="none",
                ms=9,
                label="elevator reached its limit",
            )
        if (~ok).any():
            ax.plot(df.elevator_effectiveness[~ok], df.max_abs_dh_ft[~ok], "rx", ms=9, label="left the envelope")
        if sat.any() or (~ok).any():
            ax.legend(fontsize=8)
    ax.set(xlabel="elevator effectiveness scale", ylabel="largest altitude excursion (ft)", yscale="log")
    ax = axes.flat[5]
    fails = failure_table(df)
    labels = [r[:55] for r in fails.reason]
    counts = list(fails.runs)
    if "elevator_saturated" in df:
        labels.append("stayed in, elevator at its limit")
        counts.append(int((df.elevator_saturated.fillna(False).astype(bool) & ok).sum()))
    if any(counts):
        ax.barh(labels, counts, color=["C3"] * len(fails) + ["0.5"] * (len(labels) - len(fails)))
        ax.set(xlabel="runs")
        ax.tick_params(axis="y", labelsize=7)
    else:
        ax.axis("off")
        ax.text(
            0.5,
            0.5,
            "every run stayed in the envelope,\nthe elevator within its limits",
            ha="center",
            va="center",
            transform=ax.transAxes,
        )
    ax.set_title(f"{100.0 * (~ok).mean():.1f} % of runs left the envelope or failed")
    fig.suptitle(title)
    fig.savefig(path, dpi=90)
    plt.close(fig)


def branch_figure(df: pd.DataFrame, base_wall_s: float, path: pathlib.Path) -> None:
    fig, axes = plt.subplots(1, 2, figsize=(13, 4.5), constrained_layout=True)
    br = df[~df.from_zero]
    z = df[df.from_zero]
    ax = axes[0]
    labels = ["soak (saved point)", "re-run from t = 0\n(median)", "branch from state\n(median)"]
    vals = [base_wall_s, z.wall_s.median() if len(z) else np.nan, br.wall_s.median()]
    ax.bar(labels, vals, color=["0.6", "C3", "C0"])
    ax.set(ylabel="wall time per run (s)", yscale="log")
    ax = axes[1]
    ax.scatter(br.command_delta_altitude_ft, br.final_dh_ft, s=14)
    ax.set(xlabel="altitude command (ft)", ylabel="altitude change at branch end (ft)")
    fig.savefig(path, dpi=90)
    plt.close(fig)


def html_table(d: Mapping[str, object]) -> str:
    return pd.DataFrame([d]).to_html(index=False, float_format=lambda x: f"{x:.4g}")
