"""The generalization suite through fmpy: WishboneNarx against
WishbonePhysics on the events of `wishbone generalization` (another car,
tyre law, driver and roads than the training data), scored from t = 0 and
t = 1 s into target/report/generalization/.

Every output that comes through the q_lca network and the exact
kinematics (F_lcas, v_wc, r_wc, q_lca, l_sd, toe, camber) is held to
thresholds it meets with margin here too, and a_wc, its own network
projected onto the mechanism's accelerations, to the issue's 0.02, which
the best-of-50 network meets on every event (weights/REPORT.md). Also asserted: the suite
is complete, the physics reference finite on every event, and the envelope
monitor flags the events of novel combinations and hardly a good sample."""

from __future__ import annotations

import math

import pytest

import compare

SUITE = compare.SUITES["generalization"]

#: nMAE from t = 0 and from t = 1 s that every event must stay under
#: (measured worst: F_lcas 0.0026 and v_wc 0.0028 on iso_c_80, r_wc and
#: q_lca 0.0016 on cleats_30, a_wc 0.0123 on iso_d_30; the issue's targets
#: a_wc 0.02, F_lcas 0.005, v_wc 0.02, r_wc 0.01).
LIMITS = {"a_wc": 0.02, "F_lcas": 0.004, "v_wc": 0.005, "r_wc": 0.005, "q_lca": 0.005, "l_sd": 0.005,
          "toe": 0.005, "camber": 0.005}
FMU_DIR = compare.ROOT / "target" / "fmu"


@pytest.fixture(scope="module")
def results():
    for name in ("WishboneNarx.fmu", "WishbonePhysics.fmu"):
        if not (FMU_DIR / name).is_file():
            pytest.fail(f"{FMU_DIR / name} missing: `cargo run --release -p fmu-build` builds it")
    missing = [n for n in SUITE.maneuvers if not (SUITE.data / f"{n}.csv").is_file()]
    if missing:
        pytest.fail(f"{SUITE.data}: no CSV for {', '.join(missing)}: run `{SUITE.generate}`")
    rows = compare.run(SUITE.data, FMU_DIR, SUITE.out, SUITE.maneuvers, SUITE)
    return {r["maneuver"]: r for r in rows}


def test_suite_files_are_complete_and_in_the_maneuver_layout():
    header = "time,F_wc_x,F_wc_y,F_wc_z,M_wc_x,M_wc_y,M_wc_z,s_rack"
    csvs = sorted(p.stem for p in SUITE.data.glob("*.csv") if not p.name.endswith(".targets.csv"))
    assert csvs == sorted(SUITE.maneuvers)
    for name in SUITE.maneuvers:
        with open(SUITE.data / f"{name}.csv") as f:
            assert f.readline().strip() == header, name
            rows = sum(1 for _ in f)
        assert 5_000 <= rows <= 20_001, (name, rows)


def test_physics_reference_is_finite_and_figures_are_recorded(results):
    print()
    for name in SUITE.maneuvers:
        r = results[name]
        assert r["reference_finite"], name
        figures = []
        for vector in compare.VECTORS:
            for key in ("from_0s", "from_1s"):
                s = r[key][vector]
                figures.append(f"{vector} {key} nMAE {s['nmae_overall']:.4f} R2 {s['r2']:.4f}")
                assert not math.isnan(s["nmae_overall"]), (name, vector, key)
        print(f"{name}: " + "; ".join(figures) + f"; in envelope {100 * r['in_envelope_fraction']:.1f} %")
    table = (SUITE.out / "table.md").read_text()
    assert "thesis" not in table.split("## From t = 1 s")[1].split("\n")[2]
    for name in SUITE.maneuvers:
        assert f"| {name} |" in table
        assert (SUITE.out / f"{name}.png").stat().st_size > 10_000


@pytest.mark.parametrize("group", sorted(LIMITS))
def test_outputs_through_the_kinematics_generalize(results, group):
    for name in SUITE.maneuvers:
        for key in ("from_0s", "from_1s"):
            assert results[name][key][group]["nmae_overall"] <= LIMITS[group], (name, key, group)


def test_the_envelope_monitor_flags_novel_combinations_and_few_good_samples(results):
    # The slalom combines loads the racetrack never does (measured: in the
    # envelope 62.6 % of the time). Over the suite the flag falls on large
    # errors far more often than on good samples (measured 56.2 % against
    # 6.8 %; the flags depend on the inputs only, so as the outputs got
    # better, flagged samples became good: 16.9 % against 3.8 % before the
    # a_wc projection, 37.3 % against 5.4 % with the best-of-2 q_lca).
    assert results["slalom_60"]["in_envelope_fraction"] < 0.8
    total = {k: sum(r["monitor"][k] for r in results.values())
             for k in ("large", "large_flagged", "good", "good_flagged")}
    hit = total["large_flagged"] / total["large"]
    false = total["good_flagged"] / total["good"]
    assert false <= 0.07 and hit >= 4 * false, total
