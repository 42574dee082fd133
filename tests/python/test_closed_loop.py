"""The closed loop across FMI masters: HypersonicVehicle (sas_enabled = false) with the
HypersonicAutopilot FMU, commanded to climb 100 ft at Mach 8, 85 000 ft, in an fmpy master loop,
libcosimpy (dist/OspSystemStructure.xml), ecospy (dist/HypersonicClosedLoop.ssp) and an
fmucontainer built with -sequential; each against the vehicle's built-in autopilot (the same
control law, `autopilot_law`, run inside the vehicle). scripts/closed_loop.py runs the masters.

Needs dist/HypersonicAutopilot.fmu and the system descriptions (packaging/build_autopilot_fmu.py).
"""

import functools

import closed_loop as cl
import numpy as np
import pytest

SECONDS = 60.0
STEP = 0.01

#: Mach held within this of 8 over the run: the built-in autopilot's own excursion in this
#: manoeuvre is 0.0031 (the airspeed loop at 0.1 /s lets the climb trade speed for a while).
MACH_BAND = 0.01
#: The climb reaches the command: 100 ft commanded; the law's altitude loop (0.05 rad/s) with
#: its integrator overshoots it: 128.3 ft after 60 s (built-in, fmpy, libcosim, ecos, container
#: alike, scripts/closed_loop.py with the vehicle of main at cac95bd; 119.7 ft with 39e23ad's vehicle, whose
#: trim differed). The band takes the overshoot of either, not a climb that stalls or runs on.
CLIMB_RANGE_FT = (90.0, 140.0)
#: Largest altitude difference from the built-in autopilot explained by co-simulation. The
#: built-in law acts on the continuous state; a master holds the controller's output over a
#: communication step h (zero-order hold: fmpy loop and sequential container, 0.0184 m at
#: h = 0.01 s, 0.0092 m at h/2) and the Jacobi masters (libcosim, ecos) also feed the vehicle the
#: controller's output of the previous step (one-step delay: 0.0554 m at h, 0.0277 m at h/2;
#: `scripts/closed_loop.py --halve`). Both halve with the step (ratios 0.501 and 0.500), so they
#: are first-order step effects; the bound is twice the largest at h = 0.01 s.
COSIM_DEVIATION_M = 0.11
#: Masters of the same scheme agree closer than the schemes differ (0.0315 m): measured at
#: h = 0.01 s, ecos and libcosim 2.5e-6 m apart (ecos accumulates t += h, so its communication
#: points drift from k h by round-off), the container and the fmpy loop 1.14e-3 m (the container
#: initializes the vehicle before the autopilot's first output reaches it, as it warns, so its
#: first step flies with zero increments). The bound is three times the larger.
SAME_SCHEME_M = 0.0035


@functools.cache
def run(master: str, step: float = STEP):
    return cl.MASTERS[master](SECONDS, step)


@pytest.fixture(scope="module", autouse=True)
def fmus():
    for f in (cl.VEHICLE, cl.AUTOPILOT, cl.SSP, cl.OSP):
        if not f.is_file():
            pytest.fail(f"{f} not found: run packaging/build_fmu.py and packaging/build_autopilot_fmu.py first")


def test_autopilot_fmu_validates():
    from fmpy.validation import validate_fmu

    assert validate_fmu(str(cl.AUTOPILOT)) == []


def test_autopilot_default_references_are_the_vehicle_trim():
    """The autopilot's reference_* start values are the vehicle's default trim (to 1e-6 rad and
    1e-3 m/s, the precision written in its modelDescription.xml); the system descriptions set
    them from the vehicle FMU anyway."""
    from fmpy import read_model_description

    start = {
        v.name: float(v.start) for v in read_model_description(str(cl.AUTOPILOT)).modelVariables if v.start is not None
    }
    trim = cl.system.vehicle_trim(cl.VEHICLE)
    assert abs(start["reference_alpha"] - trim["alpha"]) < 1e-6
    assert abs(start["reference_velocity"] - trim["velocity"]) < 1e-3
    assert start["reference_altitude"] == trim["altitude"]


@pytest.mark.parametrize("master", list(cl.MASTERS))
def test_closed_loop_climbs_and_holds_mach_8(master):
    t, dh, mach = run(master)
    assert t[-1] == pytest.approx(SECONDS, abs=STEP / 2)
    assert CLIMB_RANGE_FT[0] < dh[-1] / 0.3048 < CLIMB_RANGE_FT[1], dh[-1] / 0.3048
    assert np.max(np.abs(mach - 8.0)) < MACH_BAND


@pytest.mark.parametrize("master", [m for m in cl.MASTERS if m != "built-in autopilot"])
def test_closed_loop_matches_the_builtin_autopilot(master):
    assert cl.deviation(run(master), run("built-in autopilot")) < COSIM_DEVIATION_M


def test_masters_of_one_scheme_agree():
    """Zero-order hold (fmpy loop, sequential container) and one-step delay (libcosim, ecos)."""
    zoh = cl.deviation(run("fmucontainer -sequential"), run("fmpy loop"))
    delay = cl.deviation(run("ecospy"), run("libcosimpy"))
    print(f"container vs fmpy loop {zoh:.3e} m, ecos vs libcosim {delay:.3e} m")
    assert zoh < SAME_SCHEME_M and delay < SAME_SCHEME_M


def test_the_deviation_is_a_step_effect():
    """Halving the step halves the deviation from the built-in autopilot (first order in h):
    what is left at h is the co-simulation's hold and delay, not a different control law."""
    for master in ("fmpy loop", "libcosimpy"):
        full = cl.deviation(run(master), run("built-in autopilot"))
        half = cl.deviation(run(master, STEP / 2), run("built-in autopilot", STEP / 2))
        assert 0.4 < half / full < 0.6, (master, full, half)


def test_autopilot_state_round_trips_through_serialization():
    """The autopilot's integrators come back from a serialized FMU state (fmpy's FMU2Slave):
    after restoring, the same inputs and step give bit-identical outputs."""
    a = cl.Slave(cl.AUTOPILOT, "autopilot")
    try:
        a.fmu.enterInitializationMode()
        a.fmu.exitInitializationMode()
        a.set({"command_delta_altitude": cl.system.CLIMB_M, "velocity": 2390.0})
        a.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.5)
        names = cl.system.CONTROLS + ["velocity_error_integral", "altitude_error_integral"]
        saved = a.fmu.serializeFMUstate(a.fmu.getFMUstate())
        a.fmu.doStep(currentCommunicationPoint=0.5, communicationStepSize=0.5)
        after = a.get(names)
        state = a.fmu.deSerializeFMUstate(saved)
        a.fmu.setFMUstate(state)
        a.fmu.freeFMUstate(state)
        a.fmu.doStep(currentCommunicationPoint=0.5, communicationStepSize=0.5)
        assert a.get(names) == after
        assert after["altitude_error_integral"] == 10.0 * 1.0  # the 10 m band for 1 s
    finally:
        a.free()


def test_ssp_names_its_master_for_omsimulator():
    """OMSimulator takes the system's type and step only from its vendor annotation
    (OMSimulatorLib, Model::getSystemType and SystemWC::importFromSSD_SimulationInformation): the
    shipped SSD carries it as the system's last child, with the step the FMUs are run at; and
    its default experiment carries OMSimulator's result settings (without them OMSimulator
    warns of "wrong/deprecated content", Model::importFromSnapshot)."""
    import xml.etree.ElementTree as ET
    import zipfile

    with zipfile.ZipFile(cl.SSP) as z:
        root = ET.fromstring(z.read("SystemStructure.ssd"))
    ns = {
        "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
        "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
        "oms": cl.system.OMS_NAMESPACE,
    }
    sys_node = root.find("ssd:System", ns)
    last = list(sys_node)[-1]
    assert last.tag == f"{{{ns['ssd']}}}Annotations"
    ann = last.find("ssc:Annotation", ns)
    assert ann.get("type") == "org.openmodelica"
    master = ann.find("oms:Annotations/oms:SimulationInformation/oms:FixedStepMaster", ns)
    assert master.get("description") == "oms-ma"
    assert float(master.get("stepSize")) == STEP
    experiment = root.find("ssd:DefaultExperiment", ns)
    info = experiment.find("ssd:Annotations/ssc:Annotation/oms:Annotations/oms:SimulationInformation", ns)
    assert experiment.find("ssd:Annotations/ssc:Annotation", ns).get("type") == "org.openmodelica"
    assert info.get("resultFile") == "HypersonicClosedLoop_res.mat"
