#!/usr/bin/env python3
"""Builds the manual (docs/manual, Sphinx with MyST Markdown) into a folder of static HTML that
works offline and from `file://`: the theme's files are local, the equations MathML, the linear
studies page (docs/linear/) copied beside it, and the pages' pictures of it taken from there rather
than from a second copy in _images/ (the FMU ships the manual, and its size is limited). Warnings
are errors (a broken cross-reference or a missing include fails the build).

    python scripts/docs_build.py [--out docs/manual/_build/html]

packaging/build_fmu.py calls `build()` to ship the manual as the FMU's documentation/.
"""

import argparse
import pathlib
import shutil
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent
SOURCE = ROOT / "docs" / "manual"
OUT = SOURCE / "_build" / "html"


def build(out: pathlib.Path = OUT) -> pathlib.Path:
    """Builds the manual into `out` (replaced); returns `out`."""
    out = pathlib.Path(out)
    if out.exists():
        shutil.rmtree(out)
    with tempfile.TemporaryDirectory() as doctrees:
        subprocess.run(
            [
                sys.executable,
                "-m",
                "sphinx",
                "-q",
                "-W",
                "--keep-going",
                "-b",
                "html",
                "-d",
                doctrees,
                str(SOURCE),
                str(out),
            ],
            check=True,
        )
    shutil.rmtree(out / "_sources", ignore_errors=True)
    (out / ".buildinfo").unlink(missing_ok=True)
    (out / "objects.inv").unlink(missing_ok=True)
    shutil.copytree(ROOT / "docs" / "linear", out / "linear", ignore=shutil.ignore_patterns("provenance"))
    share_linear_images(out)
    return out


def share_linear_images(out: pathlib.Path) -> list[str]:
    """Points the pages at linear/NAME for every _images/NAME that is the same file, and removes
    the copy in _images/; returns the names shared."""
    images, linear = out / "_images", out / "linear"
    same = [
        p.name
        for p in sorted(images.glob("*"))
        if (linear / p.name).is_file() and (linear / p.name).read_bytes() == p.read_bytes()
    ]
    for page in out.rglob("*.html"):
        if page.parent == linear:
            continue
        text = page.read_text(encoding="utf-8")
        new = text
        for name in same:
            new = new.replace(f'_images/{name}"', f'linear/{name}"')
        if new != text:
            page.write_text(new, encoding="utf-8")
    for name in same:
        (images / name).unlink()
    return same


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", type=pathlib.Path, default=OUT)
    print(build(ap.parse_args().out))
    return 0


if __name__ == "__main__":
    sys.exit(main())
