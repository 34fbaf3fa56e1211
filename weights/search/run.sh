#!/usr/bin/env bash
# The hyperparameter searches whose tables (.md), caches (.jsonl) and plots
# (.png) are in weights/search/: the thesis' chapter 4.4 on our a_wc network
# (racetrack, hub loads + s_rack): the delay grid of its Table 4-1 at N = 5,
# the hidden-layer sizes 1..10 at n_u = 3, n_y = 4, and the activation x
# training-function pairs at N = 5, n_u = 3, n_y = 4; RESTARTS restarts of
# 20 + 20 epochs per point (the thesis: 10 iterations, 20 epochs).
#
#   bash weights/search/run.sh                      # local Ray cluster
#   CLUSTER=ray://HEAD:10001 bash weights/search/run.sh   # an existing one
#
# Resumable: a rerun trains only the points its results directory lacks.
set -euo pipefail
cd "$(dirname "$0")/../.."
cargo build --release --quiet --bin wishbone
restarts=${RESTARTS:-5}
common=(--output a_wc --with-s-rack --restarts "$restarts" --epochs-ol 20 --epochs-cl 20
    --cluster "${CLUSTER:-ray}")
target/release/wishbone search "${common[@]}" --hidden 5 --n-u 0,1,2,3,4 --n-y 1,2,3,4,5,6 \
    --out weights/search/delays.md --results target/ray/search-delays
target/release/wishbone search "${common[@]}" --hidden 1,2,3,4,5,6,7,8,9,10 --n-u 3 --n-y 4 \
    --out weights/search/hidden.md --results target/ray/search-hidden
target/release/wishbone search "${common[@]}" --hidden 5 --n-u 3 --n-y 4 \
    --activation logsig,tansig --algorithm trainbr,trainlm \
    --out weights/search/functions.md --results target/ray/search-functions
