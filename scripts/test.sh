#!/usr/bin/env bash
# Every test: formatting, lints, Rust unit/integration tests (slow validation runs in release),
# the packaged FMU (linux64 and win64) through the C loader, under wine and in the fmpy harness,
# the manual (scripts/docs.sh --check).
# CI (.ci/run) calls this script.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup_venv.sh
echo "== ruff check and format (Python lint and layout, pyproject.toml)"; .venv/bin/ruff check . && .venv/bin/ruff format --check .
echo "== mypy (type check of the Python side, pyproject.toml [tool.mypy])"; .venv/bin/mypy
echo "== cargo fmt --check"; cargo fmt --check
echo "== cargo clippy"; cargo clippy --workspace --all-targets -- -D warnings
echo "== cargo test"; cargo test --workspace
echo "== cargo test --release (slow validation runs; the 2-million-step RK4 reference check of the duct, reference_file, is the longer command in the manual's Development page)"; cargo test --release -- --ignored --skip reference_file
echo "== package the FMU"; cargo build --release; .venv/bin/python packaging/build_fmu.py --require-win64
echo "== package the autopilot FMU and the closed-loop systems"; .venv/bin/python packaging/build_autopilot_fmu.py --require-win64
echo "== the manual: generated parts current, expensive figures with provenance, every page in headless Chromium and the link checker"; scripts/docs.sh --check
echo "== the win64 binary under wine"; scripts/test_wine.sh
echo "== valgrind memcheck"; scripts/test_memcheck.sh
echo "== fmpy harness and C loader"; .venv/bin/python -m pytest -q tests/python
