"""Wrong use through the real C ABI: each gives an error status and a log
message saying what was wrong, never a crash, and the instance recovers."""

import math
from ctypes import byref
from pathlib import Path
import shutil

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave, fmi2CoSimulation

from harness import FMI2_ERROR, Log

N = 100  # ticks per run


def started(fmu, name="instance"):
    log = Log()
    s = fmu.slave(log, name)
    fmu.initialize(s)
    return s, log


def expect_error(call, log, *fragments):
    with pytest.raises(FMICallException) as e:
        call()
    assert e.value.status == FMI2_ERROR
    assert log.has(*fragments, status=FMI2_ERROR), f"no error message with {fragments} in:\n{log.text()}"


def raw_instantiate(fmu, log, resource_uri, guid=None, name="raw"):
    s = FMU2Slave(guid=fmu.md.guid, unzipDirectory=str(fmu.unzip_dir), modelIdentifier=fmu.identifier, instanceName=name)
    cb = log.callbacks()
    c = s.fmi2Instantiate(name.encode(), fmi2CoSimulation, (guid or fmu.md.guid).encode(),
                          resource_uri.encode(), byref(cb), 0, 0)
    return s, c


def test_wrong_guid_gives_no_instance_and_a_message(fmu):
    log = Log()
    s, c = raw_instantiate(fmu, log, (fmu.unzip_dir / "resources").as_uri(), guid="{00000000-0000-0000-0000-000000000000}")
    assert c is None
    assert log.has("guid"), log.text()
    s.freeLibrary()


@pytest.mark.parametrize("uri", ["http://example.com/resources", "file://otherhost/tmp/resources", "resources", "file:///tmp/bad%zzescape"])
def test_bad_resource_uri_gives_no_instance_and_a_message(fmu, uri):
    log = Log()
    s, c = raw_instantiate(fmu, log, uri)
    assert c is None
    assert log.has("resource"), log.text()
    s.freeLibrary()


@pytest.mark.parametrize("form", ["file:///", "file:/", "file://localhost/"])
def test_resource_uri_forms_and_a_path_with_spaces_are_accepted(fmu, tmp_path, form):
    spaced = tmp_path / "unpacked FMU dir"
    shutil.copytree(fmu.unzip_dir, spaced)
    encoded = (spaced / "resources").as_uri()  # file:///...%20...
    uri = form + encoded[len("file:///"):]
    log = Log()
    s, c = raw_instantiate(fmu, log, uri)
    assert c is not None, log.text()
    s.fmi2FreeInstance(c)
    s.freeLibrary()


def test_do_step_before_initialization_is_refused_naming_function_and_state(fmu):
    log = Log()
    s = fmu.slave(log)
    expect_error(lambda: s.doStep(0.0, fmu.sample_time), log, "fmi2DoStep", "state")
    s.freeInstance()


def test_non_positive_step_is_refused_with_a_message(fmu):
    s, log = started(fmu)
    expect_error(lambda: s.doStep(0.0, -fmu.sample_time), log, "fmi2DoStep")
    assert any("must be > 0" in m for _, _, m in log.messages), log.text()
    s.freeInstance()


def test_step_from_the_wrong_communication_point_is_refused(fmu):
    s, log = started(fmu)
    s.doStep(0.0, fmu.sample_time)
    expect_error(lambda: s.doStep(5 * fmu.sample_time, fmu.sample_time), log, "fmi2DoStep")
    s.freeInstance()


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
def test_non_finite_input_is_refused_and_a_saved_state_resumes_unharmed(fmu, bad):
    if not fmu.inputs:
        pytest.skip("no Real input")
    reference, _ = started(fmu, "reference")
    expected = fmu.run_cs(reference, 0, 2 * N)
    reference.freeInstance()

    s, log = started(fmu)
    first = fmu.run_cs(s, 0, N)
    saved = s.getFMUstate()
    victim = fmu.inputs[0]
    expect_error(lambda: s.setReal([victim.valueReference], [bad]), log, victim.name)
    # FMI 2.0 section 2.1.3: after fmi2Error, continue from a stored state.
    s.setFMUstate(saved)
    s.freeFMUstate(saved)
    rest = fmu.run_cs(s, N, N)
    assert np.vstack([first, rest]).tobytes() == expected.tobytes()
    s.freeInstance()


def test_reset_after_an_error_gives_a_fresh_instance(fmu):
    fresh, _ = started(fmu, "fresh")
    expected = fmu.run_cs(fresh, 0, N)
    fresh.freeInstance()

    s, log = started(fmu)
    fmu.run_cs(s, 0, N // 2)
    expect_error(lambda: s.doStep(0.0, 1.5 * fmu.sample_time), log, "fmi2DoStep")
    s.reset()
    fmu.initialize(s)
    again = fmu.run_cs(s, 0, N)
    assert again.tobytes() == expected.tobytes()
    s.terminate()
    s.freeInstance()


def test_unknown_value_reference_is_refused(fmu):
    s, log = started(fmu)
    used = {v.valueReference for v in fmu.md.modelVariables if v.type == "Real"}
    unused = max(used) + 1000
    expect_error(lambda: s.getReal([unused]), log, str(unused))
    s.freeInstance()
