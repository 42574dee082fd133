#!/usr/bin/env python3
"""Plots a cruise CSV written by `cargo run --release --example cruise` (frequencies,
temperatures, flight condition against time).

    python scripts/plot_cruise.py out/cruise_2h.csv docs/cruise_2h.png "title"

Without arguments it plots `docs/cruise_2h.csv` (the manual's cruise command writes it) into
`docs/cruise_2h.png`. A missing or unreadable CSV is a one-line error (exit status 2).
"""

import argparse
import pathlib
from collections.abc import Sequence

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def parse_args(argv: Sequence[str] | None = None) -> argparse.Namespace:
    """The CSV, the figure and its title; exits with the usage and status 2 on bad input."""
    p = argparse.ArgumentParser(description="Plots a cruise CSV of the cruise example.")
    p.add_argument(
        "src", nargs="?", default="docs/cruise_2h.csv", type=pathlib.Path, help="cruise CSV (default: %(default)s)"
    )
    p.add_argument(
        "dst", nargs="?", default="docs/cruise_2h.png", type=pathlib.Path, help="figure to write (default: %(default)s)"
    )
    p.add_argument("title", nargs="?", default="two-hour cruise", help="figure title")
    args = p.parse_args(argv)
    if not args.src.is_file():
        p.error(
            f"{args.src}: no such file (run `cargo run --release --example cruise -- 7200 "
            f"--constant-mass --out {args.src}` first)"
        )
    return args


def main(argv: Sequence[str] | None = None) -> None:
    args = parse_args(argv)
    src, dst, title = args.src, args.dst, args.title
    d = np.genfromtxt(src, delimiter=",", names=True)
    t = d["time"] / 60.0
    fig, ax = plt.subplots(2, 2, figsize=(13, 8), sharex=True)
    for i in (1, 2, 3):
        w = d[f"omega_{i}"]
        ax[0, 0].plot(t, 100 * (w / w[0] - 1), label=f"mode {i} ({w[0]:.1f} rad/s at start)")
    ax[0, 0].set_ylabel("natural frequency change (%)")
    ax[0, 0].legend()
    for name, label in [
        ("t_surface_lower_10ft", "TPS surface, lower, 10 ft"),
        ("t_surface_lower_50ft", "TPS surface, lower, 50 ft"),
        ("t_surface_upper_50ft", "TPS surface, upper, 50 ft"),
    ]:
        ax[0, 1].plot(t, d[name] * 1.8, label=label)
    ax[0, 1].set_ylabel("surface temperature (degR)")
    ax[0, 1].legend()
    for name, label in [
        ("t_structure_lower_10ft", "Ti structure, lower, 10 ft"),
        ("t_structure_lower_50ft", "Ti structure, lower, 50 ft"),
        ("t_structure_upper_50ft", "Ti structure, upper, 50 ft"),
        ("t_structure_mean", "Ti structure, mean of the stations"),
    ]:
        ax[1, 0].plot(t, d[name] * 1.8, label=label)
    ax[1, 0].set_ylabel("structure temperature (degR)")
    ax[1, 0].legend()
    ax[1, 1].plot(t, d["mach"], label="Mach")
    ax[1, 1].set_ylabel("Mach")
    a2 = ax[1, 1].twinx()
    a2.plot(t, (d["altitude"] - d["altitude"][0]) / 0.3048, "C1", label="altitude change (ft)")
    a2.set_ylabel("altitude change (ft)")
    for a in ax[1]:
        a.set_xlabel("time (min)")
    for a in ax.flat:
        a.grid(True, alpha=0.3)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(dst, dpi=80)


if __name__ == "__main__":
    main()
