#!/usr/bin/env python3
"""Provenance of the manual's expensive figures (two-hour runs, sweeps, the linear studies):
each figure has a `.provenance` file beside it naming the command, the commit, the date, the
machine and the load average it was made on.

    python scripts/provenance.py write FILE.provenance --command "..." [--started-load LOAD]
    python scripts/provenance.py check          # every expensive figure has a complete one

`write` records the working tree's commit (with `+changes` when its sources outside docs/ had
uncommitted changes),
the UTC date, the processor, the number of logical cores, the kernel and the 1-minute load
averages at the start (`--started-load`, from scripts/docs_expensive.sh) and at the end.
"""

import argparse
import datetime
import os
import pathlib
import platform
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
#: The expensive figures the manual shows, each with its provenance file beside it.
EXPENSIVE = {
    "docs/cruise_2h.png": "docs/cruise_2h.provenance",
    "docs/cruise_2h.csv": "docs/cruise_2h.provenance",
    "docs/soak_2h.png": "docs/soak_2h.provenance",
    "docs/soak_2h.csv": "docs/soak_2h.provenance",
    "docs/sweep_envelope.png": "docs/sweep_envelope.provenance",
    "docs/sweep_montecarlo.png": "docs/sweep_montecarlo.provenance",
    "docs/linear/index.html": "docs/linear/provenance",
}
FIELDS = ("command", "commit", "date", "machine", "load average")


def git(*args: str) -> str:
    return subprocess.run(["git", *args], cwd=ROOT, capture_output=True, text=True).stdout.strip()


def machine() -> str:
    cpu = platform.processor() or platform.machine()
    try:
        for line in pathlib.Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return f"{cpu}, {os.cpu_count()} logical cores, {platform.system()} {platform.release()}"


def write(path: pathlib.Path, command: str, started_load: str | None) -> None:
    commit = git("rev-parse", "--short=12", "HEAD") or "unknown"
    # Changes to the sources (not to docs/, where the figures themselves are written).
    if git("status", "--porcelain", "--untracked-files=no", "--", ".", ":(exclude)docs"):
        commit += "+changes"
    load_now = f"{os.getloadavg()[0]:.2f}"
    load = (
        f"{started_load} at the start, {load_now} at the end (1-minute)"
        if started_load
        else f"{load_now} (1-minute, at the end)"
    )
    values = {
        "command": command,
        "commit": commit,
        "date": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
        "machine": machine(),
        "load average": load,
    }
    path.write_text("".join(f"{k}: {values[k]}\n" for k in FIELDS))


def read(path: pathlib.Path) -> dict[str, str]:
    """The fields of a provenance file, by name."""
    out = {}
    for line in path.read_text().splitlines():
        if ":" in line:
            k, v = line.split(":", 1)
            out[k.strip()] = v.strip()
    return out


def check() -> int:
    problems: list[str] = []
    for figure, prov in EXPENSIVE.items():
        if not (ROOT / figure).exists():
            problems.append(f"{figure}: missing")
            continue
        p = ROOT / prov
        if not p.exists():
            problems.append(f"{figure}: no provenance ({prov}; scripts/docs_expensive.sh makes it)")
            continue
        missing = [f for f in FIELDS if not read(p).get(f)]
        if missing:
            problems.append(f"{prov}: no {', '.join(missing)}")
    for problem in problems:
        print(problem)
    print(f"{len(EXPENSIVE)} expensive figures, {len(problems)} without complete provenance")
    return 1 if problems else 0


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)
    w = sub.add_parser("write")
    w.add_argument("path", type=pathlib.Path)
    w.add_argument("--command", required=True)
    w.add_argument("--started-load", default=None, help="1-minute load average at the start")
    sub.add_parser("check")
    args = ap.parse_args()
    if args.cmd == "write":
        write(args.path, args.command, args.started_load)
        return 0
    return check()


if __name__ == "__main__":
    sys.exit(main())
