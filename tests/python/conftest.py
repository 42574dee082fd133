"""Session fixtures of the FMU harness: the packaged FMU, its extracted directory, the parsed model
description, the shared library through ctypes, and factories of instances; the same for the
FMI 3.0 FMU (dist/fmi3/, the `*3` fixtures).

The FMUs must be built first (scripts/test.sh does it):
    cargo build --release && .venv/bin/python packaging/build_fmu.py --no-reference
Set HV_FMU=/path/to/HypersonicVehicle.fmu (HV_FMU3 for the FMI 3.0 one) to test another build.
"""

import ctypes
import os
import pathlib
import zipfile
from collections.abc import Callable, Iterator

import pytest
from fmpy.fmi2 import FMU2Slave
from fmpy.model_description import ModelDescription

import capi
import capi3

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent.parent

MODEL = "HypersonicVehicle"


def _fmu(variable: str, default: pathlib.Path) -> pathlib.Path:
    path = pathlib.Path(os.environ.get(variable, default))
    if not path.is_file():
        pytest.fail(
            f"{path} not found: run `cargo build --release && "
            f".venv/bin/python packaging/build_fmu.py --no-reference` first"
        )
    return path


def _unzip(fmu: pathlib.Path, tmp_path_factory: pytest.TempPathFactory, name: str) -> pathlib.Path:
    d = tmp_path_factory.mktemp(name)
    with zipfile.ZipFile(fmu) as z:
        z.extractall(d)
    return d


def _factory(new: Callable[..., capi.Instance], resources: str) -> Iterator[Callable[..., capi.Instance]]:
    """Factory of raw C-API instances (`new(resource_uri=..., **kwargs)`); every instance made
    is freed at the end of the test."""
    made = []

    def factory(**kwargs: object) -> capi.Instance:
        kwargs.setdefault("resource_uri", resources)
        inst = new(**kwargs)
        made.append(inst)
        return inst

    yield factory
    for inst in made:
        inst.free()


@pytest.fixture(scope="session")
def fmu_path() -> pathlib.Path:
    return _fmu("HV_FMU", ROOT / "dist" / f"{MODEL}.fmu")


@pytest.fixture(scope="session")
def unzip_dir(fmu_path: pathlib.Path, tmp_path_factory: pytest.TempPathFactory) -> pathlib.Path:
    return _unzip(fmu_path, tmp_path_factory, "fmu")


@pytest.fixture(scope="session")
def md(fmu_path: pathlib.Path) -> ModelDescription:
    from fmpy import read_model_description

    return read_model_description(str(fmu_path))


@pytest.fixture(scope="session")
def so_path(unzip_dir: pathlib.Path) -> pathlib.Path:
    return unzip_dir / "binaries" / "linux64" / f"{MODEL}.so"


@pytest.fixture(scope="session")
def resource_uri(unzip_dir: pathlib.Path) -> str:
    """The resource location as fmpy passes it: a file: URI without a trailing slash."""
    return (unzip_dir / "resources").as_uri()


@pytest.fixture(scope="session")
def lib(so_path: pathlib.Path) -> ctypes.CDLL:
    return capi.load(so_path)


@pytest.fixture(scope="session")
def variables(md: ModelDescription) -> dict[str, object]:
    """name -> ScalarVariable of the model description."""
    return {v.name: v for v in md.modelVariables}


@pytest.fixture
def make(lib: ctypes.CDLL, md: ModelDescription, resource_uri: str) -> Iterator[Callable[..., capi.Instance]]:
    """Factory of raw FMI 2.0 C-API instances; every instance made is freed at the end of the test."""
    yield from _factory(lambda **kw: capi.Instance(lib, md, **kw), resource_uri)


# ---- the FMI 3.0 FMU ----


@pytest.fixture(scope="session")
def fmu3_path() -> pathlib.Path:
    return _fmu("HV_FMU3", ROOT / "dist" / "fmi3" / f"{MODEL}.fmu")


@pytest.fixture(scope="session")
def unzip3_dir(fmu3_path: pathlib.Path, tmp_path_factory: pytest.TempPathFactory) -> pathlib.Path:
    return _unzip(fmu3_path, tmp_path_factory, "fmu3")


@pytest.fixture(scope="session")
def md3(fmu3_path: pathlib.Path) -> ModelDescription:
    from fmpy import read_model_description

    return read_model_description(str(fmu3_path))


@pytest.fixture(scope="session")
def lib3(unzip3_dir: pathlib.Path) -> ctypes.CDLL:
    return capi3.load(str(unzip3_dir / "binaries" / "x86_64-linux" / f"{MODEL}.so"))


@pytest.fixture(scope="session")
def resource3_path(unzip3_dir: pathlib.Path) -> str:
    """FMI 3.0's resourcePath as fmpy passes it: the native path with a trailing separator."""
    return str(unzip3_dir / "resources") + os.sep


@pytest.fixture
def make3(lib3: ctypes.CDLL, md3: ModelDescription, resource3_path: str) -> Iterator[Callable[..., capi.Instance]]:
    """Factory of raw FMI 3.0 C-API instances (capi3); freed at the end of the test."""
    yield from _factory(lambda **kw: capi3.Instance(lib3, md3, **kw), resource3_path)


@pytest.fixture
def slave(md: ModelDescription, unzip_dir: pathlib.Path) -> Iterator[Callable[..., FMU2Slave]]:
    """Factory of fmpy FMU2Slave objects (instantiated); freed at the end of the test."""
    made = []

    def factory(name: str = "slave") -> FMU2Slave:
        s = FMU2Slave(
            guid=md.guid,
            unzipDirectory=str(unzip_dir),
            modelIdentifier=md.coSimulation.modelIdentifier,
            instanceName=name,
        )
        s.instantiate()
        made.append(s)
        return s

    yield factory
    for s in made:
        s.freeInstance()
