"""Run WishboneNarx and WishbonePhysics through fmpy on every maneuver of a suite.

Both FMUs get the same maneuver CSV (its header is the FMU input names) in
Co-Simulation with 1 ms communication steps, as a HIL rig or Simulink would
drive them. The physics FMU is the ground truth; the table compares the NARX
outputs against it like thesis Table 5-2 (nMAE, first second skipped), and
also from t = 0, where our equilibrium-initialised delay states should not
need the skip.

Two suites: `thesis` (the 11 test maneuvers of thesis Table 5-2 in
target/data, thesis figures beside ours) and `generalization` (the
independent events of `wishbone generalization` in
target/data/generalization, which the trainer never sees; no thesis
column, the thesis has none).

    python tests/fmpy/compare.py [--suite thesis|generalization] [--data DIR]
                                 [--fmu target/fmu] [--prefix Wishbone] [--out DIR]
                                 [maneuver ...]

Writes `table.md`, `results.json` and one PNG per maneuver into `--out`
(default target/report/ and target/report/generalization/).
"""

from __future__ import annotations

import argparse
import json
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]

#: The 11 test maneuvers of thesis Table 5-2 (racetrack is the training set).
MANEUVERS = [
    "road_profile",
    "acceleration_1",
    "acceleration_2",
    "braking_1",
    "braking_2",
    "step_steer_1",
    "step_steer_2",
    "dlc_30",
    "dlc_50",
    "dlc_70",
    "dlc_100",
]

#: Output vectors compared, each with its three components: the
#: suspension's, then the corner's force and moment on the chassis.
VECTORS = ["a_wc", "F_lcas", "v_wc", "r_wc", "F_ch", "M_ch"]
#: Scalar outputs compared (WishboneNarx has every output of WishbonePhysics).
SCALARS = ["q_lca", "l_sd", "toe", "camber"]
#: Every output group, in table order.
GROUPS = VECTORS + SCALARS
#: Units for the plots.
UNITS = {"a_wc": "m/s$^2$", "F_lcas": "N", "v_wc": "m/s", "r_wc": "m",
         "q_lca": "rad", "l_sd": "m", "toe": "rad", "camber": "rad",
         "F_ch": "N", "M_ch": "N m"}
#: The envelope monitor's score: a sample's error is the largest |error| /
#: range over the components of these groups; "large" beyond LARGE_ERROR,
#: "good" below GOOD_ERROR.
MONITORED = ["a_wc", "F_lcas", "v_wc", "r_wc"]
LARGE_ERROR, GOOD_ERROR = 0.05, 0.02

#: Thesis Table 5-2 (nMAE, first second skipped), per maneuver and vector.
THESIS = {
    name: dict(zip(["a_wc", "F_lcas", "v_wc"], figures))
    for name, figures in {
        "road_profile": (0.0857, 0.0181, 0.484),
        "acceleration_1": (0.0566, 0.0167, 0.415),
        "acceleration_2": (0.0160, 0.0059, 0.452),
        "braking_1": (0.0437, 0.0046, 0.343),
        "braking_2": (0.0171, 0.0036, 0.384),
        "step_steer_1": (0.519, 0.0036, 0.388),
        "step_steer_2": (0.340, 0.0055, 0.384),
        "dlc_30": (0.0025, 0.0049, 0.542),
        "dlc_50": (0.0049, 0.0039, 0.255),
        "dlc_70": (0.0825, 0.0039, 0.522),
        "dlc_100": (0.133, 0.0068, 0.887),
    }.items()
}

#: The events of `wishbone generalization` (src/generalization/events.rs,
#: `EVENTS`): another car, tyre law, driver and roads than the maneuvers.
GENERALIZATION = [
    "slalom_60",
    "brake_in_turn",
    "cleats_30",
    "potholes_40",
    "kerb_strike",
    "iso_c_30",
    "iso_c_50",
    "iso_c_80",
    "iso_d_15",
    "iso_d_20",
    "iso_d_30",
    "random_combined",
]


@dataclass(frozen=True)
class Suite:
    """A set of maneuver CSVs scored together into one table."""

    title: str
    data: Path
    out: Path
    maneuvers: list[str]
    #: reference nMAE (from 1 s) per maneuver and vector, shown beside ours
    reference: dict | None
    #: the command that writes the CSVs
    generate: str


SUITES = {
    "thesis": Suite(
        title="nMAE per test maneuver",
        data=ROOT / "target" / "data",
        out=ROOT / "target" / "report",
        maneuvers=MANEUVERS,
        reference=THESIS,
        generate="cargo run --release -- maneuvers",
    ),
    "generalization": Suite(
        title="nMAE per generalization event (never trained on)",
        data=ROOT / "target" / "data" / "generalization",
        out=ROOT / "target" / "report" / "generalization",
        maneuvers=GENERALIZATION,
        reference=None,
        generate="cargo run --release -- generalization",
    ),
}

#: Seconds skipped by the thesis' evaluation.
SKIP = 1.0


def components(group: str) -> list[str]:
    """The output variables of a group: a vector's x, y, z, or the scalar."""
    return [f"{group}_{c}" for c in "xyz"] if group in VECTORS else [group]


def read_maneuver(path: Path) -> np.ndarray:
    """The maneuver CSV as the structured array fmpy takes as `input`."""
    return np.genfromtxt(path, delimiter=",", names=True, dtype=float)


def simulate(fmu: Path, signals: np.ndarray, outputs: list[str]) -> np.ndarray:
    """Co-Simulation through fmpy, 1 ms communication steps."""
    from fmpy import simulate_fmu

    return simulate_fmu(
        str(fmu),
        fmi_type="CoSimulation",
        start_time=0.0,
        stop_time=float(signals["time"][-1]),
        step_size=1e-3,
        output_interval=1e-3,
        input=signals,
        output=outputs,
        validate=False,
    )


# The definitions of `wishbone::narx::metrics`: a component whose reference
# is constant (F_lcas_x of this geometry) has no nMAE or R2 (NaN), and the
# overall figures are means over the components that have them.


def nmae(reference: np.ndarray, estimate: np.ndarray) -> float:
    """Thesis eq. 4-6: MAE / |y_max - y_min| of the reference series."""
    span = float(np.max(reference) - np.min(reference))
    mae = float(np.mean(np.abs(reference - estimate)))
    return mae / span if span > 0 else float("nan")


def r2(reference: np.ndarray, estimate: np.ndarray) -> float:
    """1 - sum of squared errors / sum of squares about the mean."""
    residual = float(np.sum((reference - estimate) ** 2))
    total = float(np.sum((reference - reference.mean()) ** 2))
    return 1.0 - residual / total if total > 0 else float("nan")


def mean_defined(values: list[float]) -> float:
    defined = [v for v in values if not np.isnan(v)]
    return float(np.mean(defined)) if defined else float("nan")


def score(physics: np.ndarray, narx: np.ndarray, t0: float, groups: list[str]) -> dict:
    """nMAE per component and overall, and R2, for every group from t0."""
    keep = physics["time"] >= t0 - 1e-9
    out = {}
    for group in groups:
        names = components(group)
        ref = np.column_stack([physics[n][keep] for n in names])
        est = np.column_stack([narx[n][keep] for n in names])
        per = [nmae(ref[:, i], est[:, i]) for i in range(len(names))]
        out[group] = {
            "nmae": dict(zip(names, per)),
            "nmae_overall": mean_defined(per),
            "r2": mean_defined([r2(ref[:, i], est[:, i]) for i in range(len(names))]),
        }
    return out


def monitor(physics: np.ndarray, narx: np.ndarray, groups: list[str]) -> dict:
    """How `in_envelope` sorts the samples: of those with a large error, the
    number it flags (in_envelope false), and of the good ones, the number it
    flags falsely."""
    errors = []
    for group in (g for g in MONITORED if g in groups):
        for n in components(group):
            span = float(np.ptp(physics[n]))
            if span > 0:
                errors.append(np.abs(narx[n] - physics[n]) / span)
    worst = np.max(np.vstack(errors), axis=0)
    flagged = narx["in_envelope"] < 0.5
    large, good = worst > LARGE_ERROR, worst < GOOD_ERROR
    return {
        "large": int(large.sum()), "large_flagged": int((large & flagged).sum()),
        "good": int(good.sum()), "good_flagged": int((good & flagged).sum()),
    }


def compare(name: str, data: Path, fmu_dir: Path, out: Path, prefix: str = "Wishbone",
            reference: str = "physics") -> dict:
    """Simulate `<prefix>Narx.fmu` on one maneuver against the reference,
    plot, and score it. The reference is `<prefix>Physics.fmu` on the same
    inputs, or with `reference="targets"` the maneuver's own
    `<name>.targets.csv` (a user's data: every output group it has, in the
    same pairing, row k the state after the step to t_k)."""
    signals = read_maneuver(data / f"{name}.csv")
    if reference == "targets":
        physics = read_maneuver(data / f"{name}.targets.csv")
        if len(physics) != len(signals):
            raise FileNotFoundError(f"{data / name}.targets.csv: {len(physics)} rows, "
                                    f"the inputs have {len(signals)}")
        groups = [g for g in GROUPS if all(c in physics.dtype.names for c in components(g))]
    else:
        groups = GROUPS
    outputs = [n for g in groups for n in components(g)]
    if reference != "targets":
        physics = simulate(fmu_dir / f"{prefix}Physics.fmu", signals, outputs)
    narx = simulate(fmu_dir / f"{prefix}Narx.fmu", signals, outputs + ["in_envelope"])
    result = {
        "maneuver": name,
        "duration_s": float(signals["time"][-1]),
        "groups": groups,
        "from_1s": score(physics, narx, SKIP, groups),
        "from_0s": score(physics, narx, 0.0, groups),
        "in_envelope_fraction": float(np.mean(narx["in_envelope"])),
        "monitor": monitor(physics, narx, groups),
        "reference_finite": bool(all(np.all(np.isfinite(physics[n])) for n in outputs)),
    }
    plot(name, physics, narx, out / f"{name}.png", groups,
         "physics" if reference != "targets" else "data")
    return result


def plot(name: str, physics: np.ndarray, narx: np.ndarray, path: Path,
         groups: list[str], label: str = "physics") -> None:
    """NARX against physics for every component, like thesis figures 5.2-5.10."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    # One column per vector (x, y, z down), the scalars along the last row.
    fig, axes = plt.subplots(4, len(VECTORS), figsize=(18, 11), sharex=True)
    t = physics["time"]
    cells = [(row, col, comp, vector) for col, vector in enumerate(VECTORS)
             for row, comp in enumerate(components(vector))]
    cells += [(3, col, scalar, scalar) for col, scalar in enumerate(SCALARS)]
    for row, col, comp, group in cells:
        ax = axes[row, col]
        if group not in groups:
            ax.set_axis_off()
            continue
        ax.plot(t, physics[comp], color="black", lw=1.0, label=label)
        ax.plot(t, narx[comp], color="tab:red", lw=0.8, ls="--", label="NARX")
        ax.set_ylabel(f"{comp} [{UNITS[group]}]")
        ax.grid(alpha=0.3)
    for ax in axes[-1]:
        ax.set_xlabel("time [s]")
    next(ax for ax in axes.flat if ax.lines).legend(loc="best")
    fig.suptitle(f"{name}: NARX vs {label} (fmpy, Co-Simulation, 1 ms)")
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def table(results: list[dict], suite: Suite, reference: str = "physics") -> str:
    """Markdown in the shape of thesis Table 5-2, the suite's reference
    figures (if it has any) beside ours; one column group per vector."""
    ref = suite.reference
    groups = results[0]["groups"]
    vectors = [v for v in VECTORS if v in groups]
    against = ("both FMUs run through fmpy (Co-Simulation, 1 ms) on each maneuver CSV; the "
               "physics FMU is the reference." if reference != "targets" else
               "the NARX FMU runs through fmpy (Co-Simulation, 1 ms) on each input CSV; its "
               "targets CSV is the reference.")
    lines = [
        f"# NARX vs {reference} — {suite.title}",
        "",
        f"Generated by `python tests/fmpy/compare.py`: {against}",
        "nMAE = MAE / |y_max - y_min| per component, overall = mean of",
        "x, y, z (thesis eq. 4-6), R2 likewise; a component whose reference is",
        "constant (F_lcas_x here: the strut moves in the y-z plane) has neither.",
        "",
        "## From t = 1 s (thesis method)" + (", thesis Table 5-2 beside ours" if ref else ""),
        "",
    ]

    def row(name: str, cells: list[str]) -> str:
        return f"| {name} | " + " | ".join(cells) + " |"

    def header(cells: list[str]) -> list[str]:
        return [row("maneuver", cells), "|---" * (len(cells) + 1) + "|"]

    def nmae(r: dict, key: str, v: str) -> str:
        return f"{r[key][v]['nmae_overall']:.4f}"

    def thesis(r: dict, g: str) -> list[str]:
        if not ref or g not in THESIS["dlc_30"]:
            return []
        return [f"{ref[r['maneuver']][g]:.4f}" if r["maneuver"] in ref else "–"]

    lines += header([c for g in groups
                     for c in ([g, "thesis"] if ref and g in THESIS["dlc_30"] else [g])])
    for r in results:
        lines.append(row(r["maneuver"],
                         [c for g in groups for c in [nmae(r, "from_1s", g)] + thesis(r, g)]))
    lines += ["", "## From t = 0 (no skipped second)", ""]
    lines += header(
        [f"{g} nMAE" for g in groups] + [f"{v} R2" for v in vectors] + ["in envelope"]
    )
    for r in results:
        s = r["from_0s"]
        lines.append(
            row(
                r["maneuver"],
                [nmae(r, "from_0s", g) for g in groups]
                + [f"{s[v]['r2']:.5f}" for v in vectors]
                + [f"{100 * r['in_envelope_fraction']:.1f} %"],
            )
        )
    lines += ["", "## Per component, from t = 0", ""]
    lines += header([n for v in vectors for n in components(v)])
    for r in results:
        s = r["from_0s"]
        lines.append(row(r["maneuver"],
                         [f"{s[v]['nmae'][n]:.4f}" for v in vectors for n in components(v)]))
    lines += [
        "",
        "## The envelope monitor (`in_envelope`)",
        "",
        f"A sample's error is the largest |NARX - physics| / range over the components of "
        f"{', '.join(g for g in MONITORED if g in groups)}; large above {LARGE_ERROR}, good below {GOOD_ERROR}. "
        "Flagged: in_envelope false.",
        "",
    ]
    lines += header(["large-error samples", "of them flagged", "good samples", "of them flagged"])

    def share(a: int, b: int) -> str:
        return f"{100 * a / b:.1f} %" if b else "–"

    total = {k: 0 for k in ("large", "large_flagged", "good", "good_flagged")}
    for r in results:
        m = r["monitor"]
        for k in total:
            total[k] += m[k]
        lines.append(row(r["maneuver"], [str(m["large"]), share(m["large_flagged"], m["large"]),
                                         str(m["good"]), share(m["good_flagged"], m["good"])]))
    lines.append(row("**all**", [str(total["large"]), share(total["large_flagged"], total["large"]),
                                 str(total["good"]), share(total["good_flagged"], total["good"])]))
    return "\n".join(lines) + "\n"


def run(
    data: Path, fmu_dir: Path, out: Path, names: list[str], suite: Suite = SUITES["thesis"],
    prefix: str = "Wishbone", reference: str = "physics",
) -> list[dict]:
    out.mkdir(parents=True, exist_ok=True)
    missing = [n for n in names if not (data / f"{n}.csv").is_file()]
    if missing:
        raise FileNotFoundError(
            f"{data}: no maneuver CSV for {', '.join(missing)} (run `{suite.generate}` first)"
        )
    results = [compare(n, data, fmu_dir, out, prefix, reference) for n in names]
    (out / "table.md").write_text(table(results, suite, reference))
    (out / "results.json").write_text(json.dumps(results, indent=2) + "\n")
    return results


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--suite", choices=sorted(SUITES), default="thesis")
    parser.add_argument("--data", type=Path, help="maneuver CSVs (default: the suite's)")
    parser.add_argument("--fmu", type=Path, default=ROOT / "target" / "fmu")
    parser.add_argument("--out", type=Path, help="report directory (default: the suite's)")
    parser.add_argument("--prefix", default="Wishbone",
                        help="model identifier prefix: <prefix>Narx.fmu, <prefix>Physics.fmu")
    parser.add_argument("--reference", choices=["physics", "targets"], default="physics",
                        help="what the NARX FMU is scored against: the physics FMU, or each "
                        "maneuver's <name>.targets.csv (a user's data; the groups it has)")
    parser.add_argument(
        "maneuvers",
        nargs="*",
        help="maneuver names (<data>/<name>.csv; default: the suite's); any file of the "
        "maneuver format works, the thesis column is filled for the 11 thesis maneuvers",
    )
    args = parser.parse_args(argv)
    suite = SUITES[args.suite]
    out = args.out or suite.out
    try:
        run(args.data or suite.data, args.fmu, out, args.maneuvers or suite.maneuvers, suite,
            args.prefix, args.reference)
    except FileNotFoundError as e:
        print(f"compare.py: {e}", file=sys.stderr)
        return 2
    print((out / "table.md").read_text())
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
