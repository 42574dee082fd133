"""Misuse suite: wrong calls through the raw C API (ctypes, so NULLs and garbage get through),
over both standards' entry points: FMI 2.0's (dist/HypersonicVehicle.fmu, `capi`) and FMI 3.0's
(dist/fmi3/HypersonicVehicle.fmu, `capi3`, the same wrapper methods).

Each case asserts the returned status (fmi2Error / fmi3Error, both 3; NULL from the
instantiation), the logged message, that the process lives, and that the instance is unharmed:
every value reads back as before the wrong call, and continuing legally (step on, or initialize
and step) gives bit for bit what an instance that never saw the wrong call gives. FMI 3.0 lets
an importer treat an instance that returned fmi3Error as terminated (section 2.3.1, "FMU State
Setable"); this FMU stays usable, and the suite checks that it does.

One list of cases serves both standards; a case of one standard only says so and why (`only`).
The messages of an FMI 3.0 call name FMI 3.0 functions only: none contains "fmi2".
"""

import ctypes
import math
import shutil
import struct
from ctypes import byref, c_bool, c_char_p, c_double, c_int, c_size_t, c_void_p
from typing import Any, Callable, NamedTuple

import pytest

import capi
import capi3
from capi import DISCARD, ERROR, OK

ILLEGAL = "illegal call sequence"
UNKNOWN = "unknown value reference"
H = capi.DEFAULT_STEP_S
STEPS_BEFORE = 3  # steps taken before a "stepping" case
STANDARDS = (2, 3)


@pytest.fixture
def makers(make, make3):
    """Standard -> factory of its raw C-API instances."""
    return {2: make, 3: make3}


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
            assert inst.terminate() == OK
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
        assert inst.reset() == OK, inst.log.text()
        inst.initialize()
    for _ in range(2):
        assert inst.step(H) == OK, inst.log.text()
    return inst.snapshot()


# ---- helpers the cases use ----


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


def status_call(inst, func, kind, ctype):
    v = ctype()
    return getattr(inst.lib, func)(inst.c, kind, byref(v))


def first(inst, kind):
    """The value reference of the first variable of `kind`."""
    return inst.vrs_of(kind)[0]


def output_derivatives(i):
    """The output derivative of order 1 of `altitude` (maxOutputDerivativeOrder = 0)."""
    args = (i.c, capi.vr_array([i.vr("altitude")]), 1, (c_int * 1)(1), (c_double * 1)())
    if i.STANDARD == 2:
        return i.lib.fmi2GetRealOutputDerivatives(*args)
    return i.lib.fmi3GetOutputDerivatives(*args, 1)


def derivative3(i, func, n_seed, n_sensitivity):
    """fmi3GetDirectionalDerivative or fmi3GetAdjointDerivative of `lift` by `delta_elevator`,
    with seed and sensitivity arrays of the given lengths."""
    return getattr(i.lib, func)(
        i.c,
        capi.vr_array([i.vr("lift")]),
        1,
        capi.vr_array([i.vr("delta_elevator")]),
        1,
        (c_double * n_seed)(*[1.0] * n_seed),
        n_seed,
        (c_double * n_sensitivity)(),
        n_sensitivity,
    )


def serialize_wrong_size(i, delta):
    s, st = i.get_state()
    assert s == OK
    n = c_size_t()
    assert i.fn("SerializedFMUStateSize")(i.c, st, byref(n)) == OK
    buf = ctypes.create_string_buffer(n.value + 16)
    status = i.fn("SerializeFMUState")(i.c, st, buf, n.value + delta)
    assert i.free_state(st) == (OK, None)
    return status


class Case(NamedTuple):
    """A wrong call: `call(inst)` makes it and returns its status (expected: Error). `log` is
    the text the logged message contains (per standard where the messages differ); `only` the
    one standard the call exists in, and `why` it has no counterpart in the other."""

    id: str
    phase: str
    call: Callable[[Any], int]
    log: str | dict
    only: int | None = None
    why: str = ""


NO_FMI3 = {
    "setup": "FMI 3.0 has no fmi3SetupExperiment: the experiment is an argument of fmi3EnterInitializationMode",
    "status": "FMI 3.0 has no fmi3Get*Status: fmi3DoStep returns the step's results in its out-arguments",
    "cancel": "FMI 3.0 has no fmi3CancelStep (no asynchronous steps)",
    "input_derivatives": "FMI 3.0 has no input derivatives for Co-Simulation",
    "get_start": "FMI 3.0 lists fmi3Get{VariableType} among the functions of Instantiated, to read start values "
    "(section 2.3.2): not a wrong call there (reading a variable without a start value is: "
    "get_output_in_instantiated)",
}
NO_FMI2 = "FMI 3.0 only"

CASES = [
    # unknown value references
    Case("get_real_unknown_vr", "stepping", lambda i: i.get_real([i.unknown_vr("Real")])[0], UNKNOWN),
    Case("get_real_huge_vr", "stepping", lambda i: i.get_real([0xFFFFFFFF])[0], UNKNOWN),
    Case(
        "set_real_unknown_vr",
        "stepping",
        lambda i: i.set_real([i.unknown_vr("Real")], [0.0]),
        UNKNOWN,
    ),
    Case(
        "get_integer_unknown_vr",
        "stepping",
        lambda i: i.get_integer([i.unknown_vr("Integer")])[0],
        UNKNOWN,
    ),
    Case(
        "set_integer_unknown_vr",
        "init",
        lambda i: i.set_integer([i.unknown_vr("Integer")], [1]),
        UNKNOWN,
    ),
    Case(
        "get_boolean_unknown_vr",
        "stepping",
        lambda i: i.get_boolean([i.unknown_vr("Boolean")])[0],
        UNKNOWN,
    ),
    Case(
        "get_string_unknown_vr",
        "stepping",
        lambda i: i.get_string([i.unknown_vr("String")])[0],
        UNKNOWN,
    ),
    Case(
        "set_string_unknown_vr",
        "init",
        lambda i: i.set_string([i.unknown_vr("String")], ["x"]),
        UNKNOWN,
    ),
    Case(
        "unknown_vr_after_a_valid_one",
        "stepping",
        lambda i: i.set_real([i.vr("delta_elevator"), 10**6], [0.01, 0.0]),
        UNKNOWN,
    ),
    # NULL pointers with nvr > 0
    Case("get_real_null_vr", "stepping", lambda i: i.get_raw("Real", None, 1, i.buffer("Real", 1)), "is NULL"),
    Case("get_real_null_value", "stepping", lambda i: i.get_raw("Real", [first(i, "Real")], 1, None), "is NULL"),
    Case("set_real_null_value", "stepping", lambda i: i.set_raw("Real", [i.vr("delta_elevator")], 1, None), "is NULL"),
    Case(
        "get_integer_null_value", "stepping", lambda i: i.get_raw("Integer", [first(i, "Integer")], 1, None), "is NULL"
    ),
    Case("set_boolean_null_vr", "init", lambda i: i.set_raw("Boolean", None, 1, i.buffer("Boolean", [1])), "is NULL"),
    Case("get_string_null_value", "stepping", lambda i: i.get_raw("String", [first(i, "String")], 1, None), "is NULL"),
    Case(
        "set_string_not_utf8",
        "init",
        lambda i: i.set_raw("String", [first(i, "String")], 1, i.buffer("String", [b"\xff\xfe.json"])),
        "not UTF-8",
    ),
    Case(
        "set_string_null_element",
        "init",
        lambda i: i.set_raw("String", [first(i, "String")], 1, i.buffer("String", [None])),
        "is NULL",
    ),
    # setting what cannot be set
    Case("set_output", "stepping", lambda i: i.set_real([i.vr("altitude")], [1000.0]), "cannot set"),
    Case("set_calculated_parameter", "init", lambda i: i.set_real([i.vr("trim_velocity")], [2000.0]), "cannot set"),
    Case(
        "set_fixed_real_parameter_after_init",
        "stepping",
        lambda i: i.set_real([i.vr("trim_mach")], [6.0]),
        "fixed parameter",
    ),
    Case(
        "set_fixed_integer_parameter_after_init",
        "stepping",
        lambda i: i.set_integer([i.vr("integrator_method")], [2]),
        "fixed parameter",
    ),
    Case(
        "set_fixed_boolean_parameter_after_init",
        "stepping",
        lambda i: i.set_boolean([i.vr("sas_enabled")], [False]),
        "fixed parameter",
    ),
    Case(
        "set_fixed_string_parameter_after_init",
        "stepping",
        lambda i: i.set_string([i.vr("vehicle_config")], ["other.json"]),
        "fixed parameter",
    ),
    Case("set_input_after_terminate", "terminated", lambda i: i.set_real([i.vr("delta_elevator")], [0.01]), ILLEGAL),
    # non-finite values
    Case("nan_input", "stepping", lambda i: i.set_real([i.vr("delta_elevator")], [math.nan]), "not finite"),
    Case("inf_input", "stepping", lambda i: i.set_real([i.vr("gust_vertical_velocity")], [math.inf]), "not finite"),
    Case("minus_inf_parameter_in_init", "init", lambda i: i.set_real([i.vr("trim_mach")], [-math.inf]), "not finite"),
    Case("nan_tunable_parameter", "stepping", lambda i: i.set_real([i.vr("sas_k_q")], [math.nan]), "not finite"),
    Case(
        "negative_tunable_turbulence_intensity",
        "stepping",
        lambda i: i.set_real([i.vr("turbulence_intensity")], [-1.0]),
        "turbulence_intensity must not be negative",
    ),
    Case(
        "nan_after_a_valid_input",
        "stepping",
        lambda i: i.set_real([i.vr("delta_elevator"), i.vr("delta_canard")], [0.01, math.nan]),
        "not finite",
    ),
    # the step's arguments
    Case("do_step_h_zero", "stepping", lambda i: i.do_step(i.t, 0.0), "must be > 0"),
    Case("do_step_h_negative", "stepping", lambda i: i.do_step(i.t, -H), "must be > 0"),
    Case("do_step_h_nan", "stepping", lambda i: i.do_step(i.t, math.nan), "not finite"),
    Case("do_step_h_inf", "stepping", lambda i: i.do_step(i.t, math.inf), "not finite"),
    Case("do_step_time_ahead", "stepping", lambda i: i.do_step(i.t + 0.5, H), "does not match"),
    Case("do_step_time_behind", "stepping", lambda i: i.do_step(i.t - H, H), "does not match"),
    Case("do_step_time_nan", "stepping", lambda i: i.do_step(math.nan, H), "not finite"),
    # the state machine
    Case("do_step_before_init", "instantiated", lambda i: i.do_step(0.0, H), ILLEGAL),
    Case("do_step_in_initialization_mode", "init", lambda i: i.do_step(0.0, H), ILLEGAL),
    Case("do_step_after_terminate", "terminated", lambda i: i.do_step(i.t, H), ILLEGAL),
    Case("exit_init_without_enter", "instantiated", lambda i: i.exit_init(), ILLEGAL),
    Case("enter_init_twice", "init", lambda i: i.enter_init(), ILLEGAL),
    Case("enter_init_after_init", "stepping", lambda i: i.enter_init(), ILLEGAL),
    Case("exit_init_after_terminate", "terminated", lambda i: i.exit_init(), ILLEGAL),
    Case("setup_experiment_in_init", "init", lambda i: i.setup(), ILLEGAL, 2, NO_FMI3["setup"]),
    Case("setup_experiment_after_init", "stepping", lambda i: i.setup(), ILLEGAL, 2, NO_FMI3["setup"]),
    Case("get_real_in_instantiated", "instantiated", lambda i: i.get_real([0])[0], ILLEGAL, 2, NO_FMI3["get_start"]),
    Case(
        "get_string_in_instantiated", "instantiated", lambda i: i.get_string([0])[0], ILLEGAL, 2, NO_FMI3["get_start"]
    ),
    Case("terminate_in_instantiated", "instantiated", lambda i: i.terminate(), ILLEGAL),
    Case("terminate_in_initialization_mode", "init", lambda i: i.terminate(), ILLEGAL),
    Case("terminate_twice", "terminated", lambda i: i.terminate(), ILLEGAL),
    Case("cancel_step", "stepping", lambda i: i.lib.fmi2CancelStep(i.c), ILLEGAL, 2, NO_FMI3["cancel"]),
    Case(
        "get_status_in_init",
        "init",
        lambda i: status_call(i, "fmi2GetStatus", capi.DO_STEP_STATUS, c_int),
        ILLEGAL,
        2,
        NO_FMI3["status"],
    ),
    # unsupported capabilities
    Case(
        "set_real_input_derivatives",
        "stepping",
        lambda i: i.lib.fmi2SetRealInputDerivatives(
            i.c, capi.vr_array([i.vr("delta_elevator")]), 1, (c_int * 1)(1), (capi.fmi2Real * 1)(0.1)
        ),
        "not supported",
        2,
        NO_FMI3["input_derivatives"],
    ),
    Case("get_output_derivatives", "stepping", output_derivatives, {2: "not supported", 3: "not provided"}),
    # directional derivatives: of outputs with respect to inputs only (Co-Simulation)
    Case(
        "get_directional_derivative_of_a_parameter",
        "stepping",
        lambda i: i.directional([i.vr("trim_mach")], [i.vr("delta_elevator")], [1.0]),
        "not an output",
    ),
    Case(
        "get_directional_derivative_wrt_a_state",
        "stepping",
        lambda i: i.directional([i.vr("lift")], [i.vr("alpha")], [1.0]),
        "not an input",
    ),
    # status kinds that have no value of the asked type
    Case(
        "get_status_last_successful_time_kind",
        "stepping",
        lambda i: status_call(i, "fmi2GetStatus", capi.LAST_SUCCESSFUL_TIME, c_int),
        "status kind",
        2,
        NO_FMI3["status"],
    ),
    Case(
        "get_status_kind_out_of_range",
        "stepping",
        lambda i: status_call(i, "fmi2GetStatus", 99, c_int),
        "status kind",
        2,
        NO_FMI3["status"],
    ),
    Case(
        "get_real_status_do_step_kind",
        "stepping",
        lambda i: status_call(i, "fmi2GetRealStatus", capi.DO_STEP_STATUS, capi.fmi2Real),
        "status kind",
        2,
        NO_FMI3["status"],
    ),
    Case(
        "get_integer_status",
        "stepping",
        lambda i: status_call(i, "fmi2GetIntegerStatus", capi.DO_STEP_STATUS, c_int),
        "status kind",
        2,
        NO_FMI3["status"],
    ),
    Case(
        "get_boolean_status_pending_kind",
        "stepping",
        lambda i: status_call(i, "fmi2GetBooleanStatus", capi.PENDING_STATUS, c_int),
        "status kind",
        2,
        NO_FMI3["status"],
    ),
    Case(
        "get_string_status_negative_kind",
        "stepping",
        lambda i: status_call(i, "fmi2GetStringStatus", -1, c_char_p),
        "status kind",
        2,
        NO_FMI3["status"],
    ),
    Case(
        "get_boolean_status_null_value",
        "stepping",
        lambda i: i.lib.fmi2GetBooleanStatus(i.c, capi.TERMINATED, None),
        "is NULL",
        2,
        NO_FMI3["status"],
    ),
    # FMU state
    Case("set_fmu_state_null", "stepping", lambda i: i.set_state(None), "NULL"),
    Case("set_fmu_state_not_a_state", "stepping", lambda i: i.set_state(i.c), "not a state"),
    Case("free_fmu_state_null_pointer", "stepping", lambda i: i.fn("FreeFMUState")(i.c, None), "is NULL"),
    Case("free_fmu_state_not_a_state", "stepping", lambda i: i.free_state(i.c)[0], "not a state"),
    Case("get_fmu_state_null_pointer", "stepping", lambda i: i.fn("GetFMUState")(i.c, None), "is NULL"),
    Case("serialized_size_null_size", "stepping", lambda i: i.fn("SerializedFMUStateSize")(i.c, None, None), "NULL"),
    Case(
        "deserialize_garbage",
        "stepping",
        lambda i: i.deserialize(b"certainly not an FMU state, just some bytes" * 3)[0],
        "bad magic",
    ),
    Case("deserialize_empty_looking", "stepping", lambda i: i.deserialize(b"\0" * 8)[0], "too short"),
    Case("deserialize_truncated", "stepping", lambda i: i.deserialize(blob(i)[:-9])[0], "checksum"),
    Case(
        "deserialize_one_bit_flipped",
        "stepping",
        lambda i: i.deserialize(bytes([b ^ (k == 60) for k, b in enumerate(blob(i))]))[0],
        "checksum",
    ),
    Case(
        "deserialize_foreign_guid_unfixed",
        "stepping",
        lambda i: i.deserialize(foreign(blob(i), fix_checksum=False))[0],
        "checksum",
    ),
    Case(
        "deserialize_foreign_guid_consistent",
        "stepping",
        lambda i: i.deserialize(foreign(blob(i), fix_checksum=True))[0],
        "belongs to FMU",
    ),
    Case(
        "deserialize_null_buffer",
        "stepping",
        lambda i: i.fn("DeserializeFMUState")(i.c, None, 64, byref(c_void_p())),
        "is NULL",
    ),
    Case("serialize_size_too_small", "stepping", lambda i: serialize_wrong_size(i, -1), "differs from"),
    Case("serialize_size_too_large", "stepping", lambda i: serialize_wrong_size(i, 8), "differs from"),
    # logging
    Case(
        "unknown_log_category",
        "stepping",
        lambda i: i.fn("SetDebugLogging")(i.c, 1, 1, (c_char_p * 1)(b"logNoSuchThing")),
        "unknown log category",
    ),
    Case("set_debug_logging_null_categories", "init", lambda i: i.fn("SetDebugLogging")(i.c, 1, 2, None), "is NULL"),
    # the experiment (fmi2SetupExperiment; fmi3EnterInitializationMode's arguments)
    Case("setup_stop_before_start", "instantiated", lambda i: i.experiment(None, 5.0, 1.0), "before startTime"),
    Case("setup_nan_start", "instantiated", lambda i: i.experiment(None, math.nan, None), "not finite"),
    Case("setup_negative_tolerance", "instantiated", lambda i: i.experiment(-1e-6, 0.0, None), "must be positive"),
    # FMI 3.0 only: arrays and their lengths, types, time, the step's out-arguments
    Case(
        "get_array_with_too_few_values",
        "stepping",
        lambda i: i.get_raw("Real", [i.vr("eta")], 1, i.buffer("Real", 1)),
        "nValues = 1",
        3,
        NO_FMI2,
    ),
    Case(
        "set_scalar_with_too_many_values",
        "stepping",
        lambda i: i.set_raw("Real", [i.vr("delta_elevator")], 1, i.buffer("Real", [0.0, 0.0])),
        "nValues = 2",
        3,
        NO_FMI2,
    ),
    Case(
        "get_float64_of_an_int32",
        "stepping",
        lambda i: i.get_raw("Real", [first(i, "Integer")], 1, i.buffer("Real", 1)),
        "not Float64",
        3,
        NO_FMI2,
    ),
    Case(
        "set_int32_of_a_boolean",
        "init",
        lambda i: i.set_raw("Integer", [first(i, "Boolean")], 1, i.buffer("Integer", [1])),
        "not Int32",
        3,
        NO_FMI2,
    ),
    Case("set_time", "stepping", lambda i: i.set_real([i.vr("time")], [1.0]), "independent variable time", 3, NO_FMI2),
    # FMI 3.0 section 2.3.2: in Instantiated only start values can be read
    Case(
        "get_output_in_instantiated",
        "instantiated",
        lambda i: i.get_real([i.vr("altitude")])[0],
        "altitude has no value before initialization",
        3,
        NO_FMI2,
    ),
    Case(
        "get_time_in_instantiated",
        "instantiated",
        lambda i: i.get_real([i.vr("time")])[0],
        "time has no value before initialization",
        3,
        NO_FMI2,
    ),
    Case(
        "do_step_null_last_successful_time",
        "stepping",
        lambda i: i.lib.fmi3DoStep(i.c, i.t, H, True, *[byref(f) for f in i.flags[:3]], None),
        "is NULL",
        3,
        NO_FMI2,
    ),
    Case(
        "directional_derivative_wrong_n_seed",
        "stepping",
        lambda i: derivative3(i, "fmi3GetDirectionalDerivative", 2, 1),
        "nSeed = 2",
        3,
        NO_FMI2,
    ),
    Case(
        "adjoint_derivative_wrong_n_sensitivity",
        "stepping",
        lambda i: derivative3(i, "fmi3GetAdjointDerivative", 1, 3),
        "nSensitivity = 3",
        3,
        NO_FMI2,
    ),
    Case(
        "adjoint_derivative_of_a_parameter",
        "stepping",
        lambda i: i.lib.fmi3GetAdjointDerivative(
            i.c,
            capi.vr_array([i.vr("trim_mach")]),
            1,
            capi.vr_array([i.vr("delta_elevator")]),
            1,
            (c_double * 1)(1.0),
            1,
            (c_double * 1)(),
            1,
        ),
        "not an output",
        3,
        NO_FMI2,
    ),
    # FMI 3.0 only: the modes and types this FMU does not have
    Case("enter_event_mode", "stepping", lambda i: i.lib.fmi3EnterEventMode(i.c), "no Event Mode", 3, NO_FMI2),
    Case("enter_step_mode", "stepping", lambda i: i.lib.fmi3EnterStepMode(i.c), "no Event Mode", 3, NO_FMI2),
    Case(
        "update_discrete_states",
        "stepping",
        lambda i: i.lib.fmi3UpdateDiscreteStates(i.c, *[byref(c_bool()) for _ in range(5)], byref(c_double())),
        "no Event Mode",
        3,
        NO_FMI2,
    ),
    Case(
        "enter_configuration_mode",
        "instantiated",
        lambda i: i.lib.fmi3EnterConfigurationMode(i.c),
        "no structural parameters",
        3,
        NO_FMI2,
    ),
    Case(
        "get_clock",
        "stepping",
        lambda i: i.lib.fmi3GetClock(i.c, capi.vr_array([0]), 1, (c_bool * 1)()),
        "no clocks",
        3,
        NO_FMI2,
    ),
    Case(
        "get_float32",
        "stepping",
        lambda i: i.lib.fmi3GetFloat32(i.c, capi.vr_array([0]), 1, (ctypes.c_float * 1)(), 1),
        "no Float32 variables",
        3,
        NO_FMI2,
    ),
    Case(
        "set_uint64",
        "init",
        lambda i: i.lib.fmi3SetUInt64(i.c, capi.vr_array([0]), 1, (ctypes.c_uint64 * 1)(1), 1),
        "no UInt64 variables",
        3,
        NO_FMI2,
    ),
]

RUNS = [pytest.param(s, c, id=f"fmi{s}-{c.id}") for c in CASES for s in STANDARDS if c.only in (None, s)]


def _expected(case, standard):
    return case.log[standard] if isinstance(case.log, dict) else case.log


@pytest.fixture(scope="module")
def references(lib, md, resource_uri, lib3, md3, resource3_path):
    """Per standard and phase: the snapshot after continuing legally from it, with no wrong call
    made."""
    made, out = [], {}
    news = {
        2: lambda: capi.Instance(lib, md, resource_uri),
        3: lambda: capi3.Instance(lib3, md3, resource3_path),
    }

    def factory(standard):
        def new():
            inst = news[standard]()
            made.append(inst)
            return inst

        return new

    for standard in STANDARDS:
        for phase in ("instantiated", "init", "stepping", "terminated"):
            inst = prepare(factory(standard), phase)
            inst.snapshot()
            out[standard, phase] = continue_legally(inst, phase)
    for inst in made:
        inst.free()
    return out


def test_the_suite_has_at_least_30_distinct_wrong_calls_per_standard():
    ids = [c.id for c in CASES]
    assert len(set(ids)) == len(ids)
    for s in STANDARDS:
        assert sum(c.only in (None, s) for c in CASES) >= 30
    assert all(c.why for c in CASES if c.only), "a case of one standard says why"


@pytest.mark.parametrize("standard, case", RUNS)
def test_wrong_call_is_rejected_and_harmless(makers, references, standard, case):
    inst = prepare(makers[standard], case.phase)
    before = inst.snapshot()
    inst.log.clear()
    status = case.call(inst)
    text = inst.log.text()
    assert status == ERROR, f"{case.id}: {capi.STATUS_NAMES[status]}; log: {text}"
    assert _expected(case, standard).lower() in text.lower(), text
    errors = [r for r in inst.log.records if r[0] == ERROR]
    assert errors, "the rejected call logged no error"
    if standard == 3:
        assert "fmi2" not in text, f"an FMI 3.0 call's message names an FMI 2.0 function: {text}"
    assert inst.snapshot() == before, "a rejected call changed a value"
    assert continue_legally(inst, case.phase) == references[standard, case.phase]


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


@pytest.mark.parametrize(
    "func, args",
    [
        ("fmi3DoStep", (0.0, H, True, None, None, None, None)),
        ("fmi3EnterInitializationMode", (False, 0.0, 0.0, False, 0.0)),
        ("fmi3ExitInitializationMode", ()),
        ("fmi3Terminate", ()),
        ("fmi3Reset", ()),
        ("fmi3EnterEventMode", ()),
        ("fmi3GetFloat64", (capi.vr_array([0]), 1, (c_double * 1)(), 1)),
        ("fmi3GetFMUState", (byref(c_void_p()),)),
    ],
)
def test_fmi3_null_instance_is_rejected(lib3, func, args):
    assert getattr(lib3, func)(None, *args) == ERROR
    lib3.fmi3FreeInstance(None)  # FMI 3.0 section 2.3.1: a NULL instance is ignored


# ---- instantiation: wrong arguments give NULL and a logged reason ----


def _resources_with(tmp_path, config_text, standard):
    """A resources folder holding `config_text` as vehicle.json (none for None), as the
    standard names it: a file: URI (FMI 2.0) or a native path (FMI 3.0)."""
    d = tmp_path / "resources"
    d.mkdir()
    if config_text is not None:
        (d / "vehicle.json").write_text(config_text)
    return d.as_uri() if standard == 2 else str(d)


NO_URI = "FMI 3.0 passes resourcePath as a native path, not a URI"
INSTANTIATE_CASES = [
    ("wrong_guid", dict(guid="{00000000-0000-0000-0000-000000000000}"), "does not match", None),
    ("null_guid", dict(guid=None), "NULL", None),
    ("null_instance_name", dict(name=None), "instanceName", None),
    ("empty_instance_name", dict(name=""), "instanceName", None),
    ("instance_name_not_utf8", dict(name=b"\xff\xfe"), "instanceName", None),
    ("model_exchange", dict(fmu_type=capi.MODEL_EXCHANGE), "Co-Simulation", 2),
    ("fmu_type_garbage", dict(fmu_type=7), "fmuType", 2),
    ("resources_do_not_exist", dict(resource_uri="file:///definitely/not/here/resources"), "not a directory", 2),
    ("resource_path_does_not_exist", dict(resource_uri="/definitely/not/here/resources/"), "not a directory", 3),
    ("resources_http", dict(resource_uri="http://example.org/resources"), "not a file: URI", 2),
    ("resources_bad_percent_escape", dict(resource_uri="file:///tmp/%zz/resources"), "percent escape", 2),
    ("resources_remote_host", dict(resource_uri="file://elsewhere/tmp/resources"), "remote host", 2),
    ("event_mode_used", dict(event_mode_used=True), "no Event Mode", 3),
    ("required_intermediate_variables", dict(required_intermediate=[0]), "intermediate update", 3),
]
INSTANTIATE_RUNS = [
    pytest.param(s, kw, log, id=f"fmi{s}-{name}")
    for name, kw, log, only in INSTANTIATE_CASES
    for s in STANDARDS
    if only in (None, s)
]


@pytest.mark.parametrize("standard, kwargs, expect_log", INSTANTIATE_RUNS)
def test_instantiate_rejects(makers, standard, kwargs, expect_log):
    make = makers[standard]
    inst = make(**kwargs)
    assert not inst.c
    assert expect_log.lower() in inst.log.text().lower(), inst.log.text()
    if standard == 3:
        assert "fmi2" not in inst.log.text()
    # The process lives and the next proper instance works.
    make().initialize()


@pytest.mark.parametrize("standard", STANDARDS)
def test_instantiate_rejects_resources_without_the_configuration(makers, tmp_path, standard):
    inst = makers[standard](resource_uri=_resources_with(tmp_path, None, standard))
    assert not inst.c
    assert "cannot read" in inst.log.text()


@pytest.mark.parametrize("standard", STANDARDS)
def test_instantiate_rejects_a_broken_configuration(makers, tmp_path, standard):
    inst = makers[standard](resource_uri=_resources_with(tmp_path, "{ this is not json", standard))
    assert not inst.c
    assert "vehicle.json" in inst.log.text()


@pytest.mark.parametrize("standard", STANDARDS)
def test_instantiate_rejection_with_null_logger_is_silent_and_safe(makers, standard):
    inst = makers[standard](guid="{wrong}", logger=False)
    assert not inst.c


@pytest.mark.parametrize("func", ["fmi3InstantiateModelExchange"])
def test_fmi3_other_interface_types_are_refused(lib3, md3, resource3_path, func):
    log = capi3.Log()
    c = getattr(lib3, func)(b"me", md3.guid.encode(), resource3_path.encode(), False, False, None, log.callback)
    assert not c
    assert "Co-Simulation only" in log.text()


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


@pytest.mark.parametrize("standard", STANDARDS)
def test_null_logger_works_even_for_errors(makers, standard):
    inst = makers[standard](logger=False)
    assert inst.c
    _run_a_little(inst)
    assert inst.get_real([10**6])[0] == ERROR  # logged to nowhere, no crash
    assert inst.step(H) == OK


@pytest.mark.parametrize("standard", STANDARDS)
def test_null_resource_location_uses_the_built_in_configuration(makers, standard):
    a, b = makers[standard](resource_uri=None), makers[standard]()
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


def test_fmi3_resource_path_forms(make3, tmp_path, unzip3_dir):
    # A native path with a space, with and without the trailing separator.
    spaced = tmp_path / "dir with space" / "resources"
    shutil.copytree(unzip3_dir / "resources", spaced)
    reference = _run_a_little(make3())
    for path in (str(spaced), str(spaced) + "/"):
        inst = make3(resource_uri=path)
        assert inst.c, (path, inst.log.text())
        assert _run_a_little(inst) == reference, path


@pytest.mark.parametrize("standard", STANDARDS)
def test_zero_length_arrays_with_null_pointers_are_fine(makers, standard):
    inst = makers[standard]()
    inst.initialize()
    for kind in capi.KINDS:
        assert inst.get_raw(kind, None, 0, None) == OK, kind
        assert inst.set_raw(kind, None, 0, None) == OK, kind
    assert inst.fn("SetDebugLogging")(inst.c, 0, 0, None) == OK
    assert inst.step(H) == OK


@pytest.mark.parametrize("standard", STANDARDS)
def test_tunable_parameter_may_be_set_after_initialization(makers, standard):
    inst = makers[standard]()
    inst.initialize()
    assert inst.step(H) == OK
    assert inst.set_real([inst.vr("sas_k_q")], [0.5]) == OK
    assert inst.get_real([inst.vr("sas_k_q")]) == (OK, [0.5])
    assert inst.step(H) == OK


@pytest.mark.parametrize("standard", STANDARDS)
def test_free_fmu_state_of_null_state_is_fine(makers, standard):
    inst = makers[standard]()
    inst.initialize()
    assert inst.free_state(None) == (OK, None)


@pytest.mark.parametrize("standard", STANDARDS)
def test_known_log_categories_are_accepted(makers, standard):
    inst = makers[standard]()
    cats = [c.name.encode() for c in inst.md.logCategories]
    arr = (c_char_p * len(cats))(*cats)
    assert inst.fn("SetDebugLogging")(inst.c, 1, len(cats), arr) == OK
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


def test_fmi3_do_step_out_arguments(make3):
    """FMI 3.0 section 4.2.2: fmi3DoStep without early return, events or a stop of the model:
    eventHandlingNeeded, terminateSimulation and earlyReturn false, lastSuccessfulTime the end
    of the step."""
    inst = make3()
    inst.initialize()
    inst.flags[0].value = inst.flags[1].value = inst.flags[2].value = True
    assert inst.step(H) == OK
    assert [f.value for f in inst.flags] == [False, False, False, H]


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


@pytest.mark.parametrize("standard", STANDARDS)
def test_do_step_may_end_exactly_at_stop_time_but_not_beyond(makers, standard):
    inst = makers[standard]()
    inst.initialize(start=0.0, stop=2 * H)
    assert inst.step(H) == OK
    assert inst.step(2 * H) == ERROR  # would pass stopTime
    assert "stopTime" in inst.log.text()
    assert inst.step(H) == OK  # lands on stopTime
