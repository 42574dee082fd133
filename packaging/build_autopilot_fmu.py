#!/usr/bin/env python3
"""Builds dist/HypersonicAutopilot.fmu (the workspace member crates/hypersonic_autopilot: the
vehicle's SAS/autopilot law as a controller FMU) for linux64 and, with the mingw tool chain, win64,
the same way packaging/build_fmu.py builds the vehicle, and its FMI 3.0 FMU
dist/fmi3/HypersonicAutopilot.fmu (packaging/fmi3_package.py); then the closed-loop system descriptions
(scripts/system_descriptions.py): dist/HypersonicClosedLoop.ssp and dist/OspSystemStructure.xml.

    python packaging/build_autopilot_fmu.py [--require-win64]

Needs dist/HypersonicVehicle.fmu (packaging/build_fmu.py) for the system descriptions: their
autopilot reference values are the vehicle's trim, read from that FMU.
"""

import argparse
import sys

import build_fmu
import fmi3_package
import system_descriptions

MODEL = "HypersonicAutopilot"
CRATE = build_fmu.ROOT / "crates" / "hypersonic_autopilot"
FMU = build_fmu.DIST / f"{MODEL}.fmu"


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument(
        "--require-win64",
        action="store_true",
        help="fail instead of packaging linux64 alone when win64 cannot be built",
    )
    args = ap.parse_args()
    builds = build_fmu.platforms(MODEL, "hypersonic_autopilot")
    binaries = build_fmu.built_binaries(args.require_win64, builds, build_fmu.DIST / "debug-autopilot")
    build_fmu.DIST.mkdir(exist_ok=True)
    entries = {"modelDescription.xml": (CRATE / "modelDescription.xml").read_bytes(), **binaries}
    build_fmu.write_zip(FMU, entries)
    print(FMU)
    print(fmi3_package.write(MODEL, "hypersonic_autopilot", entries, build_fmu.write_zip))
    for path in system_descriptions.write_all(build_fmu.DIST / "HypersonicVehicle.fmu", FMU):
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
