"""The native FMUs' binaries for another platform run here by the tests' C hosts cross-built for it: each FMU
stepped under moving inputs, and whole loops from a plan of this project's master. Shared by
test_platform_windows.py (wine) and test_platform_aarch64.py (qemu-user)."""

from __future__ import annotations

import math
import subprocess
import zipfile
from pathlib import Path

import numpy as np

from tests.fmus.host.plan import LOOP_HOST, run_capturing_the_master, write_plan
from tests.fmus.host.toolchain import build_host, from_host_path, host_command, host_environment, host_path

__all__ = ["FMI_HOST", "assert_loop_alike", "build_hosts", "drive", "drive_rows", "run_loop", "step_fmu"]

#: The tests' one-FMU host.
FMI_HOST = Path(__file__).parent / "host" / "fmi_host.c"


def drive(name: str, md, k: int) -> dict[str, float]:
    """The inputs at step k: every input around its start value, each its own sinusoid (the Plant: voltages of 0.5 to 2 V)."""
    inputs = [v for v in md.modelVariables if v.causality == "input"]
    amplitude = 1.5 if name == "Plant" else 0.05
    return {v.name: float(v.start) + amplitude * math.sin(2e-2 * k * (1 + j % 5) + j) for j, v in enumerate(inputs)}


def drive_rows(name: str, md, steps: int) -> tuple[list, np.ndarray]:
    """The FMU's inputs and, per step, their values of :func:`drive`."""
    inputs = [v for v in md.modelVariables if v.causality == "input"]
    return inputs, np.array([list(drive(name, md, k).values()) for k in range(steps)]).reshape(steps, len(inputs))


def build_hosts(folder: Path, target: str) -> dict[str | None, Path]:
    """fmi_host for this machine (key None) and for ``target``, and loop_host for ``target`` (key ``"loop"``), built in ``folder``."""
    return {None: build_host(FMI_HOST, folder / "here"), target: build_host(FMI_HOST, folder, target), "loop": build_host(LOOP_HOST, folder, target)}


def assert_loop_alike(ours, rows: np.ndarray, recorded: list[str], pose_bound: float, series_bound: float) -> None:
    """The host's rows equal this master's result ``ours``: the same times, the poses and rates (``plant.alpha``,
    ``plant.omega``) within ``pose_bound``, every other recorded series within ``series_bound`` of 1 + its largest
    magnitude; and the run kept its trajectory."""
    np.testing.assert_array_equal(rows[:, 0], ours.time)
    for k, name in enumerate(recorded, start=1):
        series = ours.series[name]
        bound = pose_bound if name.startswith(("plant.alpha[", "plant.omega[")) else series_bound * (1.0 + np.max(np.abs(series)))
        np.testing.assert_allclose(rows[:, k], series, rtol=0, atol=bound, err_msg=name)
    assert not ours.metrics["diverged"] and ours.metrics["mean_error"] < 0.05


def _run(command: list[str], target: str | None, cwd: Path, timeout: float) -> subprocess.CompletedProcess:
    """``command`` (a host and its arguments) run for ``target`` in an environment that names no Python."""
    environment = host_environment(target, {"PATH": "/usr/bin:/bin"})
    return subprocess.run([*host_command(target), *command], env=environment, check=False, capture_output=True, text=True, timeout=timeout, cwd=cwd)


def _mapped(stderr: str, target: str | None) -> list[Path]:
    return [from_host_path(line.split(" ", 1)[1].strip(), target) for line in stderr.splitlines() if line.startswith("mapped ")]


def step_fmu(host: Path, fmu: Path, folder: Path, target: str | None, steps: int = 300) -> tuple[np.ndarray, list[Path]]:
    """The fmi_host built for ``target`` stepping the native ``fmu`` (extracted into ``folder``) ``steps`` times
    at its default step under :func:`drive_rows`: every Float64/Real output after every step (after the last,
    without inputs), and the libraries the process mapped."""
    from fmpy import read_model_description

    md = read_model_description(fmu)
    name = md.coSimulation.modelIdentifier
    inputs, rows = drive_rows(name, md, steps)
    outputs = [v for v in md.modelVariables if v.causality == "output" and v.type in ("Real", "Float64")]
    folder.mkdir(parents=True, exist_ok=True)
    with zipfile.ZipFile(fmu) as archive:
        archive.extractall(folder)
    table = folder / "in.csv"
    table.write_text("\n".join(",".join(repr(float(x)) for x in row) for row in rows) + "\n")
    references = ",".join(str(v.valueReference) for v in inputs) or "-"
    starts = ",".join(repr(float(v.start)) for v in inputs) or "-"
    argv = [host_path(host, target), host_path(folder, target), name, md.guid, repr(float(md.defaultExperiment.stepSize)), str(steps), references, starts]
    argv += [",".join(str(v.valueReference) for v in outputs), *([host_path(table, target)] if inputs else [])]
    done = _run(argv, target, folder, 600)
    assert done.returncode == 0, f"{name} for {target}: exit {done.returncode}\n{done.stderr[-3000:]}"
    values = np.array([[float(x) for x in line.split(",")] for line in done.stdout.strip().splitlines()])
    return values, _mapped(done.stderr, target)


def run_loop(host: Path, folder: Path, target: str | None, **run) -> tuple[object, np.ndarray, list[str], list[Path]]:
    """This project's master running ``cosim.run(**run)`` (the native FMUs of this machine), and the loop_host
    built for ``target`` running the same loop from the same FMUs' binaries for ``target``: the master's
    result, the host's rows (time, then the recorded series), their names and the libraries it mapped."""
    ours, master, seen = run_capturing_the_master(**run)
    for instance in master.order:
        assert "native" in instance.fmu.md.generationTool, f"{instance.name} is not a native FMU"
    plan, recorded = write_plan(master, seen, folder, target)
    done = _run([host_path(host, target), host_path(plan, target)], target, folder, 1200)
    assert done.returncode == 0, done.stderr[-3000:]
    rows = np.array([[float(x) for x in line.split(",")] for line in done.stdout.strip().splitlines()])
    return ours, rows, recorded, _mapped(done.stderr, target)
