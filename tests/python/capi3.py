"""The FMI 3.0 twin of `capi`: a ctypes binding of the FMI 3.0 Co-Simulation C API of the
packaged FMI 3.0 FMU (dist/fmi3/), with the same wrapper methods as `capi.Instance`, so that a
test of wrong calls runs over both standards.

Everything here mirrors fmi3FunctionTypes.h / fmi3PlatformTypes.h of the FMI 3.0 standard
(Modelica Association, "Functional Mock-up Interface Specification", version 3.0, 2022).
Values are asked for by FMI 2.0 kind (Real is Float64, Integer Int32); an array's value
reference stands for all its elements (FMI 3.0 section 2.2.7.1).
"""

import ctypes
import math
from collections.abc import Sequence
from ctypes import CFUNCTYPE, POINTER, byref, c_bool, c_char_p, c_double, c_int, c_size_t, c_uint32, c_void_p

from fmpy.model_description import ModelDescription

import capi
from capi import FROM_XML, OK

#: fmi3LogMessageCallback(instanceEnvironment, status, category, message): not variadic.
LOG_MESSAGE = CFUNCTYPE(None, c_void_p, c_int, c_char_p, c_char_p)

fmi3Instance = c_void_p
fmi3FMUState = c_void_p
_VR = POINTER(c_uint32)
_STATE = POINTER(fmi3FMUState)
_SIZE = c_size_t

#: FMI 2.0 kind -> FMI 3.0 type of fmpy's model description.
TYPES = {"Real": "Float64", "Integer": "Int32", "Boolean": "Boolean", "String": "String"}


def _access(t: str, ctype: type[ctypes._SimpleCData]) -> dict:
    return {
        f"fmi3Get{t}": (c_int, [fmi3Instance, _VR, _SIZE, POINTER(ctype), _SIZE]),
        f"fmi3Set{t}": (c_int, [fmi3Instance, _VR, _SIZE, POINTER(ctype), _SIZE]),
    }


#: (restype, argtypes) of the fmi3 functions the tests call.
SIGNATURES = {
    "fmi3GetVersion": (c_char_p, []),
    "fmi3SetDebugLogging": (c_int, [fmi3Instance, c_bool, _SIZE, POINTER(c_char_p)]),
    "fmi3InstantiateCoSimulation": (
        fmi3Instance,
        [c_char_p, c_char_p, c_char_p, c_bool, c_bool, c_bool, c_bool, _VR, _SIZE, c_void_p, LOG_MESSAGE, c_void_p],
    ),
    "fmi3InstantiateModelExchange": (
        fmi3Instance,
        [c_char_p, c_char_p, c_char_p, c_bool, c_bool, c_void_p, LOG_MESSAGE],
    ),
    "fmi3FreeInstance": (None, [fmi3Instance]),
    "fmi3EnterInitializationMode": (c_int, [fmi3Instance, c_bool, c_double, c_double, c_bool, c_double]),
    "fmi3ExitInitializationMode": (c_int, [fmi3Instance]),
    "fmi3EnterEventMode": (c_int, [fmi3Instance]),
    "fmi3EnterStepMode": (c_int, [fmi3Instance]),
    "fmi3EnterConfigurationMode": (c_int, [fmi3Instance]),
    "fmi3Terminate": (c_int, [fmi3Instance]),
    "fmi3Reset": (c_int, [fmi3Instance]),
    **_access("Float64", c_double),
    **_access("Int32", ctypes.c_int32),
    **_access("Boolean", c_bool),
    **_access("String", c_char_p),
    **_access("Float32", ctypes.c_float),
    **_access("UInt64", ctypes.c_uint64),
    "fmi3GetClock": (c_int, [fmi3Instance, _VR, _SIZE, POINTER(c_bool)]),
    "fmi3UpdateDiscreteStates": (c_int, [fmi3Instance] + [POINTER(c_bool)] * 5 + [POINTER(c_double)]),
    "fmi3GetFMUState": (c_int, [fmi3Instance, _STATE]),
    "fmi3SetFMUState": (c_int, [fmi3Instance, fmi3FMUState]),
    "fmi3FreeFMUState": (c_int, [fmi3Instance, _STATE]),
    "fmi3SerializedFMUStateSize": (c_int, [fmi3Instance, fmi3FMUState, POINTER(c_size_t)]),
    "fmi3SerializeFMUState": (c_int, [fmi3Instance, fmi3FMUState, c_void_p, _SIZE]),
    "fmi3DeserializeFMUState": (c_int, [fmi3Instance, c_void_p, _SIZE, _STATE]),
    "fmi3GetDirectionalDerivative": (
        c_int,
        [fmi3Instance, _VR, _SIZE, _VR, _SIZE, POINTER(c_double), _SIZE, POINTER(c_double), _SIZE],
    ),
    "fmi3GetAdjointDerivative": (
        c_int,
        [fmi3Instance, _VR, _SIZE, _VR, _SIZE, POINTER(c_double), _SIZE, POINTER(c_double), _SIZE],
    ),
    "fmi3GetOutputDerivatives": (c_int, [fmi3Instance, _VR, _SIZE, POINTER(c_int), POINTER(c_double), _SIZE]),
    "fmi3DoStep": (
        c_int,
        [fmi3Instance, c_double, c_double, c_bool] + [POINTER(c_bool)] * 3 + [POINTER(c_double)],
    ),
}


def load(so_path: str) -> ctypes.CDLL:
    """The FMI 3.0 FMU's shared library with typed functions."""
    return capi.load(so_path, SIGNATURES)


class Log(capi.Log):
    """capi.Log behind FMI 3.0's logger (which gives no instance name)."""

    def __init__(self) -> None:
        super().__init__()
        self.callback = LOG_MESSAGE(self._log3)

    def _log3(self, env: int | None, status: int, category: bytes | None, message: bytes | None) -> None:
        self.record(status, category, (message or b"").decode("utf-8", "replace"), None)


class Instance(capi.Instance):
    """One instance through the raw FMI 3.0 C API, with the methods of `capi.Instance`."""

    STANDARD = 3
    NAMES = {
        "FreeInstance": "fmi3FreeInstance",
        "SetDebugLogging": "fmi3SetDebugLogging",
        "ExitInitializationMode": "fmi3ExitInitializationMode",
        "Terminate": "fmi3Terminate",
        "Reset": "fmi3Reset",
        "GetFMUState": "fmi3GetFMUState",
        "SetFMUState": "fmi3SetFMUState",
        "FreeFMUState": "fmi3FreeFMUState",
        "SerializedFMUStateSize": "fmi3SerializedFMUStateSize",
        "SerializeFMUState": "fmi3SerializeFMUState",
        "DeserializeFMUState": "fmi3DeserializeFMUState",
        "GetDirectionalDerivative": "fmi3GetDirectionalDerivative",
    }
    ACCESS = {
        "Real": ("fmi3GetFloat64", "fmi3SetFloat64", c_double),
        "Integer": ("fmi3GetInt32", "fmi3SetInt32", ctypes.c_int32),
        "Boolean": ("fmi3GetBoolean", "fmi3SetBoolean", c_bool),
        "String": ("fmi3GetString", "fmi3SetString", c_char_p),
    }

    def __init__(
        self,
        lib: ctypes.CDLL,
        md: ModelDescription,
        resource_uri: str | None,
        name: str | bytes | None = "capi3",
        guid: str | object | None = FROM_XML,
        logger: bool = True,
        logging_on: bool = False,
        event_mode_used: bool = False,
        required_intermediate: Sequence[int] = (),
    ) -> None:
        """`resource_uri` is FMI 3.0's resourcePath (a native path of the resources folder),
        `guid` the instantiationToken (the description's by default)."""
        self.lib, self.md, self.log = lib, md, Log()
        self.sizes = {v.valueReference: math.prod(v.shape) for v in md.modelVariables}
        self.start: float = 0.0
        self.stop: float | None = None
        self.flags = (c_bool(), c_bool(), c_bool(), c_double())
        self.c = lib.fmi3InstantiateCoSimulation(
            None if name is None else capi._bytes(name),
            None if guid is None else (md.guid if guid is FROM_XML else guid).encode(),
            None if resource_uri is None else resource_uri.encode(),
            False,
            logging_on,
            event_mode_used,
            False,
            capi.vr_array(required_intermediate) if required_intermediate else None,
            len(required_intermediate),
            None,
            self.log.callback if logger else LOG_MESSAGE(),
            None,
        )
        self.t = 0.0

    # ---- lifecycle: the experiment is an argument of fmi3EnterInitializationMode ----
    def experiment(self, tolerance: float | None, start: float, stop: float | None) -> int:
        """fmi3EnterInitializationMode with this experiment."""
        return self.lib.fmi3EnterInitializationMode(
            self.c, tolerance is not None, tolerance or 0.0, start, stop is not None, stop or 0.0
        )

    def setup(self, start: float = 0.0, stop: float | None = None) -> int:
        """Keeps the experiment for enter_init (FMI 3.0 has no fmi3SetupExperiment)."""
        self.start, self.stop, self.t = start, stop, start
        return OK

    def enter_init(self) -> int:
        return self.experiment(None, self.start, self.stop)

    def do_step(self, t: float, h: float) -> int:
        """fmi3DoStep; its out-arguments are kept in `flags` (eventHandlingNeeded,
        terminateSimulation, earlyReturn, lastSuccessfulTime)."""
        return self.lib.fmi3DoStep(self.c, t, h, True, *[byref(f) for f in self.flags])

    # ---- values ----
    def vrs_of(self, kind: str) -> list[int]:
        return [v.valueReference for v in self.md.modelVariables if v.type == TYPES[kind]]

    def unknown_vr(self, kind: str) -> int:
        """A value reference of no variable of any type (past the highest one)."""
        return max(self.sizes) + 1

    def n_values(self, vrs: Sequence[int]) -> int:
        """The number of values `vrs` stand for (an array's reference: all its elements)."""
        return sum(self.sizes.get(v, 1) for v in vrs)

    def get_raw(
        self, kind: str, vrs: Sequence[int] | None, n: int, values: ctypes.Array | None, n_values: int | None = None
    ) -> int:
        """The getter of `kind` with the arguments as given; nValues is `n_values`, else the
        length of `values` (`n` for NULL)."""
        nv = (n if values is None else len(values)) if n_values is None else n_values
        return getattr(self.lib, self.ACCESS[kind][0])(
            self.c, None if vrs is None else capi.vr_array(vrs), n, values, nv
        )

    def set_raw(
        self, kind: str, vrs: Sequence[int] | None, n: int, values: ctypes.Array | None, n_values: int | None = None
    ) -> int:
        """The setter of `kind` with the arguments as given (see get_raw)."""
        nv = (n if values is None else len(values)) if n_values is None else n_values
        return getattr(self.lib, self.ACCESS[kind][1])(
            self.c, None if vrs is None else capi.vr_array(vrs), n, values, nv
        )

    def directional(self, unknowns: Sequence[int], knowns: Sequence[int], seed: Sequence[float]) -> int:
        out = (c_double * self.n_values(unknowns))()
        return self.fn("GetDirectionalDerivative")(
            self.c,
            capi.vr_array(unknowns),
            len(unknowns),
            capi.vr_array(knowns),
            len(knowns),
            self.buffer("Real", seed),
            len(seed),
            out,
            len(out),
        )
