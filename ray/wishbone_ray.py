#!/usr/bin/env python3
"""Ray driver for `wishbone train --cluster` and `wishbone search --cluster`.

    wishbone_ray.py --address ADDRESS --results DIR [--task-cpus C] -- WISHBONE ARGS...

`WISHBONE ARGS...` is the wishbone binary and the user's command
(`train ...` or `search ...`). The binary decides everything about the
procedure; this driver only places processes:

1. `WISHBONE ARGS... --plan DIR` prints a JSON plan: the tasks still
   missing from the results directory DIR, or `done` once the binary has
   combined them into the same outputs an in-process run writes;
2. each task runs `WISHBONE task` in a Ray task, on whichever node Ray
   picks, with the binary and the data files shipped through the object
   store (content-addressed, cached once per node); its result comes back
   as bytes and is written to DIR atomically (temporary file + rename);
3. repeat until done.

Faults: a task whose process dies from a signal, or whose Ray worker
dies, is retried by Ray (`max_retries`); a task that fails with an error
is not (it would fail again) and stops the run with its message. A driver
that is killed loses nothing written: rerun the same command and the plan
only lists what DIR lacks.

ADDRESS: `ray` starts a local cluster (offline: no dashboard, no usage
stats, CPUs as the machine has), `ray://HOST:PORT` connects through Ray
Client, anything else is a cluster's GCS address (`HOST:PORT`, `auto`).

On exit the driver prints one JSON line on stdout:
`{"tasks_run": N, "results": DIR}`.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import subprocess
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Any

# Before Ray is imported: no usage-stats prompt or upload, ever.
os.environ.setdefault("RAY_USAGE_STATS_ENABLED", "0")

import ray  # noqa: E402

# Ray retries a task this many times after its worker died or its
# wishbone process was killed.
MAX_RETRIES = 3
# Object store of a local cluster: the binary and the training files fit
# many times over; small, so that it works beside other jobs.
LOCAL_OBJECT_STORE_BYTES = 256 * 1024 * 1024


# A task's wishbone process that died from a signal raises this (retried);
# one that exited with an error raises RuntimeError (not retried: it would
# fail again). Built-in types, because Ray Client unpickles the retry list
# on the server, which cannot import this script's classes.
TaskKilled = ChildProcessError


@dataclass(frozen=True)
class Blob:
    """A file in the object store, materialised once per node by its hash."""

    name: str
    sha256: str
    ref: Any  # ray.ObjectRef, nested so that Ray does not fetch it eagerly

    @staticmethod
    def put(path: Path) -> "Blob":
        data = path.read_bytes()
        return Blob(path.name, hashlib.sha256(data).hexdigest(), ray.put(data))


def node_cache() -> Path:
    """This node's cache of shipped files and task work directories."""
    root = Path(tempfile.gettempdir()) / f"wishbone-ray-{os.getuid()}"
    root.mkdir(parents=True, exist_ok=True)
    return root


def write_atomic(path: Path, data: bytes, mode: int | None = None) -> None:
    """Write `path` through a temporary file in its directory and rename."""
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.")
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
        if mode is not None:
            os.chmod(tmp, mode)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def materialise(blob: Blob, directory: Path, mode: int | None = None) -> Path:
    """`directory/blob.name` with the blob's bytes, fetched only if missing."""
    path = directory / blob.name
    if not path.exists():
        write_atomic(path, ray.get(blob.ref), mode)
    return path


@ray.remote(max_retries=MAX_RETRIES, retry_exceptions=[TaskKilled])
def run_task(
    binary: Blob,
    data: list[Blob],
    name: str,
    spec: dict[str, Any],
    inputs: dict[str, bytes],
    threads: int,
) -> bytes:
    """One task: `wishbone task` on this node; returns its result file."""
    cache = node_cache()
    exe = materialise(binary, cache / "bin" / binary.sha256, 0o755)
    data_key = hashlib.sha256(
        "".join(f"{b.name}:{b.sha256}\n" for b in data).encode()
    ).hexdigest()
    data_dir = cache / "data" / data_key
    for blob in data:
        materialise(blob, data_dir)
    (cache / "work").mkdir(exist_ok=True)
    with tempfile.TemporaryDirectory(dir=cache / "work", prefix=f"{name}.") as work:
        w = Path(work)
        (w / "spec.json").write_text(json.dumps(spec))
        for input_name, content in inputs.items():
            (w / input_name).write_bytes(content)
        cmd = [str(exe), "task", "--spec", str(w / "spec.json"), "--data", str(data_dir),
               "--threads", str(threads), "--out", str(w / name)]
        proc = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        if proc.returncode < 0:
            raise TaskKilled(f"task {name}: wishbone killed by signal {-proc.returncode}")
        if proc.returncode != 0:
            raise RuntimeError(
                f"task {name}: `{' '.join(cmd)}` exited with {proc.returncode}:\n{proc.stderr}"
            )
        return (w / name).read_bytes()


def connect(address: str) -> None:
    if address == "ray":
        # "local": a new cluster even where `ray start` runs one already.
        ray.init(
            address="local",
            num_cpus=os.cpu_count(),
            include_dashboard=False,
            object_store_memory=LOCAL_OBJECT_STORE_BYTES,
        )
    else:
        ray.init(address=address)


def plan(command: list[str], results: Path) -> dict[str, Any]:
    """The binary's plan for `results` (its messages go to our stderr)."""
    proc = subprocess.run([*command, "--plan", str(results)], stdout=subprocess.PIPE, text=True)
    if proc.returncode != 0:
        sys.exit(f"wishbone_ray: `{' '.join(command)} --plan {results}` failed ({proc.returncode})")
    try:
        return json.loads(proc.stdout.strip().splitlines()[-1])
    except (json.JSONDecodeError, IndexError) as e:
        sys.exit(f"wishbone_ray: the plan for {results} is not JSON ({e}): {proc.stdout!r}")


def drive(command: list[str], results: Path, task_cpus: int) -> int:
    """Run the plan's tasks until the binary reports done; returns how many ran."""
    results.mkdir(parents=True, exist_ok=True)
    binary: Blob | None = None
    data: list[Blob] = []
    tasks_run = 0
    while True:
        step = plan(command, results)
        if step["done"]:
            return tasks_run
        if binary is None:
            binary = Blob.put(Path(command[0]).resolve())
            data = [Blob.put(Path(p)) for p in step["data_files"]]
        remote = run_task.options(num_cpus=task_cpus)
        pending = {
            remote.remote(
                binary,
                data,
                t["name"],
                t["spec"],
                {i: (results / i).read_bytes() for i in t["inputs"]},
                task_cpus,
            ): t["name"]
            for t in step["tasks"]
        }
        print(f"wishbone_ray: {len(pending)} tasks ({', '.join(sorted(pending.values())[:3])}"
              f"{', ...' if len(pending) > 3 else ''})", file=sys.stderr)
        while pending:
            ready, _ = ray.wait(list(pending), num_returns=1)
            for ref in ready:
                name = pending.pop(ref)
                try:
                    result = ray.get(ref)
                except ray.exceptions.RayTaskError as e:
                    sys.exit(f"wishbone_ray: {e.cause if e.cause is not None else e}")
                except ray.exceptions.RayError as e:
                    sys.exit(f"wishbone_ray: task {name} lost after {MAX_RETRIES} retries: {e}")
                write_atomic(results / name, result)
                tasks_run += 1


def main(argv: list[str]) -> None:
    if "--" not in argv:
        sys.exit("usage: wishbone_ray.py --address ADDRESS --results DIR [--task-cpus C] -- WISHBONE ARGS...")
    split = argv.index("--")
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--address", required=True,
                        help="`ray` (start a local cluster), `ray://HOST:PORT` or a GCS address")
    parser.add_argument("--results", required=True, type=Path, help="results directory (resume state)")
    parser.add_argument("--task-cpus", type=int, default=1, help="CPUs per task, its threads")
    args = parser.parse_args(argv[:split])
    command = argv[split + 1:]
    if len(command) < 2:
        sys.exit("wishbone_ray: expected the wishbone binary and its subcommand after `--`")
    connect(args.address)
    try:
        tasks_run = drive(command, args.results, args.task_cpus)
    finally:
        ray.shutdown()
    print(json.dumps({"tasks_run": tasks_run, "results": str(args.results)}))


if __name__ == "__main__":
    main(sys.argv[1:])
