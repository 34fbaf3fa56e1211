"""A user's model packaged by `fmu-build --geometry --identifier`: the
archive names its binary after the identifier, its GUID comes from the
content (another geometry, another GUID; the same inputs, the same bytes),
fmpy simulates it, and the binary refuses any other GUID.

Builds into a temporary directory (never target/fmu/, whose archives the
other tests take as the shipped ones); the cdylibs are cargo's, so after a
build of the shipped FMUs nothing is compiled."""

import hashlib
import json
import os
import subprocess
import zipfile

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu

from harness import FMI2_ERROR, ROOT, Fmu, Log
from test_negative import raw_instantiate

PREFIX = "Acme"
MODELS = ("Narx", "Physics")


def fmu_build(*args: str) -> subprocess.CompletedProcess:
    cargo = os.environ.get("CARGO", "cargo")
    return subprocess.run([cargo, "run", "--release", "-q", "-p", "fmu-build", "--", *args],
                          cwd=ROOT, capture_output=True, text=True, timeout=1800)


def geometry(path, l_0: float):
    g = json.loads((ROOT / "src/physics/suspension.json").read_text())
    g["spring"]["l_0"] = l_0
    path.write_text(json.dumps(g, indent=2))
    return path


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    """Two packagings of one user's model (l_0 longer by 1 mm) and one of
    another (l_0 as shipped), each into its own directory."""
    tmp = tmp_path_factory.mktemp("user model")
    longer = geometry(tmp / "longer.json", 0.400177 + 1e-3)
    shipped = geometry(tmp / "shipped.json", 0.400177)
    out = {}
    for name, g in (("a", longer), ("b", longer), ("other", shipped)):
        r = fmu_build("--geometry", str(g), "--identifier", PREFIX, "--platforms", "linux64",
                      "--out", str(tmp / name))
        assert r.returncode == 0, r.stderr
        out[name] = tmp / name
    return out


def test_the_same_inputs_give_byte_identical_archives(built):
    for m in MODELS:
        a, b = (hashlib.sha256((built[d] / f"{PREFIX}{m}.fmu").read_bytes()).hexdigest() for d in "ab")
        assert a == b, m


def test_another_geometry_gives_another_guid(built):
    for m in MODELS:
        ga, go = (read_model_description(str(built[d] / f"{PREFIX}{m}.fmu")).guid for d in ("a", "other"))
        assert ga != go, m


def test_the_identifier_names_the_binary_and_the_xml(built):
    for m in MODELS:
        path = built["a"] / f"{PREFIX}{m}.fmu"
        md = read_model_description(str(path))
        assert md.coSimulation.modelIdentifier == md.modelExchange.modelIdentifier == f"{PREFIX}{m}"
        with zipfile.ZipFile(path) as z:
            names = set(z.namelist())
            identity = json.loads(z.read("resources/identity.json"))
        assert f"binaries/linux64/{PREFIX}{m}.so" in names
        assert identity == {"modelIdentifier": f"{PREFIX}{m}", "guid": md.guid}


def test_fmpy_simulates_the_users_model_and_it_differs_from_the_shipped_one(built):
    # l_0 longer by 1 mm: the spring pushes the arm down further at rest.
    results = {}
    for d in ("a", "other"):
        r = simulate_fmu(str(built[d] / f"{PREFIX}Physics.fmu"), fmi_type="CoSimulation",
                         stop_time=0.05, output_interval=1e-3, output=["q_lca", "l_sd"])
        assert np.all(np.isfinite(r["q_lca"])) and len(r) >= 50
        results[d] = r
    assert abs(results["a"]["q_lca"][0] - results["other"]["q_lca"][0]) > 1e-5
    r = simulate_fmu(str(built["a"] / f"{PREFIX}Narx.fmu"), fmi_type="CoSimulation",
                     stop_time=0.05, output_interval=1e-3, output=["q_lca", "a_wc_z"])
    assert np.all(np.isfinite(r["q_lca"])) and np.all(np.isfinite(r["a_wc_z"]))


def test_another_models_guid_is_refused_at_instantiate(built, tmp_path):
    other = read_model_description(str(built["other"] / f"{PREFIX}Physics.fmu")).guid
    fmu = Fmu(built["a"] / f"{PREFIX}Physics.fmu", tmp_path)
    log = Log()
    s, c = raw_instantiate(fmu, log, (fmu.unzip_dir / "resources").as_uri(), guid=other)
    assert c is None
    assert log.has("fmuGUID", other, "identity.json", status=FMI2_ERROR), log.text()
    s.freeLibrary()


def test_a_missing_or_corrupt_geometry_is_refused_naming_the_file(tmp_path):
    missing = tmp_path / "missing.json"
    r = fmu_build("--geometry", str(missing), "--platforms", "linux64", "--out", str(tmp_path / "out"))
    assert r.returncode != 0 and str(missing) in r.stderr and "is not a file" in r.stderr, r.stderr
    corrupt = tmp_path / "corrupt.json"
    corrupt.write_text('{"gravity": 9.81,')
    r = fmu_build("--geometry", str(corrupt), "--platforms", "linux64", "--out", str(tmp_path / "out"))
    assert r.returncode != 0 and str(corrupt) in r.stderr and "EOF while parsing" in r.stderr, r.stderr
    r = fmu_build("--weights", str(tmp_path), "--platforms", "linux64", "--out", str(tmp_path / "out"))
    assert r.returncode != 0 and str(tmp_path / "a_wc_s_rack.json") in r.stderr, r.stderr
    assert not (tmp_path / "out").exists(), "nothing is written when an input is refused"


#: Inputs and outputs whose sign the mirror y -> -y flips (src/interface.rs,
#: MIRROR_INPUTS and MIRROR_OUTPUTS): y of the polar vectors, x and z of the
#: moments, the rack.
FLIPPED_INPUTS = ("F_wc_y", "M_wc_x", "M_wc_z", "s_rack")
FLIPPED_OUTPUTS = ("a_wc_y", "F_lcas_y", "v_wc_y", "r_wc_y")


def test_a_right_corner_through_fmpy_is_the_left_one_mirrored(tmp_path):
    """`--side right`: on mirrored loads both right FMUs give the left ones'
    outputs mirrored (WishbonePhysics on really mirrored hardpoints, to
    round-off; WishboneNarx mirrors the left networks, to the bit)."""
    r = fmu_build("--identifier", "Right", "--side", "right", "--platforms", "linux64",
                  "--out", str(tmp_path))
    assert r.returncode == 0, r.stderr
    left = np.genfromtxt(ROOT / "target/data/dlc_50.csv", delimiter=",", names=True)[:4000]
    right = left.copy()
    for name in FLIPPED_INPUTS:
        right[name] = -left[name]
    outputs = ["a_wc_x", "a_wc_y", "a_wc_z", "F_lcas_y", "F_lcas_z", "v_wc_y", "r_wc_x",
               "r_wc_y", "r_wc_z", "q_lca", "l_sd", "toe", "camber"]
    for model in MODELS:
        kw = dict(fmi_type="CoSimulation", stop_time=float(left["time"][-1]), step_size=1e-3,
                  output_interval=1e-3, output=outputs, validate=False)
        a = simulate_fmu(str(ROOT / f"target/fmu/Wishbone{model}.fmu"), input=left, **kw)
        b = simulate_fmu(str(tmp_path / f"Right{model}.fmu"), input=right, **kw)
        for name in outputs:
            want = -a[name] if name in FLIPPED_OUTPUTS else a[name]
            span = float(np.ptp(a[name])) or 1.0
            worst = float(np.max(np.abs(b[name] - want))) / span
            assert worst <= (0.0 if model == "Narx" else 1e-9), (model, name, worst)
