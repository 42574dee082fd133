"""The Dask engine: a cluster (LocalCluster by default, or an existing scheduler), the FMU shipped
to every worker as a file, studies mapped over it with a progress bar, and a serial loop that
runs the same task functions in this process (the reference the tests compare against).

Every task function catches its own failures and returns a row with a reason; a task whose
worker dies is re-run by the scheduler on another worker (Dask's own recovery of lost tasks), and
one that still fails (e.g. KilledWorker after repeated crashes) becomes a row with that reason.
Either way the study goes on and no row is lost.
"""

from __future__ import annotations

import io
import os
import pathlib
import zipfile
from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING, Any, TypeVar, cast

from distributed.diagnostics.plugin import WorkerPlugin
from tqdm import tqdm

from .rows import Row

if TYPE_CHECKING:
    from distributed import Client, Worker
    from distributed.security import Security

    from .fmu import FmuRef

S = TypeVar("S")

PACKAGE_DIR = pathlib.Path(__file__).resolve().parent
#: Columns that measure the machine, not the model: left out when runs are compared.
TIMING_PREFIX = "wall_"


class ShipFmu(WorkerPlugin):
    """Worker plugin: writes the FMU's bytes into the worker's local directory on setup (also on
    workers that join or are restarted later), so every worker reads the FMU from its own disk."""

    def __init__(self, ref: FmuRef, data: bytes) -> None:
        self.name = ref.plugin_name
        self.filename = f"{ref.sha256[:16]}-{pathlib.Path(ref.path).name}"
        self.data = data
        self.local_path: str | None = None

    def setup(self, worker: Worker) -> None:
        path = pathlib.Path(worker.local_directory) / self.filename
        if not path.exists():
            tmp = path.with_suffix(".part")
            tmp.write_bytes(self.data)
            os.replace(tmp, path)
        self.local_path = str(path)

    def teardown(self, worker: Worker) -> None:
        pass


def _package_zip() -> bytes:
    """This package as a zip for Client.upload_file (workers of an external cluster import it)."""
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w") as z:
        for f in sorted(PACKAGE_DIR.glob("*.py")):
            z.write(f, f"sweep/{f.name}")
    return buf.getvalue()


def tls_security(
    ca_file: str | os.PathLike[str], cert_file: str | os.PathLike[str], key_file: str | os.PathLike[str]
) -> Security:
    """Dask's security for a `tls://` scheduler: the CA that signed the cluster's certificates and
    this client's certificate and key (mutual TLS: the scheduler and the workers refuse a client
    without a certificate of that CA)."""
    from distributed.security import Security

    return Security(
        tls_ca_file=str(ca_file), tls_client_cert=str(cert_file), tls_client_key=str(key_file), require_encryption=True
    )


def connect(
    scheduler: str | None = None, workers: int = 2, ref: FmuRef | None = None, security: Security | None = None
) -> Client:
    """A dask.distributed Client: to `scheduler` (address; `security` for a `tls://` one, see
    `tls_security`) or to a new LocalCluster of `workers` single-threaded worker processes. Ships
    the FMU of `ref` to every worker."""
    from distributed import Client, LocalCluster

    if scheduler:
        client = Client(scheduler, security=security)
        tmp = pathlib.Path(os.environ.get("TMPDIR", "/tmp")) / f"sweep-{os.getpid()}.zip"
        tmp.write_bytes(_package_zip())
        try:
            client.upload_file(str(tmp))
        finally:
            tmp.unlink(missing_ok=True)
    else:
        cluster = LocalCluster(
            n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=":0", host="127.0.0.1"
        )
        client = Client(cluster)
    if ref is not None:
        client.register_plugin(ShipFmu(ref, pathlib.Path(ref.path).read_bytes()), name=ref.plugin_name)
    return client


def close(client: Client) -> None:
    cluster = getattr(client, "cluster", None)
    client.close()
    if cluster is not None:
        cluster.close()


def run_tasks(
    fn: Callable[..., Row],
    specs: Sequence[S],
    client: Client | None = None,
    desc: str = "runs",
    on_result: Callable[[int], object] | None = None,
    lost_row: Callable[[S, str], Row] | None = None,
    kwargs: dict[str, Any] | None = None,
) -> list[Row]:
    """Rows of `fn(spec)` for every spec, in the order of `specs`.

    With `client`, the specs go to the cluster and results are collected as they complete (a
    progress bar on stderr); without, a serial loop in this process. `kwargs` go to every call
    (Dask futures among them are resolved on the workers). `on_result(n_done)` is called
    after each result (the tests use it to kill a worker mid-study). A future that errs (its task
    raised past fn's own handling, or its workers kept dying) becomes `lost_row(spec, reason)`.
    """
    kwargs = kwargs or {}
    rows: list[Row | None] = [None] * len(specs)
    bar = tqdm(total=len(specs), desc=desc, unit="run", disable=os.environ.get("SWEEP_NO_BAR") == "1")
    if client is None:
        for i, spec in enumerate(specs):
            rows[i] = fn(spec, **kwargs)
            bar.update()
            if on_result:
                on_result(i + 1)
    else:
        from distributed import as_completed

        futures = client.map(fn, specs, pure=False, **kwargs)
        index = {f.key: i for i, f in enumerate(futures)}
        done = 0
        for fut in as_completed(futures):
            i = index[fut.key]
            try:
                rows[i] = fut.result()
            except Exception as e:  # noqa: BLE001  (kept as the run's reason)
                if lost_row is None:
                    raise
                rows[i] = lost_row(specs[i], f"task lost: {type(e).__name__}: {e}")
            fut.release()
            done += 1
            bar.update()
            if on_result:
                on_result(done)
    bar.close()
    return cast("list[Row]", rows)  # each one filled above, or an exception raised
