"""The .fmu as an importer unpacks it: valid XML, the required entries only,
a shared library that needs nothing but the C runtime."""

import re
import stat
import subprocess
import zipfile

import fmpy
import pytest
from fmpy.validation import validate_fmu

from harness import FIXTURE_DIR, ROOT, SHIPPED_DIR, fmu_files

# NEEDED entries a linux64 FMU may have: the C runtime and nothing else.
ALLOWED_NEEDED = re.compile(r"^(libc|libm|libgcc_s|libpthread|libdl|librt|ld-linux-x86-64)\.so(\.\d+)*$")

FMI2_FUNCTIONS = """
fmi2GetTypesPlatform fmi2GetVersion fmi2SetDebugLogging fmi2Instantiate fmi2FreeInstance
fmi2SetupExperiment fmi2EnterInitializationMode fmi2ExitInitializationMode fmi2Terminate fmi2Reset
fmi2GetReal fmi2GetInteger fmi2GetBoolean fmi2GetString fmi2SetReal fmi2SetInteger fmi2SetBoolean
fmi2SetString fmi2GetFMUstate fmi2SetFMUstate fmi2FreeFMUstate fmi2SerializedFMUstateSize
fmi2SerializeFMUstate fmi2DeSerializeFMUstate fmi2GetDirectionalDerivative fmi2EnterEventMode
fmi2NewDiscreteStates fmi2EnterContinuousTimeMode fmi2CompletedIntegratorStep fmi2SetTime
fmi2SetContinuousStates fmi2GetDerivatives fmi2GetEventIndicators fmi2GetContinuousStates
fmi2GetNominalsOfContinuousStates fmi2SetRealInputDerivatives fmi2GetRealOutputDerivatives
fmi2DoStep fmi2CancelStep fmi2GetStatus fmi2GetRealStatus fmi2GetIntegerStatus
fmi2GetBooleanStatus fmi2GetStringStatus
""".split()


def test_fixture_fmu_was_built():
    # The harness always has at least the fixture, so it never runs empty.
    assert sorted(FIXTURE_DIR.glob("*.fmu")), f"no fixture FMU in {FIXTURE_DIR}: run tests/run.sh"
    assert len(fmu_files()) >= 1


def test_fmpy_validate_reports_no_problems(fmu):
    assert validate_fmu(str(fmu.path)) == []


def test_model_description_declares_both_interfaces_and_1ms_step(fmu):
    md = fmu.md
    assert md.fmiVersion == "2.0"
    assert md.modelExchange.modelIdentifier == md.coSimulation.modelIdentifier == fmu.identifier
    assert md.coSimulation.canGetAndSetFMUstate and md.coSimulation.canSerializeFMUstate
    assert md.coSimulation.canHandleVariableCommunicationStepSize
    assert not md.coSimulation.canBeInstantiatedOnlyOncePerProcess
    assert md.defaultExperiment.stepSize == "0.001"
    assert md.variableNamingConvention == "flat"
    assert re.fullmatch(r"\{[0-9a-f]{8}-[0-9a-f]{4}-[0-9a-f]{4}-[0-9a-f]{4}-[0-9a-f]{12}\}", md.guid)


def test_every_output_has_explicit_dependencies(fmu):
    # A missing list means "depends on everything": false algebraic loops in Simulink.
    assert fmu.md.outputs, "an FMU without outputs"
    for unknown in list(fmu.md.outputs) + list(fmu.md.derivatives):
        assert unknown.dependencies is not None, unknown.variable.name


def test_archive_holds_the_required_entries_only(fmu):
    with zipfile.ZipFile(fmu.path) as z:
        infos = z.infolist()
    names = [i.filename for i in infos]
    files = {n for n in names if not n.endswith("/")}
    resources = {n for n in files if n.startswith("resources/")}
    expected = {"modelDescription.xml", f"binaries/linux64/{fmu.identifier}.so", "documentation/index.html"}
    if fmu.path.parent == SHIPPED_DIR:
        # The shipped FMUs also carry the Windows DLL (the fixture is linux64 only).
        expected.add(f"binaries/win64/{fmu.identifier}.dll")
    assert files - resources == expected
    assert all(n.count("/") == 1 for n in resources), resources
    assert len(names) == len(set(names)), "duplicate entries"
    for i in infos:
        assert "\\" not in i.filename and not i.filename.startswith("/") and ".." not in i.filename.split("/")
        assert i.compress_type in (zipfile.ZIP_DEFLATED, zipfile.ZIP_STORED), i.filename
        mode = i.external_attr >> 16
        assert not stat.S_ISLNK(mode), f"{i.filename} is a symlink"


def test_shipped_xml_is_the_checked_in_file_byte_for_byte(fmu):
    if fmu.path.parent != SHIPPED_DIR:
        pytest.skip("the fixture's XML is not checked in")
    with zipfile.ZipFile(fmu.path) as z:
        packaged = z.read("modelDescription.xml")
    assert packaged == (ROOT / "modelDescription" / f"{fmu.identifier}.xml").read_bytes()


def test_documentation_lists_every_variable_with_its_unit(fmu):
    with zipfile.ZipFile(fmu.path) as z:
        html = z.read("documentation/index.html").decode()
    for v in fmu.md.modelVariables:
        assert f"<code>{v.name}</code>" in html
        if v.unit:
            assert f"<td>{v.unit}</td>" in html


def test_shared_library_needs_only_the_c_runtime(fmu):
    dynamic = subprocess.run(["readelf", "-d", str(fmu.library)], capture_output=True, text=True, check=True).stdout
    needed = re.findall(r"\(NEEDED\)\s+Shared library: \[([^\]]+)\]", dynamic)
    assert needed, dynamic
    assert [n for n in needed if not ALLOWED_NEEDED.match(n)] == [], needed


# Oldest glibc the .so loads on (the build machine's symbol versions): 2.34 is
# Ubuntu 22.04 / RHEL 9. A newer floor shuts out older HIL targets.
GLIBC_FLOOR = (2, 34)


def test_shared_library_loads_on_glibc_2_34(fmu):
    symbols = subprocess.run(["objdump", "-T", str(fmu.library)], capture_output=True, text=True, check=True).stdout
    versions = {tuple(int(p) for p in v.split(".")) for v in re.findall(r"GLIBC_([0-9.]+)\)", symbols)}
    assert versions and max(versions) <= GLIBC_FLOOR, sorted(versions)[-3:]


def test_shared_library_exports_all_fmi2_functions(fmu):
    symbols = subprocess.run(["readelf", "--dyn-syms", "-W", str(fmu.library)], capture_output=True, text=True, check=True).stdout
    defined = {line.split()[-1] for line in symbols.splitlines()
               if " FUNC " in line and " UND " not in line and len(line.split()) >= 8}
    assert set(FMI2_FUNCTIONS) <= defined, sorted(set(FMI2_FUNCTIONS) - defined)
    assert defined == set(FMI2_FUNCTIONS), f"exports beyond the FMI API: {sorted(defined - set(FMI2_FUNCTIONS))}"
    assert len(FMI2_FUNCTIONS) == 44


def test_platform_and_version_strings(fmu):
    from harness import Log
    log = Log()
    s = fmu.slave(log)
    try:
        assert s.getVersion() == "2.0"
        assert s.getTypesPlatform() == "default"
    finally:
        s.freeInstance()
    assert fmpy.__version__
