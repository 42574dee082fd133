#!/usr/bin/env python3
"""Linear model of the open-loop vehicle at a trim, as JSON and MATLAB .mat, with transmission zeros.

    .venv/bin/python scripts/linear_model.py [--out-dir out/linear] [--name trim] [linear_model options]

Runs the Rust tool `linear_model` (src/bin/linear_model.rs; built with cargo if missing) with the
options after ours (--mach, --altitude-ft, --gamma-deg, --fuel, --soak, --config, --piston,
--stations-ft, --stiffness-scale, --canard, ...: see that file), adds the transmission zeros of

  * elevator -> gamma, elevator -> h, elevator -> n_z (first accelerometer station),
  * [elevator, equivalence ratio] -> [V, gamma],

and writes NAME.json and NAME.mat (one pair per soak time, NAME_soak<S>s when several). Matrices
are SI (m, s, rad; n_z in g); dx/dt = A dx + B du, dy = C dx + D du about the trim.
"""

import argparse
import json
import os
import subprocess
import sys
from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import numpy.typing as npt
import scipy.io
import scipy.linalg

ROOT = Path(__file__).resolve().parent.parent
# Generalized eigenvalues larger than this (1/s) are the pencil's infinite ones.
INFINITE_ZERO = 1e7
#: One record of linear_model --json (a soak time's linear model), as parsed.
Record = dict[str, Any]
Matrix = npt.NDArray[np.float64]


def tool_path() -> Path:
    """The release build of linear_model, built if missing."""
    target = Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
    exe = target / "release" / "linear_model"
    if not exe.exists():
        subprocess.run(["cargo", "build", "--release", "--bin", "linear_model"], cwd=ROOT, check=True)
    return exe


class ToolError(RuntimeError):
    """linear_model refused (no trim, envelope exit, bad option): its message."""


def run(args: Sequence[str]) -> list[Record]:
    """Runs linear_model with `args`; returns its records (one per soak time), with zeros added."""
    out = subprocess.run([str(tool_path()), "--json", *args], cwd=ROOT, capture_output=True, text=True)
    if out.returncode != 0:
        raise ToolError(out.stderr.strip() or f"linear_model exited with {out.returncode}")
    return [add_zeros(json.loads(line)) for line in out.stdout.splitlines() if line.strip()]


def altitude_and_phugoid(poles: Iterable[complex | Sequence[float]]) -> tuple[complex, tuple[complex, complex]]:
    """The slow rigid-body modes by the one rule the tools share (scripts/phugoid.py,
    scripts/compare_table.py): of the eigenvalues (complex, or [re, im] pairs) the one nearest
    the origin is the altitude mode, the next two the phugoid (a complex pair, or two real roots
    when it is overdamped or divergent). The short period and the bending modes are orders of
    magnitude faster at these conditions."""
    ev = sorted((p if isinstance(p, complex) else complex(*p) for p in poles), key=abs)
    return ev[0], (ev[1], ev[2])


def matrices(rec: Record) -> tuple[Matrix, ...]:
    """A, B, C, D of `rec` as 2-D arrays."""
    return tuple(
        np.array(rec[k], dtype=float).reshape(-1, len(rec[s]))
        for k, s in (("A", "states"), ("B", "inputs"), ("C", "states"), ("D", "inputs"))
    )


def transmission_zeros(a: Matrix, b: Matrix, c: Matrix, d: Matrix) -> npt.NDArray[np.complex128]:
    """Finite transmission zeros of a square system: the generalized eigenvalues s of the
    Rosenbrock pencil [[A - sI, B], [C, D]] (Emami-Naeini and Van Dooren's formulation)."""
    n, m = b.shape
    if c.shape[0] != m:
        raise ValueError("transmission zeros need as many outputs as inputs")
    big = np.block([[a, b], [c, d]])
    e = np.zeros_like(big)
    e[:n, :n] = np.eye(n)
    w = scipy.linalg.eigvals(big, e)
    z = w[np.isfinite(w) & (np.abs(w) < INFINITE_ZERO)]
    return np.sort_complex(z)


def subsystem(
    rec: Record, inputs: Sequence[str], outputs: Sequence[str], gang: Mapping[str, float] | None = None
) -> tuple[Matrix, Matrix, Matrix, Matrix]:
    """(A, B, C, D) from the named inputs to the named outputs; `gang` = {input: k} adds k times
    that input's column to the first input's (surfaces moved together by a fixed gain)."""
    a, b, c, d = matrices(rec)
    iu = [rec["inputs"].index(u) for u in inputs]
    iy = [rec["outputs"].index(y) for y in outputs]
    bs, ds = b[:, iu].copy(), d[np.ix_(iy, iu)].copy()
    for u, k in (gang or {}).items():
        j = rec["inputs"].index(u)
        bs[:, 0] += k * b[:, j]
        ds[:, 0] += k * d[iy, j]
    return a, bs, c[iy, :], ds


def zero_sets(rec: Record, gang: Mapping[str, float] | None = None) -> dict[str, npt.NDArray[np.complex128]]:
    """The zero sets the tool reports, by name."""
    nz = next(y for y in rec["outputs"] if y.startswith("n_z"))
    pairs = {
        "elevator->gamma": (["elevator"], ["gamma"]),
        "elevator->h": (["elevator"], ["h"]),
        f"elevator->{nz}": (["elevator"], [nz]),
        "[elevator,equivalence_ratio]->[V,gamma]": (["elevator", "equivalence_ratio"], ["V", "gamma"]),
    }
    return {k: transmission_zeros(*subsystem(rec, u, y, gang)) for k, (u, y) in pairs.items()}


def add_zeros(rec: Record) -> Record:
    """`rec` with its transmission zeros (zero_sets) under "zeros"."""
    rec["zeros"] = {k: [{"re": z.real, "im": z.imag} for z in v] for k, v in zero_sets(rec).items()}
    return rec


def write(rec: Record, stem: Path) -> None:
    """NAME.json and NAME.mat."""
    stem.parent.mkdir(parents=True, exist_ok=True)
    stem.with_suffix(".json").write_text(json.dumps(rec, indent=1))
    a, b, c, d = matrices(rec)

    def cells(names: Sequence[str]) -> npt.NDArray[np.object_]:
        return np.array(names, dtype=object)

    mat = {
        "A": a,
        "B": b,
        "C": c,
        "D": d,
        "states": cells(rec["states"]),
        "inputs": cells(rec["inputs"]),
        "outputs": cells(rec["outputs"]),
        "poles": np.array([p["re"] + 1j * p["im"] for p in rec["poles"]]),
        "pole_modes": cells([p["mode"] for p in rec["poles"]]),
        "accelerometer_stations_m": np.array(rec["accelerometer_stations_m"]),
    }
    for k, v in rec["zeros"].items():
        key = "zeros_" + "".join(ch if ch.isalnum() else "_" for ch in k).strip("_")
        mat[key[:63]] = np.array([z["re"] + 1j * z["im"] for z in v])
    scipy.io.savemat(stem.with_suffix(".mat"), mat, long_field_names=True)


def main(argv: list[str] | None = None) -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--out-dir", default="out/linear")
    p.add_argument("--name", default="linear_model")
    ours, rest = p.parse_known_args(argv)
    try:
        recs = run(rest)
    except ToolError as e:
        sys.exit(str(e))
    for rec in recs:
        name = ours.name if len(recs) == 1 else f"{ours.name}_soak{rec['condition']['soak_s']:g}s"
        write(rec, Path(ours.out_dir) / name)
        print(f"{Path(ours.out_dir) / name}.{{json,mat}}")
        for pl in rec["poles"]:
            print(f"  pole {pl['re']:+11.5f} {pl['im']:+11.5f}j  zeta {pl['zeta']:+.4f}  {pl['mode']}")
        for k, v in rec["zeros"].items():
            print(f"  zeros {k}: " + ", ".join(f"{z['re']:+.4f}{z['im']:+.4f}j" for z in v))


if __name__ == "__main__":
    main(sys.argv[1:])
