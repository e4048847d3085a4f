"""The benchmark command runs in its short mode and writes its JSON (no timing is asserted)."""

import json
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def test_benchmarks_quick_mode_writes_a_table_and_json(tmp_path):
    out = tmp_path / "bench.json"
    done = subprocess.run([sys.executable, "-m", "benchmarks", "--quick", "--out", str(out)], cwd=ROOT, capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr[-2000:]
    assert "| rig | loop | layout |" in done.stdout and "plant step (1 ms, 2 RK4 substeps)" in done.stdout and "arm: DSC central step" in done.stdout
    results = json.loads(out.read_text())
    layouts = {"paper": ("distributed", "bank", "bank, native", "distributed, native"), "arm": ("distributed", "bank", "bank, native")}
    assert {(r["rig"], r["loop"], r["layout"]) for r in results["loops"]} == {(g, l, k) for g in layouts for l in ("cfc", "dsc", "adsc") for k in layouts[g]}
    assert "| target | measured | met |" in done.stdout
    names = [t["target"] for t in results["targets"]]
    for loop in ("cfc", "dsc", "adsc"):  # every comparison the issue of native FMUs set, measured in this run
        assert f"all native, {loop}: in process, bank <= 1/3 of the Python FMUs' bank loop" in names
        assert f"all native, {loop}: the C host's whole process <= 1/5 of the Python FMUs' bank loop" in names
        assert f"all native, {loop}: libcosim / this master (distributed) <= 1.5" in names
    assert sum("FMU cycle within 3x of the native Plant" in n for n in names) == 3 and any("whole processes, <= 1/2" in n for n in names)
    assert {r["layout"] for r in results["c_host"]} == {"C host, bank, native"} and len(results["fmu_container"]) == 1
    assert "native AdaptiveDSC FMU cycle (set + doStep + get, ctypes)" in results["latency_us"]
    assert "native Plant FMU cycle (set + doStep + get, ctypes)" in results["latency_us"]
    assert [r["muscles"] for r in results["plant_scaling"]] == [5, 10, 20, 40]
    assert all(r["real_time_factor"] > 0 for r in results["loops"])
