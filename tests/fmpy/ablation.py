"""Ablation of the q_lca network's training set: which identification
signals to add to the racetrack, decided on both suites.

For each training set the q_lca network is trained with the shipped
command (`weights/q_lca.md`) but that `--files` list, put into a copy of
the built WishboneNarx.fmu in place of `resources/q_lca.json`, and both
FMUs are scored by `compare.run` on the thesis suite and the generalization
suite. Every output but a_wc comes from q_lca, and a_wc's projection uses
its state, so the table gives the worst nMAE per output group over each
suite's maneuvers, from t = 1 s (the stricter of the two).

    python tests/fmpy/ablation.py [--out target/ablation] [set ...]

A set is a `+`-joined list of maneuver names in target/data (default: the
racetrack alone and with each excitation signal). Writes
`<out>/<set>/q_lca.json`, the reports and `<out>/table.md`; a set whose
weights exist is not retrained. Needs `cargo run --release -p fmu-build`,
`wishbone maneuvers`, `wishbone reference`, `wishbone excitation` and
`wishbone generalization` run first (tests/run.sh does).
"""

from __future__ import annotations

import argparse
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import compare

ROOT = compare.ROOT
FMU_DIR = ROOT / "target" / "fmu"
SETS = [
    "racetrack",
    "racetrack+excitation_multisine",
    "racetrack+excitation_aprbs",
    "racetrack+excitation_combined",
]
#: The shipped q_lca command but its training files (weights/q_lca.md).
TRAIN = ["train", "--output", "q_lca", "--with-s-rack", "--restarts", "2",
         "--cl-candidates", "1", "--threads", "2"]
GROUPS = ["a_wc", "F_lcas", "v_wc", "r_wc", "q_lca"]


def train(files: str, weights: Path) -> None:
    if weights.is_file():
        return
    weights.parent.mkdir(parents=True, exist_ok=True)
    cmd = ["cargo", "run", "--release", "-q", "--", *TRAIN,
           "--files", files.replace("+", ","), "--out", str(weights)]
    subprocess.run(cmd, cwd=ROOT, check=True)


def fmu_with(weights: Path, fmu_dir: Path) -> None:
    """WishboneNarx.fmu with resources/q_lca.json replaced, beside the
    physics FMU."""
    fmu_dir.mkdir(parents=True, exist_ok=True)
    src, dst = FMU_DIR / "WishboneNarx.fmu", fmu_dir / "WishboneNarx.fmu"
    with zipfile.ZipFile(src) as zin, zipfile.ZipFile(dst, "w", zipfile.ZIP_DEFLATED) as zout:
        for item in zin.infolist():
            data = zin.read(item.filename)
            if item.filename == "resources/q_lca.json":
                data = weights.read_bytes()
            zout.writestr(item, data)
    shutil.copy(FMU_DIR / "WishbonePhysics.fmu", fmu_dir / "WishbonePhysics.fmu")


def worst(results: list[dict], group: str) -> tuple[float, str]:
    return max((r["from_1s"][group]["nmae_overall"], r["maneuver"]) for r in results)


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=ROOT / "target" / "ablation")
    parser.add_argument("sets", nargs="*", default=SETS)
    args = parser.parse_args(argv)
    lines = ["| q_lca training set | suite | " + " | ".join(GROUPS) + " |",
             "|---|---|" + "---|" * len(GROUPS)]
    for files in args.sets:
        here = args.out / files
        train(files, here / "q_lca.json")
        fmu_with(here / "q_lca.json", here / "fmu")
        for name, suite in compare.SUITES.items():
            results = compare.run(suite.data, here / "fmu", here / name, suite.maneuvers, suite)
            cells = [f"{v:.4f} ({m})" for v, m in (worst(results, g) for g in GROUPS)]
            lines.append(f"| {files} | {name} | " + " | ".join(cells) + " |")
            print(lines[-1], flush=True)
    table = "\n".join(lines) + "\n"
    (args.out / "table.md").write_text(table)
    print(table)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
