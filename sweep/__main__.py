"""Command line: ``python -m sweep {envelope,montecarlo,branch,replay} ...`` (see --help)."""

import argparse
import pathlib
import shlex
import sys
import time

import numpy as np
import pandas as pd

from . import branch, envelope, montecarlo, studies
from .engine import close, connect, tls_security
from .fmu import FmuRef
from .rows import spec_from_row

ROOT = pathlib.Path(__file__).resolve().parent.parent


def frange(text: str) -> list[float]:
    """'START:STOP:STEP' (inclusive) or 'A,B,C' as a list of floats; an argparse type, so bad
    text is a usage error (exit 2), not a traceback."""
    try:
        if ":" in text:
            a, b, s = (float(x) for x in text.split(":"))
            if not s > 0 or b < a:
                raise ValueError
            return list(np.round(np.arange(a, b + s / 2, s), 9))
        return [float(x) for x in text.split(",")]
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"{text!r} is neither START:STOP:STEP (STOP >= START, STEP > 0, e.g. 5:11:0.5) nor "
            "a comma-separated list of numbers"
        ) from None


def common(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--fmu", default=str(ROOT / "dist" / "HypersonicVehicle.fmu"), help="the packaged FMU (shipped to every worker)"
    )
    p.add_argument(
        "--scheduler",
        help="address of an existing Dask scheduler, tcp://HOST:8786 "
        "(its workers need this environment: fmpy, numpy, pandas, dask)",
    )
    p.add_argument(
        "--tls",
        nargs=3,
        metavar=("CA", "CERT", "KEY"),
        help="for a tls:// scheduler: the CA file and this client's certificate and key "
        "(plain tcp:// runs whatever any client that reaches the port sends: use it "
        "only on loopback or a private network you control)",
    )
    p.add_argument("--workers", type=int, default=2, help="LocalCluster worker processes")
    p.add_argument("--serial", action="store_true", help="no Dask: a loop in this process")
    p.add_argument("--out", default=str(ROOT / "out" / "sweep"), help="output folder")


def parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="python -m sweep", description=__doc__)
    sub = ap.add_subparsers(dest="study", required=True)
    e = sub.add_parser("envelope", help="trim maps over Mach x altitude")
    common(e)
    e.add_argument("--mach", default="5:11:0.5", type=frange, help="START:STOP:STEP or a list (default 5:11:0.5)")
    e.add_argument("--altitude-kft", default="60:110:5", type=frange, help="kft, START:STOP:STEP or a list")
    m = sub.add_parser("montecarlo", help="closed-loop runs through the FMU's turbulence with uncertain vehicle")
    common(m)
    m.add_argument("--runs", type=int, default=100)
    m.add_argument("--seed", type=int, default=1, help="master seed (per-run seeds derive from it)")
    m.add_argument("--duration", type=float, default=30.0, help="s of flight per run")
    m.add_argument(
        "--gust-sigma",
        type=float,
        default=1.0,
        help="Dryden sigma_w, m/s (default 1 m/s: our choice, about moderate high-altitude turbulence)",
    )
    m.add_argument("--mach", type=float, default=8.0)
    m.add_argument("--altitude-kft", type=float, default=85.0)
    b = sub.add_parser("branch", help="branches from a serialized soaked state")
    common(b)
    b.add_argument("--branches", type=int, default=40)
    b.add_argument("--reruns", type=int, default=2, help="control runs re-flown from t = 0")
    b.add_argument("--soak", type=float, default=7200.0, help="s of soak to the saved point")
    b.add_argument("--branch", type=float, default=30.0, help="s of flight per branch")
    b.add_argument("--seed", type=int, default=1)
    b.add_argument(
        "--gust-sigma",
        type=float,
        default=1.0,
        help="Dryden sigma_w of the FMU's turbulence, switched on at the branch time, m/s",
    )
    b.add_argument("--command-sigma-ft", type=float, default=100.0, help="1-sigma altitude command of a branch (ft)")
    r = sub.add_parser("replay", help="re-run one row of a results file alone, serially")
    r.add_argument("results", help="envelope/montecarlo/branch .parquet")
    r.add_argument("run_id", type=int)
    r.add_argument("--fmu", default=str(ROOT / "dist" / "HypersonicVehicle.fmu"))
    return ap


def replay(args: argparse.Namespace) -> int:
    if not pathlib.Path(args.results).is_file():
        sys.exit(f"sweep replay: {args.results}: no such results file")
    df = pd.read_parquet(args.results)
    rows = df[df.run_id == args.run_id]
    if rows.empty:
        sys.exit(
            f"sweep replay: run id {args.run_id} is not in {args.results} "
            f"(run ids {df.run_id.min()}..{df.run_id.max()})"
        )
    row = rows.iloc[0]
    ref = FmuRef.of(args.fmu)
    kind = pathlib.Path(args.results).stem
    if kind == "envelope":
        new = envelope.run(ref, spec_from_row(envelope.EnvelopeSpec, row))
    elif kind == "montecarlo":
        new = montecarlo.run(ref, spec_from_row(montecarlo.MonteCarloSpec, row))
    elif kind == "branch":
        spec = spec_from_row(branch.BranchSpec, row)
        state, _, t = branch.run_base(ref, spec)
        new = branch.run(ref, spec, state, t)
    else:
        sys.exit(f"unknown results file {args.results}")
    diff = [
        k for k, v in new.items() if not k.startswith("wall_") and not (pd.isna(v) and pd.isna(row[k])) and v != row[k]
    ]
    for k, v in new.items():
        print(f"{k:32s} {v}")
    print("identical to the stored row" if not diff else f"differs in: {', '.join(diff)}")
    return 0 if not diff else 1


def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)
    if not pathlib.Path(args.fmu).is_file():
        sys.exit(f"sweep: {args.fmu}: no such FMU (build it with scripts/run_default.sh, or give --fmu PATH)")
    if args.study == "replay":
        return replay(args)
    out = pathlib.Path(args.out)
    command = "python -m sweep " + shlex.join(sys.argv[1:] if argv is None else argv)
    ref = FmuRef.of(args.fmu)
    t0 = time.perf_counter()
    security = tls_security(*args.tls) if args.tls else None
    client = None if args.serial else connect(args.scheduler, args.workers, ref, security)
    try:
        if args.study == "envelope":
            rows = studies.run_envelope(ref, client, args.mach, [1000 * a for a in args.altitude_kft])
            studies.envelope_report(rows, out, command, time.perf_counter() - t0)
        elif args.study == "montecarlo":
            rows = studies.run_montecarlo(
                ref,
                client,
                args.seed,
                args.runs,
                mach=args.mach,
                altitude_ft=1000 * args.altitude_kft,
                duration_s=args.duration,
                gust_sigma_m_s=args.gust_sigma,
            )
            studies.montecarlo_report(rows, out, command, time.perf_counter() - t0)
        else:
            rows, base_wall, _, _ = studies.run_branch(
                ref,
                client,
                args.seed,
                args.branches,
                args.reruns,
                soak_s=args.soak,
                branch_s=args.branch,
                gust_sigma_m_s=args.gust_sigma,
                command_sigma_ft=args.command_sigma_ft,
            )
            _, info = studies.branch_report(rows, base_wall, out, command, time.perf_counter() - t0)
            for k, v in info.items():
                print(f"{k}: {v}")
    finally:
        if client is not None:
            close(client)
    print(f"{args.study}: {len(rows)} runs in {time.perf_counter() - t0:.1f} s -> {out / (args.study + '.html')}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
