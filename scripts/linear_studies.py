#!/usr/bin/env python3
"""The published linear stability studies (Doman 2007; Rigid-elastic coupling study) as PNG figures gathered in one HTML page.

    .venv/bin/python scripts/linear_studies.py [--out docs/linear] [--quick]

Every linear model comes from the Rust tool linear_model (through scripts/linear_model.py) at
Mach 8, 85 000 ft, level flight, autopilot off. Studies:

  * pole-zero map at the default trim, Bode of elevator to gamma and to n_z;
  * poles as the section stiffness EI scales 0.25x..4x (Rigid-elastic coupling study), with the rigid limit (the
    rigid-body block of A at EI x 1e4, where the static deflection has vanished);
  * poles with quasi-steady aerodynamics, linear and third-order piston theory (Doman 2007);
  * omega_1..3 and the poles against fuel fraction, and against soak time (the two-hour
    cruise, rigid body held, mass constant; --quick: two minutes);
  * the non-minimum-phase zero of elevator to n_z against the accelerometer station, and of
    elevator to gamma with the canard ganged to the elevator (canard = k * elevator).

The run is deterministic (no random input; the figures depend on the model only).
"""

import argparse
import html
import sys
import time
from collections.abc import Sequence
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import numpy.typing as npt
from matplotlib.figure import Figure

import linear_model as lm
from linear_model import Record

Complex = npt.NDArray[np.complex128]

FT = 0.3048
MODE_COLOURS = {
    "short period": "C3",
    "phugoid": "C2",
    "altitude": "C1",
    "bending 1": "C0",
    "bending 2": "C4",
    "bending 3": "C5",
    "actuator": "C8",
}
STIFFNESS_SCALES = [0.25, 0.35, 0.45, 0.5, 0.6, 0.7, 0.85, 1.0, 1.4, 2.0, 2.8, 4.0]
RIGID_LIMIT_SCALE = 1e4
FUEL_FRACTIONS = [0.1, 0.25, 0.4, 0.55, 0.7, 0.85, 1.0]
SOAK_TIMES = [0, 900, 1800, 2700, 3600, 4500, 5400, 6300, 7200]
SOAK_TIMES_QUICK = [0, 60, 120]
# Zeros beyond this magnitude (1/s) are off the canard figure.
CANARD_ZERO_RANGE = 30.0
STATIONS_FT = list(range(0, 101, 5))
CANARD_GAINS = np.round(np.linspace(-8.0, 1.0, 46), 3)


def poles(rec: Record, key: str = "poles") -> tuple[Complex, list[str]]:
    """The poles under `key` of `rec` and their modes' names."""
    return np.array([p["re"] + 1j * p["im"] for p in rec[key]]), [p["mode"] for p in rec[key]]


def zeros(rec: Record, key: str) -> Complex:
    return np.array([z["re"] + 1j * z["im"] for z in rec["zeros"][key]])


def nz_key(rec: Record) -> str:
    return next(k for k in rec["zeros"] if "n_z" in k)


def save(fig: Figure, out: Path, name: str) -> str:
    """Writes `fig` as out/name and closes it; returns `name`."""
    fig.tight_layout()
    fig.savefig(out / name, dpi=110, metadata={"Software": None})
    plt.close(fig)
    return name


def pole_zero_map(base: Record, out: Path) -> str:
    p, names = poles(base)
    zsets = [("elevator->gamma", "o", "C0"), ("elevator->h", "s", "C2"), (nz_key(base), "D", "C3")]
    fig, axes = plt.subplots(1, 4, figsize=(20, 5))
    views = [
        ((-16, 8), (-85, 85), "all modes"),
        ((-6, 6), (-1, 1), "short period and real zeros"),
        ((-0.006, 0.006), (-0.04, 0.04), "phugoid and altitude"),
        ((-16, 1), (0, 25), "first bending mode and the actuators"),
    ]
    for ax, (xl, yl, title) in zip(axes, views):
        for mode in MODE_COLOURS:
            sel = [k for k, n in enumerate(names) if n == mode]
            ax.plot(p[sel].real, p[sel].imag, "x", ms=9, mew=2, color=MODE_COLOURS[mode], label=f"pole: {mode}")
        for key, marker, colour in zsets:
            z = zeros(base, key)
            ax.plot(z.real, z.imag, marker, mfc="none", ms=8, color=colour, label=f"zero: {key}")
        ax.axvline(0, color="k", lw=0.5)
        ax.axhline(0, color="k", lw=0.5)
        ax.set(xlim=xl, ylim=yl, title=title, xlabel="real (1/s)", ylabel="imaginary (rad/s)")
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7, loc="upper left")
    fig.suptitle("Pole-zero map, Mach 8, 85 000 ft, open loop (x poles, o zeros)")
    return save(fig, out, "pole_zero_map.png")


def proximity(rec: Record) -> str:
    """The surface actuators' natural frequency beside the first bending mode's (rad/s), the
    interaction between the structure and the control loop Doman (2007) warns of."""
    p, names = poles(rec)
    act = [z for z, n in zip(p, names) if n == "actuator" and z.imag > 0]
    bend = [z for z, n in zip(p, names) if n == "bending 1" and z.imag > 0]
    if not act or not bend:
        return "<p>(the linear model has no actuator states: actuator_dynamics = false)</p>"
    a, b = act[0], bend[0]
    return (
        f"<p>The surface actuators' poles {fmt_c(a)} (natural frequency {abs(a):.2f} rad/s, damping ratio "
        f"{-a.real / abs(a):.3f}) lie {abs(a) - abs(b):.2f} rad/s above the first bending mode's "
        f"{fmt_c(b)} ({abs(b):.2f} rad/s, damping ratio {-b.real / abs(b):.3f}): an actuator bandwidth of "
        "20 rad/s, Doman's (2007) figure, leaves the low-frequency flexible mode below the actuator "
        "bandwidth, where the structure and the control loop interact (the right-hand panel of the "
        "pole-zero map).</p>"
    )


def frequency_response(rec: Record, inp: str, outp: str, w: npt.NDArray[np.float64]) -> Complex:
    """The frequency response from input `inp` to output `outp` at the frequencies `w` (rad/s)."""
    a, b, c, d = lm.subsystem(rec, [inp], [outp])
    n = a.shape[0]
    return np.array([(c @ np.linalg.solve(1j * wk * np.eye(n) - a, b) + d)[0, 0] for wk in w])


def bode(base: Record, out: Path) -> str:
    w = np.logspace(-3, 2.5, 1200)
    nz = next(y for y in base["outputs"] if y.startswith("n_z"))
    fig, axes = plt.subplots(2, 2, figsize=(12, 7), sharex=True)
    for col, (outp, unit) in enumerate([("gamma", "rad/rad"), (nz, "g/rad")]):
        g = frequency_response(base, "elevator", outp, w)
        axes[0, col].semilogx(w, 20 * np.log10(np.abs(g)))
        axes[1, col].semilogx(w, np.degrees(np.unwrap(np.angle(g))))
        axes[0, col].set(title=f"elevator -> {outp}", ylabel=f"magnitude (dB of {unit})")
        axes[1, col].set(xlabel="frequency (rad/s)", ylabel="phase (deg)")
        for ax in axes[:, col]:
            ax.grid(alpha=0.3, which="both")
    fig.suptitle("Bode plots, open loop (unstable plant: the phase follows the unstable pole)")
    return save(fig, out, "bode.png")


def stiffness(out: Path) -> tuple[str, dict[float, Record], Record, dict[float, str]]:
    """The stiffness figure, the linear model at each scale, the rigid limit's and the scales refused."""
    recs: dict[float, Record] = {}
    failed: dict[float, str] = {}
    for k in STIFFNESS_SCALES:
        try:
            recs[k] = lm.run(["--stiffness-scale", str(k)])[0]
        except lm.ToolError as e:
            failed[k] = str(e)
    rigid = lm.run(["--stiffness-scale", str(RIGID_LIMIT_SCALE)])[0]
    fig, axes = plt.subplots(1, 3, figsize=(16, 5))
    cmap = plt.get_cmap("viridis")
    for i, (k, rec) in enumerate(recs.items()):
        p, _ = poles(rec)
        col = cmap(i / max(len(recs) - 1, 1))
        axes[0].plot(p.real, p.imag, "x", color=col, label=f"EI x {k:g}")
    rp, _ = poles(rigid, "rigid_block_poles")
    axes[0].plot(rp.real, rp.imag, "k+", ms=12, label="rigid limit")
    axes[0].set(
        xlim=(-4, 3), ylim=(-1, 160), xlabel="real (1/s)", ylabel="imaginary (rad/s)", title="poles (upper half plane)"
    )
    axes[0].legend(fontsize=7)
    ks = np.array(list(recs))
    for rec_key, style in (("short period", "o-"),):
        sp = np.array([sorted(p["re"] for p in rec["poles"] if p["mode"] == rec_key) for rec in recs.values()])
        axes[1].semilogx(ks, sp[:, 0], style, color="C3", label="short period, stable root")
        axes[1].semilogx(ks, sp[:, 1], style, color="C1", label="short period, unstable root")
    rsp = sorted(p["re"] for p in rigid["rigid_block_poles"] if p["mode"] == "short period")
    for r in rsp:
        axes[1].axhline(r, color="k", ls="--", lw=1)
    axes[1].set(xlabel="stiffness scale", ylabel="real part (1/s)", title="short period (dashed: rigid limit)")
    axes[1].legend(fontsize=8)
    om = np.array([rec["omega_rad_s"] for rec in recs.values()])
    for i in range(om.shape[1]):
        axes[2].loglog(ks, om[:, i], "o-", label=f"omega_{i + 1}")
    axes[2].loglog(ks, om[list(ks).index(1.0), 0] * np.sqrt(ks), "k:", label="omega_1 x sqrt(scale)")
    axes[2].set(xlabel="stiffness scale", ylabel="rad/s", title="in-vacuo bending frequencies")
    axes[2].legend(fontsize=8)
    fig.suptitle(
        "Structural stiffness 0.25x to 4x (as in the rigid-elastic coupling study): EI of structure.section scaled"
    )
    return save(fig, out, "stiffness.png"), recs, rigid, failed


def piston(out: Path) -> tuple[str, dict[int, Record], dict[int, str]]:
    """The piston-theory figure, the linear model of each order and the orders' names."""
    labels = {0: "quasi-steady", 1: "linear piston theory", 3: "third-order piston theory"}
    recs = {o: lm.run(["--piston", str(o)])[0] for o in labels}
    fig, axes = plt.subplots(1, 2, figsize=(12, 5))
    for (o, rec), m in zip(recs.items(), "xo+"):
        p, _ = poles(rec)
        z = zeros(rec, "elevator->gamma")
        for ax in axes:
            ax.plot(p.real, p.imag, m, ms=9, mfc="none", label=f"poles, {labels[o]}")
        axes[1].plot(z.real, z.imag, m, ms=6, color="gray", label=f"zeros e->gamma, {labels[o]}")
    axes[0].set(xlim=(-3, 0.5), ylim=(-1, 80), title="all poles (upper half)")
    axes[1].set(xlim=(-5, 5), ylim=(-0.5, 0.5), title="short period and elevator->gamma zeros")
    for ax in axes:
        ax.set(xlabel="real (1/s)", ylabel="imaginary (rad/s)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.suptitle("Unsteady aerodynamics (Doman 2007): quasi-steady vs piston theory")
    return save(fig, out, "piston_theory.png"), recs, labels


def evolution(
    out: Path, recs: Sequence[Record], xs: Sequence[float] | npt.NDArray[np.float64], xlabel: str, name: str, title: str
) -> str:
    """The figure of frequencies and poles of `recs` against `xs`."""
    fig, axes = plt.subplots(1, 3, figsize=(16, 4.5))
    om = np.array([r["omega_rad_s"] for r in recs])
    for i in range(om.shape[1]):
        axes[0].plot(xs, om[:, i] / om[0, i], "o-", label=f"omega_{i + 1} / {om[0, i]:.2f} rad/s")
    axes[0].set(xlabel=xlabel, ylabel="omega / first value", title="in-vacuo bending frequencies")
    axes[0].legend(fontsize=8)
    sp = np.array([sorted(p["re"] for p in r["poles"] if p["mode"] == "short period") for r in recs])
    axes[1].plot(xs, sp[:, 0], "o-", color="C3", label="stable root")
    axes[1].plot(xs, sp[:, 1], "o-", color="C1", label="unstable root")
    axes[1].set(xlabel=xlabel, ylabel="1/s", title="short period")
    axes[1].legend(fontsize=8)
    for i in range(om.shape[1]):
        b = [max(p["im"] for p in r["poles"] if p["mode"] == f"bending {i + 1}") for r in recs]
        axes[2].plot(xs, np.array(b) / b[0], "o-", label=f"bending {i + 1} pole |Im| / {b[0]:.2f}")
    axes[2].set(xlabel=xlabel, ylabel="relative", title="aeroelastic pole frequencies")
    axes[2].legend(fontsize=8)
    fig.suptitle(title)
    return save(fig, out, name)


def station_zero(out: Path) -> tuple[str, list[tuple[int, complex]]]:
    """The figure of the n_z zeros by station, and each station's lowest right-half-plane zero."""
    rec = lm.run(["--stations-ft", ",".join(str(s) for s in STATIONS_FT)])[0]
    fig, ax = plt.subplots(figsize=(8, 5))
    lowest: list[complex] = []
    for s_ft, y in zip(STATIONS_FT, [y for y in rec["outputs"] if y.startswith("n_z")]):
        z = lm.transmission_zeros(*lm.subsystem(rec, ["elevator"], [y]))
        real = z[np.abs(z.imag) < 1e-9].real
        ax.plot([s_ft] * len(real), real, "k.", ms=4)
        rhp = z[(z.real > 0) & (np.abs(z) > 0.1)]
        lowest.append(rhp[np.argmin(np.abs(rhp))] if len(rhp) else np.nan)
    lowest_z = np.array(lowest)
    ax.plot(STATIONS_FT, lowest_z.real, "o-", color="C3", label="lowest-frequency RHP zero: real part")
    ax.plot(STATIONS_FT, np.abs(lowest_z.imag), "s--", color="C0", mfc="none", label="... |imaginary part|")
    cg = 55.0
    ax.axvline(cg, color="gray", ls=":", label="cg (55 ft)")
    ax.set(
        ylim=(-12, 12),
        xlabel="accelerometer station (ft aft of the nose)",
        ylabel="1/s",
        title="elevator -> n_z zeros against the accelerometer station\n(dots: every real zero)",
    )
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    return save(fig, out, "nz_zero_vs_station.png"), list(zip(STATIONS_FT, lowest_z))


def canard(out: Path) -> tuple[str, list[tuple[float, complex | None]]]:
    """The canard figure, and per gain the right-half-plane zero nearest the origin (None: none)."""
    rec = lm.run(["--canard"])[0]
    fig, ax = plt.subplots(figsize=(8, 5))
    rows: list[tuple[float, complex | None]] = []
    for k in CANARD_GAINS:
        z = lm.transmission_zeros(*lm.subsystem(rec, ["elevator"], ["gamma"], gang={"canard": k}))
        z = z[np.abs(z) > 1e-3]
        near = z[np.abs(z) < CANARD_ZERO_RANGE]
        ax.plot([k] * len(near), near.real, "k.", ms=4)
        cx = near[np.abs(near.imag) > 1e-9]
        ax.plot([k] * len(cx), np.abs(cx.imag), "c.", ms=4)
        rhp = near[near.real > 0]
        rows.append((k, rhp[np.argmin(np.abs(rhp))] if len(rhp) else None))
    ks = [k for k, _ in rows]
    ax.plot(
        ks,
        [z.real if z is not None else np.nan for _, z in rows],
        "o-",
        color="C3",
        ms=4,
        label="RHP zero nearest the origin (real part)",
    )
    ax.axhline(0, color="k", lw=0.5)
    ax.set(
        ylim=(-CANARD_ZERO_RANGE, CANARD_ZERO_RANGE),
        xlabel="canard gain k (canard = k x elevator)",
        ylabel="1/s",
        title=f"elevator -> gamma zeros with the canard ganged to the elevator\n"
        f"(black: real parts of zeros below {CANARD_ZERO_RANGE:g} /s; cyan: |Im| of complex ones)",
    )
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    return save(fig, out, "canard_gang.png"), rows


def fmt_c(z: complex) -> str:
    return f"{z.real:+.4g}" if abs(z.imag) < 1e-12 else f"{z.real:+.4g} &plusmn; {abs(z.imag):.4g}j"


def table_poles(rec: Record) -> str:
    p, names = poles(rec)
    rows = [(n, z, -z.real / abs(z) if abs(z) else float("nan")) for z, n in zip(p, names) if z.imag >= 0]
    return "".join(f"<tr><td>{html.escape(n)}</td><td>{fmt_c(z)}</td><td>{zeta:.4f}</td></tr>" for n, z, zeta in rows)


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="docs/linear")
    ap.add_argument("--quick", action="store_true", help="short soak (CI)")
    args = ap.parse_args(argv)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    t0 = time.monotonic()
    base = lm.run([])[0]
    lm.write(base, out / "default_trim")
    (out / "default_trim.mat").unlink()  # the .mat header holds its creation time: not committed
    figs = [
        ("Pole-zero map at the default trim", pole_zero_map(base, out)),
        ("Bode: elevator to flight-path angle and to n_z", bode(base, out)),
    ]
    f, srecs, rigid, sfailed = stiffness(out)
    figs.append(("Stiffness study (Rigid-elastic coupling study)", f))
    f, precs, plabels = piston(out)
    figs.append(("Quasi-steady against piston theory (Doman 2007)", f))
    frecs = [lm.run(["--fuel", str(x)])[0] for x in FUEL_FRACTIONS]
    figs.append(
        (
            "Against fuel fraction",
            evolution(
                out,
                frecs,
                FUEL_FRACTIONS,
                "fuel fraction",
                "fuel.png",
                "Fuel burn: frequencies and poles (fuel fraction 0.1 to 1)",
            ),
        )
    )
    soak = SOAK_TIMES_QUICK if args.quick else SOAK_TIMES
    krecs = lm.run(["--soak", ",".join(str(s) for s in soak), "--constant-mass"])
    figs.append(
        (
            "Against soak time (the two-hour cruise of Doman 2007)",
            evolution(
                out,
                krecs,
                np.array(soak) / 60.0,
                "soak time (min)",
                "soak.png",
                f"Thermal soak at Mach 8, 85 000 ft (rigid body held, mass constant), {soak[-1]} s",
            ),
        )
    )
    f, st_rows = station_zero(out)
    figs.append(("Non-minimum-phase zero against the accelerometer station", f))
    f, can_rows = canard(out)
    figs.append(("Canard ganged to the elevator (the mitigation Doman 2007 proposes)", f))
    elapsed = time.monotonic() - t0
    zrows = "".join(
        f"<tr><td>{html.escape(k)}</td><td>{', '.join(fmt_c(z) for z in zeros(base, k))}</td></tr>"
        for k in base["zeros"]
    )
    prow = "".join(
        f"<tr><th>{html.escape(plabels[o])}</th>"
        f"<td>{', '.join(fmt_c(z) for z, n in zip(*poles(r)) if n == 'short period')}</td>"
        f"<td>{', '.join(fmt_c(z) for z in zeros(r, 'elevator->gamma') if abs(z.imag) < 1e-9 and abs(z) > 0.1)}</td></tr>"
        for o, r in precs.items()
    )
    srow = "".join(
        f"<tr><td>{k:g}</td><td>{', '.join(f'{w:.2f}' for w in r['omega_rad_s'])}</td>"
        f"<td>{', '.join(fmt_c(z) for z, n in zip(*poles(r)) if n == 'short period')}</td></tr>"
        for k, r in srecs.items()
    )
    sfail = "".join(f"<tr><td>{k:g}</td><td colspan=2>{html.escape(m)}</td></tr>" for k, m in sfailed.items())
    rsp = ", ".join(fmt_c(z) for z, n in zip(*poles(rigid, "rigid_block_poles")) if n == "short period")
    c = base["condition"]
    t = base["trim"]
    page = (
        f"""<!DOCTYPE html>
<html><head><meta charset="utf-8"><title>Linear models and stability studies</title>
<style>body{{font-family:sans-serif;max-width:1100px;margin:auto}} img{{max-width:100%}}
table{{border-collapse:collapse}} td,th{{border:1px solid #ccc;padding:2px 6px;font-size:90%}}</style></head><body>
<h1>Linear models and the published stability studies</h1>
<p>Regenerate: <code>.venv/bin/python scripts/linear_studies.py</code> (deterministic: the same model gives
the same files; <code>--quick</code> shortens the soak to {SOAK_TIMES_QUICK[-1]} s). Linear models from
<code>linear_model</code> (src/bin/linear_model.rs): open loop (autopilot off), central differences about the
trim, slow submodels frozen. Units SI, n_z in g. The default linear model is
<a href="default_trim.json">default_trim.json</a> (A, B, C, D with names, poles, zeros); the .mat file:
<code>scripts/linear_model.py --name trim</code>.</p>
<h2>Default trim</h2>
<p>Mach {c["mach"]:g}, {c["altitude_m"]:.0f} m, gamma {c["flight_path_angle_rad"]:g} rad, fuel fraction
{c["fuel_fraction"]:g}, piston theory order {c["piston_theory_order"]}: alpha {np.degrees(t["alpha_rad"]):.4f} deg,
elevator {np.degrees(t["elevator_rad"]):.4f} deg, equivalence ratio {t["equivalence_ratio"]:.5f};
omega = {", ".join(f"{w:.3f}" for w in base["omega_rad_s"])} rad/s.</p>
<table><tr><th>mode</th><th>pole (1/s)</th><th>damping ratio</th></tr>{table_poles(base)}</table>
{proximity(base)}
<h3>Transmission zeros (1/s)</h3><table>{zrows}</table>
<h3>Short period and the elevator-to-gamma real zeros, by unsteady model</h3>
<table><tr><th></th><th>short period</th><th>real zeros e-&gt;gamma</th></tr>{prow}</table>
<p>Doman 2007 (piston-theory slides): short period -1.508 / +1.444 quasi-steady, -2.458 / +2.314 with piston theory;
phugoid -5e-5 &plusmn; 0.0335j; height mode -4.8e-4. Published control-oriented model: elevator-to-gamma zeros
&plusmn;3.49.</p>
<h3>Stiffness study</h3><table><tr><th>EI scale</th><th>omega (rad/s)</th><th>short period</th></tr>{srow}
<tr><td>rigid limit</td><td>-</td><td>{rsp}</td></tr>{sfail}</table>
"""
        + "".join(
            f'<h2>{html.escape(title)}</h2>\n<img src="{name}" alt="{html.escape(title)}">\n' for title, name in figs
        )
        + "</body></html>\n"
    )
    (out / "index.html").write_text(page)
    print(f"{out / 'index.html'}: {len(figs)} figures in {elapsed:.1f} s")


if __name__ == "__main__":
    main(sys.argv[1:])
