"""The shipped FMUs through a second, independent importer: the pure-Rust
`fmi-sim` CLI (crates.io, an fmusim clone; tests/run.sh installs it into
target/tools/), against fmpy on the same input CSV.

fmpy's conventions are not taken for granted: fmi-sim 0.7.0's were read in
its source and match them call for call, so the two are compared like with
like and must agree to rounding:

* Inputs: linear interpolation in the CSV rows, left limit. On a row's
  own time fmpy sets that row's value, fmi-sim y[k-1] + 1.0 (y[k] - y[k-1])
  (its fraction is 1 in the interval before): the same up to an ulp. In
  Co-Simulation both set u(t_k) and then call doStep(t_k, h); the row at
  t_k+1 holds the outputs after that step (fmi-sim records before setting
  the next inputs, fmpy after the step), the row at t = 0 the outputs after
  initialisation. fmi-sim passes h itself as the step size, fmpy
  (k+1) h - k h: again the same up to an ulp.
* Model Exchange: fmi-sim 0.7.0 has forward Euler only, with one step per
  output interval (its --step option is parsed but never used), and neither
  tool takes the tolerance into account for it. The sequence is fmpy's
  solver "Euler" exactly: get states and derivatives, x += h dx, set the
  states, setTime, set the inputs interpolated at the new time,
  completedIntegratorStep; at a time event both record a row before and
  after the event (the last row at a time is the one after it). So
  fmi-sim's Model Exchange is compared with fmpy's Euler, and the sampled
  NARX's also with fmi-sim's own Co-Simulation, which it must equal.
* fmi-sim infers each CSV column's type from its first 100 rows, so a
  column written as "0" there would be read as integers and fail on the
  first fraction; every value is written with Python's repr ("0.0").
"""

from __future__ import annotations

import csv
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest
from fmpy import simulate_fmu

from harness import ROOT, SHIPPED_DIR, Fmu

FMI_SIM = ROOT / "target" / "tools" / "bin" / "fmi-sim"
SHIPPED = ["WishboneNarx", "WishbonePhysics"]
STOP = 2.0  # [s]: 2000 samples, through the stimulus' slow sine

#: Largest |fmi-sim - fmpy| over the output's largest magnitude. Both
#: importers make the same calls with the same values up to an ulp (see the
#: module docstring); what is left is that ulp carried through the model
#: (measured: NARX 3.5e-14 in CS and ME, physics 1.0e-15 CS, 7.8e-16 ME).
RTOL = 1e-12


@pytest.fixture(scope="module", params=SHIPPED)
def shipped(request, tmp_path_factory):
    path = SHIPPED_DIR / f"{request.param}.fmu"
    if not path.is_file():
        pytest.fail(f"{path} missing: `cargo run --release -p fmu-build` builds it")
    return Fmu(path, tmp_path_factory.mktemp(request.param))


@pytest.fixture(scope="module")
def inputs(shipped, tmp_path_factory):
    """The harness stimulus, one row per sample, as a structured array (for
    fmpy) and as a CSV file (for fmi-sim)."""
    n = round(STOP / shipped.sample_time) + 1
    names = [v.name for v in shipped.inputs]
    table = np.array([(k * shipped.sample_time, *shipped.stimulus(k)) for k in range(n)],
                     dtype=[("time", np.float64)] + [(name, np.float64) for name in names])
    path = tmp_path_factory.mktemp(f"{shipped.identifier}-input") / "input.csv"
    with path.open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["time", *names])
        w.writerows([repr(float(x)) for x in row] for row in table)
    return table, path


def fmi_sim(fmu: Fmu, input_csv: Path, interface: str) -> dict[str, np.ndarray]:
    """One fmi-sim run; its output CSV as columns (Booleans as 0/1)."""
    if not FMI_SIM.is_file():
        pytest.skip(f"{FMI_SIM} not installed (tests/run.sh installs it)")
    out = input_csv.with_name(f"{interface}.csv")
    cmd = [str(FMI_SIM), "--model", str(fmu.path), "-i", str(input_csv), "-o", str(out),
           interface, "-s", "0", "-f", repr(STOP), "--output-interval", repr(fmu.sample_time)]
    # It prints a line per recorded row on stdout; FMU messages go to stderr.
    run = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
                         env={**os.environ, "RUST_LOG": "warn"}, timeout=300)
    assert run.returncode == 0, f"{' '.join(cmd)}\n{run.stderr}"
    with out.open(newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    parse = {"true": 1.0, "false": 0.0}
    return {name: np.array([float(parse.get(r[j], r[j])) for r in body])
            for j, name in enumerate(header)}


def fmpy_run(fmu: Fmu, table: np.ndarray, fmi_type: str) -> np.ndarray:
    kwargs = dict(fmi_type=fmi_type, start_time=0.0, stop_time=STOP,
                  output_interval=fmu.sample_time, input=table, validate=False)
    if fmi_type == "ModelExchange":
        kwargs.update(solver="Euler", step_size=fmu.sample_time)
    return simulate_fmu(str(fmu.path), **kwargs)


def after_events(time: np.ndarray) -> np.ndarray:
    """Index of the last row at each distinct time: the value after an event."""
    return np.flatnonzero(np.append(np.diff(time) > 0, True))


def relative_difference(a: np.ndarray, b: np.ndarray) -> float:
    scale = max(float(np.max(np.abs(b))), 1e-300)
    return float(np.max(np.abs(a - b))) / scale


def assert_agree(fmu: Fmu, sim: dict[str, np.ndarray], ref, rtol: float, label: str) -> None:
    """Same rows at the same times, every output within rtol of the reference."""
    sim_rows, ref_rows = after_events(sim["time"]), after_events(np.asarray(ref["time"]))
    np.testing.assert_allclose(sim["time"][sim_rows], np.asarray(ref["time"])[ref_rows], rtol=0, atol=1e-12)
    worst = {}
    for v in fmu.outputs:
        a = sim[v.name][sim_rows]
        b = np.asarray(ref[v.name], dtype=np.float64)[ref_rows]
        assert np.all(np.isfinite(a)), (label, v.name)
        worst[v.name] = relative_difference(a, b)
    bad = {k: d for k, d in worst.items() if not d <= rtol}
    assert not bad, f"{label}: {bad}"


def test_co_simulation_agrees_with_fmpy(shipped, inputs):
    table, path = inputs
    sim = fmi_sim(shipped, path, "co-simulation")
    assert len(sim["time"]) == len(table)  # t = 0 and one row per 1 ms step
    assert_agree(shipped, sim, fmpy_run(shipped, table, "CoSimulation"), RTOL, "fmi-sim CS vs fmpy CS")


def test_model_exchange_agrees_with_fmpy_euler(shipped, inputs):
    table, path = inputs
    sim = fmi_sim(shipped, path, "model-exchange")
    assert_agree(shipped, sim, fmpy_run(shipped, table, "ModelExchange"), RTOL, "fmi-sim ME vs fmpy ME Euler")


def test_sampled_model_exchange_equals_co_simulation(shipped, inputs):
    if shipped.continuous:
        # Forward Euler at 1 ms is up to a third of a_wc_x's range off RK4
        # here: no tolerance would mean anything; fmpy's Euler is the check.
        pytest.skip("continuous model: Euler and RK4 differ by their truncation error")
    _, path = inputs
    me = fmi_sim(shipped, path, "model-exchange")
    cs = fmi_sim(shipped, path, "co-simulation")
    assert_agree(shipped, me, cs, 0.0, "fmi-sim ME vs fmi-sim CS")
