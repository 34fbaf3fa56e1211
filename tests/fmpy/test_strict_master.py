"""Both shipped FMUs under a strict master that stops on any non-OK status,
as fmusim and OMSimulator (CLI and Python) do: unconnected from the start
values, on floating-point time grids of 0.25, 0.7, 1, 1.3 and 1.5 ms with
a remainder step and a round-off step at the end, and in Model Exchange
under fixed-step explicit Euler at 1 ms and at the documented limit."""

from __future__ import annotations

import bisect
import math

import numpy as np
import pytest

from harness import SHIPPED_DIR, Fmu, Log
from strict import co_simulation, euler

STEPS = [1e-3, 2.5e-4, 0.7e-3, 1.3e-3, 1.5e-3]
STOP = 0.5
# OMSimulator's last step on its floating-point grid.
ROUND_OFF_TAIL = 1.03e-13
# WishbonePhysics' explicit Euler stability limit (its XML description).
EULER_STABLE_STEP = 0.01


@pytest.fixture(scope="module", params=sorted(SHIPPED_DIR.glob("*.fmu")), ids=lambda p: p.stem)
def shipped(request, tmp_path_factory) -> Fmu:
    return Fmu(request.param, tmp_path_factory.mktemp(request.param.stem))


def column(fmu: Fmu, name: str) -> int:
    names = [v.name for v in fmu.real_outputs] + [v.name for v in fmu.bool_outputs]
    return names.index(name)


def slow_loads(fmu: Fmu) -> callable:
    """A slow manoeuvre around the start values: 1 Hz cornering and a 2 Hz
    heave. Time is taken to the microsecond, so that masters whose grids
    meet at a point (one accumulating t += h, one counting ticks) set the
    same loads there to the bit."""
    start = [float(v.start) for v in fmu.inputs]

    def at(t: float) -> list[float]:
        t = round(t * 1e6) * 1e-6
        u = list(start)
        u[1] += 1200.0 * math.sin(2 * math.pi * 1.0 * t)   # F_wc_y
        u[2] += 300.0 * math.sin(2 * math.pi * 2.0 * t)    # F_wc_z
        u[3] += -40.0 * math.sin(2 * math.pi * 1.0 * t)    # M_wc_x
        u[6] += 0.004 * math.sin(2 * math.pi * 1.0 * t)    # s_rack
        return u

    return at


def held_by_grid(h: float, stop: float, loads) -> callable:
    """The loads a master on the t += h grid holds at time t: those it set
    at its last communication point at or before t."""
    points, t = [], 0.0
    while t + h <= stop:
        points.append(t)
        t += h
    points.append(t)
    return lambda t: loads(points[bisect.bisect_right(points, t + 1e-9) - 1])


@pytest.mark.parametrize("h", STEPS, ids=lambda h: f"h={h * 1e3:g}ms")
def test_unconnected_run_from_the_start_values_is_ok_at_every_step_and_at_rest(shipped, h):
    log = Log()
    times, rows = co_simulation(shipped, h, STOP, None, log, tail=ROUND_OFF_TAIL)
    assert times[-1] == pytest.approx(STOP, abs=1e-12)
    assert np.all(np.isfinite(rows))
    # A car at rest: nothing moves, the wheel at design height.
    assert np.ptp(rows, axis=0).max() < 1e-6, "outputs drift from rest"
    assert np.abs(rows[:, column(shipped, "a_wc_z")]).max() < 1e-6
    if shipped.identifier == "WishbonePhysics":
        assert rows[-1, column(shipped, "r_wc_z")] == pytest.approx(0.1999, abs=0.2e-3)
    else:
        assert rows[:, column(shipped, "in_envelope")].min() == 1.0
    assert not any(c == "logStatusError" for _, c, _ in log.messages), log.text()


@pytest.mark.parametrize("h", STEPS[1:], ids=lambda h: f"h={h * 1e3:g}ms")
def test_a_floating_point_grid_gives_what_its_held_inputs_give_on_a_fine_grid(shipped, h):
    """The independent formulation: the same held inputs on a grid that
    contains every point of both. The sampled NARX fires each sample with
    the input held when its tick is reached, so a 1 ms run with those
    inputs is the same bit for bit; the physics integrates exactly to each
    communication point, so a 0.05 ms run agrees to RK4's own error."""
    held = held_by_grid(h, STOP, slow_loads(shipped))
    times, rows = co_simulation(shipped, h, STOP, slow_loads(shipped), Log())
    if shipped.identifier == "WishboneNarx":
        fine = 1e-3
        _, ref = co_simulation(shipped, fine, STOP, lambda t: held(t + fine - 2e-9), Log())
    else:
        fine = 5e-5
        _, ref = co_simulation(shipped, fine, STOP, held, Log())
    # Where both grids have a point (within round-off), leaving out a
    # round-off remainder step: the loads it sets are a new point's, which
    # a_wc (direct feedthrough) shows at once.
    k = np.rint(times / fine)
    steps = np.diff(times, prepend=0.0)
    common = (np.abs(times - k * fine) < 1e-9) & (steps > 1e-9)
    assert common.sum() >= 10, f"grid {h} meets the fine grid too rarely"
    ours, theirs = rows[common], ref[k[common].astype(int) - 1]
    if shipped.identifier == "WishboneNarx":
        assert np.array_equal(ours, theirs)
    else:
        span = np.maximum(np.ptp(ref, axis=0), 1e-6)
        worst = (np.abs(ours - theirs) / span).max()
        assert worst < 1e-3, f"h = {h}: {worst}"


@pytest.mark.parametrize("h", [1e-3, EULER_STABLE_STEP], ids=["h=1ms", "h=limit"])
def test_model_exchange_with_fixed_step_euler_is_ok_unconnected_and_driven(shipped, h):
    stop = 1.0
    times, rows = euler(shipped, h, stop, None, Log())
    assert times[-1] == pytest.approx(stop, abs=1e-9)
    assert np.ptp(rows, axis=0).max() < 1e-6, "at rest from the start values"
    times, rows = euler(shipped, h, stop, slow_loads(shipped), Log())
    assert np.all(np.isfinite(rows))
    # Against Co-Simulation on the same loads at the same times.
    _, ref = co_simulation(shipped, 1e-3, stop, slow_loads(shipped), Log())
    ref = ref[np.rint(times / 1e-3).astype(int) - 1, : len(shipped.real_outputs)]
    if shipped.identifier == "WishboneNarx":
        # A sampled model: its time events are the samples, whatever the solver.
        assert np.array_equal(rows, ref)
    elif h == 1e-3:
        # Euler's own error against RK4, per output (tests/physics_euler.rs
        # measures it on the test maneuvers). a_wc is the one it hurts: this
        # slow manoeuvre barely accelerates the wheel (measured 0.15 of its
        # small range; positions, rates and the strut force 0.0010-0.0033).
        # The loads on the chassis carry the bodies' mass times that
        # acceleration, which on components the slow loads barely move is
        # most of their range (measured 0.0005-0.034, F_tr_in_y the worst:
        # the rack's inertia).
        span = np.maximum(np.ptp(ref, axis=0), 1e-6)
        nmae = np.abs(rows - ref).mean(axis=0) / span
        names = [v.name for v in shipped.real_outputs]
        inertial = ("F_ch", "M_ch", "F_uca", "F_lca", "F_sd_top", "F_tr_in")
        for name, e in zip(names, nmae):
            limit = 0.2 if name.startswith("a_wc") else 0.05 if name.startswith(inertial) else 0.005
            assert e < limit, (name, e)
