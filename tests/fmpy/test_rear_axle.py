"""The rear axle as a user gets it: `wishbone pipeline` on the rear-left
geometry (PHYSICS.md Table A2, not steered) with the quick budget, run by
tests/run.sh into target/pipeline/rear_left/. The harness tests of the
other files run on its two FMUs as well (harness.REAR_DIR); here: the
comparison at thresholds the quick budget meets, and `s_rack` ignored by
both FMUs through fmpy."""

from __future__ import annotations

import json

import numpy as np
import pytest

import compare
from harness import REAR_DIR, REAR_PREFIX

RUN = REAR_DIR.parent
COMMAND = ("target/release/wishbone pipeline --geometry src/physics/rear_left.json "
           "--out target/pipeline/rear_left --identifier WishboneRear --budget quick")

#: Overall nMAE from t = 0 on every test maneuver, with margin over the
#: quick budget's worst (1 restart of 20 + 20 epochs; measured: a_wc
#: 0.0691 dlc_100, F_lcas 0.0119, v_wc 0.0220 and r_wc 0.0017 road_profile).
LIMITS = {"a_wc": 0.1, "F_lcas": 0.02, "v_wc": 0.035, "r_wc": 0.005, "q_lca": 0.005}


@pytest.fixture(scope="module")
def results():
    path = RUN / "report" / "results.json"
    if not path.is_file():
        pytest.fail(f"{path} missing: `{COMMAND}` makes it (tests/run.sh runs it)")
    return {r["maneuver"]: r for r in json.loads(path.read_text())}


def test_the_run_has_both_fmus_and_every_comparison(results):
    for model in ("Narx", "Physics"):
        assert (REAR_DIR / f"{REAR_PREFIX}{model}.fmu").is_file()
    assert sorted(results) == sorted(compare.MANEUVERS)


@pytest.mark.parametrize("group", sorted(LIMITS))
def test_the_rear_narx_tracks_the_rear_physics(results, group):
    for name, r in results.items():
        assert r["from_0s"][group]["nmae_overall"] <= LIMITS[group], (name, group)


@pytest.mark.parametrize("model", ["Narx", "Physics"])
def test_s_rack_is_ignored_through_fmpy(model):
    signals = compare.read_maneuver(RUN / "data" / "step_steer_1.csv")[:3000]
    assert np.all(signals["s_rack"] == 0.0)
    steered = signals.copy()
    steered["s_rack"] = 0.02 * np.sin(2 * np.pi * 0.5 * signals["time"])
    outputs = ["a_wc_z", "F_lcas_z", "r_wc_y", "toe", "camber"]
    fmu = REAR_DIR / f"{REAR_PREFIX}{model}.fmu"
    a = compare.simulate(fmu, signals, outputs)
    b = compare.simulate(fmu, steered, outputs)
    for name in outputs:
        assert np.array_equal(a[name], b[name]), name
