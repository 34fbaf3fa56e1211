"""The FMUs as a user's importer sees them: fmpy's low-level classes over the
real C ABI, a logger that keeps every message, and a deterministic stimulus.

Not a test module: the helpers the tests in this directory share."""

from __future__ import annotations

import math
import threading
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import (
    FMU2Model,
    FMU2Slave,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
)
from fmpy import calloc, free

FMI2_OK, FMI2_WARNING, FMI2_DISCARD, FMI2_ERROR, FMI2_FATAL = range(5)

ROOT = Path(__file__).resolve().parents[2]
SHIPPED_DIR = ROOT / "target" / "fmu"
FIXTURE_DIR = ROOT / "target" / "fmu-fixture"
#: The rear-axle model the pipeline trains and packages in tests/run.sh
#: (`wishbone pipeline --geometry src/physics/rear_left.json`): the harness
#: runs on its FMUs too.
REAR_DIR = ROOT / "target" / "pipeline" / "rear_left" / "fmu"
REAR_PREFIX = "WishboneRear"

# Per-model stimulus [offset, amplitude] in the input's own unit; inputs not
# listed get amplitude 1 around their start value.
STIMULUS: dict[str, dict[str, tuple[float, float]]] = {
    # Hub loads of a moderate manoeuvre on a front wheel, rack within travel.
    "WishbonePhysics": {
        "F_wc_x": (0.0, 800.0), "F_wc_y": (0.0, 1500.0), "F_wc_z": (0.0, 1000.0),
        "M_wc_x": (0.0, 50.0), "M_wc_y": (0.0, 50.0), "M_wc_z": (0.0, 30.0),
        "s_rack": (0.0, 0.01),
    },
}
STIMULUS["WishboneNarx"] = STIMULUS["WishbonePhysics"]
# The rear corner's s_rack is ignored; its loads are of the same size.
STIMULUS[f"{REAR_PREFIX}Narx"] = STIMULUS[f"{REAR_PREFIX}Physics"] = STIMULUS["WishbonePhysics"]


@dataclass
class Log:
    """Every message an instance sent through the host's logger callback."""

    messages: list[tuple[int, str, str]] = field(default_factory=list)
    instance_names: set[str] = field(default_factory=set)
    lock: threading.Lock = field(default_factory=threading.Lock)

    def callbacks(self) -> fmi2CallbackFunctions:
        def logger(_env, instance, status, category, message):
            # Our FMUs pass the text as a printf format without arguments, every
            # '%' escaped as '%%'. (fmpy's native formatting proxy is not used:
            # it has one process-wide target and would redirect fmpy's own logger.)
            text = (message or b"").decode("utf-8", "replace").replace("%%", "%")
            with self.lock:
                self.instance_names.add((instance or b"").decode())
                self.messages.append((status, (category or b"").decode(), text))

        cb = fmi2CallbackFunctions()
        cb.logger = fmi2CallbackLoggerTYPE(logger)
        cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        self._keep = (cb, logger)  # the C side holds raw pointers to both
        return cb

    def text(self) -> str:
        return "\n".join(f"[{s}] {c}: {m}" for s, c, m in self.messages)

    def has(self, *fragments: str, status: int | None = None) -> bool:
        return any(
            all(f.lower() in m.lower() for f in fragments) and (status is None or s == status)
            for s, _, m in self.messages
        )


class Fmu:
    """One packaged FMU, extracted once per test session."""

    def __init__(self, path: Path, unzip_dir: Path):
        self.path = path
        self.unzip_dir = Path(extract(str(path), unzipdir=str(unzip_dir)))
        self.md = read_model_description(str(path))
        self.identifier = self.md.coSimulation.modelIdentifier
        self.sample_time = float(self.md.defaultExperiment.stepSize)
        variables = self.md.modelVariables
        self.inputs = [v for v in variables if v.causality == "input" and v.type == "Real"]
        self.outputs = [v for v in variables if v.causality == "output"]
        self.real_outputs = [v for v in self.outputs if v.type == "Real"]
        self.bool_outputs = [v for v in self.outputs if v.type == "Boolean"]
        self.continuous = len(self.md.derivatives) > 0
        self.library = self.unzip_dir / "binaries" / "linux64" / f"{self.identifier}.so"

    def __repr__(self) -> str:
        return self.identifier

    def stimulus(self, k: int) -> list[float]:
        """Inputs at tick k: a sum of two sines per input, distinct frequencies."""
        t = k * self.sample_time
        spec = STIMULUS.get(self.identifier, {})
        values = []
        for j, v in enumerate(self.inputs):
            offset, amplitude = spec.get(v.name, (float(v.start or 0.0), 1.0))
            f1, f2 = 1.3 + 0.7 * j, 7.1 + 1.9 * j
            values.append(offset + amplitude * (0.7 * math.sin(2 * math.pi * f1 * t) + 0.3 * math.sin(2 * math.pi * f2 * t)))
        return values

    def slave(self, log: Log, name: str = "instance", guid: str | None = None, logging_on: bool = False) -> FMU2Slave:
        s = FMU2Slave(guid=guid or self.md.guid, unzipDirectory=str(self.unzip_dir),
                      modelIdentifier=self.identifier, instanceName=name)
        s.instantiate(callbacks=log.callbacks(), loggingOn=logging_on)
        return s

    def model(self, log: Log, name: str = "instance", logging_on: bool = False) -> FMU2Model:
        m = FMU2Model(guid=self.md.guid, unzipDirectory=str(self.unzip_dir),
                      modelIdentifier=self.identifier, instanceName=name)
        m.instantiate(callbacks=log.callbacks(), loggingOn=logging_on)
        return m

    def initialize(self, s: FMU2Slave) -> None:
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()
        s.exitInitializationMode()

    def run_cs(self, s: FMU2Slave, first_tick: int, n_ticks: int, ticks_per_step: int = 1) -> np.ndarray:
        """Set the stimulus, step, read every Real output; one row per step."""
        in_vr = [v.valueReference for v in self.inputs]
        out_vr = [v.valueReference for v in self.real_outputs]
        rows = []
        h = ticks_per_step * self.sample_time
        for k in range(first_tick, first_tick + n_ticks, ticks_per_step):
            if in_vr:
                s.setReal(in_vr, self.stimulus(k))
            s.doStep(currentCommunicationPoint=k * self.sample_time, communicationStepSize=h)
            rows.append(s.getReal(out_vr))
        return np.array(rows, dtype=np.float64)


def fmu_files() -> list[Path]:
    return (sorted(SHIPPED_DIR.glob("*.fmu")) + sorted(FIXTURE_DIR.glob("*.fmu"))
            + sorted(REAR_DIR.glob("*.fmu")))
