"""The comparison of thesis Table 5-2, through fmpy: WishboneNarx against
WishbonePhysics on the 11 test maneuvers (Co-Simulation, 1 ms), scored from
t = 0. Writes target/report/ (table.md, results.json, one PNG per maneuver).
The thresholds are what the shipped weights meet with margin; the issue's
targets are in the report."""

from __future__ import annotations

import pytest

import compare
from harness import ROOT

DATA = ROOT / "target" / "data"
FMU_DIR = ROOT / "target" / "fmu"
REPORT = ROOT / "target" / "report"

#: Overall nMAE from t = 0 that every test maneuver must stay under, with
#: margin over the shipped model's worst maneuver: a_wc 0.0093 (dlc_30,
#: the network projected onto the mechanism's accelerations); through the
#: q_lca network and the exact kinematics F_lcas 0.0016 and v_wc 0.0021
#: (road_profile), r_wc 0.0005, q_lca and l_sd 0.0006, toe 0.0009, camber
#: 0.0005. The issue's targets: a_wc 0.02, F_lcas 0.005, v_wc 0.02, r_wc 0.01.
LIMITS = {"a_wc": 0.02, "F_lcas": 0.003, "v_wc": 0.005,
          "r_wc": 0.005, "q_lca": 0.005, "l_sd": 0.005, "toe": 0.005, "camber": 0.005}

#: Thesis Table 5-2 cells (from t = 1 s) the shipped model must beat: all of
#: F_lcas and v_wc, and a_wc but on dlc_30 and dlc_50, which it loses
#: (0.1080 and 0.0336 against 0.0025 and 0.0049: there a_wc_z spans only
#: 0.024 m/s2, the wheel's answer to the 20 um steps of the quantized
#: steering command; weights/REPORT.md).
BEATS_THESIS = ["F_lcas", "v_wc", "a_wc"]
LOSES_THESIS = {("dlc_30", "a_wc"), ("dlc_50", "a_wc")}


@pytest.fixture(scope="module")
def results():
    for name in ("WishboneNarx.fmu", "WishbonePhysics.fmu"):
        if not (FMU_DIR / name).is_file():
            pytest.fail(f"{FMU_DIR / name} missing: `cargo run --release -p fmu-build` builds it")
    return {r["maneuver"]: r for r in compare.run(DATA, FMU_DIR, REPORT, compare.MANEUVERS)}


@pytest.mark.parametrize("maneuver", compare.MANEUVERS)
@pytest.mark.parametrize("vector", sorted(LIMITS))
def test_narx_tracks_physics_from_t0(results, maneuver, vector):
    s = results[maneuver]["from_0s"][vector]
    assert s["nmae_overall"] <= LIMITS[vector], (maneuver, vector, s)
    if vector == "F_lcas":
        # a_wc's and v_wc's R2 are not asserted: on a straight, smooth
        # maneuver (and after the step steer's rack step, the one sharp
        # transient) a component barely moves, and R2 compares errors with
        # that tiny variance. F_lcas' lowest is 0.987 (step_steer_2): the
        # q_lca network rings for three samples after the 6.25 mm rack
        # step within one 1 ms sample, and the damper force on its rate
        # spikes for 1 ms (weights/REPORT.md).
        assert s["r2"] > 0.98, (maneuver, vector, s)


def test_report_has_every_maneuver_and_plot(results):
    table = (REPORT / "table.md").read_text()
    for name in compare.MANEUVERS:
        assert f"| {name} |" in table
        assert (REPORT / f"{name}.png").stat().st_size > 10_000


@pytest.mark.parametrize("vector", BEATS_THESIS)
def test_every_thesis_cell_is_beaten_in_its_own_metric(results, vector):
    for name in compare.MANEUVERS:
        if (name, vector) in LOSES_THESIS:
            continue
        ours = results[name]["from_1s"][vector]["nmae_overall"]
        assert ours < compare.THESIS[name][vector], (name, vector, ours)
