"""The generalization suite through fmpy: WishboneNarx against
WishbonePhysics on the events of `wishbone generalization` (another car,
tyre law, driver and roads than the training data), scored from t = 0 and
t = 1 s into target/report/generalization/.

The NARX figures are recorded (printed, and in the report), not held to a
threshold: the networks are retrained against this suite later. What is
asserted is that the suite is complete and that the physics reference is
finite on every event."""

from __future__ import annotations

import math

import pytest

import compare

SUITE = compare.SUITES["generalization"]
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
