"""The shipped FMUs' other binaries as a user's machine loads them: the
win64 DLL beside linux64 in target/fmu/, and the aarch64 variant in
target/fmu/aarch64/ (same XML and resources, its own linux64/ .so).
Read with binutils only; tests/cross/run.sh runs them under wine and qemu."""

import re
import subprocess
import zipfile

import pytest

from harness import SHIPPED_DIR
from test_archive import FMI2_FUNCTIONS, GLIBC_FLOOR

# Windows system DLLs the Rust std and the FMI layer import: no
# libgcc_s_seh, libwinpthread or libstdc++ that a Windows seat lacks.
# bcryptprimitives.dll (ProcessPrng) and the api-ms-win-core-synch apiset
# are in Windows 10 and later: the DLL's floor.
SYSTEM_DLLS = {
    "kernel32.dll", "ntdll.dll", "msvcrt.dll", "userenv.dll", "ws2_32.dll",
    "bcryptprimitives.dll", "api-ms-win-core-synch-l1-2-0.dll",
}
AARCH64_NEEDED = re.compile(r"^(libc|libm|libgcc_s|libpthread|libdl|librt|ld-linux-aarch64)\.so(\.\d+)*$")

SHIPPED = sorted(SHIPPED_DIR.glob("*.fmu"))


def run(*command):
    return subprocess.run(command, capture_output=True, text=True, check=True).stdout


@pytest.fixture(params=SHIPPED, ids=[p.stem for p in SHIPPED], scope="module")
def shipped(request, tmp_path_factory):
    """(identifier, unzip dir of the main archive, unzip dir of the aarch64 one)."""
    path = request.param
    identifier = path.stem
    main = tmp_path_factory.mktemp(f"{identifier}-main")
    arm = tmp_path_factory.mktemp(f"{identifier}-aarch64")
    zipfile.ZipFile(path).extractall(main)
    zipfile.ZipFile(SHIPPED_DIR / "aarch64" / path.name).extractall(arm)
    return identifier, main, arm


def test_both_shipped_fmus_have_every_platform():
    assert [p.stem for p in SHIPPED] == ["WishboneNarx", "WishbonePhysics"]
    for p in SHIPPED:
        assert (SHIPPED_DIR / "aarch64" / p.name).is_file(), "run fmu-build with every platform"


def test_dll_imports_only_windows_system_dlls(shipped):
    identifier, main, _ = shipped
    dump = run("objdump", "-p", str(main / "binaries" / "win64" / f"{identifier}.dll"))
    assert "file format pei-x86-64" in dump
    imports = {n.lower() for n in re.findall(r"DLL Name: (\S+)", dump)}
    assert imports and imports <= SYSTEM_DLLS, sorted(imports - SYSTEM_DLLS)


def test_dll_carries_no_link_time_so_the_archive_is_reproducible(shipped):
    identifier, main, _ = shipped
    dump = run("objdump", "-p", str(main / "binaries" / "win64" / f"{identifier}.dll"))
    assert re.search(r"^Time/Date\s+Thu Jan  1 00:00:00 1970$", dump, re.M), "fmu-build links with --no-insert-timestamp"


def test_dll_exports_exactly_the_44_fmi2_functions(shipped):
    identifier, main, _ = shipped
    dump = run("objdump", "-p", str(main / "binaries" / "win64" / f"{identifier}.dll"))
    names = dump.split("[Ordinal/Name Pointer] Table", 1)[1]
    exports = re.findall(r"^\s*\[\s*\d+\] (\S+)$", names.split("\n\n", 1)[0], re.M)
    assert sorted(exports) == sorted(FMI2_FUNCTIONS)


def files(root):
    return {p.relative_to(root).as_posix() for p in root.rglob("*") if p.is_file()}


def test_aarch64_archive_is_the_main_one_with_its_own_so(shipped):
    identifier, main, arm = shipped
    win64 = f"binaries/win64/{identifier}.dll"
    assert files(arm) == files(main) - {win64}
    for name in files(arm):
        if not name.startswith(("binaries/", "documentation/")):
            assert (arm / name).read_bytes() == (main / name).read_bytes(), name


def test_aarch64_so_needs_the_c_runtime_and_glibc_2_34_only(shipped):
    identifier, _, arm = shipped
    so = str(arm / "binaries" / "linux64" / f"{identifier}.so")
    assert re.search(r"Machine:\s+AArch64", run("readelf", "-h", so))
    needed = re.findall(r"\(NEEDED\)\s+Shared library: \[([^\]]+)\]", run("readelf", "-d", so))
    assert needed and [n for n in needed if not AARCH64_NEEDED.match(n)] == [], needed
    symbols = run("readelf", "--dyn-syms", "-W", so)
    versions = {tuple(int(p) for p in v.split(".")) for v in re.findall(r"@GLIBC_([0-9.]+)", symbols)}
    assert versions and max(versions) <= GLIBC_FLOOR, sorted(versions)[-3:]
    defined = {line.split()[-1] for line in symbols.splitlines()
               if " FUNC " in line and " UND " not in line and len(line.split()) >= 8}
    assert defined == set(FMI2_FUNCTIONS), sorted(defined ^ set(FMI2_FUNCTIONS))
