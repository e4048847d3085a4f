"""Build the user's PD controller FMU with pythonfmu, wire it to this project's Plant and
ForceControl FMUs, and test the loop with the project's pytest plugin.

Run with: pytest examples/own_controller
"""

from pathlib import Path

from pythonfmu.builder import FmuBuilder

from cosim.system import ComponentSpec, Connection, SystemDescription, write_ssd
from cosim.testing import assert_metrics

HERE = Path(__file__).resolve().parent


def pd_loop(folder: Path) -> Path:
    """reference -> the user's PD -> five ForceControl FMUs -> plant, as an SSD beside the PD's FMU."""
    FmuBuilder.build_FMU(HERE / "pd_controller_fmu.py", dest=folder)
    pose = [f"alpha[{k}]" for k in range(1, 5)] + [f"omega[{k}]" for k in range(1, 4)]
    desired = [f"alpha_d[{k}]" for k in range(1, 5)] + [f"omega_d[{k}]" for k in range(1, 4)]
    components = [
        ComponentSpec("reference", "Reference.fmu", 5e-3, {"amplitude_deg": 20.0, "duration": 6.0}),
        ComponentSpec("pd", "PDController.fmu", 5e-3),
        ComponentSpec("plant", "Plant.fmu", 1e-3),
    ] + [ComponentSpec(f"muscle{i}", "ForceControl.fmu", 1e-3, {"muscle": i}) for i in range(1, 6)]
    connections = [Connection("reference", n, "pd", n) for n in desired]
    connections += [Connection("plant", n.replace("[", "_m[", 1), "pd", n) for n in pose]
    for i in range(1, 6):
        connections += [
            Connection("pd", f"f_d[{i}]", f"muscle{i}", "f_d"),
            Connection("plant", f"f_m[{i}]", f"muscle{i}", "f"),
            Connection("plant", f"theta_dot_m[{i}]", f"muscle{i}", "theta_dot"),
            Connection(f"muscle{i}", "v", "plant", f"v[{i}]"),
        ]
    return write_ssd(SystemDescription("pd", components, connections), folder / "pd.ssd")


def test_the_users_pd_controller_tracks_a_20_degree_move(cosim_system, tmp_path):
    system = cosim_system(pd_loop(tmp_path))
    result = system.run(stop_time=6.0)
    assert_metrics(result, mean_error=0.05, max_effort=12.0)
    assert max(result["pd.f_d[1]"]) > 5.0  # the distribution really pulled
