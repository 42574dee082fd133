#!/usr/bin/env python3
"""The short scenario of tests/wine/scenario.c, run by the linux64 .so and by the win64 .dll under
wine, compared variable by variable (scripts/test_wine.sh calls this).

    compare_traces.py vrs modelDescription.xml        # the scenario's arguments: elevator vr, Real vrs
    compare_traces.py compare modelDescription.xml linux.txt wine.txt

The columns are time and every Real variable of the XML in document order. The two builds run the
same Rust source through different compilers' back ends (ELF vs PE, glibc's libm vs mingw-w64's and
wine's msvcrt), so they may differ in the last bits of a libm call; over a short, stable scenario that
stays near round-off. A difference is measured relative to the variable's largest magnitude over
the Linux run, so that a variable passing through zero is not judged by its value there.
"""

import sys
import xml.etree.ElementTree as ET
from collections.abc import Sequence

#: The agreement asked for: 1e-9 relative. Round-off of one libm call is about
#: 1e-16; the margin allows its growth through 300 steps of an unstable-but-augmented plant.
REL_TOL = 1e-9


#: Variables that are round-off by definition, judged against a bound instead of each other:
#: trim_residual is what Newton leaves at convergence (about 1e-11 here); both runs must be
#: converged, i.e. below the trim tolerance (TrimOptions::tolerance, src/model/trim.rs).
BOUNDED = {"trim_residual": 1e-10}


def real_variables(xml_path: str) -> list[tuple[str, str]]:
    """(name, value reference) of every Real variable, in document order (both attributes are
    required by the FMI 2.0 schema)."""
    root = ET.parse(xml_path).getroot()
    return [
        (sv.attrib["name"], sv.attrib["valueReference"])
        for sv in root.iter("ScalarVariable")
        if sv.find("Real") is not None
    ]


def read(path: str) -> list[list[float]]:
    rows = [[float(x) for x in line.split()] for line in open(path) if line.strip()]
    if not rows:
        sys.exit(f"{path}: no rows")
    return rows


def compare(xml_path: str, linux_path: str, wine_path: str) -> int:
    names = ["time"] + [n for n, _ in real_variables(xml_path)]
    linux, wine = read(linux_path), read(wine_path)
    if len(linux) != len(wine):
        print(f"FAILED: {len(linux)} rows from linux64, {len(wine)} from win64")
        return 1
    worst: list[tuple[float, float, str]] = []
    bad: list[str] = []
    for j, name in enumerate(names):
        a = [r[j] for r in linux]
        b = [r[j] for r in wine]
        if name in BOUNDED:
            largest = max(abs(x) for x in a + b)
            print(f"  {name}: at most {largest:.3e} in both runs (bound {BOUNDED[name]:g})")
            if not largest < BOUNDED[name]:
                bad.append(name)
            continue
        scale = max(abs(x) for x in a)
        diff = max(abs(x - y) for x, y in zip(a, b))
        rel = diff / scale if scale > 0 else (0.0 if diff == 0 else float("inf"))
        worst.append((rel, diff, name))
    worst.sort(reverse=True)
    bad += [n for rel, _, n in worst if not rel <= REL_TOL]
    identical = sum(1 for w in worst if w[1] == 0)
    print(
        f"scenario: {len(linux)} rows x {len(names)} columns; {identical} columns "
        f"bit-identical; largest differences (relative to the variable's largest magnitude):"
    )
    for rel, diff, name in worst[:8]:
        print(f"  {name:32s} rel {rel:.3e}  abs {diff:.3e}")
    if bad:
        print(f"FAILED: {len(bad)} variables outside their tolerance: " + ", ".join(bad))
        return 1
    print(f"scenario: linux64 and win64 agree to {REL_TOL:g} relative")
    return 0


def main(argv: Sequence[str]) -> int:
    if len(argv) == 3 and argv[1] == "vrs":
        root = ET.parse(argv[2]).getroot()
        elevator = next(
            sv.get("valueReference") for sv in root.iter("ScalarVariable") if sv.get("name") == "delta_elevator"
        )
        print(elevator, *[vr for _, vr in real_variables(argv[2])])
        return 0
    if len(argv) == 5 and argv[1] == "compare":
        return compare(*argv[2:])
    sys.exit(__doc__)


if __name__ == "__main__":
    sys.exit(main(sys.argv))
