"""Emergency braking of the 2x10^4 t heavy-haul train from 80 km/h, through fmpy.

The reference study of MODEL.md section 10: emergency braking on the six line conditions of
section 5 (level; convex +4 -> -4 permille; concave -4 -> +4; ramps +4, -4 and -12 permille,
the grade change point at the middle of the train at t = 0), plus the slow-wave variant (brake
wave 70 m/s) on level track.

The brake-cylinder pressures are the SYNTHETIC emergency curves of ``synthetic_brake.py``
(never measured), fed to the FMU every communication step as the per-vehicle inputs
``vehicle[i].bc_pressure`` (``brake.source`` = 1); the vertical profile is the FMU's built-in
one (``profile.source`` = 2 with ``profile.grade_before`` / ``profile.grade_after``). Each run
goes until the FMU reports ``train.stopped`` or the stop time is reached.

Outputs, below ``--out`` (default ``results``):

* ``<scenario>/timeseries.csv`` - time, train speed and distance, forces of selected couplers
  (1, 53, 106, 107, 160, 211 for the default train - the couplers of every intermediate
  locomotive - and the couplers of the peak compression and peak tension);
* ``<scenario>/envelope.csv`` - max tension and max compression of every coupler (the FMU's
  running maxima ``coupler[j].max_tension`` / ``max_compression`` at the end of the run);
* ``<scenario>/scenario.json`` - the parameters of the run and the FMU's train maxima;
* ``<scenario>/*.png`` - envelope, coupler force histories, speed and distance, brake inputs;
* ``envelopes_line_conditions.png`` (the six line conditions overlaid),
  ``envelopes_wave_speed.png`` (level track at both wave speeds);
* ``summary.csv`` / ``summary.md`` - per scenario peak tension and compression (kN) with the
  coupler index, the compression at the intermediate locomotives, stopping distance and time.

Usage::

    python examples/emergency_braking.py --fmu target/fmu/HeavyHaulTrain.fmu --out results
    python examples/emergency_braking.py --scenarios level level_slow_wave --jobs 2
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

from fmpy.fmi1 import FMICallException  # noqa: E402
from hht_fmu import DEFAULT_FMU, TrainFMU, coupler_names, vehicle_names  # noqa: E402
from synthetic_brake import (  # noqa: E402
    DEFAULT_RADIO_DELAY,
    DEFAULT_WAVE_SPEED,
    Formation,
    SyntheticBrakeCurves,
    load_formation,
)

PERMILLE = 1e-3
SLOW_WAVE_SPEED = 70.0  # m/s, MODEL.md section 10 [E]
DEFAULT_COUPLERS = (1, 53, 106, 107, 160, 211)
SYNTHETIC_NOTE = "SYNTHETIC brake-cylinder curves (MODEL.md §10), not measured"


# --------------------------------------------------------------------------------------------
# Scenarios and settings
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Scenario:
    """One run: a line condition (built-in profile) and which brake-wave speed it uses."""

    name: str
    title: str
    grade_before: float  # slope, rise/run
    grade_after: float
    slow_wave: bool = False  # True: the slow-wave variant's speed, else --wave-speed

    @property
    def is_line_condition(self) -> bool:
        return not self.slow_wave


SCENARIOS = (
    Scenario("level", "Level track", 0.0, 0.0),
    Scenario("convex", "Convex curve +4‰ → −4‰", 4 * PERMILLE, -4 * PERMILLE),
    Scenario("concave", "Concave curve −4‰ → +4‰", -4 * PERMILLE, 4 * PERMILLE),
    Scenario("ramp_up_4", "Ramp +4‰", 4 * PERMILLE, 4 * PERMILLE),
    Scenario("ramp_down_4", "Ramp −4‰", -4 * PERMILLE, -4 * PERMILLE),
    Scenario("ramp_down_12", "Ramp −12‰", -12 * PERMILLE, -12 * PERMILLE),
    Scenario("level_slow_wave", "Level track, slow brake wave", 0.0, 0.0, slow_wave=True),
)
SCENARIOS_BY_NAME = {s.name: s for s in SCENARIOS}


@dataclass(frozen=True)
class Settings:
    fmu: Path
    out: Path
    step: float = 0.01  # s, communication step
    stop_time: float = 150.0  # s
    wave_speed: float = DEFAULT_WAVE_SPEED  # m/s, line conditions
    slow_wave_speed: float = SLOW_WAVE_SPEED  # m/s, slow-wave variant
    radio_delay: float = DEFAULT_RADIO_DELAY  # s
    couplers: tuple[int, ...] = DEFAULT_COUPLERS

    def wave_speed_of(self, scenario: Scenario) -> float:
        return self.slow_wave_speed if scenario.slow_wave else self.wave_speed


@dataclass
class ScenarioResult:
    """What one run recorded (SI units)."""

    scenario: Scenario
    wave_speed: float
    step: float
    time: np.ndarray  # (n_t,)
    speed: np.ndarray  # (n_t,) m/s
    distance: np.ndarray  # (n_t,) m
    forces: np.ndarray  # (n_t, n_couplers) N, tension +
    max_tension: np.ndarray  # (n_couplers,) N, the FMU's running maxima at the end
    max_compression: np.ndarray  # (n_couplers,) N, positive magnitude
    train_maxima: dict  # train.max_tension(_coupler), train.max_compression(_coupler)
    stop_time: float | None  # s, first communication point with train.stopped
    v0: float  # m/s, the FMU's initial speed
    wall_time: float  # s
    doStep_time: float  # s, spent inside fmi2DoStep
    checks: list[str] = field(default_factory=list)  # consistency findings

    @property
    def stop_distance(self) -> float | None:
        return float(self.distance[-1]) if self.stop_time is not None else None

    @property
    def label(self) -> str:
        """The run as the plots' titles name it (brake input included)."""
        return f"{self.scenario.title} — {SYNTHETIC_NOTE}, brake wave {self.wave_speed:g} m/s"


# --------------------------------------------------------------------------------------------
# Simulation
# --------------------------------------------------------------------------------------------


def scenario_parameters(scenario: Scenario) -> dict:
    """FMU parameters of a scenario: per-vehicle pressure inputs, built-in profile."""
    return {
        "brake.source": 1,
        "profile.source": 2,
        "profile.grade_before": scenario.grade_before,
        "profile.grade_after": scenario.grade_after,
    }


@dataclass
class Recording:
    """What :func:`record_until_stopped` saw after every communication step."""

    time: np.ndarray
    train: np.ndarray  # (n_t, 2): speed, distance
    forces: np.ndarray  # (n_t, n_couplers) N
    stop_time: float | None
    doStep_time: float
    extra: np.ndarray | None = None  # (n_t, n_extra): the extra block's values, if any
    failure: str | None = None  # why the FMU refused a step (keep_going only), else None


def record_until_stopped(
    inst,
    set_inputs,
    n_couplers: int,
    step: float,
    stop_time: float,
    extra=None,
    progress=None,
    keep_going: bool = False,
    until_stopped: bool = True,
) -> Recording:
    """Step an initialized instance until train.stopped or the stop time; record train speed
    and distance, every coupler force and (optionally) the values of the RealBlock ``extra``
    after each step. With ``until_stopped`` False the run goes on to the stop time through a
    standstill (``stop_time`` of the Recording is still the first one), e.g. to release the
    brakes of a stopped train.

    ``set_inputs(t)`` sets the inputs at the start of the step from t (they are held over the
    step); ``progress(t)``, if given, is called after every step with the time reached."""
    train = inst.real_block(["train.speed", "train.distance"])
    forces = inst.real_block(coupler_names(n_couplers, "force"))
    stopped = inst.boolean_block(["train.stopped"])

    n_steps = math.ceil(stop_time / step - 1e-9)
    times = np.empty(n_steps + 1)
    train_rec = np.empty((n_steps + 1, 2))
    force_rec = np.empty((n_steps + 1, n_couplers))
    extra_rec = None if extra is None else np.empty((n_steps + 1, len(extra.values)))
    times[0], train_rec[0], force_rec[0] = 0.0, train.read(), forces.read()
    if extra is not None:
        extra_rec[0] = extra.read()

    stopped_at, step_time, k, failure = None, 0.0, 0, None
    while k < n_steps and (stopped_at is None or not until_stopped):
        t = k * step  # from k * step, not a running sum, so that the grid does not drift
        set_inputs(t)
        started = time.perf_counter()
        try:
            inst.do_step(step, current=t)
        except FMICallException as err:
            if not keep_going:
                raise
            messages = [r.message for r in inst.log if r.status >= 2]
            failure = f"step from t = {t:.3f} s refused ({err})" + (
                f": {messages[-1]}" if messages else ""
            )
            break
        step_time += time.perf_counter() - started
        k += 1
        times[k], train_rec[k], force_rec[k] = k * step, train.read(), forces.read()
        if extra is not None:
            extra_rec[k] = extra.read()
        if stopped_at is None and stopped.read()[0]:
            stopped_at = float(times[k])
        if progress is not None:
            progress(float(times[k]))
    end = k + 1
    return Recording(
        times[:end],
        train_rec[:end],
        force_rec[:end],
        stopped_at,
        step_time,
        None if extra_rec is None else extra_rec[:end],
        failure,
    )


def _record_until_stopped(inst, curves: SyntheticBrakeCurves, settings: Settings) -> Recording:
    """The synthetic curves as the per-vehicle pressure inputs, recorded to standstill."""
    pressures = inst.real_block(vehicle_names(curves.formation.n_vehicles, "bc_pressure"))
    return record_until_stopped(
        inst,
        lambda t: pressures.write(curves.at(t)),
        curves.formation.n_couplers,
        settings.step,
        settings.stop_time,
    )


def final_maxima(inst, n_couplers: int) -> tuple[np.ndarray, np.ndarray, dict]:
    """The FMU's running maxima per coupler and for the train at the end of the run."""
    max_tension = inst.real_block(coupler_names(n_couplers, "max_tension")).read().copy()
    max_compression = inst.real_block(coupler_names(n_couplers, "max_compression")).read().copy()
    train_maxima = inst.get(
        [
            "train.max_tension",
            "train.max_tension_coupler",
            "train.max_compression",
            "train.max_compression_coupler",
        ]
    )
    return max_tension, max_compression, train_maxima


def recorded_fields(rec, maxima: tuple, v0: float, started: float) -> dict:
    """The fields of a ScenarioResult that every run records: the series of `rec`, the FMU's
    final maxima (`final_maxima`'s triple), the initial speed and the wall time since
    `started` (a `time.perf_counter()` reading)."""
    max_tension, max_compression, train_maxima = maxima
    return dict(
        time=rec.time,
        speed=rec.train[:, 0],
        distance=rec.train[:, 1],
        forces=rec.forces,
        max_tension=max_tension,
        max_compression=max_compression,
        train_maxima=train_maxima,
        stop_time=rec.stop_time,
        v0=v0,
        wall_time=time.perf_counter() - started,
        doStep_time=rec.doStep_time,
    )


def run_scenario(fmu: TrainFMU, scenario: Scenario, settings: Settings) -> ScenarioResult:
    """Run one scenario to standstill (or the stop time) and collect the recordings."""
    wave_speed = settings.wave_speed_of(scenario)
    curves = SyntheticBrakeCurves(
        fmu.formation, wave_speed=wave_speed, radio_delay=settings.radio_delay
    )
    started = time.perf_counter()
    with fmu.instance(f"emergency_{scenario.name}") as inst:
        inst.initialize(
            parameters=scenario_parameters(scenario),
            inputs=dict(zip(vehicle_names(fmu.n_vehicles, "bc_pressure"), curves.at(0.0))),
            stop_time=settings.stop_time,
        )
        v0 = float(inst.get_one("v0"))
        rec = _record_until_stopped(inst, curves, settings)
        maxima = final_maxima(inst, fmu.n_couplers)

    result = ScenarioResult(
        scenario=scenario,
        wave_speed=wave_speed,
        step=settings.step,
        **recorded_fields(rec, maxima, v0, started),
    )
    result.checks = consistency_checks(result)
    return result


def consistency_checks(result: ScenarioResult) -> list[str]:
    """Cross-check the FMU's maxima against each other and against the recordings.

    Findings are FMU problems to report, not corrected here."""
    findings = []
    tm = result.train_maxima
    j_t = int(np.argmax(result.max_tension)) + 1
    j_c = int(np.argmax(result.max_compression)) + 1
    if not math.isclose(tm["train.max_tension"], result.max_tension.max(), rel_tol=1e-12):
        findings.append(
            f"train.max_tension {tm['train.max_tension']:.6g} N != max over "
            f"coupler[j].max_tension {result.max_tension.max():.6g} N"
        )
    if not math.isclose(tm["train.max_compression"], result.max_compression.max(), rel_tol=1e-12):
        findings.append(
            f"train.max_compression {tm['train.max_compression']:.6g} N != max over "
            f"coupler[j].max_compression {result.max_compression.max():.6g} N"
        )
    if tm["train.max_tension_coupler"] != j_t and result.max_tension.max() > 0.0:
        findings.append(
            f"train.max_tension_coupler {tm['train.max_tension_coupler']} != argmax {j_t}"
        )
    if tm["train.max_compression_coupler"] != j_c and result.max_compression.max() > 0.0:
        findings.append(
            f"train.max_compression_coupler {tm['train.max_compression_coupler']} != argmax {j_c}"
        )
    slack = 1e-9 * max(1.0, float(np.abs(result.forces).max()))
    over_t = np.nonzero(result.forces.max(axis=0) > result.max_tension + slack)[0]
    over_c = np.nonzero(-result.forces.min(axis=0) > result.max_compression + slack)[0]
    if over_t.size:
        findings.append(f"recorded tension above coupler[j].max_tension at j={list(over_t + 1)}")
    if over_c.size:
        findings.append(
            f"recorded compression above coupler[j].max_compression at j={list(over_c + 1)}"
        )
    if not np.all(np.isfinite(result.forces)):
        findings.append("non-finite coupler forces recorded")
    return findings


# --------------------------------------------------------------------------------------------
# Tables
# --------------------------------------------------------------------------------------------


def selected_couplers(result: ScenarioResult, formation: Formation, requested) -> list[int]:
    """The requested couplers that exist, the couplers of every intermediate locomotive and
    the couplers of the peak compression and the peak tension (1-based, sorted)."""
    n_c = formation.n_couplers
    chosen = {j for j in requested if 1 <= j <= n_c}
    chosen |= set(formation.intermediate_locomotive_couplers())
    chosen.add(int(result.train_maxima["train.max_compression_coupler"]))
    chosen.add(int(result.train_maxima["train.max_tension_coupler"]))
    return sorted(j for j in chosen if 1 <= j <= n_c)


def write_timeseries_csv(path: Path, result: ScenarioResult, couplers: list[int]) -> None:
    with path.open("w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(
            ["time_s", "speed_kmh", "distance_m"] + [f"coupler_{j}_force_kN" for j in couplers]
        )
        cols = [j - 1 for j in couplers]
        for t, v, s, row in zip(result.time, result.speed, result.distance, result.forces):
            writer.writerow(
                [f"{t:.3f}", f"{v * 3.6:.6f}", f"{s:.6f}"] + [f"{row[c] / 1e3:.6f}" for c in cols]
            )


def write_envelope_csv(path: Path, result: ScenarioResult) -> None:
    with path.open("w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(["coupler", "max_tension_kN", "max_compression_kN"])
        for j, (tension, compression) in enumerate(
            zip(result.max_tension, result.max_compression), start=1
        ):
            writer.writerow([j, f"{tension / 1e3:.6f}", f"{compression / 1e3:.6f}"])


def summary_row(result: ScenarioResult, formation: Formation) -> dict:
    """One line of the summary table (display units)."""
    tm = result.train_maxima
    loco_couplers = formation.intermediate_locomotive_couplers()
    loco_compression = (
        max(result.max_compression[j - 1] for j in loco_couplers) if loco_couplers else math.nan
    )
    return {
        "scenario": result.scenario.name,
        "line condition": result.scenario.title,
        "v0 [km/h]": result.v0 * 3.6,
        "wave speed [m/s]": result.wave_speed,
        "peak tension [kN]": tm["train.max_tension"] / 1e3,
        "tension coupler": int(tm["train.max_tension_coupler"]),
        "peak compression [kN]": tm["train.max_compression"] / 1e3,
        "compression coupler": int(tm["train.max_compression_coupler"]),
        "mid-loco compression [kN]": loco_compression / 1e3,
        "stopping distance [m]": result.stop_distance,
        "stopping time [s]": result.stop_time,
    }


def _format_cell(value) -> str:
    if value is None:
        return "not stopped"
    if isinstance(value, float):
        return "nan" if math.isnan(value) else f"{value:.1f}"
    return str(value)


def write_summary(rows: list[dict], out: Path, settings: Settings) -> str:
    """summary.csv and summary.md; returns the table as text for printing."""
    headers = list(rows[0])
    with (out / "summary.csv").open("w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=headers)
        writer.writeheader()
        for row in rows:
            writer.writerow({k: ("" if v is None else v) for k, v in row.items()})

    cells = [[_format_cell(row[h]) for h in headers] for row in rows]
    widths = [max(len(h), *(len(c[i]) for c in cells)) for i, h in enumerate(headers)]

    def line(items) -> str:
        return "| " + " | ".join(x.ljust(w) for x, w in zip(items, widths)) + " |"

    table = "\n".join(
        [line(headers), "|" + "|".join("-" * (w + 2) for w in widths) + "|"]
        + [line(c) for c in cells]
    )
    note = (
        f"Emergency braking from v0 (the FMU's start value); {SYNTHETIC_NOTE}; brake wave "
        f"{settings.wave_speed:g} m/s on the line conditions, {settings.slow_wave_speed:g} m/s "
        f"in the slow-wave variant; radio delay {settings.radio_delay:g} s; communication step "
        f"{settings.step * 1e3:g} ms. Compression as positive magnitude; couplers numbered from "
        f"the head (coupler j joins vehicles j and j+1); mid-loco compression = the larger max "
        f"compression of the couplers on either side of the intermediate locomotive(s); stopping "
        f"time = first communication point at which the FMU reports train.stopped."
    )
    (out / "summary.md").write_text(f"# Emergency braking summary\n\n{note}\n\n{table}\n")
    return table


# --------------------------------------------------------------------------------------------
# Plots
# --------------------------------------------------------------------------------------------


def _pyplot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _mark_locomotives(ax, formation: Formation, label: bool = True) -> None:
    """Shade the couplers on both sides of each intermediate locomotive."""
    couplers = formation.intermediate_locomotive_couplers()
    for j in couplers[::2]:
        ax.axvspan(j, j + 1, color="0.85", zorder=0)
    if couplers and label:
        ax.text(
            couplers[0] + 1.5,
            0.02,
            "intermediate loco",
            transform=ax.get_xaxis_transform(),
            ha="left",
            va="bottom",
            fontsize=8,
            color="0.4",
        )


def plot_envelope(path: Path, result: ScenarioResult, formation: Formation) -> None:
    plt = _pyplot()
    j = np.arange(1, formation.n_couplers + 1)
    fig, ax = plt.subplots(figsize=(10, 5))
    ax.plot(j, result.max_tension / 1e3, color="tab:red", label="max tension")
    ax.plot(j, -result.max_compression / 1e3, color="tab:blue", label="max compression (−)")
    ax.axhline(0.0, color="k", lw=0.6)
    _mark_locomotives(ax, formation)
    ax.set_xlabel("coupler index (from the head)")
    ax.set_ylabel("coupler force [kN] (tension +)")
    ax.set_title(f"Coupler force envelope\n{result.label}", fontsize=10)
    ax.set_xlim(1, formation.n_couplers)
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def plot_coupler_forces(path: Path, result: ScenarioResult, couplers: list[int]) -> None:
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(10, 5.5))
    for j in couplers:
        ax.plot(result.time, result.forces[:, j - 1] / 1e3, lw=1.0, label=f"coupler {j}")
    ax.axhline(0.0, color="k", lw=0.6)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("coupler force [kN] (tension +)")
    ax.set_title(f"Coupler force histories\n{result.label}", fontsize=10)
    ax.grid(True, alpha=0.3)
    ax.legend(ncol=4, fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def plot_speed_distance(path: Path, result: ScenarioResult) -> None:
    plt = _pyplot()
    fig, (ax_v, ax_s) = plt.subplots(2, 1, figsize=(9, 6.5), sharex=True)
    ax_v.plot(result.time, result.speed * 3.6, color="tab:green")
    ax_v.set_ylabel("train speed [km/h]")
    ax_s.plot(result.time, result.distance, color="tab:purple")
    ax_s.set_ylabel("distance run [m]")
    ax_s.set_xlabel("time [s]")
    if result.stop_time is not None:
        for ax in (ax_v, ax_s):
            ax.axvline(result.stop_time, color="k", ls="--", lw=0.8)
        ax_s.annotate(
            f"stopped: {result.stop_time:.2f} s, {result.stop_distance:.1f} m",
            (result.stop_time, result.stop_distance),
            xytext=(-10, -25),
            textcoords="offset points",
            ha="right",
        )
    for ax in (ax_v, ax_s):
        ax.grid(True, alpha=0.3)
    fig.suptitle(f"Speed and distance\n{result.label}", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def plot_brake_inputs(path: Path, result: ScenarioResult, formation: Formation, settings) -> None:
    plt = _pyplot()
    curves = SyntheticBrakeCurves(
        formation, wave_speed=result.wave_speed, radio_delay=settings.radio_delay
    )
    n = formation.n_vehicles
    vehicles = sorted({1, n // 4, n // 2, *[i + 1 for i in formation.locomotive_indices], n})
    times = curves.time_grid(0.02, curves.end_time + 2.0)
    fig, ax = plt.subplots(figsize=(9, 5))
    for i in vehicles:
        ax.plot(times, curves.at(times)[:, i - 1] / 1e3, label=f"vehicle {i}")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("brake cylinder pressure [kPa]")
    ax.set_title(f"FMU inputs vehicle[i].bc_pressure\n{result.label}", fontsize=10)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def plot_envelope_overlay(
    path: Path,
    envelopes: list[dict],
    formation: Formation,
    title: str,
    note: str = SYNTHETIC_NOTE,
):
    """Max tension (top) and max compression (bottom) of several runs over coupler index.

    An envelope's legend entry is its ``label`` if it has one, else title and wave speed."""
    plt = _pyplot()
    j = np.arange(1, formation.n_couplers + 1)
    fig, (ax_t, ax_c) = plt.subplots(2, 1, figsize=(10, 8), sharex=True)
    for env in envelopes:
        label = env.get("label") or f"{env['title']} ({env['wave_speed']:g} m/s)"
        ax_t.plot(j, env["max_tension"] / 1e3, lw=1.2, label=label)
        ax_c.plot(j, env["max_compression"] / 1e3, lw=1.2, label=label)
    ax_t.set_ylabel("max tension [kN]")
    ax_c.set_ylabel("max compression [kN] (magnitude)")
    ax_c.set_xlabel("coupler index (from the head)")
    for ax, label in ((ax_t, False), (ax_c, True)):
        _mark_locomotives(ax, formation, label)
        ax.set_xlim(1, formation.n_couplers)
        ax.grid(True, alpha=0.3)
    ax_t.legend(fontsize=8, ncol=2)
    fig.suptitle(f"{title}\n{note}", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


# --------------------------------------------------------------------------------------------
# Driver
# --------------------------------------------------------------------------------------------


def write_scenario_outputs(result: ScenarioResult, formation: Formation, settings: Settings):
    out = settings.out / result.scenario.name
    out.mkdir(parents=True, exist_ok=True)
    couplers = selected_couplers(result, formation, settings.couplers)
    write_timeseries_csv(out / "timeseries.csv", result, couplers)
    write_envelope_csv(out / "envelope.csv", result)
    metadata = {
        "scenario": result.scenario.name,
        "title": result.scenario.title,
        "note": SYNTHETIC_NOTE,
        "fmu": str(settings.fmu),
        "parameters": scenario_parameters(result.scenario),
        "v0_m_s": result.v0,
        "brake_wave_speed_m_s": result.wave_speed,
        "radio_delay_s": settings.radio_delay,
        "communication_step_s": result.step,
        "stop_time_limit_s": settings.stop_time,
        "stopped": result.stop_time is not None,
        "stopping_time_s": result.stop_time,
        "stopping_distance_m": result.stop_distance,
        "train_maxima": result.train_maxima,
        "recorded_couplers": couplers,
        "wall_time_s": result.wall_time,
        "doStep_time_s": result.doStep_time,
        "consistency_findings": result.checks,
    }
    (out / "scenario.json").write_text(json.dumps(metadata, indent=2) + "\n")
    plot_envelope(out / "envelope.png", result, formation)
    plot_coupler_forces(out / "coupler_forces.png", result, couplers)
    plot_speed_distance(out / "speed_distance.png", result)
    plot_brake_inputs(out / "brake_inputs.png", result, formation, settings)


def run_and_write(scenario_name: str, settings: Settings) -> tuple[dict, dict, list[str]]:
    """Run one scenario and write its outputs (one process may run this per scenario).

    Returns the summary row, the envelope (for the overlay plots) and the findings."""
    scenario = SCENARIOS_BY_NAME[scenario_name]
    with TrainFMU(settings.fmu) as fmu:
        result = run_scenario(fmu, scenario, settings)
        write_scenario_outputs(result, fmu.formation, settings)
        row = summary_row(result, fmu.formation)
    stop = (
        f"stopped at {result.stop_time:.2f} s after {result.stop_distance:.1f} m"
        if result.stop_time is not None
        else f"NOT stopped by {result.time[-1]:.1f} s"
    )
    sim_rate = result.time[-1] / result.wall_time
    print(
        f"  {scenario.name:16s} wave {result.wave_speed:5g} m/s: {stop}; "
        f"wall {result.wall_time:.1f} s ({sim_rate:.1f} simulated s per s)",
        flush=True,
    )
    envelope = {
        "name": scenario.name,
        "title": scenario.title,
        "wave_speed": result.wave_speed,
        "line_condition": scenario.is_line_condition,
        "max_tension": result.max_tension,
        "max_compression": result.max_compression,
    }
    return row, envelope, [f"{scenario.name}: {c}" for c in result.checks]


def _parse_args(argv: list[str] | None) -> tuple[Settings, list[str], int]:
    parser = argparse.ArgumentParser(
        description="Emergency braking of the heavy-haul train on the line conditions of "
        f"MODEL.md §5 through fmpy, with {SYNTHETIC_NOTE}."
    )
    parser.add_argument("--fmu", type=Path, default=DEFAULT_FMU, help="default: %(default)s")
    parser.add_argument("--out", type=Path, default=Path("results"), help="default: %(default)s")
    parser.add_argument(
        "--scenarios",
        nargs="+",
        choices=list(SCENARIOS_BY_NAME),
        default=list(SCENARIOS_BY_NAME),
        metavar="NAME",
        help=f"subset of {', '.join(SCENARIOS_BY_NAME)} (default: all)",
    )
    parser.add_argument(
        "--wave-speed",
        type=float,
        default=DEFAULT_WAVE_SPEED,
        help="brake-wave speed of the line conditions [m/s] (default: %(default)s)",
    )
    parser.add_argument(
        "--slow-wave-speed",
        type=float,
        default=SLOW_WAVE_SPEED,
        help="brake-wave speed of the slow-wave variant [m/s] (default: %(default)s)",
    )
    parser.add_argument("--radio-delay", type=float, default=DEFAULT_RADIO_DELAY, help="[s]")
    parser.add_argument(
        "--step", type=float, default=0.01, help="communication step [s] (default: %(default)s)"
    )
    parser.add_argument("--stop-time", type=float, default=150.0, help="[s] (default: %(default)s)")
    parser.add_argument(
        "--couplers",
        type=lambda s: tuple(int(x) for x in s.split(",")),
        default=DEFAULT_COUPLERS,
        help="comma-separated couplers to record (default: %(default)s; the intermediate "
        "locomotives' couplers and the peak couplers are always added)",
    )
    parser.add_argument(
        "--jobs", type=int, default=1, help="scenarios run in parallel (default: %(default)s)"
    )
    args = parser.parse_args(argv)
    if args.step <= 0 or args.stop_time <= 0 or args.wave_speed <= 0:
        parser.error("--step, --stop-time and --wave-speed must be positive")
    settings = Settings(
        fmu=args.fmu,
        out=args.out,
        step=args.step,
        stop_time=args.stop_time,
        wave_speed=args.wave_speed,
        slow_wave_speed=args.slow_wave_speed,
        radio_delay=args.radio_delay,
        couplers=args.couplers,
    )
    ordered = [name for name in SCENARIOS_BY_NAME if name in set(args.scenarios)]
    return settings, ordered, max(1, args.jobs)


def main(argv: list[str] | None = None) -> int:
    settings, names, jobs = _parse_args(argv)
    settings.out.mkdir(parents=True, exist_ok=True)
    print(f"Emergency braking through fmpy: {settings.fmu} -> {settings.out}")
    print(
        f"  {SYNTHETIC_NOTE}; step {settings.step * 1e3:g} ms, stop time {settings.stop_time:g} s"
    )
    if jobs > 1:
        with ProcessPoolExecutor(max_workers=jobs) as pool:
            outcomes = list(pool.map(run_and_write, names, [settings] * len(names)))
    else:
        outcomes = [run_and_write(name, settings) for name in names]
    rows = [o[0] for o in outcomes]
    envelopes = [o[1] for o in outcomes]
    findings = [f for o in outcomes for f in o[2]]

    formation = load_formation(settings.fmu)  # for the plots' coupler axis
    line_conditions = [e for e in envelopes if e["line_condition"]]
    if len(line_conditions) > 1:
        plot_envelope_overlay(
            settings.out / "envelopes_line_conditions.png",
            line_conditions,
            formation,
            "Coupler force envelopes, emergency braking from 80 km/h, line conditions",
        )
    level = [e for e in envelopes if e["name"] in ("level", "level_slow_wave")]
    if len(level) == 2:
        plot_envelope_overlay(
            settings.out / "envelopes_wave_speed.png",
            level,
            formation,
            "Coupler force envelopes on level track: brake-wave speed sensitivity",
        )

    table = write_summary(rows, settings.out, settings)
    print(f"\nSummary ({SYNTHETIC_NOTE}):\n{table}")
    print(f"\nwrote {settings.out / 'summary.csv'} and {settings.out / 'summary.md'}")
    if findings:
        print("\nFMU consistency findings:")
        for finding in findings:
            print(f"  {finding}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
