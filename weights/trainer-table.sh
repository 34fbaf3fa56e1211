#!/usr/bin/env bash
# The f64-versus-f32 Gram table of weights/TRAINER.md: one a_wc restart
# (racetrack, rack input, 100 OL + 100 CL epochs, trainbr) per seed and
# Gram precision, then one markdown row per run from the weights files.
#
#   bash weights/trainer-table.sh [SEEDS...]      (default: 1 2 3 4 5)
#
# Runs are kept in target/trainer-table/ (DIR=... elsewhere, e.g. to rerun
# them with a changed trainer) and not repeated; EPOCHS="50 50" shortens
# them (OL CL), GRAMS=f64 runs one precision. Wall times depend on the
# machine's load.
set -euo pipefail
cd "$(dirname "$0")/.."
seeds=("${@:-1 2 3 4 5}")
read -r -a seeds <<<"${seeds[*]}"
read -r ol cl <<<"${EPOCHS:-100 100}"
dir=${DIR:-target/trainer-table}
read -r -a grams <<<"${GRAMS:-f64 f32}"
mkdir -p "$dir"
cargo build --release --quiet
for seed in "${seeds[@]}"; do
    for gram in "${grams[@]}"; do
        out="$dir/a_wc_s${seed}_${ol}_${cl}_${gram}.json"
        [[ -f $out ]] && continue
        target/release/wishbone train --output a_wc --with-s-rack --files racetrack \
            --restarts 1 --epochs-ol "$ol" --epochs-cl "$cl" --seed "$seed" \
            --threads 2 --gram "$gram" --out "$out" --summary "${out%.json}.md" >/dev/null
    done
done
python3 - "$dir" "$ol" "$cl" "${grams[*]}" "${seeds[@]}" <<'PY'
import json, sys
d, ol, cl, grams, seeds = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4].split(), sys.argv[5:]
print("| seed | Gram | MSE test CL | kept | settled input steps | worst swing | MSE test OL / CL after OL | epochs OL / CL | stop CL | gamma | time OL / CL |")
print("|---|---|---|---|---|---|---|---|---|---|---|")
for seed in seeds:
    for gram in grams:
        t = json.load(open(f"{d}/a_wc_s{seed}_{ol}_{cl}_{gram}.json"))["training"]
        r, rs = t["report"], t["restarts"][0]
        s = rs["settling"]
        print(f"| {seed} | {gram} | {r['mse_test_cl']:.4e} | {'CL' if rs['kept_closed_loop'] else 'OL'} "
              f"| {s['steps'] - s['unsettled']} / {s['steps']} | {s['worst_swing']:.1e} "
              f"| {rs['mse_test_ol']:.3e} / {rs['mse_test_cl_after_ol']:.3e} | {r['epochs_ol']} / {r['epochs_cl']} "
              f"| {r['stop_cl']} | {r['effective_parameters']:.0f} | {r['time_ol_s']:.0f} s / {r['time_cl_s']:.0f} s |")
PY
