"""Misuse suite: wrong calls through the raw C API (ctypes, so NULLs and garbage get through).

Each case asserts the returned status (fmi2Error, or NULL from fmi2Instantiate), the logged
message, that the process lives, and that the instance is unharmed: every value reads back as
before the wrong call, and continuing legally (step on, or initialize and step) gives bit for
bit what an instance that never saw the wrong call gives.
"""

import ctypes
import math
import shutil
import struct
from ctypes import POINTER, byref, c_char_p, c_int, c_size_t

import pytest

import capi
from capi import DISCARD, ERROR, OK

ILLEGAL = "illegal call sequence"
H = capi.DEFAULT_STEP_S
STEPS_BEFORE = 3  # steps taken before a "stepping" case


# ---- phases an instance is prepared into ----


def prepare(make, phase):
    inst = make()
    assert inst.c, inst.log.text()
    if phase == "instantiated":
        pass
    elif phase == "init":
        assert inst.setup() == OK and inst.enter_init() == OK
    elif phase in ("stepping", "terminated"):
        inst.initialize()
        for _ in range(STEPS_BEFORE):
            assert inst.step(H) == OK, inst.log.text()
        if phase == "terminated":
            assert inst.lib.fmi2Terminate(inst.c) == OK
    else:
        raise ValueError(phase)
    return inst


def continue_legally(inst, phase):
    """Legal calls after the rejected one; each must succeed. Returns the final snapshot."""
    if phase == "instantiated":
        inst.initialize()
    elif phase == "init":
        assert inst.exit_init() == OK, inst.log.text()
    elif phase == "terminated":
        assert inst.lib.fmi2Reset(inst.c) == OK, inst.log.text()
        inst.initialize()
    for _ in range(2):
        assert inst.step(H) == OK, inst.log.text()
    return inst.snapshot()


# ---- helpers the cases use ----

vr = capi.vr


def n_of(md, kind):
    return sum(1 for v in md.modelVariables if v.type == kind)


def blob(inst):
    """The serialized bytes of the instance's current state (legal calls only)."""
    s, st = inst.get_state()
    assert s == OK
    s, data = inst.serialize(st)
    assert s == OK
    assert inst.free_state(st) == (OK, None)
    return data


def foreign(data, fix_checksum):
    """The state with its GUID patched (first hex digit changed), as another FMU would write it.
    Layout (state_io.rs): magic[8], version u32, guid_len u32, guid, ..., checksum u64."""
    b = bytearray(data)
    glen = struct.unpack_from("<I", b, 12)[0]
    assert glen > 2 and b[16] == ord("{")
    b[17] = ord("0") if b[17] != ord("0") else ord("1")
    if fix_checksum:
        struct.pack_into("<Q", b, len(b) - 8, capi.fnv1a64(bytes(b[:-8])))
    return bytes(b)


def do_step(inst, t, h):
    return inst.lib.fmi2DoStep(inst.c, t, h, 1)


def status_call(inst, func, kind, ctype):
    v = ctype()
    return getattr(inst.lib, func)(inst.c, kind, byref(v))


def null_array(ctype):
    return ctypes.cast(None, POINTER(ctype))


# ---- the cases: (id, phase, call, expected log text) ----
# `call(inst, md)` makes the wrong call and returns its status. Expected status: fmi2Error.

CASES = [
    # unknown value references
    ("get_real_unknown_vr", "stepping", lambda i, md: i.get_real([n_of(md, "Real")])[0], "unknown value reference"),
    ("get_real_huge_vr", "stepping", lambda i, md: i.get_real([0xFFFFFFFF])[0], "unknown value reference"),
    ("set_real_unknown_vr", "stepping", lambda i, md: i.set_real([n_of(md, "Real")], [0.0]), "unknown value reference"),
    (
        "get_integer_unknown_vr",
        "stepping",
        lambda i, md: i.get_integer([n_of(md, "Integer")])[0],
        "unknown value reference",
    ),
    (
        "set_integer_unknown_vr",
        "init",
        lambda i, md: i.set_integer([n_of(md, "Integer")], [1]),
        "unknown value reference",
    ),
    (
        "get_boolean_unknown_vr",
        "stepping",
        lambda i, md: i.get_boolean([n_of(md, "Boolean")])[0],
        "unknown value reference",
    ),
    (
        "get_string_unknown_vr",
        "stepping",
        lambda i, md: i.get_string([n_of(md, "String")])[0],
        "unknown value reference",
    ),
    (
        "set_string_unknown_vr",
        "init",
        lambda i, md: i.set_string([n_of(md, "String")], ["x"]),
        "unknown value reference",
    ),
    (
        "unknown_vr_after_a_valid_one",
        "stepping",
        lambda i, md: i.set_real([vr(md, "delta_elevator"), 10**6], [0.01, 0.0]),
        "unknown value reference",
    ),
    # NULL pointers with nvr > 0
    ("get_real_null_vr", "stepping", lambda i, md: i.lib.fmi2GetReal(i.c, None, 1, (capi.fmi2Real * 1)()), "is NULL"),
    ("get_real_null_value", "stepping", lambda i, md: i.lib.fmi2GetReal(i.c, capi.vr_array([0]), 1, None), "is NULL"),
    (
        "set_real_null_value",
        "stepping",
        lambda i, md: i.lib.fmi2SetReal(i.c, capi.vr_array([vr(md, "delta_elevator")]), 1, None),
        "is NULL",
    ),
    (
        "get_integer_null_value",
        "stepping",
        lambda i, md: i.lib.fmi2GetInteger(i.c, capi.vr_array([0]), 1, None),
        "is NULL",
    ),
    (
        "set_boolean_null_vr",
        "init",
        lambda i, md: i.lib.fmi2SetBoolean(i.c, None, 1, (capi.fmi2Boolean * 1)(1)),
        "is NULL",
    ),
    (
        "get_string_null_value",
        "stepping",
        lambda i, md: i.lib.fmi2GetString(i.c, capi.vr_array([0]), 1, None),
        "is NULL",
    ),
    (
        "set_string_not_utf8",
        "init",
        lambda i, md: i.lib.fmi2SetString(i.c, capi.vr_array([0]), 1, (c_char_p * 1)(b"\xff\xfe.json")),
        "not UTF-8",
    ),
    (
        "set_string_null_element",
        "init",
        lambda i, md: i.lib.fmi2SetString(i.c, capi.vr_array([0]), 1, (c_char_p * 1)(None)),
        "is NULL",
    ),
    # setting what cannot be set
    ("set_output", "stepping", lambda i, md: i.set_real([vr(md, "altitude")], [1000.0]), "cannot set"),
    ("set_calculated_parameter", "init", lambda i, md: i.set_real([vr(md, "trim_velocity")], [2000.0]), "cannot set"),
    (
        "set_fixed_real_parameter_after_init",
        "stepping",
        lambda i, md: i.set_real([vr(md, "trim_mach")], [6.0]),
        "fixed parameter",
    ),
    (
        "set_fixed_integer_parameter_after_init",
        "stepping",
        lambda i, md: i.set_integer([vr(md, "integrator_method")], [2]),
        "fixed parameter",
    ),
    (
        "set_fixed_boolean_parameter_after_init",
        "stepping",
        lambda i, md: i.set_boolean([vr(md, "sas_enabled")], [False]),
        "fixed parameter",
    ),
    (
        "set_fixed_string_parameter_after_init",
        "stepping",
        lambda i, md: i.set_string([vr(md, "vehicle_config")], ["other.json"]),
        "fixed parameter",
    ),
    ("set_input_after_terminate", "terminated", lambda i, md: i.set_real([vr(md, "delta_elevator")], [0.01]), ILLEGAL),
    # non-finite values
    ("nan_input", "stepping", lambda i, md: i.set_real([vr(md, "delta_elevator")], [math.nan]), "not finite"),
    ("inf_input", "stepping", lambda i, md: i.set_real([vr(md, "gust_vertical_velocity")], [math.inf]), "not finite"),
    ("minus_inf_parameter_in_init", "init", lambda i, md: i.set_real([vr(md, "trim_mach")], [-math.inf]), "not finite"),
    ("nan_tunable_parameter", "stepping", lambda i, md: i.set_real([vr(md, "sas_k_q")], [math.nan]), "not finite"),
    (
        "negative_tunable_turbulence_intensity",
        "stepping",
        lambda i, md: i.set_real([vr(md, "turbulence_intensity")], [-1.0]),
        "turbulence_intensity must not be negative",
    ),
    (
        "nan_after_a_valid_input",
        "stepping",
        lambda i, md: i.set_real([vr(md, "delta_elevator"), vr(md, "delta_canard")], [0.01, math.nan]),
        "not finite",
    ),
    # fmi2DoStep arguments
    ("do_step_h_zero", "stepping", lambda i, md: do_step(i, i.t, 0.0), "must be > 0"),
    ("do_step_h_negative", "stepping", lambda i, md: do_step(i, i.t, -H), "must be > 0"),
    ("do_step_h_nan", "stepping", lambda i, md: do_step(i, i.t, math.nan), "not finite"),
    ("do_step_h_inf", "stepping", lambda i, md: do_step(i, i.t, math.inf), "not finite"),
    ("do_step_time_ahead", "stepping", lambda i, md: do_step(i, i.t + 0.5, H), "does not match"),
    ("do_step_time_behind", "stepping", lambda i, md: do_step(i, i.t - H, H), "does not match"),
    ("do_step_time_nan", "stepping", lambda i, md: do_step(i, math.nan, H), "not finite"),
    # the state machine
    ("do_step_before_init", "instantiated", lambda i, md: do_step(i, 0.0, H), ILLEGAL),
    ("do_step_in_initialization_mode", "init", lambda i, md: do_step(i, 0.0, H), ILLEGAL),
    ("do_step_after_terminate", "terminated", lambda i, md: do_step(i, i.t, H), ILLEGAL),
    ("exit_init_without_enter", "instantiated", lambda i, md: i.exit_init(), ILLEGAL),
    ("enter_init_twice", "init", lambda i, md: i.enter_init(), ILLEGAL),
    ("enter_init_after_init", "stepping", lambda i, md: i.enter_init(), ILLEGAL),
    ("exit_init_after_terminate", "terminated", lambda i, md: i.exit_init(), ILLEGAL),
    ("setup_experiment_in_init", "init", lambda i, md: i.setup(), ILLEGAL),
    ("setup_experiment_after_init", "stepping", lambda i, md: i.setup(), ILLEGAL),
    ("get_real_in_instantiated", "instantiated", lambda i, md: i.get_real([0])[0], ILLEGAL),
    ("get_string_in_instantiated", "instantiated", lambda i, md: i.get_string([0])[0], ILLEGAL),
    ("terminate_in_instantiated", "instantiated", lambda i, md: i.lib.fmi2Terminate(i.c), ILLEGAL),
    ("terminate_twice", "terminated", lambda i, md: i.lib.fmi2Terminate(i.c), ILLEGAL),
    ("cancel_step", "stepping", lambda i, md: i.lib.fmi2CancelStep(i.c), ILLEGAL),
    ("get_status_in_init", "init", lambda i, md: status_call(i, "fmi2GetStatus", capi.DO_STEP_STATUS, c_int), ILLEGAL),
    # unsupported capabilities
    (
        "set_real_input_derivatives",
        "stepping",
        lambda i, md: i.lib.fmi2SetRealInputDerivatives(
            i.c, capi.vr_array([vr(md, "delta_elevator")]), 1, (c_int * 1)(1), (capi.fmi2Real * 1)(0.1)
        ),
        "not supported",
    ),
    (
        "get_real_output_derivatives",
        "stepping",
        lambda i, md: i.lib.fmi2GetRealOutputDerivatives(
            i.c, capi.vr_array([vr(md, "altitude")]), 1, (c_int * 1)(1), (capi.fmi2Real * 1)()
        ),
        "not supported",
    ),
    # directional derivatives: of outputs with respect to inputs only (Co-Simulation)
    (
        "get_directional_derivative_of_a_parameter",
        "stepping",
        lambda i, md: i.lib.fmi2GetDirectionalDerivative(
            i.c,
            capi.vr_array([vr(md, "trim_mach")]),
            1,
            capi.vr_array([vr(md, "delta_elevator")]),
            1,
            (capi.fmi2Real * 1)(1.0),
            (capi.fmi2Real * 1)(),
        ),
        "not an output",
    ),
    (
        "get_directional_derivative_wrt_a_state",
        "stepping",
        lambda i, md: i.lib.fmi2GetDirectionalDerivative(
            i.c,
            capi.vr_array([vr(md, "lift")]),
            1,
            capi.vr_array([vr(md, "alpha")]),
            1,
            (capi.fmi2Real * 1)(1.0),
            (capi.fmi2Real * 1)(),
        ),
        "not an input",
    ),
    # status kinds that have no value of the asked type
    (
        "get_status_last_successful_time_kind",
        "stepping",
        lambda i, md: status_call(i, "fmi2GetStatus", capi.LAST_SUCCESSFUL_TIME, c_int),
        "status kind",
    ),
    (
        "get_status_kind_out_of_range",
        "stepping",
        lambda i, md: status_call(i, "fmi2GetStatus", 99, c_int),
        "status kind",
    ),
    (
        "get_real_status_do_step_kind",
        "stepping",
        lambda i, md: status_call(i, "fmi2GetRealStatus", capi.DO_STEP_STATUS, capi.fmi2Real),
        "status kind",
    ),
    (
        "get_integer_status",
        "stepping",
        lambda i, md: status_call(i, "fmi2GetIntegerStatus", capi.DO_STEP_STATUS, c_int),
        "status kind",
    ),
    (
        "get_boolean_status_pending_kind",
        "stepping",
        lambda i, md: status_call(i, "fmi2GetBooleanStatus", capi.PENDING_STATUS, c_int),
        "status kind",
    ),
    (
        "get_string_status_negative_kind",
        "stepping",
        lambda i, md: status_call(i, "fmi2GetStringStatus", -1, c_char_p),
        "status kind",
    ),
    (
        "get_boolean_status_null_value",
        "stepping",
        lambda i, md: i.lib.fmi2GetBooleanStatus(i.c, capi.TERMINATED, None),
        "is NULL",
    ),
    # FMU state
    ("set_fmu_state_null", "stepping", lambda i, md: i.set_state(None), "NULL"),
    ("set_fmu_state_not_a_state", "stepping", lambda i, md: i.set_state(i.c), "not a state"),
    ("free_fmu_state_null_pointer", "stepping", lambda i, md: i.lib.fmi2FreeFMUstate(i.c, None), "is NULL"),
    ("free_fmu_state_not_a_state", "stepping", lambda i, md: i.free_state(i.c)[0], "not a state"),
    ("get_fmu_state_null_pointer", "stepping", lambda i, md: i.lib.fmi2GetFMUstate(i.c, None), "is NULL"),
    ("serialized_size_null_size", "stepping", lambda i, md: i.lib.fmi2SerializedFMUstateSize(i.c, None, None), "NULL"),
    (
        "deserialize_garbage",
        "stepping",
        lambda i, md: i.deserialize(b"certainly not an FMU state, just some bytes" * 3)[0],
        "bad magic",
    ),
    ("deserialize_empty_looking", "stepping", lambda i, md: i.deserialize(b"\0" * 8)[0], "too short"),
    ("deserialize_truncated", "stepping", lambda i, md: i.deserialize(blob(i)[:-9])[0], "checksum"),
    (
        "deserialize_one_bit_flipped",
        "stepping",
        lambda i, md: i.deserialize(bytes([b ^ (k == 60) for k, b in enumerate(blob(i))]))[0],
        "checksum",
    ),
    (
        "deserialize_foreign_guid_unfixed",
        "stepping",
        lambda i, md: i.deserialize(foreign(blob(i), fix_checksum=False))[0],
        "checksum",
    ),
    (
        "deserialize_foreign_guid_consistent",
        "stepping",
        lambda i, md: i.deserialize(foreign(blob(i), fix_checksum=True))[0],
        "belongs to FMU",
    ),
    (
        "deserialize_null_buffer",
        "stepping",
        lambda i, md: i.lib.fmi2DeSerializeFMUstate(i.c, None, 64, byref(capi.fmi2FMUstate())),
        "is NULL",
    ),
    # logging
    (
        "unknown_log_category",
        "stepping",
        lambda i, md: i.lib.fmi2SetDebugLogging(i.c, 1, 1, (c_char_p * 1)(b"logNoSuchThing")),
        "unknown log category",
    ),
    ("set_debug_logging_null_categories", "init", lambda i, md: i.lib.fmi2SetDebugLogging(i.c, 1, 2, None), "is NULL"),
    # experiment setup
    (
        "setup_stop_before_start",
        "instantiated",
        lambda i, md: i.lib.fmi2SetupExperiment(i.c, 0, 0.0, 5.0, 1, 1.0),
        "before startTime",
    ),
    (
        "setup_nan_start",
        "instantiated",
        lambda i, md: i.lib.fmi2SetupExperiment(i.c, 0, 0.0, math.nan, 0, 0.0),
        "not finite",
    ),
    (
        "setup_negative_tolerance",
        "instantiated",
        lambda i, md: i.lib.fmi2SetupExperiment(i.c, 1, -1e-6, 0.0, 0, 0.0),
        "must be positive",
    ),
]


def _serialize_wrong_size(i, md, delta):
    s, st = i.get_state()
    assert s == OK
    n = c_size_t()
    assert i.lib.fmi2SerializedFMUstateSize(i.c, st, byref(n)) == OK
    buf = ctypes.create_string_buffer(n.value + 16)
    status = i.lib.fmi2SerializeFMUstate(i.c, st, buf, n.value + delta)
    assert i.free_state(st) == (OK, None)
    return status


CASES += [
    ("serialize_size_too_small", "stepping", lambda i, md: _serialize_wrong_size(i, md, -1), "differs from"),
    ("serialize_size_too_large", "stepping", lambda i, md: _serialize_wrong_size(i, md, 8), "differs from"),
]


@pytest.fixture(scope="module")
def references(lib, md, resource_uri):
    """Per phase: the snapshot after continuing legally from it, with no wrong call made."""
    made, out = [], {}

    def factory(**kw):
        inst = capi.Instance(lib, md, resource_uri, **kw)
        made.append(inst)
        return inst

    for phase in ("instantiated", "init", "stepping", "terminated"):
        inst = prepare(factory, phase)
        inst.snapshot()
        out[phase] = continue_legally(inst, phase)
    for inst in made:
        inst.free()
    return out


def test_the_suite_has_at_least_30_distinct_wrong_calls():
    ids = [c[0] for c in CASES]
    assert len(set(ids)) == len(ids)
    assert len(ids) >= 30


@pytest.mark.parametrize("case_id, phase, call, expect_log", CASES, ids=[c[0] for c in CASES])
def test_wrong_call_is_rejected_and_harmless(make, md, references, case_id, phase, call, expect_log):
    inst = prepare(make, phase)
    before = inst.snapshot()
    inst.log.clear()
    status = call(inst, md)
    assert status == ERROR, f"{case_id}: {capi.STATUS_NAMES[status]}; log: {inst.log.text()}"
    assert expect_log.lower() in inst.log.text().lower(), inst.log.text()
    errors = [r for r in inst.log.records if r[0] == ERROR]
    assert errors, "the rejected call logged no error"
    assert inst.snapshot() == before, "a rejected call changed a value"
    assert continue_legally(inst, phase) == references[phase]


@pytest.mark.parametrize(
    "func, args",
    [
        ("fmi2DoStep", (0.0, H, 1)),
        ("fmi2EnterInitializationMode", ()),
        ("fmi2Terminate", ()),
        ("fmi2Reset", ()),
        ("fmi2CancelStep", ()),
    ],
)
def test_null_component_is_rejected(lib, func, args):
    assert getattr(lib, func)(None, *args) == ERROR


def test_null_component_get_real_and_free(lib):
    out = (capi.fmi2Real * 1)()
    assert lib.fmi2GetReal(None, capi.vr_array([0]), 1, out) == ERROR
    lib.fmi2FreeInstance(None)  # FMI 2.0.4: a NULL component is ignored


# ---- fmi2Instantiate: wrong arguments give NULL and a logged reason ----


def _resources_with(tmp_path, config_text):
    d = tmp_path / "resources"
    d.mkdir()
    if config_text is not None:
        (d / "vehicle.json").write_text(config_text)
    return d.as_uri()


INSTANTIATE_CASES = [
    ("wrong_guid", dict(guid="{00000000-0000-0000-0000-000000000000}"), "does not match"),
    ("null_guid", dict(guid=None), "NULL"),
    ("null_instance_name", dict(name=None), "instanceName"),
    ("empty_instance_name", dict(name=""), "instanceName"),
    ("instance_name_not_utf8", dict(name=b"\xff\xfe"), "instanceName"),
    ("model_exchange", dict(fmu_type=capi.MODEL_EXCHANGE), "Co-Simulation"),
    ("fmu_type_garbage", dict(fmu_type=7), "fmuType"),
    ("resources_do_not_exist", dict(resource_uri="file:///definitely/not/here/resources"), "not a directory"),
    ("resources_http", dict(resource_uri="http://example.org/resources"), "not a file: URI"),
    ("resources_bad_percent_escape", dict(resource_uri="file:///tmp/%zz/resources"), "percent escape"),
    ("resources_remote_host", dict(resource_uri="file://elsewhere/tmp/resources"), "remote host"),
]


@pytest.mark.parametrize(
    "kwargs, expect_log", [c[1:] for c in INSTANTIATE_CASES], ids=[c[0] for c in INSTANTIATE_CASES]
)
def test_instantiate_rejects(make, kwargs, expect_log):
    inst = make(**kwargs)
    assert not inst.c
    assert expect_log.lower() in inst.log.text().lower(), inst.log.text()
    # The process lives and the next proper instance works.
    make().initialize()


def test_instantiate_rejects_resources_without_the_configuration(make, tmp_path):
    inst = make(resource_uri=_resources_with(tmp_path, None))
    assert not inst.c
    assert "cannot read" in inst.log.text()


def test_instantiate_rejects_a_broken_configuration(make, tmp_path):
    inst = make(resource_uri=_resources_with(tmp_path, "{ this is not json"))
    assert not inst.c
    assert "vehicle.json" in inst.log.text()


def test_instantiate_rejection_with_null_logger_is_silent_and_safe(make):
    inst = make(guid="{wrong}", logger=False)
    assert not inst.c


# ---- what looks odd but is allowed ----


def _run_a_little(inst):
    inst.initialize()
    for _ in range(3):
        assert inst.step(H) == OK
    return inst.snapshot()


def test_null_callbacks_work(make):
    inst = make(callbacks=False)
    assert inst.c
    assert _run_a_little(inst)["Real"] is not None


def test_null_logger_works_even_for_errors(make):
    inst = make(logger=False)
    assert inst.c
    _run_a_little(inst)
    assert inst.get_real([10**6])[0] == ERROR  # logged to nowhere, no crash
    assert inst.step(H) == OK


def test_null_resource_location_uses_the_built_in_configuration(make, resource_uri):
    a, b = make(resource_uri=None), make()
    assert a.c and b.c
    assert _run_a_little(a) == _run_a_little(b)


def test_resource_location_forms(make, tmp_path, unzip_dir):
    # file:/// with a trailing slash, and a percent-encoded path with a space in it.
    spaced = tmp_path / "dir with space" / "resources"
    shutil.copytree(unzip_dir / "resources", spaced)
    reference = _run_a_little(make())
    for uri in (spaced.as_uri(), spaced.as_uri() + "/", (unzip_dir / "resources").as_uri() + "/"):
        inst = make(resource_uri=uri)
        assert inst.c, (uri, inst.log.text())
        assert _run_a_little(inst) == reference, uri


def test_zero_length_arrays_with_null_pointers_are_fine(make):
    inst = make()
    inst.initialize()
    lib, c = inst.lib, inst.c
    for f in (
        "fmi2GetReal",
        "fmi2GetInteger",
        "fmi2GetBoolean",
        "fmi2GetString",
        "fmi2SetReal",
        "fmi2SetInteger",
        "fmi2SetBoolean",
        "fmi2SetString",
    ):
        assert getattr(lib, f)(c, None, 0, None) == OK, f
    assert lib.fmi2SetDebugLogging(c, 0, 0, None) == OK
    assert inst.step(H) == OK


def test_tunable_parameter_may_be_set_after_initialization(make, md):
    inst = make()
    inst.initialize()
    assert inst.step(H) == OK
    assert inst.set_real([vr(md, "sas_k_q")], [0.5]) == OK
    assert inst.get_real([vr(md, "sas_k_q")]) == (OK, [0.5])
    assert inst.step(H) == OK


def test_free_fmu_state_of_null_state_is_fine(make):
    inst = make()
    inst.initialize()
    assert inst.free_state(None) == (OK, None)


def test_known_log_categories_are_accepted(make, md):
    inst = make()
    cats = [c.name.encode() for c in md.logCategories]
    arr = (c_char_p * len(cats))(*cats)
    assert inst.lib.fmi2SetDebugLogging(inst.c, 1, len(cats), arr) == OK
    inst.initialize()
    assert inst.step(H) == OK


def test_status_queries_that_have_values(make):
    inst = make()
    inst.initialize()
    assert inst.step(H) == OK
    assert inst.real_status() == (OK, H)
    assert inst.boolean_status() == (OK, 0)
    v = c_int(-1)
    assert inst.lib.fmi2GetStatus(inst.c, capi.DO_STEP_STATUS, byref(v)) == OK and v.value == OK


def test_pending_status_is_discarded(make):
    """FMI 2.0.4 section 4.2.3: "If a status is required which cannot be retrieved by the slave
    it returns fmi2Discard": a synchronous FMU has no pending step (fmi2PendingStatus). Both FMUs
    answer so (the vehicle answered with a string before their policy was shared); a kind of
    another type or out of range stays an error (the cases of test_wrong_call_is_rejected...)."""
    inst = make()
    inst.initialize()
    assert inst.step(H) == OK
    s = c_char_p()
    assert inst.lib.fmi2GetStringStatus(inst.c, capi.PENDING_STATUS, byref(s)) == DISCARD
    assert "fmi2PendingStatus" in inst.log.text()


def test_do_step_may_end_exactly_at_stop_time_but_not_beyond(make):
    inst = make()
    inst.initialize(start=0.0, stop=2 * H)
    assert inst.step(H) == OK
    assert inst.step(2 * H) == ERROR  # would pass stopTime
    assert "stopTime" in inst.log.text()
    assert inst.step(H) == OK  # lands on stopTime
