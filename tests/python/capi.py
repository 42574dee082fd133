"""A thin ctypes binding of the FMI 2.0 C API of the packaged FMU, for tests that must pass what
a well-behaved importer (fmpy) never passes: NULL pointers, garbage buffers, calls out of sequence.

Everything here mirrors fmi2FunctionTypes.h / fmi2TypesPlatform.h of the FMI 2.0.4 standard.
The logger callback records every message, so a test can assert what the FMU logged.
"""

import ctypes
import pathlib
import xml.etree.ElementTree as ET
from collections.abc import Callable, Sequence
from ctypes import (
    CFUNCTYPE,
    POINTER,
    Structure,
    byref,
    c_char_p,
    c_double,
    c_int,
    c_size_t,
    c_uint,
    c_void_p,
)

from fmpy.model_description import ModelDescription

#: The default experiment's communication step, s: modelDescription.xml's DefaultExperiment
#: stepSize (the one definition the Python tests read).
DEFAULT_STEP_S = float(
    ET.parse(pathlib.Path(__file__).resolve().parents[2] / "modelDescription.xml")
    .getroot()
    .find("DefaultExperiment")
    .get("stepSize")
)


def fnv1a64(data: bytes) -> int:
    """FNV-1a 64-bit (Fowler, Noll, Vo), the checksum that ends a serialized FMU state
    (crates/fmi2_export/src/envelope.rs): to make a patched state pass the envelope check."""
    h = 0xCBF29CE484222325
    for b in data:
        h = ((h ^ b) * 0x100000001B3) & 0xFFFFFFFFFFFFFFFF
    return h


def vr(md: ModelDescription, name: str) -> int:
    """The value reference of the variable `name` of a parsed modelDescription (fmpy's), the one
    lookup every test uses; a KeyError names a variable the XML does not have."""
    for v in md.modelVariables:
        if v.name == name:
            return v.valueReference
    raise KeyError(f"{name!r} is not a variable of {md.modelName}")


# fmi2Status
OK, WARNING, DISCARD, ERROR, FATAL, PENDING = range(6)
STATUS_NAMES = ["fmi2OK", "fmi2Warning", "fmi2Discard", "fmi2Error", "fmi2Fatal", "fmi2Pending"]
# fmi2Type
MODEL_EXCHANGE, CO_SIMULATION = 0, 1
# fmi2StatusKind
DO_STEP_STATUS, PENDING_STATUS, LAST_SUCCESSFUL_TIME, TERMINATED = range(4)

fmi2Component = c_void_p
fmi2FMUstate = c_void_p
fmi2ValueReference = c_uint
fmi2Real = c_double
fmi2Integer = c_int
fmi2Boolean = c_int
fmi2String = c_char_p

#: The logger is variadic; the FMU always calls it with the format "%s" and one string argument,
#: which on the SysV x86-64 ABI arrives exactly like a sixth fixed `char *` parameter.
LOGGER = CFUNCTYPE(None, c_void_p, c_char_p, c_int, c_char_p, c_char_p, c_char_p)
ALLOCATE = CFUNCTYPE(c_void_p, c_size_t, c_size_t)
FREE = CFUNCTYPE(None, c_void_p)
STEP_FINISHED = CFUNCTYPE(None, c_void_p, c_int)


class CallbackFunctions(Structure):
    _fields_ = [
        ("logger", LOGGER),
        ("allocateMemory", ALLOCATE),
        ("freeMemory", FREE),
        ("stepFinished", STEP_FINISHED),
        ("componentEnvironment", c_void_p),
    ]


_VR = POINTER(fmi2ValueReference)
_STATE = POINTER(fmi2FMUstate)

#: (restype, argtypes) of every fmi2 function of the Co-Simulation interface.
SIGNATURES = {
    "fmi2GetTypesPlatform": (c_char_p, []),
    "fmi2GetVersion": (c_char_p, []),
    "fmi2SetDebugLogging": (c_int, [fmi2Component, fmi2Boolean, c_size_t, POINTER(c_char_p)]),
    "fmi2Instantiate": (
        fmi2Component,
        [c_char_p, c_int, c_char_p, c_char_p, POINTER(CallbackFunctions), fmi2Boolean, fmi2Boolean],
    ),
    "fmi2FreeInstance": (None, [fmi2Component]),
    "fmi2SetupExperiment": (c_int, [fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean, fmi2Real]),
    "fmi2EnterInitializationMode": (c_int, [fmi2Component]),
    "fmi2ExitInitializationMode": (c_int, [fmi2Component]),
    "fmi2Terminate": (c_int, [fmi2Component]),
    "fmi2Reset": (c_int, [fmi2Component]),
    "fmi2GetReal": (c_int, [fmi2Component, _VR, c_size_t, POINTER(fmi2Real)]),
    "fmi2GetInteger": (c_int, [fmi2Component, _VR, c_size_t, POINTER(fmi2Integer)]),
    "fmi2GetBoolean": (c_int, [fmi2Component, _VR, c_size_t, POINTER(fmi2Boolean)]),
    "fmi2GetString": (c_int, [fmi2Component, _VR, c_size_t, POINTER(fmi2String)]),
    "fmi2SetReal": (c_int, [fmi2Component, _VR, c_size_t, POINTER(fmi2Real)]),
    "fmi2SetInteger": (c_int, [fmi2Component, _VR, c_size_t, POINTER(fmi2Integer)]),
    "fmi2SetBoolean": (c_int, [fmi2Component, _VR, c_size_t, POINTER(fmi2Boolean)]),
    "fmi2SetString": (c_int, [fmi2Component, _VR, c_size_t, POINTER(fmi2String)]),
    "fmi2GetFMUstate": (c_int, [fmi2Component, _STATE]),
    "fmi2SetFMUstate": (c_int, [fmi2Component, fmi2FMUstate]),
    "fmi2FreeFMUstate": (c_int, [fmi2Component, _STATE]),
    "fmi2SerializedFMUstateSize": (c_int, [fmi2Component, fmi2FMUstate, POINTER(c_size_t)]),
    "fmi2SerializeFMUstate": (c_int, [fmi2Component, fmi2FMUstate, c_void_p, c_size_t]),
    "fmi2DeSerializeFMUstate": (c_int, [fmi2Component, c_void_p, c_size_t, _STATE]),
    "fmi2GetDirectionalDerivative": (
        c_int,
        [fmi2Component, _VR, c_size_t, _VR, c_size_t, POINTER(fmi2Real), POINTER(fmi2Real)],
    ),
    "fmi2SetRealInputDerivatives": (c_int, [fmi2Component, _VR, c_size_t, POINTER(fmi2Integer), POINTER(fmi2Real)]),
    "fmi2GetRealOutputDerivatives": (c_int, [fmi2Component, _VR, c_size_t, POINTER(fmi2Integer), POINTER(fmi2Real)]),
    "fmi2DoStep": (c_int, [fmi2Component, fmi2Real, fmi2Real, fmi2Boolean]),
    "fmi2CancelStep": (c_int, [fmi2Component]),
    "fmi2GetStatus": (c_int, [fmi2Component, c_int, POINTER(c_int)]),
    "fmi2GetRealStatus": (c_int, [fmi2Component, c_int, POINTER(fmi2Real)]),
    "fmi2GetIntegerStatus": (c_int, [fmi2Component, c_int, POINTER(fmi2Integer)]),
    "fmi2GetBooleanStatus": (c_int, [fmi2Component, c_int, POINTER(fmi2Boolean)]),
    "fmi2GetStringStatus": (c_int, [fmi2Component, c_int, POINTER(fmi2String)]),
}


def load(so_path: str | pathlib.Path, signatures: dict | None = None) -> ctypes.CDLL:
    """Loads the FMU's shared library (CDLL: calls release the GIL) with typed functions
    (`signatures`: name -> (restype, argtypes); FMI 2.0's by default)."""
    lib = ctypes.CDLL(str(so_path))
    for name, (res, args) in (SIGNATURES if signatures is None else signatures).items():
        f = getattr(lib, name)
        f.restype = res
        f.argtypes = args
    return lib


def vr_array(vrs: Sequence[int]) -> ctypes.Array:
    """The value references as a C array of fmi2ValueReference (FMI 3.0's is the same uint32)."""
    return (fmi2ValueReference * len(vrs))(*vrs)


class Log:
    """Collects (status, category, message) of every logger call."""

    def __init__(self) -> None:
        self.records: list[tuple[int, str, str]] = []
        self.instance_names: list[str] = []
        self.callback = LOGGER(self._log)

    def _log(
        self,
        env: int | None,
        name: bytes | None,
        status: int,
        category: bytes | None,
        fmt: bytes | None,
        arg: bytes | None,
    ) -> None:
        text = arg.decode("utf-8", "replace") if fmt == b"%s" and arg else (fmt or b"").decode()
        self.record(status, category, text, name)

    def record(self, status: int, category: bytes | None, text: str, name: bytes | None) -> None:
        """One message, as the FMU logged it (FMI 3.0's logger gives no instance name: None)."""
        self.records.append((status, (category or b"").decode(), text))
        self.instance_names.append((name or b"").decode("utf-8", "replace"))

    def messages(self) -> list[str]:
        return [m for _, _, m in self.records]

    def text(self) -> str:
        return "\n".join(self.messages())

    def clear(self) -> None:
        self.records.clear()
        self.instance_names.clear()


def _bytes(s: str | bytes) -> bytes:
    return s if isinstance(s, bytes) else s.encode()


#: Sentinel: pass the GUID of modelDescription.xml.
FROM_XML = object()

#: The four FMI 2.0 types, by the names of fmpy's model description.
KINDS = ("Real", "Integer", "Boolean", "String")


class Instance:
    """One instance through the raw C API. `status` values are returned, never raised.

    The methods are those of every standard's wrapper (`capi3.Instance` has the same for FMI
    3.0), so one list of wrong calls serves both: values by FMI 2.0 kind (Real, Integer,
    Boolean, String), `fn(name)` for the functions both standards have under their own names."""

    #: The standard whose C functions this wrapper calls.
    STANDARD = 2
    #: The functions both standards have: neutral name -> this standard's C name.
    NAMES = {
        "FreeInstance": "fmi2FreeInstance",
        "SetDebugLogging": "fmi2SetDebugLogging",
        "ExitInitializationMode": "fmi2ExitInitializationMode",
        "Terminate": "fmi2Terminate",
        "Reset": "fmi2Reset",
        "GetFMUState": "fmi2GetFMUstate",
        "SetFMUState": "fmi2SetFMUstate",
        "FreeFMUState": "fmi2FreeFMUstate",
        "SerializedFMUStateSize": "fmi2SerializedFMUstateSize",
        "SerializeFMUState": "fmi2SerializeFMUstate",
        "DeserializeFMUState": "fmi2DeSerializeFMUstate",
        "GetDirectionalDerivative": "fmi2GetDirectionalDerivative",
    }
    #: kind -> (getter, setter, C type of a value).
    ACCESS = {
        "Real": ("fmi2GetReal", "fmi2SetReal", fmi2Real),
        "Integer": ("fmi2GetInteger", "fmi2SetInteger", fmi2Integer),
        "Boolean": ("fmi2GetBoolean", "fmi2SetBoolean", fmi2Boolean),
        "String": ("fmi2GetString", "fmi2SetString", fmi2String),
    }

    def __init__(
        self,
        lib: ctypes.CDLL,
        md: ModelDescription,
        resource_uri: str | None,
        name: str | bytes | None = "capi",
        guid: str | object | None = FROM_XML,
        fmu_type: int = CO_SIMULATION,
        logger: bool = True,
        callbacks: bool = True,
        logging_on: bool = False,
    ) -> None:
        self.lib = lib
        self.md = md
        self.log = Log()
        if callbacks:
            self.callbacks = CallbackFunctions()
            if logger:
                self.callbacks.logger = self.log.callback
            cb = byref(self.callbacks)
        else:
            self.callbacks, cb = None, None
        self.c = lib.fmi2Instantiate(
            None if name is None else _bytes(name),
            fmu_type,
            None if guid is None else (md.guid if guid is FROM_XML else guid).encode(),
            None if resource_uri is None else resource_uri.encode(),
            cb,
            0,
            int(logging_on),
        )
        self.t = 0.0

    def fn(self, name: str) -> Callable[..., int]:
        """The C function of this standard that the neutral `name` (a key of NAMES) stands for."""
        return getattr(self.lib, self.NAMES[name])

    # ---- lifecycle ----
    def free(self) -> None:
        if self.c:
            self.fn("FreeInstance")(self.c)
            self.c = None

    def experiment(self, tolerance: float | None, start: float, stop: float | None) -> int:
        """The call that sets the experiment (fmi2SetupExperiment)."""
        return self.lib.fmi2SetupExperiment(
            self.c, int(tolerance is not None), tolerance or 0.0, start, int(stop is not None), stop or 0.0
        )

    def setup(self, start: float = 0.0, stop: float | None = None) -> int:
        s = self.experiment(None, start, stop)
        if s == OK:
            self.t = start
        return s

    def enter_init(self) -> int:
        return self.lib.fmi2EnterInitializationMode(self.c)

    def exit_init(self) -> int:
        return self.fn("ExitInitializationMode")(self.c)

    def terminate(self) -> int:
        return self.fn("Terminate")(self.c)

    def reset(self) -> int:
        return self.fn("Reset")(self.c)

    def initialize(self, start: float = 0.0, stop: float | None = None) -> "Instance":
        """The experiment, enter and exit initialization; asserts each returns OK."""
        for s in (self.setup(start, stop), self.enter_init(), self.exit_init()):
            assert s == OK, self.log.text()
        return self

    def do_step(self, t: float, h: float) -> int:
        """One step from `t` by `h`, its status (the time this wrapper tracks unchanged)."""
        return self.lib.fmi2DoStep(self.c, t, h, 1)

    def step(self, h: float, t: float | None = None) -> int:
        """A step from `t` (default: the time this wrapper tracks) by `h`."""
        t = self.t if t is None else t
        s = self.do_step(t, h)
        if s == OK:
            self.t = t + h
        return s

    # ---- values ----
    def vr(self, name: str) -> int:
        return vr(self.md, name)

    def vrs_of(self, kind: str) -> list[int]:
        """The value references of every variable of the FMI 2.0 type `kind`."""
        return [v.valueReference for v in self.md.modelVariables if v.type == kind]

    def unknown_vr(self, kind: str) -> int:
        """A value reference no variable of `kind` has (the first after the last one)."""
        return len(self.vrs_of(kind))

    def n_values(self, vrs: Sequence[int]) -> int:
        """The number of values `vrs` stand for (one each: FMI 2.0 has scalars only)."""
        return len(vrs)

    def buffer(self, kind: str, values: Sequence | int) -> ctypes.Array:
        """A C array of `kind`'s values: `values` itself, or that many zeros."""
        ctype = self.ACCESS[kind][2]
        return (ctype * values)() if isinstance(values, int) else (ctype * len(values))(*values)

    def get_raw(self, kind: str, vrs: Sequence[int] | None, n: int, values: ctypes.Array | None) -> int:
        """The getter of `kind` with the arguments as given (None: a NULL pointer)."""
        return getattr(self.lib, self.ACCESS[kind][0])(self.c, None if vrs is None else vr_array(vrs), n, values)

    def set_raw(self, kind: str, vrs: Sequence[int] | None, n: int, values: ctypes.Array | None) -> int:
        """The setter of `kind` with the arguments as given (None: a NULL pointer)."""
        return getattr(self.lib, self.ACCESS[kind][1])(self.c, None if vrs is None else vr_array(vrs), n, values)

    def get(self, kind: str, vrs: Sequence[int]) -> tuple[int, list]:
        """The values of `vrs` (strings decoded, None for NULL)."""
        out = self.buffer(kind, self.n_values(vrs))
        s = self.get_raw(kind, vrs, len(vrs), out)
        if kind == "String":
            return s, [None if v is None else v.decode() for v in out]
        return s, list(out)

    def set(self, kind: str, vrs: Sequence[int], values: Sequence) -> int:
        if kind == "String":
            values = [_bytes(v) for v in values]
        elif kind == "Boolean":
            values = [int(v) for v in values]
        return self.set_raw(kind, vrs, len(vrs), self.buffer(kind, values))

    def get_real(self, vrs: Sequence[int]) -> tuple[int, list]:
        return self.get("Real", vrs)

    def get_integer(self, vrs: Sequence[int]) -> tuple[int, list]:
        return self.get("Integer", vrs)

    def get_boolean(self, vrs: Sequence[int]) -> tuple[int, list]:
        return self.get("Boolean", vrs)

    def get_string(self, vrs: Sequence[int]) -> tuple[int, list]:
        return self.get("String", vrs)

    def set_real(self, vrs: Sequence[int], values: Sequence[float]) -> int:
        return self.set("Real", vrs, values)

    def set_integer(self, vrs: Sequence[int], values: Sequence[int]) -> int:
        return self.set("Integer", vrs, values)

    def set_boolean(self, vrs: Sequence[int], values: Sequence[bool]) -> int:
        return self.set("Boolean", vrs, values)

    def set_string(self, vrs: Sequence[int], values: Sequence[str]) -> int:
        return self.set("String", vrs, values)

    def snapshot(self) -> dict[str, list | None]:
        """Every variable's value (all four types), or None where reading is not allowed."""
        out = {}
        for kind in KINDS:
            s, vals = self.get(kind, self.vrs_of(kind))
            out[kind] = vals if s == OK else None
        return out

    def directional(self, unknowns: Sequence[int], knowns: Sequence[int], seed: Sequence[float]) -> int:
        """The directional derivative of `unknowns` along `seed` in `knowns`, its status."""
        out = (fmi2Real * self.n_values(unknowns))()
        return self.fn("GetDirectionalDerivative")(
            self.c, vr_array(unknowns), len(unknowns), vr_array(knowns), len(knowns), self.buffer("Real", seed), out
        )

    def real_status(self, kind: int = LAST_SUCCESSFUL_TIME) -> tuple[int, float]:
        v = fmi2Real()
        return self.lib.fmi2GetRealStatus(self.c, kind, byref(v)), v.value

    def boolean_status(self, kind: int = TERMINATED) -> tuple[int, int]:
        v = fmi2Boolean()
        return self.lib.fmi2GetBooleanStatus(self.c, kind, byref(v)), v.value

    # ---- FMU state ----
    def get_state(self, state: int | None = None) -> tuple[int, int | None]:
        st = fmi2FMUstate(state)
        s = self.fn("GetFMUState")(self.c, byref(st))
        return s, st.value

    def set_state(self, state: int | None) -> int:
        return self.fn("SetFMUState")(self.c, state)

    def free_state(self, state: int | None) -> tuple[int, int | None]:
        st = fmi2FMUstate(state)
        s = self.fn("FreeFMUState")(self.c, byref(st))
        return s, st.value

    def serialize(self, state: int | None) -> tuple[int, bytes | None]:
        n = c_size_t()
        s = self.fn("SerializedFMUStateSize")(self.c, state, byref(n))
        if s != OK:
            return s, None
        buf = ctypes.create_string_buffer(n.value)
        s = self.fn("SerializeFMUState")(self.c, state, buf, n.value)
        return s, buf.raw if s == OK else None

    def deserialize(self, data: bytes) -> tuple[int, int | None]:
        st = fmi2FMUstate()
        buf = ctypes.create_string_buffer(bytes(data), len(data))
        s = self.fn("DeserializeFMUState")(self.c, buf, len(data), byref(st))
        return s, st.value
