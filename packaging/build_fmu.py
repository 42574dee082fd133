#!/usr/bin/env python3
"""Builds dist/HypersonicVehicle.fmu: the release cdylib for linux64 and (cross-compiled with mingw)
for win64, both stripped, modelDescription.xml, the vehicle configuration and the manual as
documentation/ (built by scripts/docs_build.py; documentation/index.html is its entry page); then
simulates the default experiment with fmpy to produce the reference results
that ship inside the FMU (documentation/crosscheck/) and beside it in the FMI cross-check layout
(dist/crosscheck/); and the FMI 3.0 FMU of the same library, dist/fmi3/HypersonicVehicle.fmu
(packaging/fmi3_package.py). The debug info of each library stays beside the FMU, in
dist/debug/<platform>/ (linked from the stripped library by .gnu_debuglink).

    python packaging/build_fmu.py [--no-reference] [--require-win64]

It runs `cargo build --release --lib` for both targets. Without the win64 tool chain (the Rust
target x86_64-pc-windows-gnu and the Debian package gcc-mingw-w64-x86-64) it packages linux64
alone with a warning, or fails with --require-win64 (scripts/test.sh).
"""

import argparse
import pathlib
import shutil
import subprocess
import sys
import tempfile
import zipfile
from collections.abc import Mapping, Sequence
from typing import Any

import fmi3_package

ROOT = pathlib.Path(__file__).resolve().parent.parent
DIST = ROOT / "dist"
MODEL = "HypersonicVehicle"
FMU = DIST / f"{MODEL}.fmu"
WIN64_TARGET = "x86_64-pc-windows-gnu"
#: An FMU's contents: zip entry name -> bytes.
Entries = dict[str, bytes]


class Platform:
    """One binary of the FMU: where cargo builds it and which binutils strip it."""

    def __init__(
        self,
        name: str,
        target: str | None,
        built: pathlib.Path,
        shipped: str,
        binutils_prefix: str,
        package: str | None = None,
    ) -> None:
        self.name = name
        self.package = package  # None: the root package (the vehicle)
        self.target = target  # None: the host
        self.built = built  # path under target/
        self.shipped = shipped  # file name inside binaries/<name>/
        self.prefix = binutils_prefix

    def tool(self, name: str) -> str:
        return f"{self.prefix}{name}"

    def missing_tools(self) -> list[str]:
        """What this machine lacks to build and strip this platform's library."""
        missing = [t for t in (self.tool("objcopy"), self.tool("strip")) if not shutil.which(t)]
        if self.target is not None:
            if not shutil.which(self.tool("gcc")):
                missing.append(self.tool("gcc"))
            if shutil.which("rustup"):
                installed = subprocess.run(
                    ["rustup", "target", "list", "--installed"], capture_output=True, text=True
                ).stdout.split()
                if self.target not in installed:
                    missing.append(f"the Rust target {self.target}")
        return missing

    def build(self) -> None:
        cmd = ["cargo", "build", "--release", "--lib"]
        if self.package is not None:
            cmd += ["-p", self.package]
        if self.target is not None:
            cmd += ["--target", self.target]
        subprocess.run(cmd, cwd=ROOT, check=True)

    def stripped(self, debug_dir: pathlib.Path) -> bytes:
        """The library without symbols or debug info; the debug info goes to debug_dir, and the
        stripped library names it in its .gnu_debuglink section."""
        debug_dir.mkdir(parents=True, exist_ok=True)
        debug = debug_dir / f"{self.shipped}.debug"
        subprocess.run([self.tool("objcopy"), "--only-keep-debug", str(self.built), str(debug)], check=True)
        with tempfile.TemporaryDirectory() as tmp:
            out = pathlib.Path(tmp) / self.shipped
            subprocess.run([self.tool("strip"), "--strip-all", "-o", str(out), str(self.built)], check=True)
            # objcopy records the debug file's name (no directory) and its CRC.
            subprocess.run([self.tool("objcopy"), f"--add-gnu-debuglink={debug}", str(out)], check=True)
            return out.read_bytes()


def documentation_files() -> Entries:
    """The built manual, zip entry -> bytes, under documentation/."""
    import docs_build  # scripts/docs_build.py, installed by scripts/setup_venv.sh

    with tempfile.TemporaryDirectory() as tmp:
        html = docs_build.build(pathlib.Path(tmp) / "html")
        return {
            "documentation/" + f.relative_to(html).as_posix(): f.read_bytes()
            for f in sorted(html.rglob("*"))
            if f.is_file()
        }


def write_zip(fmu: pathlib.Path, entries: Mapping[str, bytes]) -> None:
    """An FMU archive of `entries` (zip name -> bytes), fixed dates, binaries executable."""
    tmp = fmu.with_suffix(".tmp")
    with zipfile.ZipFile(tmp, "w", zipfile.ZIP_DEFLATED) as z:
        for name, data in entries.items():
            info = zipfile.ZipInfo(name, date_time=(2026, 1, 1, 0, 0, 0))
            info.compress_type = zipfile.ZIP_DEFLATED
            executable = name.startswith("binaries/")
            info.external_attr = (0o755 if executable else 0o644) << 16
            z.writestr(info, data)
    tmp.replace(fmu)


def build_zip(binaries: Mapping[str, bytes], extra: Mapping[str, Any]) -> Entries:
    """Writes dist/HypersonicVehicle.fmu; returns its entries. `extra`: more entries (name ->
    bytes) and, under "documentation", the manual's entries (else built here)."""
    DIST.mkdir(exist_ok=True)
    entries = {
        "modelDescription.xml": (ROOT / "modelDescription.xml").read_bytes(),
        **binaries,
    }
    extra = dict(extra)
    entries.update(extra.pop("documentation", None) or documentation_files())
    for f in sorted((ROOT / "resources").rglob("*")):
        if f.is_file():
            entries["resources/" + f.relative_to(ROOT / "resources").as_posix()] = f.read_bytes()
    entries.update(extra)
    write_zip(FMU, entries)
    return entries


#: Communication step of the shipped reference results (s): the default experiment's own;
#: `_ref.opt` carries it, and a run with it reproduces the reference exactly.
REFERENCE_STEP_S = 0.01


def reference_files() -> Entries:
    """Simulates the default experiment (the default scenario's input) and returns the
    cross-check files."""
    import scenario  # scripts/scenario.py (the default scenario), installed by scripts/setup_venv.sh

    result, inputs, opts = scenario.simulate(FMU, step=REFERENCE_STEP_S)
    files = {
        f"{MODEL}_ref.csv": scenario.to_csv(result, scenario.REFERENCE_OUTPUTS),
        f"{MODEL}_in.csv": scenario.to_csv(inputs, scenario.INPUTS),
        f"{MODEL}_ref.opt": "".join(f"{k}, {v}\n" for k, v in opts.items()),
    }
    cc = DIST / "crosscheck"
    if cc.exists():
        shutil.rmtree(cc)
    cc.mkdir(parents=True)
    for name, text in files.items():
        (cc / name).write_text(text)
    return {f"documentation/crosscheck/{k}": v.encode() for k, v in files.items()}


def platforms(model: str, package: str | None = None) -> tuple[Platform, Platform]:
    """The linux64 and win64 builds of the cdylib `model` (of the workspace member `package`)."""
    return (
        Platform("linux64", None, ROOT / "target" / "release" / f"lib{model}.so", f"{model}.so", "", package),
        Platform(
            "win64",
            WIN64_TARGET,
            ROOT / "target" / WIN64_TARGET / "release" / f"{model}.dll",
            f"{model}.dll",
            "x86_64-w64-mingw32-",
            package,
        ),
    )


LINUX64, WIN64 = platforms(MODEL)


def built_binaries(
    require_win64: bool, builds: Sequence[Platform] = (LINUX64, WIN64), debug_root: pathlib.Path = DIST / "debug"
) -> Entries:
    """Builds and strips every platform this machine can build: zip entry -> bytes."""

    def without_win64(why: str) -> None:
        if require_win64:
            sys.exit(f"cannot build win64: {why}")
        print(
            f"WARNING: packaging linux64 only, without the win64 binary: {why} "
            f"(apt-get install gcc-mingw-w64-x86-64; rustup target add {WIN64_TARGET})",
            file=sys.stderr,
        )

    if debug_root.exists():
        shutil.rmtree(debug_root)
    entries: Entries = {}
    win64 = builds[-1]
    for p in builds:
        missing = p.missing_tools()
        try:
            if missing:
                raise RuntimeError(f"missing {', '.join(missing)}")
            p.build()
        except (RuntimeError, subprocess.CalledProcessError) as e:
            if p is not win64:
                sys.exit(f"cannot build {p.name}: {e}")
            without_win64(str(e))
            continue
        entries[f"binaries/{p.name}/{p.shipped}"] = p.stripped(debug_root / p.name)
    return entries


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--no-reference", action="store_true", help="skip the reference simulation")
    ap.add_argument(
        "--require-win64",
        action="store_true",
        help="fail instead of packaging linux64 alone when win64 cannot be built",
    )
    args = ap.parse_args()
    binaries = built_binaries(args.require_win64)
    docs = documentation_files()
    entries = build_zip(binaries, {"documentation": docs})
    if not args.no_reference:
        entries = build_zip(binaries, {"documentation": docs, **reference_files()})
        shutil.copy(FMU, DIST / "crosscheck" / FMU.name)
    print(FMU)
    print(fmi3_package.write(MODEL, "hypersonic_vehicle", entries, write_zip))
    return 0


if __name__ == "__main__":
    sys.exit(main())
