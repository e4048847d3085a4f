"""Fixtures for the master's tests: tiny FMUs and systems built from them."""

from pathlib import Path

import pytest

from cosim.system import ComponentSpec, Connection, SystemDescription
from fmus.build import build_script

HERE = Path(__file__).parent


@pytest.fixture(scope="session")
def tiny_dir(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("tiny")
    for name, script in (("Counter", "tiny_counter.py"), ("Gain", "tiny_gain.py"), ("Integrator", "tiny_integrator.py")):
        build_script(HERE / script, name, out)
    return out


def chain(counter=3e-3, gain=2e-3, integrator=1e-3, fail_at=1e9) -> SystemDescription:
    """counter.n -> gain.u, gain.y -> integrator.u, each at its own step."""
    return SystemDescription(
        "chain",
        [
            ComponentSpec("counter", "Counter.fmu", counter),
            ComponentSpec("gain", "Gain.fmu", gain, {"k": 10.0, "fail_at": fail_at}),
            ComponentSpec("integrator", "Integrator.fmu", integrator),
        ],
        [Connection("counter", "n", "gain", "u"), Connection("gain", "y", "integrator", "u")],
    )
