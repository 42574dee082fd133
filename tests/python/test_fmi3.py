"""The FMI 3.0 FMUs (dist/fmi3/, packaging/fmi3_package.py) against the FMI 2.0 ones they are
derived from: fmpy's validation, the two descriptions of one declaration, the default experiment
and the closed loop bit for bit through fmpy's FMI 3.0 slave, the archive (platforms, size), and
wrong calls through the raw C API (ctypes: NULLs, foreign pointers, call sequences).

The closed loop runs in fmpy and in ecospy (whose importer, fmi4c, reads FMI 3.0 too).

Needs the FMUs of packaging/build_fmu.py and packaging/build_autopilot_fmu.py.
"""

import ctypes
import xml.etree.ElementTree as ET
import zipfile
from ctypes import POINTER, c_bool, c_char_p, c_double, c_size_t, c_uint32, c_void_p

import closed_loop as cl
import numpy as np
import pytest

import scenario
import system_descriptions as system

DIST = cl.DIST
PAIRS = {
    "HypersonicVehicle": (DIST / "HypersonicVehicle.fmu", DIST / "fmi3" / "HypersonicVehicle.fmu"),
    "HypersonicAutopilot": (DIST / "HypersonicAutopilot.fmu", DIST / "fmi3" / "HypersonicAutopilot.fmu"),
}
#: The shift of each FMI 2.0 type's value references in FMI 3.0 (fmi_vars::fmi3::BASE) and the
#: FMI 3.0 type it becomes.
BASE = {
    "Real": ("Float64", 0),
    "Integer": ("Int32", 100_000),
    "Boolean": ("Boolean", 200_000),
    "String": ("String", 300_000),
}
MAX_FMU_BYTES = 4 * 1024 * 1024
OK, ERROR = 0, 3


@pytest.fixture(scope="module", autouse=True)
def fmus():
    for pair in PAIRS.values():
        for f in pair:
            if not f.is_file():
                pytest.fail(f"{f} not found: run packaging/build_fmu.py and packaging/build_autopilot_fmu.py first")


def description(fmu):
    with zipfile.ZipFile(fmu) as z:
        return ET.fromstring(z.read("modelDescription.xml"))


@pytest.mark.parametrize("model", list(PAIRS))
def test_fmi3_fmu_validates(model):
    from fmpy.validation import validate_fmu

    assert validate_fmu(str(PAIRS[model][1])) == []


@pytest.mark.parametrize("model", list(PAIRS))
def test_one_declaration_both_standards(model):
    """Every FMI 2.0 variable is in the FMI 3.0 description: a scalar by its name, an element k
    of an array `<base>_k` at position k; same type, causality, variability, start and unit; the
    value references those of fmi_vars::fmi3 (FMI 2.0's shifted per type, an array on its first
    element's); the GUID the instantiation token; every output an Output."""
    md2, md3 = (description(f) for f in PAIRS[model])
    assert md3.get("fmiVersion") == "3.0" and md3.get("instantiationToken") == md2.get("guid")
    vars3 = {v.get("name"): v for v in md3.find("ModelVariables")}
    seen = set()
    for sv in md2.find("ModelVariables").iter("ScalarVariable"):
        name, ty_el = sv.get("name"), sv[0]
        ty3, base = BASE[ty_el.tag]
        vr2 = int(sv.get("valueReference"))
        v3, k = vars3.get(name), 0
        if v3 is None:
            stem, _, idx = name.rpartition("_")
            v3, k = vars3[stem], int(idx) - 1
            assert v3.find("Dimension") is not None, name
        seen.add(v3.get("name"))
        assert v3.tag == ty3, name
        assert int(v3.get("valueReference")) + k == vr2 + base, name
        for a in ("causality", "variability", "initial"):
            assert v3.get(a) == sv.get(a), (name, a)
        assert v3.get("unit") == ty_el.get("unit") and v3.get("displayUnit") == ty_el.get("displayUnit"), name
        start2 = ty_el.get("start")
        if ty3 == "String":
            start3 = None if v3.find("Start") is None else v3.find("Start").get("value")
        else:
            start3 = None if v3.get("start") is None else v3.get("start").split()[k]
        assert start3 == start2, name
    assert seen | {"time"} == set(vars3)
    outputs = {int(o.get("valueReference")) for o in md3.find("ModelStructure").iter("Output")}
    assert outputs == {int(v.get("valueReference")) for v in vars3.values() if v.get("causality") == "output"}


def test_default_experiment_fmi3_equals_fmi2_bit_for_bit():
    """The default scenario (scripts/scenario.py: the 1 deg doublet, its step) through fmpy's
    FMI 2.0 and FMI 3.0 slaves: every recorded output equal to the last bit."""
    from fmpy import simulate_fmu

    fmi2, fmi3 = PAIRS["HypersonicVehicle"]
    r2, _, _ = scenario.simulate(fmi2)
    # FMI 3.0 names: an element `<base>_k` of an array is column k - 1 of `<base>`.
    names3 = {v.get("name") for v in description(fmi3).find("ModelVariables")}
    where = {
        n: (n, None) if n in names3 else (n.rpartition("_")[0], int(n.rpartition("_")[2]) - 1)
        for n in scenario.REFERENCE_OUTPUTS
    }
    start, stop, step = scenario.default_experiment(fmi3)
    r3 = simulate_fmu(
        str(fmi3),
        fmi_type="CoSimulation",
        start_time=start,
        stop_time=stop,
        output_interval=step,
        input=scenario.doublet_input(start, stop),
        output=sorted({w[0] for w in where.values()}),
    )
    assert len(r2) == len(r3) == 2001
    assert np.array_equal(r2["time"], r3["time"])
    for name, (name3, k) in where.items():
        col = np.ascontiguousarray(r3[name3] if k is None else r3[name3][:, k])
        assert np.ascontiguousarray(r2[name]).tobytes() == col.tobytes(), name


def test_closed_loop_of_the_fmi3_fmus_equals_fmi2():
    """The two FMI 3.0 FMUs in the fmpy master loop of scripts/closed_loop.py: the 100 ft climb
    of the FMI 2.0 pair (test_closed_loop.py), bit for bit."""
    t2, dh2, m2 = cl.fmpy_loop(20.0, 0.01)
    t3, dh3, m3 = cl.fmpy_loop(20.0, 0.01, cl.VEHICLE3, cl.AUTOPILOT3)
    assert np.array_equal(t2, t3)
    assert dh2.tobytes() == dh3.tobytes() and m2.tobytes() == m3.tobytes()
    assert dh3[-1] > 1.0, "the climb is under way"


def ecos_loop(vehicle, autopilot, seconds, step):
    """The closed loop of scripts/system_descriptions.py (its connections and settings) built as
    an ecospy structure of the two FMUs given, stepped one step at a time: (t, altitude)."""
    from ecospy import EcosSimulation, EcosSimulationStructure

    settings = system.parameters(system.vehicle_trim(cl.VEHICLE))
    rows = []
    with EcosSimulationStructure() as ss:
        ss.add_model("vehicle", str(vehicle))
        ss.add_model("autopilot", str(autopilot))
        for a, x, b, y in system.connections():
            ss.make_real_connection(f"{a}::{x}", f"{b}::{y}")
        ss.add_parameter_set("loop", {f"{c}::{v}": val for (c, v), val in settings.items()})
        with EcosSimulation(structure=ss, step_size=step) as sim:
            sim.init(parameter_set="loop")
            rows.append((0.0, sim.get_real("vehicle::altitude")))
            for k in range(int(round(seconds / step))):
                sim.step()
                rows.append(((k + 1) * step, sim.get_real("vehicle::altitude")))
            sim.terminate()
    return np.array(rows)


def test_closed_loop_of_the_fmi3_fmus_in_ecos_equals_fmi2():
    """ecospy's FMI 3.0 import runs the two FMI 3.0 FMUs: the same climb as the FMI 2.0 pair in
    the same structure, bit for bit (the vehicle started: its altitude is the trim's, not 0)."""
    r2 = ecos_loop(cl.VEHICLE, cl.AUTOPILOT, 20.0, 0.01)
    r3 = ecos_loop(cl.VEHICLE3, cl.AUTOPILOT3, 20.0, 0.01)
    assert r2.shape == r3.shape == (2001, 2)
    assert r2.tobytes() == r3.tobytes()
    assert r3[0, 1] == pytest.approx(system.vehicle_trim(cl.VEHICLE)["altitude"])
    assert r3[-1, 1] - r3[0, 1] > 1.0, "the climb is under way"


@pytest.mark.parametrize("model", list(PAIRS))
def test_fmi3_archive_platforms_and_size(model):
    fmu = PAIRS[model][1]
    with zipfile.ZipFile(fmu) as z:
        names = set(z.namelist())
    assert {f"binaries/x86_64-linux/{model}.so", f"binaries/x86_64-windows/{model}.dll"} <= names
    assert not any(n.startswith("binaries/linux64") or n.startswith("binaries/win64") for n in names)
    assert fmu.stat().st_size <= MAX_FMU_BYTES


# ---- wrong calls through the raw C API ----

LOG = ctypes.CFUNCTYPE(None, c_void_p, ctypes.c_int, c_char_p, c_char_p)


@pytest.fixture(scope="module")
def lib(tmp_path_factory):
    d = tmp_path_factory.mktemp("fmi3")
    with zipfile.ZipFile(PAIRS["HypersonicVehicle"][1]) as z:
        z.extractall(d)
    so = ctypes.CDLL(str(d / "binaries" / "x86_64-linux" / "HypersonicVehicle.so"))
    so.fmi3InstantiateCoSimulation.restype = c_void_p
    so.fmi3InstantiateCoSimulation.argtypes = [c_char_p, c_char_p, c_char_p, c_bool, c_bool, c_bool, c_bool]
    so.fmi3InstantiateCoSimulation.argtypes += [POINTER(c_uint32), c_size_t, c_void_p, LOG, c_void_p]
    for f in ("fmi3EnterInitializationMode", "fmi3ExitInitializationMode", "fmi3GetFloat64", "fmi3DoStep"):
        getattr(so, f).restype = ctypes.c_int
    so.fmi3FreeInstance.argtypes = [c_void_p]
    so.resources = str(d / "resources") + "/"
    so.token = description(PAIRS["HypersonicVehicle"][1]).get("instantiationToken")
    return so


class Instance:
    def __init__(self, lib):
        self.lib, self.messages = lib, []
        self.cb = LOG(lambda env, status, cat, msg: self.messages.append(msg.decode()))
        self.c = lib.fmi3InstantiateCoSimulation(
            b"misuse",
            lib.token.encode(),
            lib.resources.encode(),
            False,
            False,
            False,
            False,
            None,
            0,
            None,
            self.cb,
            None,
        )
        assert self.c

    def init(self):
        lib = self.lib
        assert (
            lib.fmi3EnterInitializationMode(c_void_p(self.c), False, c_double(0), c_double(0), False, c_double(0)) == OK
        )
        assert lib.fmi3ExitInitializationMode(c_void_p(self.c)) == OK

    def free(self):
        self.lib.fmi3FreeInstance(self.c)


def test_fmi3_null_arguments_are_errors_with_a_message(lib):
    i = Instance(lib)
    i.init()
    c = c_void_p(i.c)
    assert lib.fmi3GetFloat64(c, None, c_size_t(1), None, c_size_t(1)) == ERROR
    flag, t = c_bool(), c_double()
    assert (
        lib.fmi3DoStep(c, c_double(0), c_double(0.01), False, None, ctypes.byref(flag), None, ctypes.byref(t)) == ERROR
    )
    assert any("is NULL" in m for m in i.messages), i.messages
    done = (c_bool(), c_bool(), c_bool(), c_double())
    args = [ctypes.byref(x) for x in done]
    assert lib.fmi3DoStep(c, c_double(0), c_double(0.01), False, *args) == OK, i.messages
    assert done[3].value == 0.01 and not done[2].value
    i.free()


def test_fmi3_foreign_and_null_instances_are_refused(lib):
    junk = ctypes.create_string_buffer(64)
    out = c_double()
    vr = c_uint32(0)
    assert (
        lib.fmi3GetFloat64(ctypes.cast(junk, c_void_p), ctypes.byref(vr), c_size_t(1), ctypes.byref(out), c_size_t(1))
        == ERROR
    )
    assert lib.fmi3GetFloat64(None, ctypes.byref(vr), c_size_t(1), ctypes.byref(out), c_size_t(1)) == ERROR
    lib.fmi3FreeInstance(None)
    lib.fmi3FreeInstance(ctypes.cast(junk, c_void_p))
