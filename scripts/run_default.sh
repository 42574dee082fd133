#!/usr/bin/env bash
# The main job: build the FMUs (the vehicle and the autopilot, FMI 2.0 in dist/ and FMI 3.0 in
# dist/fmi3/, and the closed-loop system descriptions) and run the default scenario (CSV and PNG
# in out/).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup_venv.sh
rustup target list --installed 2>/dev/null | grep -q '^x86_64-pc-windows-gnu$' || rustup target add x86_64-pc-windows-gnu || echo "WARNING: no win64 target: the FMU will be linux64 only"
cargo build --release
.venv/bin/python packaging/build_fmu.py
.venv/bin/python packaging/build_autopilot_fmu.py
.venv/bin/python scripts/scenario.py dist/HypersonicVehicle.fmu --out out
