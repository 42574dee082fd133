"""The sweep on a cluster of separate processes: a `dask scheduler` and `dask worker` processes
on 127.0.0.1 started by the test give the serial loop's rows exactly (the Monte Carlo study on
the FMU's turbulence, and the branch study, whose branches switch the turbulence of their seeds
on at the branch time of a deserialized state); the same over `tls://` with a throwaway CA and certificates made here by
openssl, and a client without a certificate of that CA is refused (plain TCP, or a certificate
of another CA)."""

import json
import pathlib
import subprocess
import sys
import time

import pytest

from sweep import studies
from sweep.engine import close, connect, tls_security
from sweep.fmu import FmuRef

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from test_sweep import BRANCH_S, BRANCHES, MC_RUNS, MC_SECONDS, SOAK_S, _same_rows  # noqa: E402

DASK = pathlib.Path(sys.executable).parent / "dask"
KW = dict(duration_s=MC_SECONDS, gust_sigma_m_s=2.0)
BRANCH_KW = dict(soak_s=SOAK_S, branch_s=BRANCH_S)


def _openssl(*args, cwd):
    subprocess.run(["openssl", *args], cwd=cwd, check=True, capture_output=True)


def _certificates(d):
    """A throwaway CA and one certificate for 127.0.0.1 signed by it (the scheduler's, the
    workers' and the client's: one identity is enough for the test)."""
    _openssl(
        "req",
        "-x509",
        "-newkey",
        "rsa:2048",
        "-nodes",
        "-days",
        "1",
        "-subj",
        "/CN=test-ca",
        "-keyout",
        "ca.key",
        "-out",
        "ca.pem",
        cwd=d,
    )
    _openssl(
        "req",
        "-newkey",
        "rsa:2048",
        "-nodes",
        "-subj",
        "/CN=127.0.0.1",
        "-keyout",
        "node.key",
        "-out",
        "node.csr",
        cwd=d,
    )
    (d / "ext.cnf").write_text("subjectAltName=IP:127.0.0.1\n")
    _openssl(
        "x509",
        "-req",
        "-in",
        "node.csr",
        "-CA",
        "ca.pem",
        "-CAkey",
        "ca.key",
        "-CAcreateserial",
        "-days",
        "1",
        "-extfile",
        "ext.cnf",
        "-out",
        "node.pem",
        cwd=d,
    )
    return d / "ca.pem", d / "node.pem", d / "node.key"


class Cluster:
    """A scheduler and a worker process (two single-threaded workers) on 127.0.0.1."""

    def __init__(self, d, tls=None):
        self.file = d / "scheduler.json"
        sec = []
        if tls:
            ca, cert, key = tls
            sec = ["--tls-ca-file", str(ca), "--tls-cert", str(cert), "--tls-key", str(key)]
        proto = ["--protocol", "tls"] if tls else []
        self.procs = [
            subprocess.Popen(
                [
                    str(DASK),
                    "scheduler",
                    "--host",
                    "127.0.0.1",
                    "--port",
                    "0",
                    "--no-dashboard",
                    "--scheduler-file",
                    str(self.file),
                    *proto,
                    *sec,
                ],
                stdout=subprocess.DEVNULL,
                stderr=open(d / "scheduler.log", "w"),
            )
        ]
        deadline = time.time() + 60
        while not self.file.exists() and time.time() < deadline:
            time.sleep(0.2)
        time.sleep(0.5)  # the file is written whole before the scheduler listens; be safe
        self.address = json.loads(self.file.read_text())["address"]
        self.procs.append(
            subprocess.Popen(
                [
                    str(DASK),
                    "worker",
                    "--scheduler-file",
                    str(self.file),
                    "--nworkers",
                    "2",
                    "--nthreads",
                    "1",
                    "--no-dashboard",
                    "--host",
                    "127.0.0.1",
                    *sec,
                ],
                stdout=subprocess.DEVNULL,
                stderr=open(d / "worker.log", "w"),
            )
        )

    def stop(self):
        for p in reversed(self.procs):
            p.terminate()
        for p in self.procs:
            try:
                p.wait(timeout=30)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()


@pytest.fixture(scope="module")
def ref(fmu_path):
    return FmuRef.of(fmu_path)


@pytest.fixture(scope="module")
def serial_rows(ref):
    return studies.run_montecarlo(ref, None, 7, MC_RUNS, **KW)


def _rows_on(cluster, ref, security=None, branches=False):
    """The Monte Carlo rows (with `branches`, also the branch study's rows) on `cluster`."""
    from distributed import Client

    # the workers first: connect() ships the package and the FMU to the workers it finds
    with Client(cluster.address, security=security, timeout=60) as c:
        c.wait_for_workers(2, timeout=120)
    client = connect(cluster.address, ref=ref, security=security)
    try:
        rows = studies.run_montecarlo(ref, client, 7, MC_RUNS, **KW)
        if not branches:
            return rows
        return rows, studies.run_branch(ref, client, 3, BRANCHES, 1, **BRANCH_KW)[0]
    finally:
        close(client)


def test_separate_process_cluster_equals_the_serial_loop(ref, serial_rows, tmp_path):
    c = Cluster(tmp_path)
    try:
        assert c.address.startswith("tcp://127.0.0.1:")
        rows, branch_rows = _rows_on(c, ref, branches=True)
        _same_rows(rows, serial_rows)
        _same_rows(branch_rows, studies.run_branch(ref, None, 3, BRANCHES, 1, **BRANCH_KW)[0])
    finally:
        c.stop()


def test_tls_cluster_equals_the_serial_loop_and_refuses_a_client_without_certificates(ref, serial_rows, tmp_path):
    tls = _certificates(tmp_path)
    c = Cluster(tmp_path, tls)
    try:
        assert c.address.startswith("tls://127.0.0.1:")
        _same_rows(_rows_on(c, ref, tls_security(*tls)), serial_rows)
        from distributed import Client
        from distributed.security import Security

        # plain TCP to the TLS port, and TLS that trusts the cluster but shows a certificate of
        # another CA: both refused
        rogue_dir = tmp_path / "rogue"
        rogue_dir.mkdir()
        _, rogue_cert, rogue_key = _certificates(rogue_dir)
        rogue = Security(
            tls_ca_file=str(tls[0]),
            tls_client_cert=str(rogue_cert),
            tls_client_key=str(rogue_key),
            require_encryption=True,
        )
        for address, security in [(c.address.replace("tls://", "tcp://"), None), (c.address, rogue)]:
            with pytest.raises((OSError, TimeoutError)):
                Client(address, security=security, timeout=10)
    finally:
        c.stop()
