"""FMU state: saved and restored whole (integrator state, filters, integrals, RBF weights), bit for bit."""

import numpy as np
import pytest

import cosim
from cosim.api import friction_overrides, load_system, split_overrides
from cosim.master import Master

M = 5
OUTPUTS = [f"alpha[{k}]" for k in range(1, 5)] + [f"omega[{k}]" for k in range(1, 4)] + [f"f[{i}]" for i in range(1, M + 1)]


@pytest.mark.parametrize("loop", ["cfc", "dsc", "adsc"])
def test_checkpoint_at_one_second_resumed_to_two_gives_identical_outputs(fmu_dir, tmp_path, loop):
    system = load_system(loop)
    parameters = split_overrides(friction_overrides("high"))
    checkpoint = tmp_path / "run.ckpt"
    with Master(system, fmu_dir) as master:
        record = [f"{i.name}.{v.name}" for i in master.instances for v in i.fmu.md.modelVariables if v.causality == "output"]
        straight = master.run(2.0, record, 5e-3, parameters, checkpoint=checkpoint, checkpoint_every=1.0)
    with Master(system, fmu_dir) as master:
        resumed = master.run(2.0, record, 5e-3, parameters, resume=checkpoint)
    np.testing.assert_array_equal(resumed.time, straight.time)
    assert np.array_equal(resumed.values, straight.values)  # bit-identical, every output of every FMU
    moved = [n for k, n in enumerate(record) if np.ptp(straight.values[200:, k]) > 0]
    assert any(n.startswith(f"{loop}.") for n in moved)  # the central controller's outputs changed after 1 s


def test_plant_fmu_state_restores_and_reruns_identically(open_slave):
    s = open_slave("Plant")
    s.initialize({"tau_s": 0.05, "tau_c": 0.04, "mu_c": 0.4})
    v = [f"v[{i}]" for i in range(1, M + 1)]

    def run(k0, k1):
        for k in range(k0, k1):
            s.set(dict(zip(v, 0.1 + 1.5 * np.sin(0.003 * k + np.arange(M)))))
            s.slave.doStep(k * 1e-3, 1e-3)
        return s.get(OUTPUTS)

    run(0, 1000)
    state = s.slave.getFMUstate()
    serialized = s.slave.serializeFMUstate(state)
    first = run(1000, 2000)
    s.slave.setFMUstate(state)
    assert run(1000, 2000) == first
    restored = s.slave.deSerializeFMUstate(serialized)  # through bytes, as a checkpoint file would
    s.slave.setFMUstate(restored)
    assert run(1000, 2000) == first
    s.slave.freeFMUstate(state)
    s.slave.freeFMUstate(restored)


def test_every_fmu_declares_it_can_save_and_serialise_its_state(fmu_dir):
    from fmpy import read_model_description

    for fmu in fmu_dir.glob("*.fmu"):
        cs = read_model_description(fmu).coSimulation
        assert cs.canGetAndSetFMUstate and cs.canSerializeFMUstate, fmu.name


def test_cli_checkpoint_and_resume(fmu_dir, tmp_path):
    from cosim.cli import main as cli

    ckpt = tmp_path / "c.ckpt"
    assert cli(["run", "dsc", "--stop-time", "1", "--checkpoint", str(ckpt), "--checkpoint-every", "0.5", "--fmu-dir", str(fmu_dir), "--out", str(tmp_path / "a")]) == 0
    assert cli(["run", "dsc", "--stop-time", "1", "--resume", str(ckpt), "--fmu-dir", str(fmu_dir), "--out", str(tmp_path / "b")]) == 0
    assert (tmp_path / "a" / "results.csv").read_text() == (tmp_path / "b" / "results.csv").read_text()


def test_a_checkpoint_of_another_system_is_refused(fmu_dir, tmp_path):
    ckpt = tmp_path / "c.ckpt"
    cosim.run("dsc", stop_time=0.2, fmu_dir=fmu_dir, checkpoint=ckpt, checkpoint_every=0.1)
    with pytest.raises(cosim.CosimError, match="different system"):
        cosim.run("cfc", stop_time=0.2, fmu_dir=fmu_dir, resume=ckpt)
