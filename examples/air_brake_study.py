"""The built-in air brake of the train FMU (brake.source = 3) in the studies a brake engineer
runs: issue 19, item 5.

Every run drives ``HeavyHaulTrain.fmu`` through fmpy with ``brake.source = 3``: the FMU's own
brake pipe, 120 valves, locomotive brake valves, radio distributed power and EOT device
(BRAKE.md; its [E] parameters in the FMU's ``resources/brake/air_brake.toml``). Nothing here
computes a pressure; the script sets handles and parameters and reads what the FMU reports.

Cases (80 km/h, the FMU's start value ``v0``):

* ``emergency_<line>`` - emergency braking on the six line conditions of MODEL.md §5 (the
  profiles of ``emergency_braking.py``), the radio at its default delay (``air.radio_delay``'s
  start value, 1 s);
* ``radio_<d>s`` - emergency on level track with the radio delay swept over 0, 0.5, 2 and 3 s
  (1 s is ``emergency_level``); ``radio_lost`` - the remote never hears the lead and brakes
  only on the emergency it senses in the pipe; ``eot_vent`` - the radio at 1 s and the EOT
  commanded to vent at t = 0 (it opens after ``air.eot_delay``); ``radio_lost_eot`` - both;
* ``service_<r>kPa`` - on the -12 permille down-ramp, the lead's handle at service with a
  reduction of 50, 100, 170 kPa from t = 0 (the remote following by radio), released (handle 1)
  at ``--release-at`` (60 s) and run on to ``--service-time`` (150 s) through any standstill.
  Why these times: by about 40 s every valve of the 2.6 km train has lapped (the study reports
  the time each case's BC settled and says so if it had not by the release), so the forces
  under a steady service and the run-out on release are seen separately; the release takes
  about 50-60 s until every BC is below the arrival threshold, which 150 s covers.

Outputs below ``--out`` (default ``results/air_brake``): ``summary.csv`` / ``summary.md``
(peaks with their couplers, stopping distance and time, wave speed, arrival at the rear,
service BC levels and release times), ``arrival_times.csv``, per case ``timeseries.csv`` and
``envelope.csv``, ``study.json`` and the plots:

1. ``heatmap_emergency_level.png`` - BP and BC over vehicle index and time (and
   ``heatmap_service_100kPa.png`` for the service application and its release);
2. ``arrival_times.png`` - application arrival against position with the least-squares line
   through the lead-driven part and the wave speed read off;
3. ``envelopes_radio.png`` - coupler-force envelopes per radio delay, lost radio, EOT vent;
4. ``envelopes_line_conditions.png`` - the six line conditions with the air brake;
5. ``service_release.png`` (+ ``envelopes_service.png``) - service and release on -12 permille;
6. ``synthetic_vs_air.png`` - the synthetic curves of MODEL.md §10 beside the air brake's BC at
   the same vehicles, and the level-track envelopes they give (the synthetic run at 10 ms
   steps, as ``emergency_braking.py`` runs it).

Usage::

    python examples/air_brake_study.py --fmu target/fmu/HeavyHaulTrain.fmu --out results/air_brake
    python examples/air_brake_study.py --quick      # level emergency, lost radio, EOT, service
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import sys
import time
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

from emergency_braking import (  # noqa: E402
    DEFAULT_COUPLERS,
    SCENARIOS,
    SCENARIOS_BY_NAME,
    SYNTHETIC_NOTE,
    Scenario,
    _format_cell,
    _mark_locomotives,
    _pyplot,
    consistency_checks,
    final_maxima,
    plot_envelope_overlay,
    record_until_stopped,
    run_scenario,
    scenario_parameters,
    write_envelope_csv,
)
from emergency_braking import Settings as SyntheticSettings  # noqa: E402
from hht_fmu import DEFAULT_FMU, TrainFMU, coupler_names, vehicle_names  # noqa: E402
from synthetic_brake import Formation, SyntheticBrakeCurves  # noqa: E402

AIR_SOURCE = 3
RELEASE, RUNNING, SERVICE, EMERGENCY, FOLLOW = 1, 2, 3, 4, 0
RADIO_DELAYS = (0.0, 0.5, 1.0, 2.0, 3.0)  # s, the sweep of issue 19
SERVICE_REDUCTIONS = (50e3, 100e3, 170e3)  # Pa
SERVICE_LINE = "ramp_down_12"
LEAD_FIT_FRACTION = 0.8  # of the stretch from the lead to where its front meets the remote's
AIR_NOTE = "built-in air brake (brake.source = 3, BRAKE.md; [E] parameters in air_brake.toml)"
QUICK_CASES = (
    "emergency_level",
    "radio_lost",
    "eot_vent",
    "service_50kPa",
    "service_100kPa",
    "service_170kPa",
)


class StudyError(ValueError):
    """A bad argument or an FMU that does not offer what the study needs."""


# --------------------------------------------------------------------------------------------
# Cases
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Case:
    """One run of the train with its air brake."""

    name: str
    group: str  # "line", "radio" or "service"
    title: str
    line: Scenario  # the line condition (built-in profile)
    radio_delay: float | None = None  # s; None: the FMU's start value
    radio_lost: bool = False
    eot_vent: bool = False
    service_reduction: float | None = None  # Pa; None: emergency (the lead's start value)
    release_at: float | None = None  # s, the lead's handle to release
    duration: float | None = None  # s; None: until the train stops (or the stop-time limit)

    @property
    def brake(self) -> str:
        if self.service_reduction is None:
            return "emergency"
        return f"service {self.service_reduction / 1e3:g} kPa"

    def parameters(self) -> dict:
        params = {**scenario_parameters(self.line), "brake.source": AIR_SOURCE}
        if self.radio_delay is not None:
            params["air.radio_delay"] = self.radio_delay
        if self.radio_lost:
            params["air.radio_lost"] = True
        return params

    def initial_inputs(self) -> dict:
        inputs: dict = {}
        if self.service_reduction is not None:
            inputs["loco[1].brake_handle"] = SERVICE
            inputs["loco[1].service_reduction"] = self.service_reduction
        if self.eot_vent:
            inputs["brake.eot_vent"] = True
        return inputs

    def events(self) -> list[tuple[float, dict]]:
        if self.release_at is None:
            return []
        return [(self.release_at, {"loco[1].brake_handle": RELEASE})]


def _delay_name(delay: float) -> str:
    return f"radio_{delay:g}s"


def build_cases(radio_default: float, release_at: float, service_time: float) -> list[Case]:
    """All cases of the study (the level emergency at the default delay is the sweep's 1 s)."""
    lines = [s for s in SCENARIOS if s.is_line_condition]
    level = SCENARIOS_BY_NAME["level"]
    cases = [Case(f"emergency_{s.name}", "line", s.title, s) for s in lines]
    for delay in RADIO_DELAYS:
        if not math.isclose(delay, radio_default):
            cases.append(
                Case(_delay_name(delay), "radio", f"radio delay {delay:g} s", level, delay)
            )
    cases += [
        Case("radio_lost", "radio", "radio lost", level, radio_lost=True),
        Case("eot_vent", "radio", f"EOT vent, radio {radio_default:g} s", level, eot_vent=True),
        Case(
            "radio_lost_eot", "radio", "radio lost, EOT vent", level, radio_lost=True, eot_vent=True
        ),
    ]
    ramp = SCENARIOS_BY_NAME[SERVICE_LINE]
    for r in SERVICE_REDUCTIONS:
        cases.append(
            Case(
                f"service_{r / 1e3:g}kPa",
                "service",
                f"service {r / 1e3:g} kPa, release at {release_at:g} s ({ramp.title})",
                ramp,
                service_reduction=r,
                release_at=release_at,
                duration=service_time,
            )
        )
    return cases


def radio_sweep(radio_default: float) -> list[str]:
    """The names of the radio-delay sweep in delay order, the default's run included."""
    return [
        "emergency_level" if math.isclose(d, radio_default) else _delay_name(d)
        for d in RADIO_DELAYS
    ]


# --------------------------------------------------------------------------------------------
# The FMU's interface, checked against its modelDescription
# --------------------------------------------------------------------------------------------


def _number(text):
    return None if text is None else float(text)


def _range_text(lo, hi, scale: float = 1.0) -> str:
    return "-".join("unbounded" if v is None else f"{v / scale:g}" for v in (lo, hi))


def check_interface(fmu: TrainFMU, cases: list[Case]) -> dict:
    """Confirm from the modelDescription the names, types, causalities, ranges and start values
    the study relies on; raise StudyError naming what is missing. Returns the start values."""
    n, n_c = fmu.n_vehicles, fmu.n_couplers
    expected = {
        "brake.source": ("Integer", "parameter"),
        "air.radio_delay": ("Real", "parameter"),
        "air.radio_lost": ("Boolean", "parameter"),
        "air.eot_delay": ("Real", "parameter"),
        "loco[1].brake_handle": ("Integer", "input"),
        "loco[1].service_reduction": ("Real", "input"),
        "brake.eot_vent": ("Boolean", "input"),
        f"vehicle[{n}].air.bp": ("Real", "output"),
        f"vehicle[{n}].air.ar": ("Real", "output"),
        f"vehicle[{n}].air.bc": ("Real", "output"),
        f"vehicle[{n}].air.application_time": ("Real", "output"),
        f"coupler[{n_c}].max_tension": ("Real", "output"),
        f"coupler[{n_c}].max_compression": ("Real", "output"),
        "train.stopped": ("Boolean", "output"),
        "train.max_compression_coupler": ("Integer", "output"),
    }
    remotes = [k + 1 for k in range(1, len(fmu.formation.locomotive_indices))]
    for k in remotes:
        expected[f"loco[{k}].brake_handle"] = ("Integer", "input")
    problems = []
    for name, (type_name, causality) in expected.items():
        var = fmu.variables.get(name)
        if var is None:
            problems.append(f"no variable {name}")
        elif var.type != type_name or var.causality != causality:
            problems.append(
                f"{name} is {var.type} {var.causality}, the study needs {type_name} {causality}"
            )
    if problems:
        raise StudyError(f"{fmu.path}: " + "; ".join(problems))

    def var_range(name):
        var = fmu.variable(name)
        return _number(var.min), _number(var.max)

    lo, hi = var_range("brake.source")
    if hi is not None and hi < AIR_SOURCE:
        raise StudyError(f"{fmu.path}: brake.source goes to {hi:g}, no built-in air brake (3)")
    lo, hi = var_range("loco[1].service_reduction")
    for case in cases:
        r = case.service_reduction
        if r is not None and ((lo is not None and r < lo) or (hi is not None and r > hi)):
            raise StudyError(
                f"case {case.name}: service reduction {r / 1e3:g} kPa outside the brake valve's "
                f"loco[1].service_reduction range {_range_text(lo, hi, 1e3)} kPa"
            )
    lo, hi = var_range("air.radio_delay")
    for case in cases:
        d = case.radio_delay
        if d is not None and ((lo is not None and d < lo) or (hi is not None and d > hi)):
            raise StudyError(
                f"case {case.name}: radio delay {d:g} s outside {_range_text(lo, hi)} s"
            )
    starts = {
        "air.radio_delay": float(fmu.start_value("air.radio_delay")),
        "air.eot_delay": float(fmu.start_value("air.eot_delay")),
        "loco[1].brake_handle": int(fmu.start_value("loco[1].brake_handle")),
        "v0": float(fmu.start_value("v0")),
    }
    for k in remotes:
        starts[f"loco[{k}].brake_handle"] = int(fmu.start_value(f"loco[{k}].brake_handle"))
    # The emergency cases rely on the start values: the lead at emergency, the remotes following.
    if starts["loco[1].brake_handle"] != EMERGENCY:
        raise StudyError(f"loco[1].brake_handle starts at {starts['loco[1].brake_handle']}, not 4")
    for k in remotes:
        if starts[f"loco[{k}].brake_handle"] != FOLLOW:
            raise StudyError(f"loco[{k}].brake_handle does not start at 0 (follow the lead)")
    return starts


def arrival_threshold(fmu: TrainFMU) -> float:
    """The BC pressure [Pa] the FMU counts as an application's arrival (and release), from the
    air brake's parameter file inside the FMU."""
    path = fmu.unzipdir / "resources" / "brake" / "air_brake.toml"
    try:
        return float(tomllib.loads(path.read_text())["output"]["arrival_threshold"])
    except (OSError, KeyError, tomllib.TOMLDecodeError) as err:
        raise StudyError(f"cannot read output.arrival_threshold from {path}: {err}") from err


# --------------------------------------------------------------------------------------------
# Runs
# --------------------------------------------------------------------------------------------


@dataclass
class CaseResult:
    case: Case
    time: np.ndarray  # (n_t,)
    speed: np.ndarray  # m/s
    distance: np.ndarray  # m
    forces: np.ndarray  # (n_t, n_couplers) N, tension +
    bp: np.ndarray  # (n_t, n_vehicles) Pa gauge
    ar: np.ndarray
    bc: np.ndarray
    arrival: np.ndarray  # (n_vehicles,) s, -1: never applied
    max_tension: np.ndarray  # (n_couplers,) N
    max_compression: np.ndarray
    train_maxima: dict
    stop_time: float | None
    v0: float
    release_applied: float | None  # s, the communication point the release was set at
    wall_time: float
    checks: list[str] = field(default_factory=list)

    @property
    def stop_distance(self) -> float | None:
        if self.stop_time is None:
            return None
        return float(self.distance[np.searchsorted(self.time, self.stop_time - 1e-9)])


def run_case(fmu: TrainFMU, case: Case, step: float, stop_limit: float) -> CaseResult:
    n, n_c = fmu.n_vehicles, fmu.n_couplers
    duration = case.duration if case.duration is not None else stop_limit
    started = time.perf_counter()
    with fmu.instance(f"air_{case.name}") as inst:
        inst.initialize(
            parameters=case.parameters(), inputs=case.initial_inputs(), stop_time=duration
        )
        v0 = float(inst.get_one("v0"))
        air = inst.real_block(
            vehicle_names(n, "air.bp") + vehicle_names(n, "air.ar") + vehicle_names(n, "air.bc")
        )
        pending = sorted(case.events(), key=lambda e: e[0])
        applied: list[float] = []

        def set_inputs(t: float) -> None:
            while pending and pending[0][0] <= t + 1e-9:
                inst.set(pending.pop(0)[1])
                applied.append(t)

        rec = record_until_stopped(
            inst, set_inputs, n_c, step, duration, extra=air, until_stopped=case.duration is None
        )
        maxima = final_maxima(inst, n_c)
        arrival = inst.real_block(vehicle_names(n, "air.application_time")).read().copy()
    if pending:
        raise StudyError(
            f"case {case.name}: the event at {pending[0][0]:g} s lies beyond the run "
            f"({rec.time[-1]:g} s)"
        )
    max_tension, max_compression, train_maxima = maxima
    result = CaseResult(
        case=case,
        time=rec.time,
        speed=rec.train[:, 0],
        distance=rec.train[:, 1],
        forces=rec.forces,
        bp=rec.extra[:, :n],
        ar=rec.extra[:, n : 2 * n],
        bc=rec.extra[:, 2 * n :],
        arrival=arrival,
        max_tension=max_tension,
        max_compression=max_compression,
        train_maxima=train_maxima,
        stop_time=rec.stop_time,
        v0=v0,
        release_applied=applied[0] if applied else None,
        wall_time=time.perf_counter() - started,
    )
    result.checks = consistency_checks(result)
    return result


# --------------------------------------------------------------------------------------------
# What is read off the runs
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class WaveFit:
    vehicles: np.ndarray  # 1-based vehicles the line is fitted through
    slope: float  # s/m
    intercept: float  # s
    rms: float  # s, residual

    @property
    def speed(self) -> float:
        return 1.0 / self.slope


def lead_wave_fit(formation: Formation, arrival: np.ndarray) -> WaveFit | None:
    """Least squares of arrival time on position over the lead-driven part of the train: from
    vehicle 2 over the first LEAD_FIT_FRACTION of the stretch up to where the lead's front meets
    the next locomotive's (the latest arrival before the next locomotive); None if the stretch
    has fewer than 5 applied vehicles."""
    n = formation.n_vehicles
    locos = formation.locomotive_indices
    end = locos[1] if len(locos) > 1 else n  # 0-based, exclusive
    stretch = np.arange(1, end)  # 0-based vehicles 2 .. the one before the next locomotive
    if stretch.size == 0 or np.any(arrival[stretch] < 0.0):
        return None
    meet = int(np.argmax(arrival[stretch]))
    chosen = stretch[: max(1, int(round(LEAD_FIT_FRACTION * (meet + 1))))]
    if chosen.size < 5:
        return None
    x, t = formation.centres[chosen], arrival[chosen]
    slope, intercept = np.polyfit(x, t, 1)
    if slope <= 0.0:
        return None
    rms = float(np.sqrt(np.mean((t - (slope * x + intercept)) ** 2)))
    return WaveFit(chosen + 1, float(slope), float(intercept), rms)


def watched_vehicles(formation: Formation) -> list[int]:
    """1-based: the lead's first wagon, a quarter, either side of every intermediate
    locomotive, three quarters, the rear."""
    n = formation.n_vehicles
    chosen = {2, n // 4, 3 * n // 4, n}
    for i in formation.locomotive_indices[1:]:
        chosen |= {i, i + 2}  # 1-based neighbours of the 0-based locomotive i
    return sorted(v for v in chosen if 1 <= v <= n)


@dataclass(frozen=True)
class ServiceFigures:
    bc_at_release_mean: float  # Pa, wagons
    bc_at_release_min: float
    bc_at_release_max: float
    settled_at: float | None  # s, last time any wagon's BC moved by > 1 kPa per s before release
    released_after: float | None  # s after the release until every BC < threshold
    released_front_after: float | None  # vehicle 2
    released_rear_after: float | None  # vehicle n


def service_figures(result: CaseResult, formation: Formation, threshold: float):
    if result.case.release_at is None or result.release_applied is None:
        return None
    t = result.time
    k_rel = int(np.searchsorted(t, result.release_applied - 1e-9))
    wagons = [i for i, v in enumerate(formation.vehicles) if not v.is_locomotive]
    bc_rel = result.bc[k_rel, wagons]
    rate = np.abs(np.diff(result.bc[: k_rel + 1, wagons], axis=0)) / np.diff(t[: k_rel + 1])[
        :, None
    ]
    moving = np.nonzero(rate.max(axis=1) > 1e3)[0]
    settled = float(t[moving[-1] + 1]) if moving.size else 0.0
    if settled >= t[k_rel] - 1e-9:
        settled = None  # still moving at the release

    def released(columns) -> float | None:
        below = np.all(result.bc[k_rel:, columns] < threshold, axis=1)
        # the first time from which every chosen BC stays below the threshold to the end
        if not below[-1]:
            return None
        last_above = np.nonzero(~below)[0]
        k = 0 if last_above.size == 0 else last_above[-1] + 1
        return float(t[k_rel + k] - t[k_rel])

    n = formation.n_vehicles
    return ServiceFigures(
        float(bc_rel.mean()),
        float(bc_rel.min()),
        float(bc_rel.max()),
        settled,
        released(list(range(n))),
        released([1]),
        released([n - 1]),
    )


def summary_row(result: CaseResult, formation: Formation, threshold: float) -> dict:
    case, tm = result.case, result.train_maxima
    fit = lead_wave_fit(formation, result.arrival)
    applied = result.arrival >= 0.0
    last = int(np.argmax(np.where(applied, result.arrival, -np.inf))) if applied.any() else None
    svc = service_figures(result, formation, threshold)
    n = formation.n_vehicles
    return {
        "case": case.name,
        "title": case.title,
        "line condition": case.line.title,
        "brake": case.brake,
        "radio delay [s]": "lost" if case.radio_lost else case.radio_delay,
        "EOT vent": case.eot_vent,
        "peak tension [kN]": tm["train.max_tension"] / 1e3,
        "tension coupler": int(tm["train.max_tension_coupler"]),
        "peak compression [kN]": tm["train.max_compression"] / 1e3,
        "compression coupler": int(tm["train.max_compression_coupler"]),
        "stopping distance [m]": result.stop_distance,
        "stopping time [s]": result.stop_time,
        "speed at release [km/h]": None
        if result.release_applied is None
        else float(result.speed[np.searchsorted(result.time, result.release_applied - 1e-9)] * 3.6),
        "speed at end [km/h]": float(result.speed[-1] * 3.6),
        "lead wave speed [m/s]": None if fit is None else fit.speed,
        "fit vehicles": "" if fit is None else f"{fit.vehicles[0]}-{fit.vehicles[-1]}",
        "last application [s]": None if last is None else float(result.arrival[last]),
        "last applied vehicle": None if last is None else last + 1,
        "rear application [s]": float(result.arrival[n - 1]) if applied[n - 1] else None,
        "BC at release [kPa]": None if svc is None else svc.bc_at_release_mean / 1e3,
        "BC at release min-max [kPa]": ""
        if svc is None
        else f"{svc.bc_at_release_min / 1e3:.1f}-{svc.bc_at_release_max / 1e3:.1f}",
        "BC settled at [s]": None if svc is None else svc.settled_at,
        "all released after [s]": None if svc is None else svc.released_after,
        "front released after [s]": None if svc is None else svc.released_front_after,
        "rear released after [s]": None if svc is None else svc.released_rear_after,
        "wall time [s]": result.wall_time,
    }


# --------------------------------------------------------------------------------------------
# Tables
# --------------------------------------------------------------------------------------------

EMERGENCY_COLUMNS = [
    "case",
    "title",
    "line condition",
    "peak tension [kN]",
    "tension coupler",
    "peak compression [kN]",
    "compression coupler",
    "stopping distance [m]",
    "stopping time [s]",
    "lead wave speed [m/s]",
    "rear application [s]",
    "last application [s]",
    "last applied vehicle",
]
SERVICE_COLUMNS = [
    "case",
    "peak tension [kN]",
    "tension coupler",
    "peak compression [kN]",
    "compression coupler",
    "lead wave speed [m/s]",
    "BC at release [kPa]",
    "BC at release min-max [kPa]",
    "BC settled at [s]",
    "all released after [s]",
    "front released after [s]",
    "rear released after [s]",
    "stopping time [s]",
    "speed at release [km/h]",
    "speed at end [km/h]",
]


def _cell(value) -> str:
    if value is None:
        return "—"
    if isinstance(value, bool):
        return "yes" if value else "no"
    return _format_cell(value)


def markdown_table(rows: list[dict], columns: list[str]) -> str:
    cells = [[_cell(row[c]) for c in columns] for row in rows]
    widths = [max(len(c), *(len(r[i]) for r in cells)) for i, c in enumerate(columns)]

    def line(items) -> str:
        return "| " + " | ".join(x.ljust(w) for x, w in zip(items, widths)) + " |"

    return "\n".join(
        [line(columns), "|" + "|".join("-" * (w + 2) for w in widths) + "|"]
        + [line(r) for r in cells]
    )


def write_summary(rows: list[dict], out: Path, notes: list[str]) -> str:
    with (out / "summary.csv").open("w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0]))
        writer.writeheader()
        for row in rows:
            writer.writerow({k: ("" if v is None else v) for k, v in row.items()})
    emergency = [r for r in rows if r["brake"] == "emergency"]
    service = [r for r in rows if r["brake"] != "emergency"]
    parts = ["# Air brake study (brake.source = 3)", "", *notes, ""]
    if emergency:
        table = markdown_table(emergency, EMERGENCY_COLUMNS)
        parts += ["## Emergency braking from 80 km/h", "", table, ""]
    if service:
        parts += [
            f"## Service application and release, {SCENARIOS_BY_NAME[SERVICE_LINE].title}",
            "",
            markdown_table(service, SERVICE_COLUMNS),
            "",
        ]
    text = "\n".join(parts)
    (out / "summary.md").write_text(text)
    return text


def write_case_outputs(result: CaseResult, formation: Formation, out: Path) -> None:
    folder = out / result.case.name
    folder.mkdir(parents=True, exist_ok=True)
    write_envelope_csv(folder / "envelope.csv", result)
    vehicles = watched_vehicles(formation)
    couplers = sorted(
        {j for j in DEFAULT_COUPLERS if j <= formation.n_couplers}
        | {int(result.train_maxima["train.max_tension_coupler"])}
        | {int(result.train_maxima["train.max_compression_coupler"])}
    )
    with (folder / "timeseries.csv").open("w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(
            ["time_s", "speed_kmh", "distance_m"]
            + [f"vehicle_{i}_bp_kPa" for i in vehicles]
            + [f"vehicle_{i}_bc_kPa" for i in vehicles]
            + [f"coupler_{j}_force_kN" for j in couplers]
        )
        for k, t in enumerate(result.time):
            writer.writerow(
                [f"{t:.3f}", f"{result.speed[k] * 3.6:.4f}", f"{result.distance[k]:.3f}"]
                + [f"{result.bp[k, i - 1] / 1e3:.3f}" for i in vehicles]
                + [f"{result.bc[k, i - 1] / 1e3:.3f}" for i in vehicles]
                + [f"{result.forces[k, j - 1] / 1e3:.3f}" for j in couplers]
            )


def write_arrival_csv(path: Path, results: list[CaseResult], formation, synthetic) -> None:
    with path.open("w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(
            ["vehicle", "position_m"]
            + [f"{r.case.name}_s" for r in results]
            + ["synthetic_MODEL10_s"]
        )
        for i in range(formation.n_vehicles):
            writer.writerow(
                [i + 1, f"{formation.centres[i]:.3f}"]
                + [f"{r.arrival[i]:.3f}" for r in results]
                + [f"{synthetic.start_times[i]:.3f}"]
            )


# --------------------------------------------------------------------------------------------
# Plots
# --------------------------------------------------------------------------------------------


def _loco_lines(ax, formation: Formation, horizontal: bool) -> None:
    for i in formation.locomotive_indices:
        if horizontal:
            ax.axhline(i + 1, color="w", ls="--", lw=0.8)
        else:
            ax.axvline(formation.centres[i], color="0.5", ls=":", lw=1.0)


def plot_heatmaps(path: Path, result: CaseResult, formation: Formation, t_end: float, title: str):
    plt = _pyplot()
    k_end = int(np.searchsorted(result.time, t_end - 1e-9)) + 1
    t = result.time[:k_end]
    n = formation.n_vehicles
    fig, axes = plt.subplots(1, 2, figsize=(14, 6), sharey=True)
    for ax, data, label, cmap in (
        (axes[0], result.bp, "brake pipe (BP) [kPa]", "viridis"),
        (axes[1], result.bc, "brake cylinder (BC) [kPa]", "inferno"),
    ):
        mesh = ax.pcolormesh(
            t, np.arange(1, n + 1), data[:k_end].T / 1e3, cmap=cmap, shading="nearest"
        )
        fig.colorbar(mesh, ax=ax, label=label)
        _loco_lines(ax, formation, horizontal=True)
        for i in formation.locomotive_indices:
            ax.text(t[-1], i + 1, f"loco {i + 1} ", color="w", ha="right",
                    va="top" if i == 0 else "bottom", fontsize=8)
        ax.set_xlabel("time [s]")
        ax.set_title(label.split(" [")[0])
    axes[0].set_ylabel("vehicle index (1 = head)")
    axes[0].set_ylim(n + 0.5, 0.5)
    fig.suptitle(f"{title}\n{AIR_NOTE}", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_arrivals(path: Path, results: dict, formation: Formation, synthetic, sweep: list[str]):
    plt = _pyplot()
    x = formation.centres
    fig, ax = plt.subplots(figsize=(11, 6.5))
    main = results["emergency_level"]
    others = [name for name in sweep if name != "emergency_level"] + [
        name for name in ("radio_lost", "eot_vent", "radio_lost_eot") if name in results
    ]
    colours = plt.cm.tab10(np.linspace(0, 1, 10))
    for c, name in enumerate(others):
        if name in results:
            r = results[name]
            ok = r.arrival >= 0
            style = "-." if r.case.eot_vent else "-"
            ax.plot(
                x[ok], r.arrival[ok], style, lw=1.3, color=colours[(c + 1) % 10], label=r.case.title
            )
    ok = main.arrival >= 0
    ax.plot(x[ok], main.arrival[ok], "o", ms=2.5, color="k", label=f"{main.case.title}: air brake")
    fit = lead_wave_fit(formation, main.arrival)
    if fit is not None:
        xs = x[fit.vehicles - 1]
        xl = np.array([0.0, xs[-1] * 1.25])
        ax.plot(
            xl,
            fit.slope * xl + fit.intercept,
            color="tab:red",
            lw=2,
            label=f"least squares, vehicles {fit.vehicles[0]}-{fit.vehicles[-1]}: "
            f"wave {fit.speed:.0f} m/s (rms {fit.rms * 1e3:.0f} ms)",
        )
    ax.plot(
        x,
        synthetic.start_times,
        "--",
        color="0.4",
        lw=1.2,
        label=f"synthetic MODEL.md §10: {synthetic.wave_speed:g} m/s, "
        f"radio {synthetic.radio_delay:g} s",
    )
    _loco_lines(ax, formation, horizontal=False)
    ax.set_xlabel("vehicle position behind the head's front [m]")
    ax.set_ylabel("brake application arrival [s] (BC above the arrival threshold)")
    ax.set_xlim(0, formation.train_length)
    ax.set_ylim(bottom=0)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8, loc="upper left")
    ax.set_title(
        f"Emergency application along the train, level track, 80 km/h\n{AIR_NOTE}", fontsize=10
    )
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def _envelope(result: CaseResult, label: str | None = None) -> dict:
    return {
        "label": label or result.case.title,
        "max_tension": result.max_tension,
        "max_compression": result.max_compression,
    }


def plot_service(path: Path, service: list[CaseResult], formation: Formation):
    plt = _pyplot()
    vehicles = watched_vehicles(formation)
    couplers = [j for j in DEFAULT_COUPLERS if j <= formation.n_couplers]
    fig, axes = plt.subplots(3, len(service), figsize=(5.2 * len(service), 11), sharex=True)
    axes = np.atleast_2d(axes.T).T if len(service) == 1 else axes
    bc_top = max(r.bc.max() for r in service) / 1e3 * 1.08
    f_all = np.concatenate([r.forces.ravel() for r in service]) / 1e3
    f_lim = (f_all.min() * 1.08, f_all.max() * 1.08)
    v_top = max(r.speed.max() for r in service) * 3.6 * 1.05
    for col, r in enumerate(service):
        ax_bc, ax_f, ax_v = axes[0, col], axes[1, col], axes[2, col]
        for i in vehicles:
            ax_bc.plot(r.time, r.bc[:, i - 1] / 1e3, lw=1.1, label=f"vehicle {i}")
        for j in couplers:
            ax_f.plot(r.time, r.forces[:, j - 1] / 1e3, lw=0.9, label=f"coupler {j}")
        ax_v.plot(r.time, r.speed * 3.6, color="tab:green")
        ax_bc.set_ylim(0, bc_top)
        ax_f.set_ylim(*f_lim)
        ax_v.set_ylim(0, v_top)
        ax_bc.set_title(f"service {r.case.service_reduction / 1e3:g} kPa", fontsize=11)
        for ax in (ax_bc, ax_f, ax_v):
            if r.release_applied is not None:
                ax.axvline(r.release_applied, color="k", ls="--", lw=0.8)
            ax.grid(True, alpha=0.3)
        if r.release_applied is not None:
            ax_bc.text(r.release_applied, bc_top * 0.97, " release", va="top", fontsize=8)
        if r.stop_time is not None:
            ax_v.axvline(r.stop_time, color="tab:green", ls=":", lw=0.8)
            ax_v.text(r.stop_time, v_top * 0.05, f" stopped {r.stop_time:.0f} s", fontsize=8)
        ax_f.axhline(0.0, color="k", lw=0.5)
        ax_v.set_xlabel("time [s]")
    axes[0, 0].set_ylabel("BC pressure [kPa]")
    axes[1, 0].set_ylabel("coupler force [kN] (tension +)")
    axes[2, 0].set_ylabel("head speed train.speed [km/h]")
    axes[0, -1].legend(fontsize=8, loc="lower right")
    axes[1, -1].legend(fontsize=8, ncol=2, loc="lower right")
    fig.suptitle(
        f"Service application at t = 0 and release, "
        f"{SCENARIOS_BY_NAME[SERVICE_LINE].title}, from 80 km/h\n{AIR_NOTE}",
        fontsize=10,
    )
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_synthetic_vs_air(
    path: Path, air: CaseResult, synthetic_result, synthetic, formation, radio_delay: float
):
    plt = _pyplot()
    vehicles = watched_vehicles(formation)
    t_end = 35.0
    times = np.arange(0.0, t_end + 1e-9, 0.05)
    syn = synthetic.at(times)
    fig, (ax_p, ax_e) = plt.subplots(1, 2, figsize=(15, 6))
    colours = plt.cm.tab10(np.linspace(0, 1, 10))
    k_end = int(np.searchsorted(air.time, t_end)) + 1
    for c, i in enumerate(vehicles):
        colour = colours[c % 10]
        ax_p.plot(air.time[:k_end], air.bc[:k_end, i - 1] / 1e3, color=colour, lw=1.5,
                  label=f"vehicle {i}")
        ax_p.plot(times, syn[:, i - 1] / 1e3, color=colour, lw=1.2, ls="--")
    ax_p.plot([], [], color="k", lw=1.5, label=f"air brake, radio {radio_delay:g} s")
    ax_p.plot([], [], color="k", lw=1.2, ls="--",
              label=f"synthetic §10: {synthetic.wave_speed:g} m/s, "
              f"radio {synthetic.radio_delay:g} s")
    ax_p.set_xlabel("time [s]")
    ax_p.set_ylabel("brake cylinder pressure [kPa]")
    ax_p.set_xlim(0, t_end)
    ax_p.set_ylim(bottom=0)
    ax_p.grid(True, alpha=0.3)
    ax_p.legend(fontsize=8, loc="lower right")
    ax_p.set_title("BC pressure: air brake (solid) and synthetic curves (dashed)", fontsize=10)
    j = np.arange(1, formation.n_couplers + 1)
    pairs = [(air, "air brake", "tab:red")]
    for res, label, colour in pairs:
        ax_e.plot(j, res.max_tension / 1e3, color=colour, lw=1.3, label=f"{label}: max tension")
        ax_e.plot(j, -res.max_compression / 1e3, color=colour, lw=1.3, ls="--",
                  label=f"{label}: max compression (−)")
    if synthetic_result is not None:
        ax_e.plot(j, synthetic_result.max_tension / 1e3, color="tab:blue", lw=1.3,
                  label="synthetic: max tension")
        ax_e.plot(j, -synthetic_result.max_compression / 1e3, color="tab:blue", lw=1.3, ls="--",
                  label="synthetic: max compression (−)")
    ax_e.axhline(0.0, color="k", lw=0.6)
    _mark_locomotives(ax_e, formation)
    ax_e.set_xlim(1, formation.n_couplers)
    ax_e.set_xlabel("coupler index (from the head)")
    ax_e.set_ylabel("coupler force [kN] (tension +)")
    ax_e.grid(True, alpha=0.3)
    ax_e.legend(fontsize=8)
    ax_e.set_title("Coupler force envelopes, emergency on level track", fontsize=10)
    fig.suptitle(
        f"Emergency from 80 km/h, level track: {AIR_NOTE}\nagainst the {SYNTHETIC_NOTE}",
        fontsize=10,
    )
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def heatmap_end(result: CaseResult, margin: float = 5.0) -> float:
    """The time by which every BC has settled (< 1 kPa/s) plus a margin, within the run."""
    rate = np.abs(np.diff(result.bc, axis=0)).max(axis=1) / np.diff(result.time)
    moving = np.nonzero(rate > 1e3)[0]
    settled = float(result.time[moving[-1] + 1]) if moving.size else float(result.time[-1])
    return min(float(result.time[-1]), settled + margin)


# --------------------------------------------------------------------------------------------
# Driver
# --------------------------------------------------------------------------------------------


def _positive(text: str) -> float:
    value = float(text)
    if not (value > 0.0 and math.isfinite(value)):
        raise argparse.ArgumentTypeError(f"must be a positive number, not {text}")
    return value


def parse_args(argv: list[str] | None):
    parser = argparse.ArgumentParser(
        description="Emergency (six line conditions, radio delay sweep, lost radio, EOT vent) "
        "and service/release studies of the train FMU's built-in air brake through fmpy."
    )
    parser.add_argument("--fmu", type=Path, default=DEFAULT_FMU, help="default: %(default)s")
    parser.add_argument(
        "--out", type=Path, default=Path("results/air_brake"), help="default: %(default)s"
    )
    parser.add_argument(
        "--quick", action="store_true", help=f"only {', '.join(QUICK_CASES)} (and no synthetic run)"
    )
    parser.add_argument("--cases", nargs="+", metavar="NAME", help="run only these cases")
    parser.add_argument(
        "--step",
        type=_positive,
        default=0.1,
        help="communication and recording step [s], a whole number of the air brake's 10 ms "
        "(default: %(default)s)",
    )
    parser.add_argument("--release-at", type=_positive, default=60.0, help="[s] (default: 60)")
    parser.add_argument("--service-time", type=_positive, default=150.0, help="[s] (default: 150)")
    parser.add_argument(
        "--stop-limit", type=_positive, default=150.0,
        help="longest emergency run if the train has not stopped [s] (default: 150)",
    )
    parser.add_argument(
        "--no-synthetic", action="store_true",
        help="skip the synthetic-curve run of the level track (its BC curves are still drawn)",
    )
    args = parser.parse_args(argv)
    ratio = args.step / 0.01
    if abs(ratio - round(ratio)) > 1e-9:
        parser.error(f"--step {args.step:g} s is not a whole number of 10 ms")
    on_grid = args.release_at / args.step
    if abs(on_grid - round(on_grid)) > 1e-9:
        parser.error(f"--release-at {args.release_at:g} s is not on the {args.step:g} s step grid")
    if args.release_at >= args.service_time:
        parser.error(
            f"--release-at {args.release_at:g} s must come before --service-time "
            f"{args.service_time:g} s"
        )
    if args.quick and args.cases:
        parser.error("--quick and --cases exclude each other")
    return args


def main(argv: list[str] | None = None) -> int:
    args = parse_args(argv)
    try:
        return run_study(args)
    except StudyError as err:
        print(f"air_brake_study: {err}", file=sys.stderr)
        return 2


def run_study(args: argparse.Namespace) -> int:
    wall_start = time.perf_counter()
    try:
        fmu_cm = TrainFMU(args.fmu)
    except FileNotFoundError as err:
        print(f"air_brake_study: {err}", file=sys.stderr)
        return 2
    with fmu_cm as fmu:
        formation = fmu.formation
        radio_default = float(fmu.start_value("air.radio_delay"))
        all_cases = build_cases(radio_default, args.release_at, args.service_time)
        by_name = {c.name: c for c in all_cases}
        wanted = list(QUICK_CASES) if args.quick else (args.cases or list(by_name))
        unknown = [w for w in wanted if w not in by_name]
        if unknown:
            print(
                f"air_brake_study: unknown case(s) {unknown}; known: {', '.join(by_name)}",
                file=sys.stderr,
            )
            return 2
        cases = [by_name[w] for w in by_name if w in set(wanted)]
        starts = check_interface(fmu, cases)
        threshold = arrival_threshold(fmu)
        out = args.out
        out.mkdir(parents=True, exist_ok=True)
        print(f"Air brake study through fmpy: {args.fmu} -> {out}")
        print(
            f"  {len(cases)} cases, step {args.step:g} s; start values: radio delay "
            f"{starts['air.radio_delay']:g} s, EOT delay {starts['air.eot_delay']:g} s, v0 "
            f"{starts['v0'] * 3.6:.1f} km/h; arrival threshold {threshold / 1e3:g} kPa"
        )
        results: dict[str, CaseResult] = {}
        rows = []
        for case in cases:
            r = run_case(fmu, case, args.step, args.stop_limit)
            results[case.name] = r
            write_case_outputs(r, formation, out)
            row = summary_row(r, formation, threshold)
            rows.append(row)
            wave = row["lead wave speed [m/s]"]
            stop = (
                f"stopped {r.stop_time:.1f} s / {r.stop_distance:.0f} m"
                if r.stop_time is not None
                else f"{r.speed[-1] * 3.6:.1f} km/h at {r.time[-1]:.0f} s"
            )
            print(
                f"  {case.name:22s} T {row['peak tension [kN]']:6.0f} kN "
                f"@{row['tension coupler']:3d}"
                f"  C {row['peak compression [kN]']:6.0f} kN @{row['compression coupler']:3d}  "
                f"{stop}; wave {wave if wave is None else round(wave)} m/s; "
                f"wall {r.wall_time:.1f} s",
                flush=True,
            )

        synthetic = SyntheticBrakeCurves(formation)
        synthetic_result = None
        if "emergency_level" in results and not (args.quick or args.no_synthetic):
            settings = SyntheticSettings(fmu=args.fmu, out=out, step=0.01)
            synthetic_result = run_scenario(fmu, SCENARIOS_BY_NAME["level"], settings)
            syn_max = synthetic_result.train_maxima
            print(
                f"  synthetic level (10 ms steps): T {syn_max['train.max_tension'] / 1e3:.0f} kN, "
                f"C {syn_max['train.max_compression'] / 1e3:.0f} kN, "
                f"wall {synthetic_result.wall_time:.1f} s"
            )
        ordered = [results[c.name] for c in cases]
        write_arrival_csv(out / "arrival_times.csv", ordered, formation, synthetic)

        # -- plots --------------------------------------------------------------------------
        written = []
        if "emergency_level" in results:
            level = results["emergency_level"]
            plot_heatmaps(
                out / "heatmap_emergency_level.png",
                level,
                formation,
                heatmap_end(level),
                "Emergency braking from 80 km/h, level track, radio "
                f"{radio_default:g} s: BP and BC along the train",
            )
            sweep = radio_sweep(radio_default)
            plot_arrivals(out / "arrival_times.png", results, formation, synthetic, sweep)
            plot_synthetic_vs_air(
                out / "synthetic_vs_air.png",
                level,
                synthetic_result,
                synthetic,
                formation,
                radio_default,
            )
            written += ["heatmap_emergency_level.png", "arrival_times.png", "synthetic_vs_air.png"]
            radio_names = [n for n in sweep if n in results] + [
                n for n in ("radio_lost", "eot_vent", "radio_lost_eot") if n in results
            ]
            if len(radio_names) > 1:
                envs = [
                    _envelope(results[n], f"radio delay {radio_default:g} s (default)")
                    if n == "emergency_level"
                    else _envelope(results[n])
                    for n in radio_names
                ]
                plot_envelope_overlay(
                    out / "envelopes_radio.png",
                    envs,
                    formation,
                    "Coupler force envelopes, emergency from 80 km/h on level track: radio delay, "
                    "lost radio, EOT vent",
                    note=AIR_NOTE,
                )
                written.append("envelopes_radio.png")
        line_names = [f"emergency_{s.name}" for s in SCENARIOS if s.is_line_condition]
        if sum(n in results for n in line_names) > 1:
            plot_envelope_overlay(
                out / "envelopes_line_conditions.png",
                [_envelope(results[n]) for n in line_names if n in results],
                formation,
                f"Coupler force envelopes, emergency from 80 km/h, line conditions, radio "
                f"{radio_default:g} s",
                note=AIR_NOTE,
            )
            written.append("envelopes_line_conditions.png")
        service = [results[c.name] for c in cases if c.group == "service"]
        if service:
            plot_service(out / "service_release.png", service, formation)
            plot_envelope_overlay(
                out / "envelopes_service.png",
                [_envelope(r, r.case.brake + ", then release") for r in service],
                formation,
                f"Coupler force envelopes, service and release, "
                f"{SCENARIOS_BY_NAME[SERVICE_LINE].title}, 80 km/h",
                note=AIR_NOTE,
            )
            written += ["service_release.png", "envelopes_service.png"]
            middle = service[len(service) // 2]
            plot_heatmaps(
                out / f"heatmap_{middle.case.name}.png",
                middle,
                formation,
                float(middle.time[-1]),
                f"{middle.case.title}: BP and BC along the train",
            )
            written.append(f"heatmap_{middle.case.name}.png")

        total = time.perf_counter() - wall_start
        notes = [
            f"FMU `{args.fmu}`; {AIR_NOTE}. From v0 = {starts['v0'] * 3.6:.1f} km/h; "
            f"communication step {args.step:g} s (the air brake steps at 10 ms inside it; peaks "
            f"are the FMU's running maxima, so no step is missed). Radio delay "
            f"{radio_default:g} s unless the case says otherwise; EOT delay "
            f"{starts['air.eot_delay']:g} s. Compression as a positive magnitude; coupler j "
            f"joins vehicles j and j+1.",
            f"Lead wave speed: least squares of the application arrival (BC above "
            f"{threshold / 1e3:g} kPa) on position, from vehicle 2 over the first "
            f"{LEAD_FIT_FRACTION:.0%} of the stretch to where the lead's front meets the "
            f"remote's. Service: BC at release = mean (min-max) over the wagons at the release; "
            f"settled = when the last wagon's BC stopped moving by more than 1 kPa/s; released "
            f"= every BC below {threshold / 1e3:g} kPa, counted from the release.",
            f"Total wall time of this run: {total:.1f} s.",
        ]
        if synthetic_result is not None:
            notes.append(
                f"Synthetic curves (MODEL.md §10, level track, 10 ms steps): peak tension "
                f"{synthetic_result.train_maxima['train.max_tension'] / 1e3:.1f} kN, compression "
                f"{synthetic_result.train_maxima['train.max_compression'] / 1e3:.1f} kN."
            )
        findings = [f"{r.case.name}: {c}" for r in ordered for c in r.checks]
        for r in ordered:
            svc = service_figures(r, formation, threshold)
            if svc is not None and svc.settled_at is None:
                findings.append(f"{r.case.name}: the BC was still moving at the release")
            if svc is not None and svc.released_after is None:
                findings.append(f"{r.case.name}: not every BC released by the end of the run")
        if findings:
            notes.append("Findings: " + "; ".join(findings))
        text = write_summary(rows, out, notes)
        (out / "study.json").write_text(
            json.dumps(
                {
                    "fmu": str(args.fmu),
                    "step_s": args.step,
                    "release_at_s": args.release_at,
                    "service_time_s": args.service_time,
                    "start_values": starts,
                    "arrival_threshold_Pa": threshold,
                    "cases": [c.name for c in cases],
                    "plots": written,
                    "findings": findings,
                    "wall_time_s": total,
                },
                indent=2,
            )
            + "\n"
        )
    print("\n" + text)
    print(f"wrote {', '.join(written)} and summary.csv/md to {out}; total {total:.1f} s")
    if findings:
        print("\nFindings:\n  " + "\n  ".join(findings))
    return 0


if __name__ == "__main__":
    sys.exit(main())
