"""The paper's Section VI reproduced through the FMUs: ``cosim reproduce``.

Five scenarios (low friction: CFC, DSC; high friction: CFC, DSC, adaptive DSC)
with the default gains of one protocol, plus four attribution runs that split
the high-friction preset into its joint part and its tendon part, so that the
report can say from measurements what makes this reproduction differ from the
paper. Runs go on two worker processes (this machine's two cores).
"""

from __future__ import annotations

import json
import math
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from plant.parameters import FRICTION_PRESETS

from ..animate import SLACK_FORCE

__all__ = ["PAPER", "SCENARIOS", "Scenario", "reproduce"]

#: The paper's mean position errors (rad), Section VI.
PAPER = {"low": {"cfc": 0.052, "dsc": 0.004}, "high": {"cfc": 0.080, "dsc": 0.069, "adsc": 0.009}}
LABELS = {"cfc": "CFC", "dsc": "DSC", "adsc": "adaptive DSC"}


@dataclass(frozen=True)
class Scenario:
    key: str
    loop: str
    friction: str
    overrides: tuple = ()
    label: str = ""


SCENARIOS = [
    Scenario("low-cfc", "cfc", "low", label="low friction, CFC"),
    Scenario("low-dsc", "dsc", "low", label="low friction, DSC"),
    Scenario("high-cfc", "cfc", "high", label="high friction, CFC"),
    Scenario("high-dsc", "dsc", "high", label="high friction, DSC"),
    Scenario("high-adsc", "adsc", "high", label="high friction, adaptive DSC"),
]
_LOW, _HIGH = FRICTION_PRESETS["low"], FRICTION_PRESETS["high"]
ATTRIBUTION = [
    Scenario("joint-cfc", "cfc", "high", (("plant.mu_c", _LOW["mu_c"]),), "high joint friction only, CFC"),
    Scenario("joint-dsc", "dsc", "high", (("plant.mu_c", _LOW["mu_c"]),), "high joint friction only, DSC"),
    Scenario("tendon-cfc", "cfc", "low", (("plant.mu_c", _HIGH["mu_c"]),), "high tendon friction only, CFC"),
    Scenario("tendon-dsc", "dsc", "low", (("plant.mu_c", _HIGH["mu_c"]),), "high tendon friction only, DSC"),
]


#: The runs shown under both readings of eq. 58: the high preset and the tendon-only attribution runs.
READINGS = ("high-cfc", "high-dsc", "high-adsc", "tendon-cfc", "tendon-dsc")


def _with_reading(scenario: Scenario, reading: str, suffix: str = "") -> Scenario:
    from ..api import tendon_friction_overrides

    return Scenario(scenario.key + suffix, scenario.loop, scenario.friction, scenario.overrides + tuple(tendon_friction_overrides(reading).items()), scenario.label)


def _run_one(scenario: Scenario, out: str, fmu_dir: str, stop_time: float, rig: str = "paper"):
    from ..api import run

    start = time.perf_counter()
    result = run(scenario.loop, scenario.friction, dict(scenario.overrides), stop_time=stop_time, fmu_dir=fmu_dir, rig=rig)
    folder = Path(out) / "runs" / scenario.key
    result.save(folder)
    return scenario, result, time.perf_counter() - start


def reproduce(out: str | Path = "results", stop_time: float = 15.0, workers: int = 2, log=print, study: bool = False, rig: str = "paper", tendon_friction: str = "loss", animate: bool = False) -> dict:
    """Run every scenario on a rig, write the runs, ``summary.json``, ``fig3.png``, ``rig.png`` and ``REPORT.md``; return the summary.

    ``rig`` is ``"paper"`` (default), ``"arm"`` or an MJCF path; ``tendon_friction`` the reading
    of eq. 58 of the main table (the high-friction and tendon-only runs also run under the other
    reading, for the report's side-by-side section). With ``study``, also the friction study
    (:func:`cosim.studies.friction.friction_study`) into ``out/friction``, its figure and tables appended to
    the report.
    """
    from plant import load_rig

    from ..draw import draw_rig
    from ..fmucache import project_fmu_dir
    from ..plots import plot_scenarios

    rig_model = load_rig(rig)  # a bad rig file fails here, before anything is written
    rig = str(rig)
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    fmu_dir = str(project_fmu_dir(progress=log, rig=rig_model))
    other = "coulomb" if tendon_friction == "loss" else "loss"
    main = [s if tendon_friction == "loss" else _with_reading(s, tendon_friction) for s in SCENARIOS + ATTRIBUTION]
    extra = [_with_reading(s, other, f"-{other}") for s in SCENARIOS + ATTRIBUTION if s.key in READINGS]
    scenarios = main + extra
    results = {}
    start = time.perf_counter()
    with ProcessPoolExecutor(max_workers=workers) as pool:
        futures = [pool.submit(_run_one, s, str(out), fmu_dir, stop_time, rig) for s in scenarios]
        for n, future in enumerate(futures, start=1):
            scenario, result, seconds = future.result()
            results[scenario.key] = result
            log(f"[{n}/{len(scenarios)}] {scenario.label}: mean error {result.metrics['mean_error']:.4f} rad, mean |v| {result.metrics['mean_effort']:.2f} V ({seconds:.1f} s)")
    wall = time.perf_counter() - start
    summary: dict[str, dict] = {"low": {}, "high": {}}
    for s in SCENARIOS:
        summary[s.friction][s.loop] = results[s.key].metrics
    (out / "summary.json").write_text(json.dumps(summary, indent=2) + "\n")
    plot_scenarios([(s.label, results[s.key]) for s in SCENARIOS], out / "fig3.png")
    draw_rig(out / "rig.png", rig_model, renderer="matplotlib")  # the same three views on every machine, OpenGL or not
    tensions = {s.key: tension(results[s.key]) for s in SCENARIOS}
    report = _report(summary, {s.key: results[s.key].metrics for s in ATTRIBUTION}, stop_time, wall, tensions, None if rig == "paper" else rig_model)
    readings = {tendon_friction: {k: results[k].metrics for k in READINGS}, other: {k: results[f"{k}-{other}"].metrics for k in READINGS}}
    summary["readings"] = readings
    (out / "summary.json").write_text(json.dumps(summary, indent=2) + "\n")
    report = report.replace("\n## The rig\n", "\n" + _readings_text(readings, tendon_friction) + "\n## The rig\n")
    n = len(SCENARIOS) + len(ATTRIBUTION)
    report = report.replace(f"{n} runs, ", f"{n} runs (and {len(extra)} under the other reading of eq. 58), ", 1)
    if study:
        from .friction import friction_study

        friction_study(out / "friction", workers=workers, stop_time=stop_time, log=log, rig=rig)
        body = (out / "friction" / "REPORT.md").read_text().replace("](friction.png)", "](friction/friction.png)").replace("# Friction study", "## Friction study", 1)
        report += "\n" + body.replace("\n## ", "\n### ")
    (out / "REPORT.md").write_text(report)
    log("")
    log(table(summary))
    log(f"\nwrote {out / 'REPORT.md'}, {out / 'summary.json'}, {out / 'fig3.png'} and every run under {out / 'runs'}")
    if animate:
        video = animate_scenarios(out, rig_model)
        log(f"wrote {video.path}: {video.frames} frames, the five scenarios side by side, in {video.seconds:.0f} s")
    return summary


def animate_scenarios(out: str | Path, rig=None):
    """``out/fig3.mp4`` (``fig3.gif`` without imageio-ffmpeg) from the scenarios' run folders under ``out/runs``: Fig. 3's
    five runs moving side by side, labelled as its panels (:func:`cosim.animate.animate`)."""
    from ..animate import animate, mp4_available, read_run

    out = Path(out)
    motions = [read_run(out / "runs" / s.key, rig, f"({chr(97 + k)}) {s.label}") for k, s in enumerate(SCENARIOS)]
    return animate(motions, out / ("fig3.mp4" if mp4_available() else "fig3.gif"))


def _lost(metrics: dict) -> str:
    """A table cell's mark for a run that lost its trajectory (:class:`controllers.divergence.Divergence`)."""
    return f" (lost at {metrics['diverged_at']:.2f} s)" if metrics.get("diverged") else ""


def table(summary: dict) -> str:
    """The results table beside the paper's numbers."""
    rows = ["| friction | controller | mean error (rad) | paper (rad) | RMS (rad) | max (rad) | mean \\|v\\| (V) | max \\|v\\| (V) |", "| --- | --- | --- | --- | --- | --- | --- | --- |"]
    for friction in ("low", "high"):
        for loop, m in summary[friction].items():
            rows.append(
                f"| {friction} | {LABELS[loop]} | {m['mean_error']:.4f}{_lost(m)} | {PAPER[friction][loop]:.3f} | {m['rms_error']:.4f} | {m['max_error']:.4f} | {m['mean_effort']:.2f} | {m['max_effort']:.2f} |"
            )
    return "\n".join(rows)


def targets(summary: dict) -> list[tuple[str, bool, str]]:
    """The issue's targets: (statement, met, the numbers)."""
    low, high = summary["low"], summary["high"]
    e = {f: {k: v["mean_error"] for k, v in summary[f].items()} for f in summary}
    out = [
        ("low friction: DSC <= 0.4 x CFC", e["low"]["dsc"] <= 0.4 * e["low"]["cfc"], f"{e['low']['dsc']:.4f} vs 0.4 x {e['low']['cfc']:.4f} = {0.4 * e['low']['cfc']:.4f}"),
        ("low friction: DSC <= 0.01 rad", e["low"]["dsc"] <= 0.01, f"{e['low']['dsc']:.4f}"),
        ("high friction: adaptive DSC <= 0.25 x DSC", e["high"]["adsc"] <= 0.25 * e["high"]["dsc"], f"{e['high']['adsc']:.4f} vs {0.25 * e['high']['dsc']:.4f}"),
        ("high friction: adaptive DSC < CFC", e["high"]["adsc"] < e["high"]["cfc"], f"{e['high']['adsc']:.4f} vs {e['high']['cfc']:.4f}"),
        ("high friction: adaptive DSC <= 0.02 rad", e["high"]["adsc"] <= 0.02, f"{e['high']['adsc']:.4f}"),
    ]
    for friction, runs in (("low", low), ("high", high)):
        efforts = [m["mean_effort"] for m in runs.values()]
        ratio = max(efforts) / min(efforts)
        listed = ", ".join(f"{LABELS[k]} {m['mean_effort']:.2f} V" for k, m in runs.items())
        out.append((f"{friction} friction: mean efforts within a factor 1.5", ratio <= 1.5, f"max/min = {ratio:.2f} ({listed})"))
    return out


def tension(result, slack_below: float = SLACK_FORCE) -> dict:
    """Muscle tension over a run: the slack time (s) of each muscle that went slack, the peak
    velocity error (rad/s) and the dominant frequency (Hz) of the velocity error's fast part."""
    dt = float(np.median(np.diff(result.time)))
    slack = {}
    i = 1
    while f"plant.f[{i}]" in result.series:
        f = result[f"plant.f[{i}]"]
        i += 1
        if np.any(f < slack_below):
            slack[i - 1] = {"time": float(np.sum(f < slack_below) * dt), "from": float(result.time[np.argmax(f < slack_below)])}
    dw = result.omega_d - result.omega
    fast = dw[:, 0] - np.convolve(dw[:, 0], np.ones(40) / 40, mode="same")  # above ~5 Hz smoothing
    spectrum = np.abs(np.fft.rfft(fast))
    frequency = float(np.fft.rfftfreq(len(fast), dt)[1 + int(np.argmax(spectrum[1:]))])
    return {"slack": slack, "peak_velocity_error": float(np.max(np.abs(dw))), "dominant_frequency": frequency}


def _report(summary: dict, attribution: dict, stop_time: float, wall: float, tensions: dict, rig=None) -> str:
    """REPORT.md; ``rig`` is the rig when it is not the paper's (the text then says so)."""
    e = {f: {k: v["mean_error"] for k, v in summary[f].items()} for f in summary}
    a = {k: m["mean_error"] for k, m in attribution.items()}
    ae = {k: m["mean_effort"] for k, m in attribution.items()}
    hv = {k: m["mean_effort"] for k, m in summary["high"].items()}
    if rig is None:
        setting = [
            f"`cosim reproduce`: the reference rig (docs/model.md section 2), the {stop_time:g} s trajectory (45 deg up and back about",
            "an axis at 30 deg in the X-Y plane), plant and muscle controllers at 1 ms, reference and central",
        ]
    else:
        joints = ", ".join(f"{j.name} ({j.kind})" for j in rig.joints)
        setting = [
            f"`cosim reproduce --rig`: the rig '{rig.name}' ({joints}; {rig.n_muscles} muscles), the {stop_time:g} s trajectory",
            "(every joint 45 deg up and back from its home pose; a ball about an axis at 30 deg in its parent's X-Y plane).",
            "The paper's numbers are for its own rig (one ball joint, five muscles): they are shown for orientation, and the",
            "text below compares this rig's runs with them as the paper rig's report does. Plant and muscle controllers at 1 ms, reference and central",
        ]
    lines = [
        "# The paper's Section VI, reproduced through the FMUs" + ("" if rig is None else f" on the rig '{rig.name}'"),
        "",
        *setting,
        "controllers at 5 ms, Gauss-Seidel master, default gains by the bandwidth protocol of docs/controllers.md",
        f"(the same for every scenario). {len(SCENARIOS) + len(ATTRIBUTION)} runs, {wall:.0f} s wall time on two worker processes.",
        "",
        "## Results",
        "",
        table(summary),
        "",
        "![Fig. 3](fig3.png)",
        "",
        "## Targets",
        "",
    ]
    lines += [f"- {'met' if ok else 'NOT met'}: {text} ({numbers})" for text, ok, numbers in targets(summary)]
    lines += [
        "",
        "## Where this reproduction differs from the paper, and why",
        "",
        f"- **The orderings hold.** At low friction DSC beats CFC by {e['low']['cfc'] / e['low']['dsc']:.1f}x (paper: 13x); at high friction "
        f"the adaptive DSC beats DSC by {e['high']['dsc'] / e['high']['adsc']:.0f}x and CFC by {e['high']['cfc'] / e['high']['adsc']:.0f}x (paper: 7.7x and 8.9x).",
        f"- **CFC is {'better' if e['low']['cfc'] < PAPER['low']['cfc'] else 'worse'} here at low friction** ({e['low']['cfc']:.4f} rad against the paper's 0.052). The paper gives neither its "
        "CFC gains nor its force controller, so the cause cannot be measured here; ours give CFC the same joint-level bandwidth as "
        "DSC (10 rad/s) and a PI force loop with static feed-forward.",
        f"- **CFC and DSC lose far more to high friction** ({e['high']['cfc']:.3f} and {e['high']['dsc']:.3f} rad against the paper's 0.080 and 0.069). "
        "The attribution runs split the high preset into its two parts:",
        "",
        "  | high-friction part | CFC mean error (rad) | DSC mean error (rad) |",
        "  | --- | --- | --- |",
        f"  | joint friction only (tau_s = {_HIGH['tau_s']}, tau_c = {_HIGH['tau_c']} N m, mu_c = 0) | {a['joint-cfc']:.4f} | {a['joint-dsc']:.4f} |",
        f"  | tendon friction only (mu_c = {_HIGH['mu_c']}, low joint friction) | {a['tendon-cfc']:.4f} | {a['tendon-dsc']:.4f} |",
        f"  | both (the high preset) | {e['high']['cfc']:.4f} | {e['high']['dsc']:.4f} |",
        "",
        f"  The tendon loss does it: with `mu_c = {_HIGH['mu_c']}` only {1 - _HIGH['mu_c']:.0%} of every measured muscle force reaches the link "
        "(eq. 58 read as a loss, docs/model.md section 7: a loss `mu_c f`, whatever the tendon's motion), so the controllers, which model no friction, deliver "
        f"{1 - _HIGH['mu_c']:.0%} of the torque they ask for, and the link sags under gravity: the error grows while the link is "
        "lifted and shrinks on the way back down (panels (c), (d)). Joint friction alone costs far less, and gives errors of the paper's order. So the paper's "
        "numbers are consistent with a much weaker effect of its tendon friction than eq. 58 read as a loss of `mu_c f`; the paper "
        "does not say how its Simulink model applied it.",
        _effort_text(hv, ae, {k: m["mean_effort"] for k, m in summary["low"].items()}),
        f"- **The adaptive DSC does {'better' if e['high']['adsc'] < PAPER['high']['adsc'] else 'worse'} than the paper's** ({e['high']['adsc']:.4f} rad against 0.009). Its networks learn what "
        'the loop needs, not the friction functions themselves (docs/controllers.md, "Controllers and their default gains").',
        _tension_text(tensions),
        "",
        "## The rig",
        "",
        "![The rig](rig.png)",
        "",
        "Every run's series (`results.csv`), metrics (`metrics.json`) and errors figure (`errors.png`) is under `runs/`.",
        "",
    ]
    return "\n".join(lines)


def _readings_text(readings: dict, main: str) -> str:
    """The section comparing the two readings of eq. 58 at the high preset, against the paper (``readings``: metrics by reading and run)."""
    loss = {k: m["mean_error"] for k, m in readings["loss"].items()}
    coulomb = {k: m["mean_error"] for k, m in readings["coulomb"].items()}
    cm = readings["coulomb"]
    paper = {"high-cfc": PAPER["high"]["cfc"], "high-dsc": PAPER["high"]["dsc"], "high-adsc": PAPER["high"]["adsc"]}
    names = {
        "high-cfc": "high preset, CFC",
        "high-dsc": "high preset, DSC",
        "high-adsc": "high preset, adaptive DSC",
        "tendon-cfc": "tendon friction only, CFC",
        "tendon-dsc": "tendon friction only, DSC",
    }
    rows = ["| run | loss: link gets (1 - mu_c) f | coulomb: f (1 + mu_c tanh(l_dot / l_dot_eps)) | paper |", "| --- | --- | --- | --- |"]
    rows += [f"| {names[k]} | {loss[k]:.4f} | {coulomb[k]:.4f} | {paper[k]:.3f} |" if k in paper else f"| {names[k]} | {loss[k]:.4f} | {coulomb[k]:.4f} | - |" for k in READINGS]

    def distance(r):
        return float(np.mean([abs(math.log(r[k] / paper[k])) for k in paper]))

    d_loss, d_coulomb = distance(loss), distance(coulomb)
    closer, farther = ("coulomb", "loss") if d_coulomb < d_loss else ("loss", "coulomb")
    above = [k for k in ("tendon-cfc", "tendon-dsc") if min(loss[k], coulomb[k]) > paper["high-" + k.split("-")[1]]]
    lines = [
        "## Two readings of eq. 58 (tendon friction)",
        "",
        'The paper calls its tendon friction "Coulomb friction which depends only on the transmitted force", `f_F = mu_c f`. '
        f"Read as a constant loss, the link always receives `(1 - mu_c) f`, at rest too; read as Coulomb friction against the tendon's sliding, a "
        "shortening muscle delivers `(1 - mu_c) f`, a lengthening one `(1 + mu_c) f`, and a muscle at rest `f` (`l_dot_eps` = 5 mm/s regularises the sign). "
        f"Mean error (rad), default gains, {'the main table above uses ' + main}:",
        "",
        *rows,
        "",
        f"- **The {closer} reading fits the paper's high-friction numbers better**: the mean |log(error / paper)| over CFC, DSC and the adaptive DSC is "
        f"{min(d_loss, d_coulomb):.2f} against {max(d_loss, d_coulomb):.2f} for the {farther} reading "
        f"(CFC {coulomb['high-cfc']:.3f} against {loss['high-cfc']:.3f} rad, DSC {coulomb['high-dsc']:.3f} against {loss['high-dsc']:.3f}, "
        f"adaptive DSC {coulomb['high-adsc']:.4f} against {loss['high-adsc']:.4f}; coulomb against loss).",
        "- **Neither reaches the paper's 0.080 / 0.069 rad.** "
        + (
            f"The tendon friction alone already costs more than the paper's whole high-friction error under both readings ({', '.join(names[k] for k in above)}): "
            "with `mu_c = 0.4` the muscles that lift the link against gravity are the shortening ones, and both readings take 40 % of their force "
            "while they lift; the loss reading also at rest. So the paper's Simulink model most likely applied a weaker tendon effect than "
            "`mu_c = 0.4` on the transmitted force, under either reading, or one the controllers partly saw (a friction on the measured side)."
            if above
            else "The tendon-only runs stay below the paper's errors, so the remaining difference is in the joint part or the gains."
        ),
    ]
    if coulomb["tendon-dsc"] > coulomb["high-dsc"]:
        lines.append(
            f"- **Under the coulomb reading the tendon-only runs are worse than the whole high preset** (DSC {coulomb['tendon-dsc']:.3f} against "
            f"{coulomb['high-dsc']:.3f} rad, CFC {coulomb['tendon-cfc']:.3f} against {coulomb['high-cfc']:.3f}): with only the low joint friction the loop rings "
            f"against the tendon friction's sign switch (peak |v| {cm['tendon-dsc']['max_effort']:.1f} V for DSC, mean velocity error "
            f"{cm['tendon-dsc']['mean_velocity_error']:.3f} rad/s), and the high preset's joint friction damps it ({cm['high-dsc']['max_effort']:.1f} V, "
            f"{cm['high-dsc']['mean_velocity_error']:.3f} rad/s). The loss reading has no such switch and its tendon-only runs sit at its high-preset errors."
        )
    lines.append("")
    return "\n".join(lines)


def _effort_text(hv: dict, ae: dict, low: dict) -> str:
    """The efforts bullet: whether the high-friction efforts are within a factor 1.5, and which controller draws the most."""
    ratio = max(hv.values()) / min(hv.values())
    listed = f"CFC draws {hv['cfc']:.2f} V against DSC's {hv['dsc']:.2f} V and the adaptive DSC's {hv['adsc']:.2f} V"
    if ratio <= 1.5:
        head = f"- **Efforts.** The mean voltages at high friction are within a factor 1.5 of each other ({ratio:.2f}): {listed}."
    else:
        head = f"- **Efforts.** The mean voltages are not within a factor 1.5 of each other at high friction when the target says they should be: {listed}."
    most = max(hv, key=lambda loop: hv[loop])
    if most == "cfc":
        why = (
            "The gains are the same for every scenario by protocol and were not retuned to equalise effort; the extra voltage is CFC fighting its large "
            f"error (the tendon-only runs draw {ae['tendon-cfc']:.2f} V for CFC, {ae['tendon-dsc']:.2f} V for DSC)."
        )
    else:
        why = (
            f"The gains are the same for every scenario by protocol and were not retuned to equalise effort; the {LABELS[most]} draws the most, "
            f"and CFC and DSC draw less while their tendon-only runs already sag (tendon-only: {ae['tendon-cfc']:.2f} V for CFC, {ae['tendon-dsc']:.2f} V for DSC)."
        )
    if max(low.values()) / min(low.values()) <= 1.1:
        why += " At low friction the efforts agree closely."
    return (
        f'{head} {why} In a noise-free simulation effort does not constrain the gains (docs/studies.md, "A fair comparison under sensor noise"); the comparison '
        "under sensor noise and one voltage-noise budget is its own study."
    )


def _tension_text(tensions: dict) -> str:
    t = tensions["high-adsc"]
    others = [key for key, v in tensions.items() if key != "high-adsc" and v["slack"]]
    if not t["slack"]:
        return f"- **Tension.** No muscle went slack in the adaptive run (peak velocity error {t['peak_velocity_error']:.3f} rad/s)."
    slack = "; ".join(f"muscle {i} for {s['time']:.1f} s from t = {s['from']:.1f} s" for i, s in t["slack"].items())
    return (
        f"- **But its velocity error oscillates** (panel (e)): peaks of {t['peak_velocity_error']:.3f} rad/s at about "
        f"{t['dominant_frequency']:.1f} Hz, where a muscle runs out of tension: {slack} (force below {SLACK_FORCE:g} N). The tendon-friction "
        "estimate is added to the distributed forces after the QP (eq. 46), so it can take a muscle's demand below `f_min` and the "
        "tendon goes slack; the link then loses that muscle's pull and rings. " + (f"Slack muscles in other runs: {', '.join(others)}." if others else "No muscle goes slack in any other scenario.")
    )


def main(out: str, stop_time: float, study: bool = False, rig: str = "paper", tendon_friction: str = "loss", animate: bool = False) -> int:
    try:
        reproduce(out, stop_time, log=lambda s: print(s, file=sys.stdout, flush=True), study=study, rig=rig, tendon_friction=tendon_friction, animate=animate)
    except ValueError as error:  # a bad rig file: its error, nothing written
        print(f"error: {error}", file=sys.stderr)
        return 2
    return 0
