"""The FMU on one process (a Dask worker or the client): extracted once, instances with their log
captured, per-run vehicle configurations written into the resources folder.

Parameters the FMU does not expose as FMI parameters are set through its ``vehicle_config``
string parameter, which names a JSON file inside the FMU's resources folder: each run writes its
perturbed copy of ``resources/vehicle.json`` there under a unique name and removes it afterwards.
"""

from __future__ import annotations

import atexit
import ctypes
import hashlib
import itertools
import json
import os
import pathlib
import shutil
import tempfile
import uuid
from _ctypes import CFuncPtr as _CFuncPtr
from collections.abc import Iterator, Mapping, Sequence
from contextlib import contextmanager
from dataclasses import dataclass
from functools import cache
from typing import TYPE_CHECKING, Any, cast

if TYPE_CHECKING:
    from distributed import Worker

    from .engine import ShipFmu

#: A value of an FMI variable as the studies set it (Real, Integer/Enumeration, Boolean, String).
Value = float | int | bool | str

FMI2_LAST_SUCCESSFUL_TIME = 2  # fmi2StatusKind


class RunFailed(Exception):
    """A run that cannot go on: failed initialization (trim) or a step that returned
    fmi2Discard / fmi2Error. `reason` is the FMU's own message when it logged one."""

    def __init__(self, reason: str, time: float = float("nan")) -> None:
        super().__init__(reason)
        self.reason = reason
        self.time = time


@dataclass(frozen=True)
class FmuRef:
    """How a task finds the FMU: its path on the client and its SHA-256 (the worker plugin that
    ships it is named after the hash, so two FMUs never mix)."""

    path: str
    sha256: str

    @staticmethod
    def of(path: str | os.PathLike[str]) -> FmuRef:
        data = pathlib.Path(path).read_bytes()
        return FmuRef(str(pathlib.Path(path).resolve()), hashlib.sha256(data).hexdigest())

    @property
    def plugin_name(self) -> str:
        return f"sweep-fmu-{self.sha256[:16]}"

    def local_path(self) -> pathlib.Path:
        """The FMU file on this process: the shipped copy on a Dask worker, else `path`."""
        worker = _this_worker()
        plugin = cast("ShipFmu | None", worker.plugins.get(self.plugin_name)) if worker is not None else None
        if plugin is None:
            return pathlib.Path(self.path)
        assert plugin.local_path is not None, "a worker sets its plugins up before it runs a task"
        return pathlib.Path(plugin.local_path)


def _this_worker() -> Worker | None:
    """The Dask worker running this code, or None."""
    try:
        from distributed import get_worker

        return get_worker()
    except (ImportError, ValueError):
        return None


_HANDLES: dict[str, FmuHandle] = {}


def handle(ref: FmuRef) -> FmuHandle:
    """The process-wide extracted FMU for `ref` (extracted on first use)."""
    h = _HANDLES.get(ref.sha256)
    if h is None:
        worker = _this_worker()
        # On a worker, extract into its own directory (Dask removes it, even after a kill).
        scratch = worker.local_directory if worker is not None else None
        h = _HANDLES[ref.sha256] = FmuHandle(ref.local_path(), scratch)
    return h


class FmuHandle:
    """One extracted FMU: model description, value references, the base vehicle configuration."""

    def __init__(self, fmu_path: str | os.PathLike[str], scratch: str | None = None) -> None:
        from fmpy import extract, read_model_description

        self.fmu_path = pathlib.Path(fmu_path)
        self.md: Any = read_model_description(str(fmu_path))  # fmpy's ModelDescription
        unzipdir = tempfile.mkdtemp(prefix="sweep-fmu-", dir=scratch)
        self.unzipdir = pathlib.Path(extract(str(fmu_path), unzipdir=unzipdir))
        atexit.register(shutil.rmtree, self.unzipdir, True)
        self.resources = self.unzipdir / "resources"
        self.variables: dict[str, Any] = {v.name: v for v in self.md.modelVariables}  # fmpy ScalarVariables
        self.vr: dict[str, int] = {n: v.valueReference for n, v in self.variables.items()}
        self.base_config: dict[str, Any] = json.loads((self.resources / "vehicle.json").read_text())

    def write_config(self, config: Mapping[str, Any]) -> str:
        """Writes `config` into the resources folder under a unique name; returns the name."""
        name = f"sweep-{os.getpid()}-{uuid.uuid4().hex}.json"
        (self.resources / name).write_text(json.dumps(config))
        return name

    def remove_config(self, name: str) -> None:
        (self.resources / name).unlink(missing_ok=True)

    @contextmanager
    def instance(
        self, params: Mapping[str, Value], config: Mapping[str, Any] | None = None, initialize: bool = True
    ) -> Iterator[Instance]:
        """An initialized FMU2Slave with `params` ({name: value}) set in initialization mode and,
        if `config` is given, that vehicle configuration; freed on exit. Raises RunFailed with
        the FMU's message when initialization (the trim) fails."""
        config_name = self.write_config(config) if config is not None else None
        try:
            inst = Instance(self, f"run-{uuid.uuid4().hex[:8]}")
            try:
                if initialize:
                    if config_name is not None:
                        params = {**params, "vehicle_config": config_name}
                    inst.initialize(params)
                yield inst
            finally:
                inst.free()
        finally:
            if config_name is not None:
                self.remove_config(config_name)


#: The logs of the live instances, by the componentEnvironment each was instantiated with.
_LOGS: dict[int, list[tuple[int, str, str]]] = {}
_NEXT_ENV = itertools.count(1)


def _dispatch(env: int | None, name: bytes | None, status: int, category: bytes | None, message: bytes | None) -> None:
    """The one Python logger of every instance: appends (fmi2Status, category, message) to the
    log of the instance whose componentEnvironment is `env`; prints a message of any other FMU
    as fmpy's default logger does."""
    log = _LOGS.get(env or 0)
    if log is None:
        from fmpy.fmi2 import printLogMessage

        printLogMessage(env, name or b"", status, category or b"", message or b"")
        return
    log.append((status, (category or b"").decode(errors="replace"), (message or b"").decode(errors="replace")))


@cache
def _logger() -> _CFuncPtr:
    """`_dispatch` as an fmi2CallbackLogger, made once and kept for the life of the process.
    fmpy's native proxy (fmpy.logging.addLoggerProxy, which formats the variadic message the
    FMU logs as "%s" + text) keeps one process-wide pointer to the last logger registered with
    it, and calls it for every FMU whose callbacks carry the proxy, fmpy's own default ones
    included: a logger made per instance would leave that pointer dangling once the instance
    is collected, and the next FMU's message would crash the process."""
    from fmpy.fmi2 import fmi2CallbackLoggerTYPE

    return fmi2CallbackLoggerTYPE(_dispatch)


class Instance:
    """An fmpy FMU2Slave whose log messages are kept (`log`), with the calls the studies use."""

    def __init__(self, h: FmuHandle, name: str) -> None:
        from fmpy import calloc, free
        from fmpy.fmi2 import (
            FMU2Slave,
            fmi2CallbackAllocateMemoryTYPE,
            fmi2CallbackFreeMemoryTYPE,
            fmi2CallbackFunctions,
        )
        from fmpy.logging import addLoggerProxy

        self.h = h
        self.vr = h.vr
        self.log: list[tuple[int, str, str]] = []  # (fmi2Status, category, message)
        self.time = 0.0
        self._env = next(_NEXT_ENV)
        _LOGS[self._env] = self.log

        cb = fmi2CallbackFunctions()
        cb.logger = _logger()
        cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        cb.componentEnvironment = self._env
        addLoggerProxy(ctypes.byref(cb))
        self._callbacks = cb  # keep the ctypes callbacks alive as long as the instance
        self.slave = FMU2Slave(
            guid=h.md.guid,
            unzipDirectory=str(h.unzipdir),
            modelIdentifier=h.md.coSimulation.modelIdentifier,
            instanceName=name,
        )
        try:
            self.slave.instantiate(callbacks=cb, loggingOn=False)
        except BaseException:
            del _LOGS[self._env]
            raise
        self._freed = False

    def last_message(self, default: str) -> str:
        """The FMU's last error (else warning) message, else `default`."""
        for wanted in (3, 2, 1):  # fmi2Error, fmi2Discard, fmi2Warning
            for status, _cat, msg in reversed(self.log):
                if status >= wanted and msg:
                    return msg
        return default

    def set(self, values: Mapping[str, Value]) -> None:
        """Sets {name: value} with the setter of each variable's type."""
        for name, value in values.items():
            v = self.h.variables[name]
            if v.type == "Real":
                self.slave.setReal([v.valueReference], [float(value)])
            elif v.type in ("Integer", "Enumeration"):
                self.slave.setInteger([v.valueReference], [int(value)])
            elif v.type == "Boolean":
                self.slave.setBoolean([v.valueReference], [bool(value)])
            elif v.type == "String":
                self.slave.setString([v.valueReference], [str(value)])
            else:
                raise ValueError(f"{name}: type {v.type}")

    def initialize(self, params: Mapping[str, Value], start_time: float = 0.0) -> None:
        from fmpy.fmi1 import FMICallException

        try:
            self.slave.setupExperiment(startTime=start_time)
            self.slave.enterInitializationMode()
            self.set(params)
            self.slave.exitInitializationMode()
        except FMICallException as e:
            raise RunFailed(self.last_message(f"initialization: {e}"), start_time) from None
        self.time = start_time

    def get(self, names: Sequence[str]) -> dict[str, float]:
        return dict(zip(names, self.slave.getReal([self.vr[n] for n in names])))

    def get_reals(self, vrs: Sequence[int]) -> list[float]:
        return self.slave.getReal(vrs)

    def step(self, dt: float) -> None:
        """One communication step from self.time; RunFailed on fmi2Discard or fmi2Error."""
        from fmpy.fmi1 import FMICallException

        try:
            self.slave.doStep(currentCommunicationPoint=self.time, communicationStepSize=dt)
        except FMICallException as e:
            reached = self.time
            try:
                reached = self.slave.getRealStatus(FMI2_LAST_SUCCESSFUL_TIME)
            except FMICallException:
                pass
            raise RunFailed(self.last_message(f"doStep: {e}"), reached) from None
        self.time += dt

    def serialize(self) -> bytes:
        """The FMU state as bytes (fmi2GetFMUstate + fmi2SerializeFMUstate)."""
        state = self.slave.getFMUstate()
        try:
            return bytes(self.slave.serializeFMUstate(state))
        finally:
            self.slave.freeFMUstate(state)

    def restore(self, data: bytes, time: float) -> None:
        """Loads a serialized state (fmi2DeSerializeFMUstate + fmi2SetFMUstate) at `time`."""
        state = self.slave.deSerializeFMUstate(data)
        try:
            self.slave.setFMUstate(state)
        finally:
            self.slave.freeFMUstate(state)
        self.time = time

    def free(self) -> None:
        if not self._freed:
            self._freed = True
            try:
                self.slave.terminate()
            except Exception:  # noqa: BLE001  (a terminated or discarded instance may refuse)
                pass
            self.slave.freeInstance()  # fmpy unloads its copy of the shared library here too
            _LOGS.pop(self._env, None)
