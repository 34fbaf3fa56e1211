#!/usr/bin/env bash
# Every test of the project: the Rust workspace, then the FMUs as a user's
# importer sees them (fmpy + pytest in a venv from PyPI, and fmi-sim from
# crates.io as a second importer), and their win64 and aarch64 binaries
# under wine and qemu-user (tests/cross; .ci/run installs the toolchains).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

# Each stage's heading with the seconds since the start, so that a CI log
# shows where the time goes.
stage() { echo "== [${SECONDS} s] $*"; }

stage "Python venv (.venv) with tests/fmpy/requirements.txt and ray/requirements.txt"
# First: `cargo test` runs `wishbone pipeline`, whose comparison stage
# runs compare.py with it (tests/pipeline.rs).
PYTHON="${PYTHON:-python3}"
if [ ! -x .venv/bin/python ]; then
    "$PYTHON" -m venv .venv
fi
# Each pinned file once per content (stamp); tests/ray needs Ray
# (ray/requirements.txt, for `train --cluster` / `search --cluster`).
for req in tests/fmpy/requirements.txt ray/requirements.txt; do
    stamp=".venv/.requirements-$(echo "$req" | tr / _).sha256"
    want="$(sha256sum "$req" | cut -d' ' -f1)"
    if [ "$(cat "$stamp" 2>/dev/null || true)" != "$want" ]; then
        .venv/bin/python -m pip install --quiet --disable-pip-version-check -r "$req"
        echo "$want" > "$stamp"
    fi
done

# Release profile throughout: the tests run the physics, the trainer and
# the maneuvers on real data sizes, and share their build with fmu-build.
stage "cargo test --workspace --release"
cargo test --workspace --release

stage "checked-in modelDescription/ and README tables against the models"
cargo run --release -q -p fmu-build -- --check

stage "fmi-sim, the second FMI importer (crates.io), into target/tools/"
# Built once per machine; its fmi-sys runs bindgen, which needs libclang:
# the PyPI wheel in .venv has the library but not clang's builtin headers
# (stddef.h), so gcc's are put on the path. An unoptimised build without
# debug info: on the 2-vCPU EPYC it built in 152 s, while the optimised
# build took 460 s in CI. It made test_second_importer.py 2.6 s slower
# (4.5 s against 1.9 s).
FMI_SIM_VERSION=0.7.0
if ! grep -qs "^\"fmi-sim $FMI_SIM_VERSION " target/tools/.crates.toml; then
    LIBCLANG_PATH="$(.venv/bin/python -c 'import clang, os; print(os.path.join(os.path.dirname(clang.__file__), "native"))')" \
    BINDGEN_EXTRA_CLANG_ARGS="-isystem $(gcc -print-file-name=include)" \
    CARGO_TARGET_DIR=target/tools-build CARGO_PROFILE_DEV_DEBUG=0 \
        cargo install --locked --debug --root target/tools fmi-sim --version "$FMI_SIM_VERSION"
fi

stage "FMUs: target/fmu/ (linux64 + win64), target/fmu/aarch64/ and target/fmu-fixture/ (test-only fixture)"
cargo run --release -q -p fmu-build -- --platforms all
cargo run --release -q -p fmu-build -- --fixture

stage "fmi-fuzz: the FMUs' C ABI (tests/fmi-fuzz): random call sequences, 64 threads"
cargo build --release -q -p wishbone-fmi-fuzz
fuzz=target/release/fmi-fuzz
"$fuzz" fuzz --seed 1 --sequences 100000 --timeout 20 target/fmu/*.fmu
"$fuzz" threads --threads 64 --ticks 3000 target/fmu/*.fmu

stage "valgrind memcheck: the fuzzer and 1000 instantiate/free cycles per FMU"
# Only definite and indirect leaks count: Rust's std keeps a few bytes
# still reachable until exit.
if command -v valgrind >/dev/null; then
    memcheck=(valgrind --error-exitcode=99 --leak-check=full
        --errors-for-leak-kinds=definite,indirect --show-leak-kinds=definite,indirect)
    "${memcheck[@]}" "$fuzz" fuzz --seed 1 --sequences 2000 --timeout 300 target/fmu/*.fmu
    "${memcheck[@]}" "$fuzz" cycles --count 1000 target/fmu/*.fmu
else
    echo "SKIPPED: valgrind is not installed (apt-get install valgrind; .ci/run installs it)"
fi

stage "maneuver hub loads and physics targets (target/data/), the generalization suite (target/data/generalization/), for the comparisons"
cargo build --release -q --bin wishbone
target/release/wishbone maneuvers --out target/data --no-plots
target/release/wishbone generalization --out target/data/generalization --no-plots
maneuvers=()
for f in target/data/*.csv; do
    [[ "$f" == *.targets.csv ]] || maneuvers+=("$f")
done
target/release/wishbone reference "${maneuvers[@]}"

stage "the rear axle end to end: wishbone pipeline, quick budget -> target/pipeline/rear_left/ (pytest runs the fmpy harness on its FMUs)"
target/release/wishbone pipeline --geometry src/physics/rear_left.json --out target/pipeline/rear_left \
    --identifier WishboneRear --budget quick --threads 2

stage "win64 under wine and aarch64 under qemu-user against linux64, one C master (tests/cross)"
bash tests/cross/run.sh

stage "pytest tests/fmpy"
# The fixture FMU is always there, so pytest never collects nothing (exit 5).
.venv/bin/python -m pytest tests/fmpy -q -p no:cacheprovider

stage "pytest tests/ray: train and search --cluster on a local Ray cluster against in-process"
# Offline: no dashboard, no usage stats; about 1.5 min on two cores.
RAY_USAGE_STATS_ENABLED=0 .venv/bin/python -m pytest tests/ray -q -p no:cacheprovider
stage "every test passed"
