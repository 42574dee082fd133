#!/usr/bin/env python3
"""Why our phugoid differs from the published one: the rigid-body linear model of this FMU's
physics set beside the one of the published control-oriented curve fit, entry by entry.

    .venv/bin/python scripts/phugoid.py [--config vehicle_published.json] [--velocity-ft-s 7702.08]
        [--piston 0|1|3] [--json out/phugoid.json]

1. The published curve fit (Parker et al. 2007, as read from public MATLAB copies of that model; English
   units per foot of span) flown over the same spherical earth as this model (mu and R_E of
   Parker et al. 2007) with the US 1976 density gradient at the trim altitude (the 20-32 km layer's
   lapse rate of 1 K/km): its Jacobian by central differences at the published trim.
2. This model's open-loop linearization at the same speed and altitude (`linear_model`, slow
   submodels frozen), rigid block (V, gamma, h, alpha, Q) with the bending modes residualized
   (static condensation: eta_dot = 0, eta from the modal rows), converted to ft.
3. The phugoid of each, and of ours with one entry at a time taken from the fit: the entries that
   move it are the cause. Each entry is printed in both models with its share of the phugoid's
   characteristic-polynomial coefficients.
"""

import argparse
import json
import math
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import numpy.typing as npt

import linear_model
import published_trim as pt

FT = 0.3048  # m per ft (exact)
MU = 1.40765e16  # ft^3/s^2, Parker et al. 2007 (spherical earth)
R_E = 20_925_646.0  # ft, Parker et al. 2007
RHO_0 = 6.7429e-5  # slug/ft^3 at 85 000 ft, the published model's value
H_0 = 85_000.0  # ft

# Published curve fit of the rigid coefficients (Parker et al. 2007).
S, C_BAR, Z_T, MASS, I_YY = 17.0, 17.0, 8.36, 300.0, 5.0e5
CL = (4.6773, 0.76224, -0.018714)  # alpha, de, 0
CD = (5.8224, -0.045315, 0.81993, 2.7699e-4, 0.010131)  # a^2, a, de^2, de, 0
CM = (6.2926, 2.1335, 0.18979, -1.2897)  # a^2, a, 0, de
BETA = (-3.7693e5, -3.7225e4, 2.6814e4, -1.7277e4, 3.5542e4, -2.4216e3, 6.3785e3, -1.0090e2)
TRIM = dict(
    V=pt.VELOCITY_FT_S, alpha=math.radians(pt.ALPHA_DEG), de=math.radians(pt.ELEVATOR_DEG), phi=pt.EQUIVALENCE_RATIO
)
STATES = ["V", "gamma", "h", "alpha", "Q"]
Array = npt.NDArray[np.float64]


def us76_dlnrho_dh_per_ft(h_ft: float) -> float:
    """d(ln rho)/dh of the US 1976 atmosphere in its 20-32 km layer (lapse +1 K/km from 216.65 K
    at 20 km geopotential): -(1 + g0 M / (R* L)) L / T, per ft."""
    r0 = 6_356_766.0  # m, US76 effective earth radius for geopotential height
    z = h_ft * FT
    hg = r0 * z / (r0 + z)
    lapse = 0.001
    t = 216.65 + lapse * (hg - 20_000.0)
    g0_over_r_lapse = 9.80665 / (287.05287 * lapse)
    return -(1.0 + g0_over_r_lapse) * lapse / t * FT


def fit_derivatives(x: Array, u: Sequence[float], dlnrho: float) -> Array:
    """State derivatives of the published fit over a spherical earth (English units)."""
    v, gam, h, alpha, q = x
    de, phi = u
    rho = RHO_0 * math.exp(dlnrho * (h - H_0))
    qbar = 0.5 * rho * v * v
    c_l = CL[0] * alpha + CL[1] * de + CL[2]
    c_d = CD[0] * alpha**2 + CD[1] * alpha + CD[2] * de**2 + CD[3] * de + CD[4]
    c_m = CM[0] * alpha**2 + CM[1] * alpha + CM[2] + CM[3] * de
    b = BETA
    thrust = (
        (b[0] * phi + b[1]) * alpha**3
        + (b[2] * phi + b[3]) * alpha**2
        + (b[4] * phi + b[5]) * alpha
        + (b[6] * phi + b[7])
    )
    lift, drag = qbar * S * c_l, qbar * S * c_d
    moment = Z_T * thrust + qbar * S * C_BAR * c_m
    r = R_E + h
    g = MU / r**2
    v_dot = (thrust * math.cos(alpha) - drag) / MASS - g * math.sin(gam)
    gam_dot = (lift + thrust * math.sin(alpha)) / (MASS * v) - (g / v - v / r) * math.cos(gam)
    return np.array([v_dot, gam_dot, v * math.sin(gam), q - gam_dot, moment / I_YY])


def jacobian(f: Callable[[Array], Array], x0: Array, rel: float = 1e-6) -> Array:
    """df/dx at x0 by central differences (relative step `rel`)."""
    n = len(x0)
    a = np.zeros((n, n))
    for j in range(n):
        h = rel * max(abs(x0[j]), 1e-3)
        xp, xm = x0.copy(), x0.copy()
        xp[j] += h
        xm[j] -= h
        a[:, j] = (f(xp) - f(xm)) / (2 * h)
    return a


def fit_model(dlnrho: float) -> tuple[Array, Array]:
    """The published fit's Jacobian at its trim and its derivatives there (the trim residual)."""
    x0 = np.array([TRIM["V"], 0.0, H_0, TRIM["alpha"], 0.0])
    u = (TRIM["de"], TRIM["phi"])
    residual = fit_derivatives(x0, u, dlnrho)
    return jacobian(lambda x: fit_derivatives(x, u, dlnrho), x0), residual


def ours_rigid(args: argparse.Namespace) -> tuple[Array, Array, dict[str, Any]]:
    """This model's rigid block in ft units, bending modes residualized."""
    extra = ["--altitude-ft", str(H_0)]
    if args.velocity_ft_s:
        extra += ["--velocity-ft-s", str(args.velocity_ft_s)]
    if args.config:
        extra += ["--config", args.config]
    if args.piston is not None:
        extra += ["--piston", str(args.piston)]
    rec = linear_model.run(extra)[0]
    names = rec["states"]
    a = np.array(rec["A"], dtype=float).reshape(len(names), len(names))
    rigid = [names.index(s) for s in STATES]
    flex = [i for i in range(len(names)) if i not in rigid]
    # Static condensation: the flexible rows' derivatives set to zero.
    a_rr, a_rf = a[np.ix_(rigid, rigid)], a[np.ix_(rigid, flex)]
    a_fr, a_ff = a[np.ix_(flex, rigid)], a[np.ix_(flex, flex)]
    cond = a_rr - a_rf @ np.linalg.solve(a_ff, a_fr)
    # SI -> ft: states V, h in m -> ft.
    scale = np.array([1 / FT, 1.0, 1 / FT, 1.0, 1.0])
    return np.diag(scale) @ cond @ np.diag(1 / scale), a_rr, rec


def phugoid(a: Array) -> tuple[complex, tuple[complex, complex]]:
    """The altitude root and the phugoid of the rigid-body matrix `a`
    (linear_model.altitude_and_phugoid's rule)."""
    return linear_model.altitude_and_phugoid(complex(z) for z in np.linalg.eigvals(a))


def fmt(z: complex) -> str:
    return f"{z.real:+.3e}{z.imag:+.4f}j" if abs(z.imag) > 0 else f"{z.real:+.3e}"


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--config")
    ap.add_argument("--velocity-ft-s", type=float, default=TRIM["V"])
    ap.add_argument("--piston", type=int)
    ap.add_argument("--json")
    args = ap.parse_args()
    dlnrho = us76_dlnrho_dh_per_ft(H_0)
    a_fit, res = fit_model(dlnrho)
    a_ours, a_ours_stiff, rec = ours_rigid(args)
    report = {"density_scale_height_ft": -1 / dlnrho, "fit_trim_residual": res.tolist()}
    print(f"US 1976 density scale height at {H_0:.0f} ft: {-1 / dlnrho:.0f} ft")
    print(
        "published fit's residual at its trim (V_dot ft/s^2, gamma_dot, h_dot, alpha_dot /s, Q_dot /s^2):",
        " ".join(f"{r:+.2e}" for r in res),
    )
    for name, a in (
        ("published fit", a_fit),
        ("this model (modes residualized)", a_ours),
        ("this model (modes removed)", np.diag([1 / FT, 1, 1 / FT, 1, 1]) @ a_ours_stiff @ np.diag([FT, 1, FT, 1, 1])),
    ):
        alt, ph = phugoid(a)
        print(
            f"{name:34s} altitude {fmt(alt)}  phugoid {fmt(ph[0])}, {fmt(ph[1])}  "
            f"short period {', '.join(fmt(e) for e in sorted(np.linalg.eigvals(a), key=abs)[3:])}"
        )
        report[name] = {"altitude": [alt.real, alt.imag], "phugoid": [[p.real, p.imag] for p in ph]}
    a_frozen = np.diag([1 / FT, 1, 1 / FT, 1, 1]) @ a_ours_stiff @ np.diag([FT, 1, FT, 1, 1])
    print(
        "\n(ft, s, rad)        published fit  ours, modes frozen  ours, residualized   "
        "phugoid of ours (residualized) with the fit's entry; with the frozen-modes entry"
    )
    rows = []
    for i, ri in enumerate(STATES):
        for j, cj in enumerate(STATES):
            if a_fit[i, j] == 0 and a_ours[i, j] == 0:
                continue
            b = a_ours.copy()
            b[i, j] = a_fit[i, j]
            c = a_ours.copy()
            c[i, j] = a_frozen[i, j]
            rows.append((f"d{ri}/d{cj}", a_fit[i, j], a_frozen[i, j], a_ours[i, j], phugoid(b)[1], phugoid(c)[1]))
    base = phugoid(a_ours)[1]
    for name, f, z, o, ph, pz in rows:
        moved = abs(ph[0] - base[0]) + abs(ph[1] - base[1])
        mark = "<-" if moved > 2e-3 else "  "
        print(
            f"{name:16s} {f:+.4e}   {z:+.4e}   {o:+.4e} {mark} {fmt(ph[0])}, {fmt(ph[1])};  {fmt(pz[0])}, {fmt(pz[1])}"
        )
    report["entries"] = [
        {
            "entry": n,
            "fit": f,
            "ours_modes_frozen": z,
            "ours_residualized": o,
            "phugoid_with_fit_entry": [[p.real, p.imag] for p in ph],
            "phugoid_with_frozen_entry": [[p.real, p.imag] for p in pz],
        }
        for n, f, z, o, ph, pz in rows
    ]
    report["trim"] = rec.get("trim")
    if args.json:
        Path(args.json).parent.mkdir(parents=True, exist_ok=True)
        Path(args.json).write_text(json.dumps(report, indent=1))


if __name__ == "__main__":
    main()
