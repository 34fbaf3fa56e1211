"""`wishbone train --cluster` and `wishbone search --cluster` on a local Ray
cluster against the in-process runs: the same bytes (all but wall times and
the command line), after a killed task and after a killed driver.

Needs Ray (ray/requirements.txt; tests/run.sh installs it into .venv), the
release binary and target/data/braking_2 (tests/run.sh builds both before
it runs pytest). One cluster for the module, joined by its GCS address;
one test starts its own (`--cluster ray`).
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

os.environ.setdefault("RAY_USAGE_STATS_ENABLED", "0")
ray = pytest.importorskip(
    "ray", reason="Ray is not installed: pip install -r ray/requirements.txt (tests/run.sh does)"
)

REPO = Path(__file__).resolve().parents[2]
BIN = Path(os.environ.get("WISHBONE_BIN", REPO / "target/release/wishbone"))
DATA = REPO / "target/data"
DRIVER = REPO / "ray/wishbone_ray.py"

if not BIN.exists():
    pytest.skip(f"{BIN} is missing: cargo build --release --bin wishbone", allow_module_level=True)
if not (DATA / "braking_2.targets.csv").exists():
    pytest.skip(
        f"{DATA}/braking_2 is missing: wishbone maneuvers --out target/data, then "
        "wishbone reference target/data/braking_2.csv",
        allow_module_level=True,
    )

# A small training: the shortest maneuver (4 s), 3 restarts, 2 of them
# closed-loop trained, so that both task kinds and the candidate ranking run.
TRAIN = ["train", "--output", "a_wc", "--files", "braking_2", "--hidden", "3", "--n-u", "2",
         "--n-y", "2", "--restarts", "3", "--epochs-ol", "2", "--epochs-cl", "2",
         "--cl-candidates", "2"]
# Long enough tasks (about a second each) to kill one in the middle.
TRAIN_SLOW = [*TRAIN[:-6], "--epochs-ol", "40", "--epochs-cl", "8", "--cl-candidates", "2"]
SEARCH = ["search", "--output", "a_wc", "--files", "braking_2", "--hidden", "2,3", "--n-u", "1",
          "--n-y", "1,2", "--activation", "logsig", "--algorithm", "trainlm", "--restarts", "2",
          "--epochs-ol", "2", "--epochs-cl", "2"]

# Keys whose values are wall times or how the run was started.
VOLATILE = ('"seconds":', '"time_ol_s":', '"time_cl_s":', '"time_total_s":', '"command_line":', '"ran_on":')


def stable(weights: Path) -> bytes:
    """The weights file without the lines of wall times and command line."""
    lines = weights.read_bytes().splitlines(keepends=True)
    return b"".join(l for l in lines if not l.strip().startswith(tuple(v.encode() for v in VOLATILE)))


def wishbone(*args: str | Path) -> subprocess.CompletedProcess[str]:
    proc = subprocess.run([str(BIN), *map(str, args)], stdout=subprocess.PIPE,
                          stderr=subprocess.PIPE, text=True, cwd=REPO)
    assert proc.returncode == 0, f"wishbone {' '.join(map(str, args))}:\n{proc.stderr}"
    return proc


def on_cluster(address: str, *args: str | Path) -> int:
    """Run a `--cluster` command; returns how many tasks its driver ran."""
    proc = wishbone(*args, "--cluster", address, "--python", sys.executable)
    return json.loads(proc.stdout.strip().splitlines()[-1])["tasks_run"]


@pytest.fixture(scope="module")
def address():
    ray.init(address="local", num_cpus=os.cpu_count(), include_dashboard=False,
             object_store_memory=128 * 1024 * 1024, log_to_driver=False)
    try:
        yield ray.get_runtime_context().gcs_address
    finally:
        ray.shutdown()


@pytest.fixture(scope="module")
def in_process(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("in-process") / "a_wc.json"
    wishbone(*TRAIN, "--threads", "1", "--out", out)
    return out


def test_local_cluster_gives_the_in_process_weights(tmp_path, in_process):
    out = tmp_path / "a_wc.json"
    results = tmp_path / "results"
    ran = on_cluster("ray", *TRAIN, "--out", out, "--results", results)
    assert ran == 6, "3 open-loop and 3 closed-loop tasks"
    assert stable(out) == stable(in_process)
    assert out.with_suffix(".md").read_text().startswith("| output |")


def test_resumes_after_the_driver_is_killed(tmp_path, address, in_process):
    out = tmp_path / "a_wc.json"
    results = tmp_path / "results"
    # The driver run directly, so that its process is the one killed.
    driver = subprocess.Popen(
        [sys.executable, str(DRIVER), "--address", address, "--results", str(results), "--",
         str(BIN), *TRAIN, "--out", str(out)],
        cwd=REPO, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.monotonic() + 120
    while not list(results.glob("ol-*.cbor")) and driver.poll() is None:
        assert time.monotonic() < deadline, "no task result within 120 s"
        time.sleep(0.01)
    driver.send_signal(signal.SIGKILL)
    driver.wait()
    written = len(list(results.glob("[oc]l-*.cbor")))
    assert 1 <= written and not out.exists()
    ran = on_cluster(address, *TRAIN, "--out", out, "--results", results)
    assert ran == 6 - written
    assert stable(out) == stable(in_process)
    # A finished run reruns nothing: it only combines again.
    (results / "cl-0001.cbor").unlink()
    assert on_cluster(address, *TRAIN, "--out", out, "--results", results) == 1
    assert stable(out) == stable(in_process)


def task_processes() -> dict[int, int]:
    """pid -> parent pid of every running `wishbone task` process."""
    found = {}
    for proc in Path("/proc").iterdir():
        if not proc.name.isdigit():
            continue
        try:
            cmd = (proc / "cmdline").read_bytes().split(b"\0")
            stat = (proc / "stat").read_text()
        except OSError:
            continue
        if len(cmd) > 2 and cmd[0].endswith(b"/wishbone") and cmd[1] == b"task":
            found[int(proc.name)] = int(stat.rsplit(")", 1)[1].split()[1])
    return found


def test_killed_task_and_killed_worker_are_retried_to_the_same_bytes(tmp_path, address):
    expected = tmp_path / "in-process.json"
    wishbone(*TRAIN_SLOW, "--threads", "1", "--out", expected)
    out = tmp_path / "a_wc.json"
    results = tmp_path / "results"
    run = subprocess.Popen(
        [str(BIN), *TRAIN_SLOW, "--out", str(out), "--results", str(results), "--cluster", address,
         "--python", sys.executable],
        cwd=REPO, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    killed: list[str] = []
    deadline = time.monotonic() + 120
    while len(killed) < 2 and run.poll() is None:
        assert time.monotonic() < deadline, "no task process within 120 s"
        for pid, parent in task_processes().items():
            try:
                if not killed:
                    # The task's own process, in the middle of its training.
                    os.kill(pid, signal.SIGKILL)
                    killed.append(f"wishbone task {pid}")
                elif not killed[0].endswith(f" {pid}"):
                    # Another task's Ray worker (its parent).
                    os.kill(parent, signal.SIGKILL)
                    killed.append(f"Ray worker {parent}")
            except ProcessLookupError:
                continue
            break
        time.sleep(0.005)
    stdout, stderr = run.communicate(timeout=300)
    assert run.returncode == 0, stderr
    assert len(killed) == 2, f"killed only {killed} before the run ended"
    assert json.loads(stdout.strip().splitlines()[-1])["tasks_run"] == 6
    assert stable(out) == stable(expected)


def search_rows(cache: Path) -> list[dict]:
    rows = [json.loads(l) for l in cache.read_text().splitlines() if l.strip()]
    for r in rows:
        del r["seconds"]
    return sorted(rows, key=lambda r: json.dumps(r, sort_keys=True))


def test_reduced_search_grid_writes_table_and_plot(tmp_path, address):
    in_process = tmp_path / "in-process" / "search.md"
    wishbone(*SEARCH, "--threads", "1", "--out", in_process)
    out = tmp_path / "search" / "search.md"
    assert on_cluster(address, *SEARCH, "--out", out) == 4
    table = out.read_text()
    assert "Median closed-loop test nMAE, N = 3, logsig, trainlm" in table
    assert table.count("| trainlm |") == 4
    assert out.with_suffix(".png").stat().st_size > 10_000
    assert search_rows(out.with_suffix(".jsonl")) == search_rows(in_process.with_suffix(".jsonl"))
    # The cache is the resume state: a rerun trains nothing.
    assert on_cluster(address, *SEARCH, "--out", out) == 0
