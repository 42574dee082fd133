"""The sweep tool (python -m sweep) on a LocalCluster of two workers: every study gives exactly the
rows of a serial loop over the same seeds, a worker killed mid-study loses no row, a branch from a
deserialized state is bit-identical to continuing the original run, each branch in the FMU's own
turbulence of its seed switched on at the branch time; and the Rayleigh choking limit."""

import os
import signal

import numpy as np
import pytest

from sweep import branch, choking, studies
from sweep.__main__ import main as sweep_main
from sweep.engine import close, connect
from sweep.fmu import FmuRef, handle

os.environ.setdefault("SWEEP_NO_BAR", "1")

#: Small studies (seconds of flight) so that the whole file stays well under CI's budget.
MC_RUNS, MC_SECONDS = 4, 3.0
SOAK_S, BRANCH_S, BRANCHES = 10.0, 2.0, 3


def _model(row):
    """A row without its wall-clock columns (the machine's, not the model's numbers)."""
    return {k: v for k, v in row.items() if not k.startswith("wall_")}


def _same_rows(a, b):
    assert len(a) == len(b)
    for x, y in zip(a, b):
        x, y = _model(x), _model(y)
        assert x.keys() == y.keys()
        for k in x:
            same = (x[k] == y[k]) or (isinstance(x[k], float) and np.isnan(x[k]) and np.isnan(y[k]))
            assert same, f"run {x['run_id']} column {k}: {x[k]!r} != {y[k]!r}"


@pytest.fixture(scope="module")
def ref(fmu_path):
    return FmuRef.of(fmu_path)


@pytest.fixture(scope="module")
def client(ref):
    c = connect(None, 2, ref)
    yield c
    close(c)


def _reported(df, out, name):
    """The study's page and figure exist and the page lists every run."""
    assert (out / f"{name}.png").stat().st_size > 0
    assert (out / f"{name}.html").read_text().count("<tr>") > len(df)


def test_envelope_on_two_workers_equals_the_serial_loop(ref, client, tmp_path):
    # Mach 6 at 100 000 ft has no trim (manual, "Trim envelope": thermal-choking limit): its row must be kept.
    args = ([6.0, 8.0], [85000.0, 100000.0])
    rows = studies.run_envelope(ref, client, *args)
    _same_rows(rows, studies.run_envelope(ref, None, *args))
    assert [r["status"] for r in rows] == ["ok", "ok", "failed", "ok"]
    assert "no trim" in rows[2]["reason"]
    assert all(r["short_period_root"] > 0 for r in rows if r["status"] == "ok")
    _reported(studies.envelope_report(rows, tmp_path, "test", 0.0), tmp_path, "envelope")


def test_montecarlo_on_two_workers_equals_the_serial_loop(ref, client, tmp_path, fmu_path):
    kw = dict(duration_s=MC_SECONDS, gust_sigma_m_s=2.0)
    rows = studies.run_montecarlo(ref, client, 7, MC_RUNS, **kw)
    _same_rows(rows, studies.run_montecarlo(ref, None, 7, MC_RUNS, **kw))
    assert len({r["seed"] for r in rows}) == MC_RUNS
    assert all(r["status"] == "ok" and r["t_end_s"] > 0.99 * MC_SECONDS for r in rows)
    # The FMU's own turbulence, one seed a run: each run meets its own, of the set size (over
    # 3 s, 13 vertical time scales, the rms of one run lies within a factor 2 of sigma_w)
    assert len({r["gust_rms_m_s"] for r in rows}) == MC_RUNS
    assert all(0.5 * 2.0 < r["gust_rms_m_s"] < 2.0 * 2.0 for r in rows), [r["gust_rms_m_s"] for r in rows]
    _reported(studies.montecarlo_report(rows, tmp_path, "test", 0.0), tmp_path, "montecarlo")
    # One row of the results file replays alone to the same numbers (exit status 0).
    assert sweep_main(["replay", str(tmp_path / "montecarlo.parquet"), "2", "--fmu", str(fmu_path)]) == 0


def test_branch_study_on_two_workers_equals_the_serial_loop(ref, client, tmp_path):
    kw = dict(soak_s=SOAK_S, branch_s=BRANCH_S)
    rows, _, state, _ = studies.run_branch(ref, client, 3, BRANCHES, 1, **kw)
    serial, _, serial_state, _ = studies.run_branch(ref, None, 3, BRANCHES, 1, **kw)
    assert state == serial_state
    _same_rows(rows, serial)
    # The control run from t = 0 repeats branch 0 and must give its numbers exactly.
    rerun = _model(rows[-1])
    assert rerun.pop("from_zero") and rerun.pop("run_id") == BRANCHES
    first = _model(rows[0])
    first.pop("from_zero"), first.pop("run_id")
    assert rerun == first
    # Each branch flies the FMU's turbulence of its own seed, switched on at the branch time
    # from a calm soak: distinct, non-zero rms
    branch_rms = [r["gust_rms_m_s"] for r in rows[:BRANCHES]]
    assert len(set(branch_rms)) == BRANCHES and min(branch_rms) > 0, branch_rms
    df, info = studies.branch_report(rows, 1.0, tmp_path, "test", 0.0)
    assert info["re-runs identical to their branch"] == "1/1"
    _reported(df, tmp_path, "branch")


def test_branch_from_a_deserialized_state_is_bit_identical_to_continuing(ref, client):
    spec = branch.specs(11, 1, 0, soak_s=SOAK_S, branch_s=BRANCH_S)[0]
    h = handle(ref)
    with h.instance(branch.base_params(spec)) as inst:
        branch.soak(inst, spec.soak_s)
        state, t_state = inst.serialize(), inst.time
        _, reason, original = branch._branch(inst, spec, record=True)
    assert reason == ""
    row, restored = client.submit(branch.run, ref, spec, state, t_state, record=True, pure=False).result()
    assert row["status"] == "ok"
    assert restored.shape == original.shape and restored.shape[0] == round(BRANCH_S / 0.01)
    assert restored.tobytes() == original.tobytes()


def test_a_worker_killed_during_a_study_loses_no_result(ref):
    kw = dict(duration_s=MC_SECONDS, gust_sigma_m_s=1.0)
    runs = 8
    c = connect(None, 2, ref)
    try:
        pids = c.run(os.getpid)
        victim = sorted(pids.values())[0]
        killed = {}

        def kill_after_first(done):
            if done == 1:
                os.kill(victim, signal.SIGKILL)
                killed["at"] = done

        rows = studies.run_montecarlo(ref, c, 5, runs, on_result=kill_after_first, **kw)
        c.wait_for_workers(2, timeout=60)
        assert killed["at"] == 1 and victim not in c.run(os.getpid).values()
    finally:
        close(c)
    assert [r["run_id"] for r in rows] == list(range(runs))
    assert all(r["status"] == "ok" for r in rows), [r["reason"] for r in rows]
    _same_rows(rows, studies.run_montecarlo(ref, None, 5, runs, **kw))


def test_analytic_rayleigh_choking_ratio():
    # T0/T0* = 1 at Mach 1, and (gamma+1)(gamma-1)/gamma^2 as M -> infinity (Rayleigh flow).
    assert choking.rayleigh_t0_ratio(1.0) == pytest.approx(1.0, rel=1e-15)
    assert choking.rayleigh_t0_ratio(1e4) == pytest.approx(2.4 * 0.4 / 1.96, rel=1e-6)
    y = {
        "combustor_inlet_mach": 3.0,
        "combustor_inlet_total_temperature": 1000.0,
        "fuel_mass_flow": 0.0,
        "captured_mass_flow": 1.0,
    }
    assert choking.margin({**y, "combustor_exit_total_temperature": 1000.0}) == 1.0
    t_star = 1000.0 / choking.rayleigh_t0_ratio(3.0)
    assert choking.margin({**y, "combustor_exit_total_temperature": t_star}) == pytest.approx(0.0, abs=1e-12)


def test_a_freed_instance_leaves_fmpy_logging_usable(fmu_path):
    """fmpy's native log proxy (fmpy.logging.addLoggerProxy, which formats the variadic
    message) keeps one process-wide pointer to the last Python logger registered with it. A
    sweep instance, freed and collected, must not leave that pointer dangling: an FMU
    instantiated afterwards with fmpy's default callbacks that logs (a getter called before
    initialization: an error message) has its message printed, and the process lives. Run in a subprocess, so a
    crash is a failure of this test, not of the test run."""
    import subprocess
    import sys

    code = f"""
import gc
import fmpy
from fmpy.fmi2 import FMU2Slave
from sweep.fmu import FmuRef, handle
h = handle(FmuRef.of({str(fmu_path)!r}))
with h.instance({{}}, initialize=False):
    pass
gc.collect()
s = FMU2Slave(guid=h.md.guid, unzipDirectory=str(h.unzipdir),
              modelIdentifier=h.md.coSimulation.modelIdentifier, instanceName="after")
s.instantiate()
try:
    s.getReal([0])
except Exception as e:
    print("refused:", e)
s.freeInstance()
"""
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, f"rc {r.returncode}\n{r.stdout}\n{r.stderr}"
    assert "[ERROR] fmi2GetReal: illegal call sequence" in r.stdout, r.stdout


def test_each_instance_keeps_its_own_messages(ref):
    """Two instances alive at once (as on a threaded Dask worker): the error of the first one
    goes to its own log, not to the log of the one instantiated last (fmpy's native proxy
    calls one process-wide logger; the instances are told apart by their
    componentEnvironment)."""
    h = handle(ref)
    with h.instance({}, initialize=False) as first, h.instance({}, initialize=False) as second:
        with pytest.raises(Exception, match="fmi2GetReal"):
            first.slave.getReal([0])
        assert [m for _, _, m in first.log] == ["fmi2GetReal: illegal call sequence: not allowed in state Instantiated"]
        assert second.log == []
