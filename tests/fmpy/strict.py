"""A strict FMI 2.0 master, as fmusim and OMSimulator are: any status other
than fmi2OK from any call ends the simulation.

fmpy's low-level classes let fmi2Warning pass; these subclasses check
every status themselves. The masters step on a floating-point time grid
(`t += h`) and end with a remainder step to the stop time, as OMSimulator
does, and run Model Exchange with a fixed-step explicit Euler solver, as
the FMU Compliance Checker does.

Not a test module: the helpers test_strict_master.py uses."""

from __future__ import annotations

from ctypes import c_double, c_int
from typing import Callable

import numpy as np
from fmpy.fmi2 import FMU2Model, FMU2Slave

from harness import FMI2_OK, Fmu, Log


class StrictFailure(AssertionError):
    def __init__(self, function: str, status: int):
        super().__init__(f"{function} returned status {status}, not fmi2OK: a strict master stops here")
        self.function, self.status = function, status


class _Strict:
    """Every C call through fmpy goes through `_call`: refuse any non-OK status."""

    def _call(self, fname, *args):
        f = self._functions[fname]
        res = f(*args)
        if f.restype == c_int and res != FMI2_OK:
            raise StrictFailure(fname, res)
        return res


# fmpy finds the C functions by the class name's prefix: it must be "FMU2".
class FMU2StrictSlave(_Strict, FMU2Slave):
    pass


class FMU2StrictModel(_Strict, FMU2Model):
    pass


def instantiate(fmu: Fmu, cls, log: Log):
    inst = cls(guid=fmu.md.guid, unzipDirectory=str(fmu.unzip_dir),
               modelIdentifier=fmu.identifier, instanceName="strict")
    inst.instantiate(callbacks=log.callbacks(), loggingOn=True)
    inst.setDebugLogging(True, ["logStatusWarning", "logStatusError"])
    inst.setupExperiment(startTime=0.0)
    inst.enterInitializationMode()
    inst.exitInitializationMode()
    return inst


Stimulus = Callable[[float], list[float]] | None


def co_simulation(fmu: Fmu, h: float, stop: float, stimulus: Stimulus, log: Log,
                  tail: float | None = None) -> tuple[np.ndarray, np.ndarray]:
    """CS on the grid t += h while t + h <= stop, then the remainder to
    `stop` (if any), then an extra step of `tail` seconds (OMSimulator's
    round-off remainder). Inputs set at every communication point (none:
    the start values). Returns the times after each step and the Real
    outputs (plus in_envelope as 0/1 where the model has it)."""
    s = instantiate(fmu, FMU2StrictSlave, log)
    in_vr = [v.valueReference for v in fmu.inputs]
    out_vr = [v.valueReference for v in fmu.real_outputs]
    flag_vr = [v.valueReference for v in fmu.bool_outputs]
    times, rows = [], []

    def step(t: float, dt: float) -> float:
        if stimulus is not None:
            s.setReal(in_vr, stimulus(t))
        s.doStep(currentCommunicationPoint=t, communicationStepSize=dt)
        t = t + dt
        flags = [float(b) for b in s.getBoolean(flag_vr)] if flag_vr else []
        times.append(t)
        rows.append(s.getReal(out_vr) + flags)
        return t

    t = 0.0
    while t + h <= stop:
        t = step(t, h)
    if stop - t > 0.0:
        t = step(t, stop - t)
    if tail is not None:
        step(t, tail)
    s.terminate()
    s.freeInstance()
    return np.array(times), np.array(rows)


def euler(fmu: Fmu, h: float, stop: float, stimulus: Stimulus, log: Log) -> tuple[np.ndarray, np.ndarray]:
    """Model Exchange with fixed-step explicit Euler at `h` (the Compliance
    Checker's solver), time events handled where the model announces them.
    Returns the times and the Real outputs after each step."""
    m = instantiate(fmu, FMU2StrictModel, log)
    in_vr = [v.valueReference for v in fmu.inputs]
    out_vr = [v.valueReference for v in fmu.real_outputs]
    n = len(fmu.md.derivatives)
    x, dx = (c_double * max(n, 1))(), (c_double * max(n, 1))()

    def event_iteration() -> float | None:
        while True:
            needed, terminate, _, _, defined, next_time = m.newDiscreteStates()
            assert not terminate
            if not needed:
                return next_time if defined else None

    # Inputs for t are set before the event at t, as a master connects them.
    if stimulus is not None:
        m.setReal(in_vr, stimulus(0.0))
    next_event = event_iteration()
    m.enterContinuousTimeMode()
    times, rows = [], []
    t = 0.0
    while t < stop - 1e-12:
        if n:
            m.getContinuousStates(x, n)
            m.getDerivatives(dx, n)
        t_next = min(t + h, stop)
        if next_event is not None and next_event <= t_next + 1e-12:
            t_next = next_event
        if n:
            for i in range(n):
                x[i] += (t_next - t) * dx[i]
        t = t_next
        m.setTime(t)
        if n:
            m.setContinuousStates(x, n)
        if stimulus is not None:
            m.setReal(in_vr, stimulus(t))
        enter_event, terminate = m.completedIntegratorStep()
        assert not terminate
        if enter_event or (next_event is not None and t >= next_event - 1e-12):
            m.enterEventMode()
            next_event = event_iteration()
            m.enterContinuousTimeMode()
        times.append(t)
        rows.append(m.getReal(out_vr))
    m.terminate()
    m.freeInstance()
    return np.array(times), np.array(rows)
