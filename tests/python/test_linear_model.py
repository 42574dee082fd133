"""The linearization tool (scripts/linear_model.py over src/bin/linear_model.rs): the
JSON and .mat files agree, the poles are named, the zeros are the pencil's, and a short soak
gives one model per soak time. Needs the release build (scripts/test.sh builds it)."""

import json
import pathlib
import subprocess
import sys

import numpy as np
import scipy.io

import linear_model as lm

ROOT = pathlib.Path(__file__).resolve().parent.parent.parent

# Mode names of the default vehicle (3 retained modes; the default actuators: the surfaces'
# second-order pair and the fuel valve's lag): 14 poles.
EXPECTED_MODES = {
    "short period": 2,
    "phugoid": 2,
    "altitude": 1,
    "bending 1": 2,
    "bending 2": 2,
    "bending 3": 2,
    "actuator": 3,
}


def tool(tmp_path, *args):
    subprocess.run(
        [sys.executable, str(ROOT / "scripts" / "linear_model.py"), "--out-dir", str(tmp_path), "--name", "lm", *args],
        check=True,
        cwd=ROOT,
        capture_output=True,
    )


def test_json_and_mat_agree(tmp_path):
    tool(tmp_path, "--stations-ft", "30,80")
    rec = json.loads((tmp_path / "lm.json").read_text())
    mat = scipy.io.loadmat(tmp_path / "lm.mat")
    for k in "ABCD":
        assert np.array_equal(np.array(rec[k]), mat[k]), k
    assert [str(s[0]) for s in mat["states"].ravel()] == rec["states"]
    assert rec["outputs"][-2:] == ["n_z@9.144m", "n_z@24.384m"]
    modes = [p["mode"] for p in rec["poles"]]
    assert {m: modes.count(m) for m in set(modes)} == EXPECTED_MODES


def test_zeros_are_roots_of_the_transfer_function(tmp_path):
    """Each finite zero of elevator -> gamma makes the transfer function C (sI - A)^-1 B + D
    vanish relative to its size near there (it is a root of the numerator polynomial)."""
    tool(tmp_path)
    rec = json.loads((tmp_path / "lm.json").read_text())
    a, b, c, d = lm.subsystem(rec, ["elevator"], ["gamma"])
    n = a.shape[0]

    def g(s):
        return (c @ np.linalg.solve(s * np.eye(n) - a, b) + d)[0, 0]

    eig = np.linalg.eigvals(a)
    for z in rec["zeros"]["elevator->gamma"]:
        s = z["re"] + 1j * z["im"]
        if abs(s) < 1e-6:
            continue
        # a decoupling zero (a mode the elevator does not reach, the fuel valve's) is also a
        # pole: the transfer function is not defined there
        if np.min(np.abs(eig - s)) < 1e-6 * abs(s):
            continue
        # |G| at the zero against |G| on a circle of 1 % of |s| around it (a root makes the
        # ratio about the distance fraction, here well under 0.1).
        ring = np.mean([abs(g(s + 0.01 * abs(s) * np.exp(1j * t))) for t in np.linspace(0, 6, 7)])
        assert abs(g(s)) < 0.1 * ring, s
    real_rhp = [z["re"] for z in rec["zeros"]["elevator->gamma"] if z["re"] > 0.5 and abs(z["im"]) < 1e-9]
    assert real_rhp, "non-minimum-phase zero of elevator to gamma (Doman 2007)"


def test_short_soak_gives_one_model_per_time(tmp_path):
    tool(tmp_path, "--soak", "0,20", "--constant-mass")
    recs = [json.loads((tmp_path / f"lm_soak{s}s.json").read_text()) for s in (0, 20)]
    assert [r["condition"]["soak_s"] for r in recs] == [0, 20]
    assert recs[1]["trim"]["residual"] < 1e-8
    # 20 s of heating at Mach 8 warms the structure a little: it does not cool.
    assert recs[1]["structure_temperature_mean_k"] >= recs[0]["structure_temperature_mean_k"]
