"""The packaged FMU as an importer sees it: archive layout, both platforms' binaries (stripped, the
FMU at most 4 MB), the manual as documentation/, exported symbols, fmpy's validation, every
variable of the XML through the C API, and fmpy.simulate_fmu of the default experiment."""

import math
import pathlib
import re
import shutil
import struct
import subprocess
import zipfile

import pytest

import capi

#: The functions of the FMI 2.0 standard, common and Co-Simulation (fmi2Functions.h).
FMI2_CS_FUNCTIONS = sorted(capi.SIGNATURES)


def fmi3_functions():
    """The functions of FMI 3.0's fmi3Functions.h, as the project's FMI 3.0 C importer
    (tests/c/fmi3_loader.c) lists and resolves them."""
    text = (pathlib.Path(__file__).resolve().parent.parent / "c" / "fmi3_loader.c").read_text()
    table = text[text.index("NAMES[] = {") : text.index("};", text.index("NAMES[] = {"))]
    return sorted(re.findall(r'"(fmi3\w+)"', table))


def test_fmi2_function_list_is_the_standards():
    # FMI 2.0.4, section 2.1.2 (common: 27 functions incl. the 4 type/version/logging ones) and
    # section 4.2 (Co-Simulation: 7 functions): 34 in all.
    assert len(FMI2_CS_FUNCTIONS) == 34


def test_validate_fmu_reports_no_problem(fmu_path):
    from fmpy.validation import validate_fmu

    problems = validate_fmu(str(fmu_path))
    assert problems == []


def test_zip_entries_use_forward_slashes_and_no_dot_prefix(fmu_path):
    with zipfile.ZipFile(fmu_path) as z:
        names = z.namelist()
    for n in names:
        assert "\\" not in n, n
        assert not n.startswith("./") and not n.startswith("/"), n
    for required in ("modelDescription.xml", *BINARIES.values(), "documentation/index.html", "resources/vehicle.json"):
        assert required in names, required


#: The platforms the FMU ships (manual, "Platforms"): binaries/<platform>/<modelIdentifier>.<ext>.
BINARIES = {"linux64": "binaries/linux64/HypersonicVehicle.so", "win64": "binaries/win64/HypersonicVehicle.dll"}

#: A lean binary: the FMU is at most 4 MB, the manual and the full-rate reference results
#: included. Stripped, the two libraries deflate to about 1.95 MB together; with its debug info
#: the linux64 library alone deflates to about 3.75 MB (manual, "Platforms").
MAX_FMU_BYTES = 4 * 1024 * 1024


def test_fmu_ships_linux64_and_win64(fmu_path):
    with zipfile.ZipFile(fmu_path) as z:
        names = set(z.namelist())
    for platform, entry in BINARIES.items():
        assert entry in names, f"no {platform} binary ({entry}) in {fmu_path}"
    assert sorted(n.split("/")[1] for n in names if n.startswith("binaries/") and not n.endswith("/")) == sorted(
        BINARIES
    )


def test_fmpy_info_lists_both_platforms(fmu_path):
    r = subprocess.run([_fmpy_cli(), "info", str(fmu_path)], capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    platforms = next(line for line in r.stdout.splitlines() if "Platforms" in line)
    assert "linux64" in platforms and "win64" in platforms, r.stdout


def test_fmu_is_at_most_4_mib(fmu_path):
    size = fmu_path.stat().st_size
    assert size <= MAX_FMU_BYTES, f"{fmu_path} is {size} bytes"


def elf_section_names(data: bytes) -> list:
    """Section names of a little-endian ELF64 file (System V gABI, "ELF Header", "Sections")."""
    assert data[:4] == b"\x7fELF" and data[4] == 2 and data[5] == 1, "not a little-endian ELF64"
    (shoff,) = struct.unpack_from("<Q", data, 0x28)
    shentsize, shnum, shstrndx = struct.unpack_from("<HHH", data, 0x3A)

    def header(i):  # sh_name, sh_offset, sh_size
        base = shoff + i * shentsize
        return (struct.unpack_from("<I", data, base)[0], *struct.unpack_from("<QQ", data, base + 0x18))

    _, str_off, str_size = header(shstrndx)
    strtab = data[str_off : str_off + str_size]
    return [strtab[n : strtab.index(b"\0", n)].decode() for n, _, _ in map(header, range(shnum))]


def pe_sections_and_symbol_count(data: bytes):
    """Section names and COFF symbol count of a PE image (Microsoft PE/COFF specification,
    sections 3.2 "COFF File Header", 4 "Section Table"; a name "/n" is at offset n of the
    string table that follows the symbol table)."""
    (pe,) = struct.unpack_from("<I", data, 0x3C)
    assert data[pe : pe + 4] == b"PE\0\0", "not a PE image"
    (n_sections,) = struct.unpack_from("<H", data, pe + 6)
    symtab, n_symbols = struct.unpack_from("<II", data, pe + 12)
    (opt_size,) = struct.unpack_from("<H", data, pe + 20)
    strtab = symtab + 18 * n_symbols
    names = []
    for i in range(n_sections):
        raw = data[pe + 24 + opt_size + 40 * i :][:8].rstrip(b"\0").decode()
        if raw.startswith("/"):
            start = strtab + int(raw[1:])
            raw = data[start : data.index(b"\0", start)].decode()
        names.append(raw)
    return names, n_symbols


def test_both_binaries_are_stripped(fmu_path):
    # Stripped: no symbol table beyond the dynamic exports, no DWARF. The debug info stays in
    # dist/debug/<platform>/, named by the .gnu_debuglink section (packaging/build_fmu.py).
    with zipfile.ZipFile(fmu_path) as z:
        so = z.read(BINARIES["linux64"])
        dll = z.read(BINARIES["win64"])
    elf = elf_section_names(so)
    assert ".dynsym" in elf and ".gnu_debuglink" in elf, elf
    assert ".symtab" not in elf, elf
    assert not [n for n in elf if n.startswith(".debug")], elf
    pe, n_symbols = pe_sections_and_symbol_count(dll)
    assert ".text" in pe and ".edata" in pe and ".gnu_debuglink" in pe, pe
    assert n_symbols == 0, f"{n_symbols} COFF symbols"
    assert not [n for n in pe if n.startswith(".debug")], pe


def test_fmi3_function_list_is_the_standards():
    # FMI 3.0 fmi3Functions.h: 64 common and Co-Simulation functions, 10 of Model Exchange and
    # fmi3ActivateModelPartition of Scheduled Execution (answering that they are not provided).
    assert len(fmi3_functions()) == len(set(fmi3_functions())) == 75


def test_shared_library_exports_exactly_the_fmi2_and_fmi3_symbols(so_path):
    nm = shutil.which("nm")
    if nm is None:
        pytest.fail("nm (binutils) is required by this test")
    out = subprocess.run([nm, "-D", "--defined-only", str(so_path)], check=True, capture_output=True, text=True).stdout
    # Each line: address, type, name. Keep what the dynamic linker could bind (code and data).
    exported = sorted(
        line.split()[-1] for line in out.splitlines() if len(line.split()) == 3 and line.split()[1] in "TtDdBbRrVvWwi"
    )
    assert exported == sorted(FMI2_CS_FUNCTIONS + fmi3_functions())


def test_types_platform_and_version(lib):
    assert lib.fmi2GetTypesPlatform() == b"default"
    assert lib.fmi2GetVersion() == b"2.0"


def test_capability_flags_are_what_the_harness_exercises(md):
    cs = md.coSimulation
    # What the XML declares, this suite tests: state get/set, serialization, variable steps.
    assert cs.canGetAndSetFMUstate and cs.canSerializeFMUstate
    assert cs.canHandleVariableCommunicationStepSize
    # Directional derivatives: tests/feedthrough.rs.
    assert cs.providesDirectionalDerivative
    # What it does not declare returns fmi2Error (test_misuse.py).
    assert not cs.canInterpolateInputs


def _by_type(md, kind):
    return [v for v in md.modelVariables if v.type == kind]


GETTERS = {"Real": "get_real", "Integer": "get_integer", "Boolean": "get_boolean", "String": "get_string"}


def _read_each(inst, md):
    """Reads every variable on its own (one call per value reference) and all of a type at once;
    asserts both give fmi2OK and the same values. Returns name -> value."""
    values = {}
    for kind, getter in GETTERS.items():
        vars_ = _by_type(md, kind)
        s, together = getattr(inst, getter)([v.valueReference for v in vars_])
        assert s == capi.OK, (kind, inst.log.text())
        for v, joint in zip(vars_, together):
            s, (alone,) = getattr(inst, getter)([v.valueReference])
            assert s == capi.OK, (v.name, inst.log.text())
            same = alone == joint or (kind == "Real" and math.isnan(alone) and math.isnan(joint))
            assert same, v.name
            values[v.name] = alone
    return values


def _xml_start(v):
    if v.type == "Real":
        return float(v.start)
    if v.type == "Integer":
        return int(v.start)
    if v.type == "Boolean":
        return int(v.start in ("true", "1"))
    return v.start


def test_every_variable_reads_back_in_initialization_mode_and_after_a_step(make, md):
    inst = make()
    assert inst.c
    assert inst.setup() == capi.OK
    assert inst.enter_init() == capi.OK
    in_init = _read_each(inst, md)
    assert len(in_init) == len(md.modelVariables)
    assert inst.exit_init() == capi.OK
    assert inst.step(float(md.defaultExperiment.stepSize)) == capi.OK
    after = _read_each(inst, md)
    assert len(after) == len(md.modelVariables)
    for v in md.modelVariables:
        if v.type == "Real":
            assert math.isfinite(after[v.name]), v.name


def test_parameter_and_input_start_values_read_back_equal_to_the_xml(make, md):
    inst = make()
    inst.setup()
    assert inst.enter_init() == capi.OK
    values = _read_each(inst, md)
    checked = 0
    for v in md.modelVariables:
        if v.causality in ("parameter", "input") and v.start is not None:
            # Exact equality: the XML start is the only source of the value (build.rs table).
            assert values[v.name] == _xml_start(v), v.name
            checked += 1
    # modelDescription.xml: 25 parameters and 7 inputs, each with a start value.
    assert checked == sum(1 for v in md.modelVariables if v.causality in ("parameter", "input"))
    assert checked > 0


def test_simulate_fmu_default_experiment_cosimulation(fmu_path, md):
    from fmpy import simulate_fmu

    de = md.defaultExperiment
    result = simulate_fmu(str(fmu_path), fmi_type="CoSimulation", output_interval=float(de.stepSize))
    t = result["time"]
    assert t[0] == pytest.approx(float(de.startTime))
    assert t[-1] == pytest.approx(float(de.stopTime))
    # One row per communication point of the default experiment (start included).
    n_steps = round((float(de.stopTime) - float(de.startTime)) / float(de.stepSize))
    assert len(t) == n_steps + 1
    outputs = [v.name for v in md.modelVariables if v.causality == "output"]
    for name in outputs:
        assert name in result.dtype.names
        col = result[name]
        assert all(math.isfinite(x) for x in col), name


def _fmpy_cli():
    import pathlib
    import sys

    exe = pathlib.Path(sys.executable).with_name("fmpy")
    if not exe.exists():
        pytest.fail(f"the fmpy command line ({exe}) is missing from the venv")
    return str(exe)


def test_fmpy_cli_validate_prints_no_problem(fmu_path):
    r = subprocess.run([_fmpy_cli(), "validate", str(fmu_path)], capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "No problems found." in r.stdout


def test_fmpy_cli_simulate_default_experiment(fmu_path, md, tmp_path):
    out = tmp_path / "result.csv"
    r = subprocess.run(
        [_fmpy_cli(), "simulate", "--interface-type", "CoSimulation", str(fmu_path), "--output-file", str(out)],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert r.returncode == 0, r.stdout + r.stderr
    lines = out.read_text().splitlines()
    header = lines[0].replace('"', "").split(",")
    assert header[0] == "time"
    last_time = float(lines[-1].split(",")[0])
    assert last_time == pytest.approx(float(md.defaultExperiment.stopTime))


#: The shipped reference results were produced by this very FMU with the shipped inputs, and the
#: CSV holds repr() of each double (exact round trip): agreement to the last bits is expected; the
#: margin allows libm differences if the suite runs on another CPU than the packaging did.
REF_REL_TOL = 1e-12

CROSSCHECK = "documentation/crosscheck/HypersonicVehicle"


def test_shipped_reference_results_reproduce(fmu_path, unzip_dir):
    import numpy as np
    from fmpy import simulate_fmu
    from fmpy.util import read_csv

    ref_csv = unzip_dir / f"{CROSSCHECK}_ref.csv"
    if not ref_csv.exists():
        pytest.skip("FMU packaged with --no-reference: no reference results inside")
    opts = dict(line.split(", ") for line in (unzip_dir / f"{CROSSCHECK}_ref.opt").read_text().splitlines() if line)
    ref = read_csv(str(ref_csv))
    inputs = read_csv(str(unzip_dir / f"{CROSSCHECK}_in.csv"))
    result = simulate_fmu(
        str(fmu_path),
        fmi_type="CoSimulation",
        start_time=float(opts["StartTime"]),
        stop_time=float(opts["StopTime"]),
        output_interval=float(opts["StepSize"]),
        input=inputs,
        output=[n for n in ref.dtype.names if n != "time"],
    )
    assert len(result) == len(ref)
    for name in ref.dtype.names:
        np.testing.assert_allclose(result[name], ref[name], rtol=REF_REL_TOL, atol=0.0, err_msg=name)


def _table_rows(page: str) -> list:
    """The text of each table row's cells of an HTML page."""
    import html.parser

    class Rows(html.parser.HTMLParser):
        def __init__(self):
            super().__init__()
            self.rows, self.cell = [], None

        def handle_starttag(self, tag, attrs):
            if tag == "tr":
                self.rows.append([])
            elif tag in ("td", "th"):
                self.cell = []

        def handle_endtag(self, tag):
            if tag in ("td", "th") and self.cell is not None and self.rows:
                self.rows[-1].append("".join(self.cell).strip())
                self.cell = None

        def handle_data(self, data):
            if self.cell is not None:
                self.cell.append(data)

    parser = Rows()
    parser.feed(page)
    return parser.rows


def test_documentation_is_the_manual_and_lists_every_variable_with_its_unit(unzip_dir, md):
    doc = unzip_dir / "documentation"
    entry = (doc / "index.html").read_text()
    # The entry page is the manual's: it links the model pages and the interface reference.
    for page in ("interface.html", "model/index.html", "bibliography.html"):
        assert f'href="{page}' in entry, page
        assert (doc / page).is_file(), page
    rows = {r[0]: r for r in _table_rows((doc / "interface.html").read_text()) if r}
    for v in md.modelVariables:
        assert v.name in rows, v.name
        if v.unit:
            assert rows[v.name][3].split(" (")[0] == v.unit, (v.name, v.unit, rows[v.name])


def test_documentation_ships_no_file_twice(unzip_dir):
    # The manual's pictures of the linear studies page are taken from linear/, not copied into
    # _images/ as well (scripts/docs_build.py): each byte of documentation/ counts against the
    # size limit above.
    seen: dict[bytes, str] = {}
    for p in sorted((unzip_dir / "documentation").rglob("*")):
        if p.is_file() and p.stat().st_size > 1024:
            rel = str(p.relative_to(unzip_dir))
            assert p.read_bytes() not in seen, f"{rel} is the same file as {seen.get(p.read_bytes())}"
            seen[p.read_bytes()] = rel


def test_reference_results_at_the_default_experiments_step(unzip_dir, md):
    opts = dict(line.split(", ") for line in (unzip_dir / f"{CROSSCHECK}_ref.opt").read_text().splitlines() if line)
    assert float(opts["StepSize"]) == float(md.defaultExperiment.stepSize)
