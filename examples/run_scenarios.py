"""Run emergency-braking scenario files through the HeavyHaulTrain FMU with fmpy.

One command runs one scenario file, a set file (a list of scenarios or a sweep of one field) or
a folder of them, and writes plain CSV results and PNG plots below ``--out``:

* ``<scenario>/timeseries.csv`` – time, speed, distance, the forces of the recorded couplers
  (those asked for, the intermediate locomotives' and the peak couplers) and, with the focus on,
  the live couplers' swing angles and every focused vehicle's largest Q/P, ΔP/P̄, |H|;
* ``<scenario>/envelope.csv`` – max tension and compression of every coupler;
* ``<scenario>/positions.csv`` – every vehicle's track position and height at t = 0 and at stop;
* ``<scenario>/scenario.json`` – the scenario as read, the FMU parameters set, the results;
* ``<scenario>/*.png`` – envelope, coupler histories, the middle locomotive's couplers (and
  their swing angles with the focus on), speed/distance, brake inputs, the train on the
  vertical profile, and with the focus on the wheel–rail quantities of the focused vehicles;
* ``summary.csv`` / ``summary.md`` – one row per scenario: peak tension and compression with
  the coupler index, stopping distance and time, the peak Q/P, ΔP/P̄, H per focused vehicle;
* per sweep set ``<set>/sweep.csv`` and ``<set>/sweep.png`` (peak forces, and Q/P where the
  focus is on, against the varied value) and ``<set>/envelopes.png``; ``envelopes.png`` over
  the other runs of one formation.

The FMU for a scenario's formation is the one given by ``--fmu`` when that FMU holds the same
formation file; otherwise one is built with fmu-build into ``<fmu dir>/formations/`` and reused
while it is newer than the ``--fmu`` FMU.

Usage::

    python examples/run_scenarios.py scenarios/line_conditions.toml --out results/scenarios
    python examples/run_scenarios.py scenarios/sensitivity/switching_speed.toml
    python examples/run_scenarios.py scenarios/level_slow_wave.toml scenarios/unit_1x10kt.toml
    python examples/run_scenarios.py --write-reference     # regenerate reference/ (see there)
"""

from __future__ import annotations

import argparse
import csv
import hashlib
import json
import math
import os
import shutil
import subprocess
import sys
import time
import zipfile
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

from emergency_braking import (  # noqa: E402
    ScenarioResult,
    consistency_checks,
    final_maxima,
    plot_coupler_forces,
    plot_envelope,
    plot_envelope_overlay,
    plot_speed_distance,
    record_until_stopped,
    recorded_fields,
    selected_couplers,
    write_envelope_csv,
)
from emergency_braking import Scenario as LineCondition  # noqa: E402
from hht_fmu import TrainFMU, vehicle_names  # noqa: E402
from scenario_file import (  # noqa: E402
    ROOT,
    AirBrake,
    Scenario,
    ScenarioError,
    ScenarioSet,
    StationCurves,
    SyntheticBrake,
    load_any,
    patch_toml_value,
)
from synthetic_brake import Formation, SyntheticBrakeCurves  # noqa: E402

REFERENCE_DIR = ROOT / "reference"
LINE_CONDITIONS_SET = ROOT / "scenarios" / "line_conditions.toml"
#: Sampling interval of the reference time series: enough to see the force waves of the first
#: 20 s without making the files large.
REFERENCE_INTERVAL = 0.5


def default_fmu() -> Path:
    """HHT_FMU if set, else $CARGO_TARGET_DIR/fmu/HeavyHaulTrain.fmu, else target/fmu/..."""
    if os.environ.get("HHT_FMU"):
        return Path(os.environ["HHT_FMU"])
    target = Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
    if not target.is_absolute():
        target = ROOT / target
    return target / "fmu" / "HeavyHaulTrain.fmu"


# --------------------------------------------------------------------------------------------
# FMUs per formation
# --------------------------------------------------------------------------------------------


def _formation_in_fmu(fmu: Path) -> bytes | None:
    try:
        with zipfile.ZipFile(fmu) as z:
            return z.read("resources/formation.toml")
    except (KeyError, zipfile.BadZipFile, FileNotFoundError):
        return None


def _fmu_build(formation: Path | None, out: Path) -> None:
    cmd = ["cargo", "run", "--release", "-p", "fmu-build", "--"]
    if formation is not None:
        cmd += ["--formation", str(formation)]
    cmd += ["--out", str(out)]
    print(f"building {out.name}: {' '.join(cmd)}", flush=True)
    result = subprocess.run(cmd, cwd=ROOT)
    if result.returncode != 0:
        raise RuntimeError(f"fmu-build failed for {formation or 'the default formation'}")


class FmuCache:
    """The FMU for each formation file, built once when needed."""

    def __init__(self, main_fmu: Path, build: bool = True):
        self.main = Path(main_fmu)
        self.build = build
        self._paths: dict[Path, Path] = {}

    def path_for(self, formation: Path) -> Path:
        if formation in self._paths:
            return self._paths[formation]
        if not self.main.is_file():
            if not self.build:
                raise FileNotFoundError(f"{self.main} not found (and --no-build given)")
            _fmu_build(None, self.main)
        wanted = formation.read_bytes()
        if _formation_in_fmu(self.main) == wanted:
            path = self.main
        else:
            digest = hashlib.sha256(wanted).hexdigest()[:10]
            path = self.main.parent / "formations" / f"{formation.stem}-{digest}.fmu"
            # The cached FMU has the library of the day it was built: rebuild it when the main
            # FMU (rebuilt with every change of the model) is newer.
            stale = not path.is_file() or path.stat().st_mtime < self.main.stat().st_mtime
            if stale:
                if not self.build:
                    raise FileNotFoundError(f"{path} missing or stale (and --no-build given)")
                path.parent.mkdir(parents=True, exist_ok=True)
                _fmu_build(formation, path)
        self._paths[formation] = path
        return path


# --------------------------------------------------------------------------------------------
# One run
# --------------------------------------------------------------------------------------------


@dataclass
class RunResult(ScenarioResult):
    """A scenario's run: what emergency_braking's plots and checks need, and more."""

    spec: Scenario | None = None
    fmu_path: Path | None = None
    guid: str = ""
    parameters: dict = field(default_factory=dict)  # every parameter set, SI
    profile: dict = field(default_factory=dict)  # the built-in profile in effect
    positions_start: np.ndarray | None = None  # vehicle[i].x after initialization
    positions_end: np.ndarray | None = None
    focus_keys: list[str] = field(default_factory=list)
    focus_values: np.ndarray | None = None  # (n_t, n_keys)
    focus_layout: list[dict] = field(default_factory=list)
    live_couplers: list[int] = field(default_factory=list)
    focus_maxima: dict = field(default_factory=dict)
    failure: str | None = None  # the FMU refused a step: its message (results end there)

    @property
    def label(self) -> str:
        return f"{self.spec.title}\n{self.spec.brake.describe()}"

    def focus_series(self, key: str) -> np.ndarray:
        return self.focus_values[:, self.focus_keys.index(key)]

    def has_focus_series(self, key: str) -> bool:
        return key in self.focus_keys


class _ProbeBlock:
    """A FocusProbe seen as a block of values (for record_until_stopped's ``extra``)."""

    def __init__(self, probe):
        self.probe = probe
        self.keys = probe.keys()
        self.values = np.zeros(len(self.keys))

    def read(self) -> np.ndarray:
        row = self.probe.read()
        self.values[:] = [row[k] for k in self.keys]
        return self.values


class _OutputBlock:
    """Real FMU variables by name, read as one block of values (keys: the FMI names)."""

    def __init__(self, inst, names: list[str]):
        self.keys = list(names)
        self.block = inst.real_block(self.keys)
        self.values = self.block.values

    def read(self) -> np.ndarray:
        return self.block.read()


class _Blocks:
    """Several extra blocks read one after the other as one (keys and values concatenated)."""

    def __init__(self, blocks: list):
        self.blocks = blocks
        self.keys = [k for b in blocks for k in b.keys]
        self.values = np.zeros(len(self.keys))

    def read(self) -> np.ndarray:
        self.values[:] = np.concatenate([b.read() for b in self.blocks])
        return self.values


def air_watched_vehicles(formation: Formation) -> list[int]:
    """Vehicles whose air-brake BC pressure a scenario with brake.input = "air" records: the
    first wagon, a quarter, the middle, every locomotive's next wagon and the last vehicle."""
    n = formation.n_vehicles
    after_locos = [i + 2 for i in formation.locomotive_indices if i + 2 <= n]
    return sorted({2 if n > 1 else 1, max(1, n // 4), max(1, n // 2), *after_locos, n})


def check_parameters(fmu: TrainFMU, scenario: Scenario, parameters: dict) -> None:
    """Every parameter exists, is a parameter and lies in the FMU's range; errors name the
    scenario field it came from."""
    for name, value in parameters.items():
        field_name = scenario.parameter_fields.get(name, name)
        var = fmu.variables.get(name)
        if var is None:
            hint = " (this FMU has no 3D focused vehicles)" if name.startswith(
                ("focus.", "irregularity.", "wheel_rail.")
            ) else ""
            raise ScenarioError(
                scenario.path, field_name, f"the FMU has no parameter {name!r}{hint}", value
            )
        if var.causality != "parameter":
            raise ScenarioError(
                scenario.path, field_name, f"{name} is an FMU {var.causality}, not a parameter"
            )
        if var.type == "Boolean":
            if not isinstance(value, bool):
                raise ScenarioError(scenario.path, field_name, f"{name} takes true/false", value)
            continue
        lo = float(var.min) if var.min is not None else -math.inf
        hi = float(var.max) if var.max is not None else math.inf
        if not lo <= value <= hi:
            unit = var.unit or ""
            raise ScenarioError(
                scenario.path,
                field_name,
                f"gives {name} = {value:g} {unit}, outside the FMU's range [{lo:g}, {hi:g}]",
                scenario_value(scenario, field_name, value),
            )


def scenario_value(scenario: Scenario, field_name: str, default):
    table, _, key = field_name.partition(".")
    return scenario.data.get(table, {}).get(key, default)


def synthetic_curves(formation: Formation, brake) -> SyntheticBrakeCurves:
    """The synthetic brake curves of a scenario's `[brake]` table on `formation`."""
    return SyntheticBrakeCurves(
        formation,
        wave_speed=brake.wave_speed,
        radio_delay=brake.radio_delay,
        jump_fraction=brake.jump_fraction,
        jump_time=brake.jump_time,
        rise_time=brake.rise_time,
        p_max_wagon=brake.p_max_wagon,
        p_max_loco=brake.p_max_loco,
    )


def brake_setup(fmu: TrainFMU, scenario: Scenario):
    """Brake parameters, the pressure input names and a function t -> pressures.

    For the built-in air brake there are no pressure inputs (the FMU computes them); its
    handle and EOT inputs are set at initialization (:func:`air_brake_inputs`)."""
    brake = scenario.brake
    if isinstance(brake, AirBrake):
        return {"brake.source": 3}, [], lambda t: ()
    if isinstance(brake, StationCurves):
        n_stations = sum(
            1 for name in fmu.variables if name.startswith("brake.station[")
            and name.endswith("].vehicle")
        )
        if len(brake.vehicles) != n_stations:
            raise ScenarioError(
                scenario.path,
                "brake.csv",
                f"{brake.path.name} has {len(brake.vehicles)} stations, the FMU's formation "
                f"has {n_stations} (brake.station[k])",
            )
        if brake.vehicles[-1] > fmu.n_vehicles:
            raise ScenarioError(
                scenario.path,
                "brake.csv",
                f"station vehicle {brake.vehicles[-1]} beyond the train's {fmu.n_vehicles}",
            )
        parameters = {"brake.source": 2}
        parameters.update(
            {f"brake.station[{k + 1}].vehicle": v for k, v in enumerate(brake.vehicles)}
        )
        names = [f"brake.station[{k + 1}].bc_pressure" for k in range(n_stations)]
        return parameters, names, brake.at
    curves = synthetic_curves(fmu.formation, brake)
    return {"brake.source": 1}, vehicle_names(fmu.n_vehicles, "bc_pressure"), curves.at


class Progress:
    """One status line per scenario, redrawn in place on a terminal at most 4 times a second."""

    def __init__(self, label: str, stop_time: float, live: bool):
        self.label, self.stop_time, self.live = label, stop_time, live
        self.started = time.perf_counter()
        self._last = 0.0

    def __call__(self, t: float) -> None:
        if not self.live:
            return
        now = time.perf_counter()
        if now - self._last >= 0.25:
            self._last = now
            print(
                f"\r  {self.label}: t = {t:6.1f} / {self.stop_time:g} s simulated, "
                f"wall {now - self.started:6.1f} s",
                end="",
                flush=True,
            )

    def done(self, text: str) -> None:
        prefix = "\r" if self.live else ""
        print(f"{prefix}  {self.label}: {text}" + " " * 20, flush=True)


def air_brake_inputs(fmu: TrainFMU, scenario: Scenario) -> dict:
    """The air brake's inputs at t = 0 (the lead's handle, the service reduction, the EOT
    vent), each checked against the FMU's range; errors name the scenario field."""
    if not isinstance(scenario.brake, AirBrake):
        return {}
    inputs = scenario.brake.inputs()
    fields = {"loco[1].brake_handle": "brake.handle",
              "loco[1].service_reduction": "brake.service_reduction_kPa",
              "brake.eot_vent": "brake.eot_vent"}
    for name, value in inputs.items():
        var = fmu.variables.get(name)
        if var is None or var.causality != "input":
            raise ScenarioError(scenario.path, fields[name],
                                f"this FMU has no air-brake input {name!r}", value)
        if var.type == "Real":
            lo, hi = float(var.min), float(var.max)
            if not lo <= value <= hi:
                raise ScenarioError(
                    scenario.path, fields[name],
                    f"gives {name} = {value:g} {var.unit or ''}, outside the FMU's range "
                    f"[{lo:g}, {hi:g}]", scenario_value(scenario, fields[name], value),
                )
    return inputs


def run_scenario(
    fmu: TrainFMU, scenario: Scenario, progress=None, record: tuple[str, ...] = ()
) -> RunResult:
    """Run a scenario to standstill (or its stop time) and collect everything.

    ``record`` names further Real FMU variables recorded after every step (in the result's
    ``focus_keys``/``focus_values``, after the focus probe's); with the air brake the BC
    pressures of :func:`air_watched_vehicles` are recorded too."""
    brake_parameters, input_names, pressures_at = brake_setup(fmu, scenario)
    parameters = {"profile.source": 2, **brake_parameters, **scenario.parameters}
    check_parameters(fmu, scenario, parameters)
    inputs = dict(zip(input_names, pressures_at(0.0)))
    inputs.update(air_brake_inputs(fmu, scenario))
    outputs = list(record)
    if scenario.uses_air_brake:
        outputs += [f"vehicle[{i}].air.bc" for i in air_watched_vehicles(fmu.formation)]
    outputs = list(dict.fromkeys(outputs))
    for name in outputs:
        var = fmu.variables.get(name)
        if var is None or var.type != "Real":
            raise ScenarioError(scenario.path, None, f"no Real FMU variable {name!r} to record")
    started = time.perf_counter()
    with fmu.instance(f"scenario_{scenario.name}") as inst:
        inst.initialize(
            parameters=parameters,
            inputs=inputs,
            stop_time=scenario.stop_time,
        )
        v0 = float(inst.get_one("v0"))
        profile = inst.get(
            [
                "profile.grade_before",
                "profile.grade_after",
                "profile.change_point",
                "profile.vertical_curve_radius",
            ]
        )
        x_names = vehicle_names(fmu.n_vehicles, "x")
        positions_start = inst.real_block(x_names).read().copy()
        pressure_block = inst.real_block(input_names)
        blocks, layout, live = [], [], []
        if scenario.focus:
            from focused_vehicles import FocusProbe

            probe = FocusProbe(fmu, inst)
            blocks, layout, live = [_ProbeBlock(probe)], probe.focus, probe.couplers
        if outputs:
            blocks.append(_OutputBlock(inst, outputs))
        extra = blocks[0] if len(blocks) == 1 else _Blocks(blocks) if blocks else None
        set_inputs = (lambda t: pressure_block.write(pressures_at(t))) if input_names else (
            lambda t: None
        )
        rec = record_until_stopped(
            inst,
            set_inputs,
            fmu.n_couplers,
            scenario.step,
            scenario.stop_time,
            extra=extra,
            progress=progress,
            keep_going=True,
        )
        maxima = final_maxima(inst, fmu.n_couplers)
        positions_end = inst.real_block(x_names).read().copy()
        focus_maxima = {}
        if scenario.focus:
            focus_maxima = inst.get(
                [
                    "train.max_QP",
                    "train.max_QP_vehicle",
                    "train.max_dPP",
                    "train.max_dPP_vehicle",
                ]
            )
    title = scenario.title
    result = RunResult(
        scenario=LineCondition(
            scenario.name, title, profile["profile.grade_before"], profile["profile.grade_after"]
        ),
        wave_speed=getattr(scenario.brake, "wave_speed", math.nan),
        step=scenario.step,
        **recorded_fields(rec, maxima, v0, started),
        spec=scenario,
        fmu_path=fmu.path,
        guid=fmu.guid,
        parameters=parameters,
        profile=profile,
        positions_start=positions_start,
        positions_end=positions_end,
        focus_keys=list(extra.keys) if extra else [],
        focus_values=rec.extra,
        focus_layout=layout,
        live_couplers=live,
        focus_maxima=focus_maxima,
        failure=rec.failure,
    )
    result.checks = consistency_checks(result)
    return result


# --------------------------------------------------------------------------------------------
# Profile
# --------------------------------------------------------------------------------------------


def profile_height(profile: dict, s: np.ndarray) -> np.ndarray:
    """Rail height of the built-in profile (MODEL.md §5; the same formula as src/profile.rs)
    relative to the change point's height on the first tangent produced."""
    g1, g2 = profile["profile.grade_before"], profile["profile.grade_after"]
    c, radius = profile["profile.change_point"], profile["profile.vertical_curve_radius"]
    length = radius * abs(g2 - g1)
    start = c - 0.5 * length
    s = np.asarray(s, dtype=float)
    x = s - start
    xc = np.clip(x, 0.0, length)
    bend = (g2 - g1) * xc**2 / (2.0 * max(length, np.finfo(float).tiny))
    beyond = np.maximum(x - xc, 0.0) * (g2 - g1)
    return g1 * (s - c) + np.where(x > 0.0, bend + beyond, 0.0)


# --------------------------------------------------------------------------------------------
# Tables
# --------------------------------------------------------------------------------------------


def middle_locomotive_couplers(formation: Formation) -> list[int]:
    """The couplers on both sides of every intermediate locomotive and the next ones out (its
    neighbours' other couplers); for a train without one, the head locomotive's first three."""
    inner = formation.intermediate_locomotive_couplers()
    if not inner:
        return [j for j in (1, 2, 3) if j <= formation.n_couplers]
    chosen = set()
    for j in inner:
        chosen |= {j - 1, j, j + 1}
    return sorted(j for j in chosen if 1 <= j <= formation.n_couplers)


def output_rows(result: RunResult) -> np.ndarray:
    """Indices of the recorded steps at the scenario's time-series interval (and the last)."""
    stride = max(1, round(result.spec.timeseries_interval / result.step))
    rows = np.arange(0, len(result.time), stride)
    if rows[-1] != len(result.time) - 1:
        rows = np.append(rows, len(result.time) - 1)
    return rows


def write_timeseries(path: Path, result: RunResult, couplers: list[int]) -> None:
    rows = output_rows(result)
    header = ["time_s", "speed_kmh", "distance_m"] + [f"coupler_{j}_force_kN" for j in couplers]
    header += result.focus_keys
    with path.open("w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(header)
        for k in rows:
            line = [f"{result.time[k]:.3f}", f"{result.speed[k] * 3.6:.6f}"]
            line.append(f"{result.distance[k]:.6f}")
            line += [f"{result.forces[k, j - 1] / 1e3:.6f}" for j in couplers]
            if result.focus_values is not None:
                line += [f"{x:.6g}" for x in result.focus_values[k]]
            writer.writerow(line)


def write_positions(path: Path, result: RunResult, formation: Formation) -> None:
    with path.open("w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(["vehicle", "type", "x_start_m", "z_start_m", "x_stop_m", "z_stop_m"])
        z0 = profile_height(result.profile, result.positions_start)
        z1 = profile_height(result.profile, result.positions_end)
        for i, vehicle in enumerate(formation.vehicles):
            writer.writerow(
                [
                    i + 1,
                    vehicle.type,
                    f"{result.positions_start[i]:.4f}",
                    f"{z0[i]:.5f}",
                    f"{result.positions_end[i]:.4f}",
                    f"{z1[i]:.5f}",
                ]
            )


def _after_start(series: np.ndarray) -> np.ndarray:
    """The values after the first step: the sample at t = 0 is the FMU's initial static state
    before any step. (A wheel's Q/P at rest comes from the contact geometry alone; running,
    creep forces change it, and near standstill it returns — a run to standstill shows the value
    at rest at its end, which can be a wagon's largest.)"""
    return series[1:] if len(series) > 1 else series


def focus_peaks(result: RunResult) -> dict[int, dict[str, float]]:
    """Per focused vehicle: the largest Q/P, ΔP/P̄ and |H| over the run's steps."""
    peaks = {}
    for f in result.focus_layout:
        v = f["vehicle"]
        peaks[v] = {
            key: float(np.max(_after_start(result.focus_series(f"v{v}_{key}"))))
            for key in ("QP", "dPP", "H_kN")
        }
    return peaks


def swing_peaks(result: RunResult) -> dict[int, float]:
    """Per live coupler: the largest |swing angle| (deg) at either end over the run's steps."""
    return {
        j: float(
            max(
                np.max(np.abs(_after_start(result.focus_series(f"c{j}_swing_front_deg")))),
                np.max(np.abs(_after_start(result.focus_series(f"c{j}_swing_rear_deg")))),
            )
        )
        for j in result.live_couplers
    }


def summary_row(result: RunResult, formation: Formation) -> dict:
    tm = result.train_maxima
    loco = formation.intermediate_locomotive_couplers()
    loco_compression = max(result.max_compression[j - 1] for j in loco) if loco else math.nan
    row = {
        "scenario": result.spec.name,
        "title": result.spec.title,
        "formation": formation.name,
        "v0 [km/h]": result.v0 * 3.6,
        "peak tension [kN]": tm["train.max_tension"] / 1e3,
        "tension coupler": int(tm["train.max_tension_coupler"]),
        "peak compression [kN]": tm["train.max_compression"] / 1e3,
        "compression coupler": int(tm["train.max_compression_coupler"]),
        "mid-loco compression [kN]": loco_compression / 1e3,
        "stopping distance [m]": result.stop_distance,
        # Communication points are k * step: rounded, they print as the step grid they are.
        "stopping time [s]": None if result.stop_time is None else round(result.stop_time, 9),
        "simulated [s]": round(float(result.time[-1]), 9),
        "wall [s]": result.wall_time,
        "FMU refused a step": "" if result.failure is None else f"at {result.time[-1]:.2f} s",
    }
    for v, p in focus_peaks(result).items():
        row[f"v{v} max Q/P"] = p["QP"]
        row[f"v{v} max dP/P"] = p["dPP"]
        row[f"v{v} max |H| [kN]"] = p["H_kN"]
    for j, angle in swing_peaks(result).items():
        row[f"c{j} max |swing| [deg]"] = angle
    return row


def _cell(value, key: str) -> str:
    if value is None:
        return "not stopped"
    if isinstance(value, float):
        if math.isnan(value):
            return "–"
        return f"{value:.3f}" if ("Q/P" in key or "dP/P" in key) else f"{value:.1f}"
    return str(value)


def write_summary(rows: list[dict], out: Path, note: str) -> str:
    """summary.csv and summary.md over all runs (columns: the union, in first-seen order)."""
    headers: list[str] = []
    for row in rows:
        headers += [k for k in row if k not in headers]
    with (out / "summary.csv").open("w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=headers)
        writer.writeheader()
        for row in rows:
            writer.writerow({k: "" if row.get(k) is None else row.get(k, "") for k in headers})
    cells = [[_cell(row.get(h, math.nan), h) for h in headers] for row in rows]
    lines = ["| " + " | ".join(headers) + " |", "|" + "---|" * len(headers)]
    lines += ["| " + " | ".join(c) + " |" for c in cells]
    table = "\n".join(lines)
    (out / "summary.md").write_text(f"# Scenario summary\n\n{note}\n\n{table}\n", encoding="utf-8")
    return table


SUMMARY_NOTE = (
    "Compression as a positive magnitude; couplers numbered from the head (coupler j joins "
    "vehicles j and j+1); mid-loco compression = the larger max compression of the couplers on "
    "either side of the intermediate locomotive(s); stopping time = first communication point "
    "at which the FMU reports train.stopped. Q/P, dP/P, |H|: the largest over every wheel of "
    "the focused vehicle and over the run's steps (t > 0; the t = 0 sample is the initial "
    "static state; near standstill Q/P returns to its value at rest). Brake inputs as named "
    "in each scenario: SYNTHETIC curves (MODEL.md §10) unless the scenario reads measured "
    "curves from a CSV."
)


# --------------------------------------------------------------------------------------------
# Plots
# --------------------------------------------------------------------------------------------


def _pyplot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def plot_middle_locomotive(path: Path, result: RunResult, formation: Formation) -> None:
    """Forces of the middle locomotive's couplers and its neighbours' (the paper's Fig. 9-10
    kind), and with the focus on their swing angles."""
    plt = _pyplot()
    couplers = middle_locomotive_couplers(formation)
    live = [j for j in couplers if j in result.live_couplers]
    n_axes = 2 if live else 1
    fig, axes = plt.subplots(n_axes, 1, figsize=(10, 4.5 * n_axes), sharex=True, squeeze=False)
    ax = axes[0, 0]
    for j in couplers:
        ax.plot(result.time, result.forces[:, j - 1] / 1e3, lw=1.0, label=f"coupler {j}")
    ax.axhline(0.0, color="k", lw=0.6)
    ax.set_ylabel("coupler force [kN] (tension +)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8, ncol=3)
    loco = [i + 1 for i in formation.locomotive_indices if 0 < i < formation.n_vehicles - 1]
    where = f"locomotive {', '.join(map(str, loco))}" if loco else "head locomotive"
    ax.set_title(f"Couplers at the {where} and its neighbours\n{result.label}", fontsize=10)
    if live:
        ax = axes[1, 0]
        for j in live:
            ax.plot(result.time, result.focus_series(f"c{j}_swing_front_deg"), label=f"{j} front")
            ax.plot(
                result.time, result.focus_series(f"c{j}_swing_rear_deg"), ls="--", label=f"{j} rear"
            )
        ax.set_ylabel("coupler swing angle [deg]")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8, ncol=4)
    axes[-1, 0].set_xlabel("time [s]")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def plot_profile_positions(path: Path, result: RunResult, formation: Formation) -> None:
    """The vertical profile with the train drawn on it at t = 0 (top) and at stop (bottom):
    wagons as segments along the rail from coupler face to coupler face, locomotives black."""
    plt = _pyplot()
    x0, x1 = result.positions_start, result.positions_end
    half = formation.lengths / 2
    lo = min(x0.min(), x1.min()) - 150.0
    hi = max(x0.max(), x1.max()) + 150.0
    s = np.linspace(lo, hi, 2000)
    rail = profile_height(result.profile, s)
    locos = [i for i, v in enumerate(formation.vehicles) if v.is_locomotive]
    when = "at stop" if result.stop_time is not None else f"at t = {result.time[-1]:.1f} s"
    if result.stop_time is not None:
        when += f" (t = {result.stop_time:.1f} s, {result.stop_distance:.0f} m run)"
    fig, axes = plt.subplots(2, 1, figsize=(11, 6.5), sharex=True, sharey=True)
    panels = ((axes[0], x0, "t = 0", "tab:blue"), (axes[1], x1, when, "tab:orange"))
    for ax, x, text, colour in panels:
        ax.plot(s, rail, color="0.3", lw=1.0)
        for i in range(len(x)):
            # A small gap at each end keeps neighbouring vehicles apart in the drawing.
            xs = np.array([x[i] - half[i] * 0.94, x[i] + half[i] * 0.94])
            ax.plot(xs, profile_height(result.profile, xs), lw=5, solid_capstyle="butt",
                    color="k" if i in locos else colour)
        for i in locos:
            ax.annotate(f"loco {i + 1}", (x[i], profile_height(result.profile, x[i])),
                        xytext=(0, 10), textcoords="offset points", ha="center", fontsize=8)
        ax.axvline(result.profile["profile.change_point"], color="k", ls=":", lw=0.8)
        ax.set_ylabel("height [m]")
        ax.set_title(text, fontsize=9, loc="left")
        ax.grid(True, alpha=0.3)
    axes[1].set_xlabel(
        "track position [m] (head's front at 0 at t = 0, running towards +; dotted: grade "
        "change point)"
    )
    g1 = result.profile["profile.grade_before"] * 1e3
    g2 = result.profile["profile.grade_after"] * 1e3
    fig.suptitle(
        f"Train on the vertical profile ({g1:+g} ‰ → {g2:+g} ‰, R_vc = "
        f"{result.profile['profile.vertical_curve_radius']:g} m) — {result.spec.title}",
        fontsize=10,
    )
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def plot_brake_inputs(path: Path, result: RunResult, formation: Formation) -> None:
    plt = _pyplot()
    brake = result.spec.brake
    fig, ax = plt.subplots(figsize=(9, 5))
    if isinstance(brake, AirBrake):
        for i in air_watched_vehicles(formation):
            ax.plot(result.time, result.focus_series(f"vehicle[{i}].air.bc") / 1e3,
                    label=f"vehicle {i}")
        ax.set_xlim(0.0, min(result.time[-1], 40.0))
    elif isinstance(brake, StationCurves):
        times = np.linspace(0.0, max(brake.time[-1], 1.0), 600)
        values = np.array([brake.at(t) for t in times])
        for k, v in enumerate(brake.vehicles):
            ax.plot(times, values[:, k] / 1e3, label=f"station {k + 1} (vehicle {v})")
        ax.plot(brake.time, brake.pressures[:, 0] / 1e3, "k.", ms=3, label="CSV rows (station 1)")
    else:
        curves = synthetic_curves(formation, brake)
        n = formation.n_vehicles
        vehicles = sorted({1, n // 4, n // 2, *[i + 1 for i in formation.locomotive_indices], n})
        times = curves.time_grid(0.02, curves.end_time + 2.0)
        for i in vehicles:
            ax.plot(times, curves.at(times)[:, i - 1] / 1e3, label=f"vehicle {i}")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("brake cylinder pressure [kPa]")
    what = "computed by the FMU's air brake" if isinstance(brake, AirBrake) else "inputs"
    ax.set_title(f"Brake cylinder pressure {what}\n{result.label}", fontsize=10)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def plot_wheel_rail(path: Path, result: RunResult) -> None:
    """Q/P, ΔP/P̄ and |H| of every focused vehicle side by side (one column per vehicle, the
    same y scale in a row) so that the most loaded vehicle is seen at a glance; on the elastic
    track also the largest wheel load and the rail displacements under the wheels."""
    plt = _pyplot()
    layout = result.focus_layout
    rows = (("QP", "max Q/P"), ("dPP", "max ΔP/P̄"), ("H_kN", "max |H| [kN]"))
    first = f"v{layout[0]['vehicle']}_rail_dz_mm"
    if result.has_focus_series(first):
        rows += (
            ("P_kN", "max P [kN]"),
            ("rail_dz_mm", "max rail dz [mm]"),
            ("rail_dy_mm", "max |rail dy| [mm]"),
        )
    fig, axes = plt.subplots(
        len(rows), len(layout), figsize=(3.3 * len(layout), 2.5 * len(rows)), sharex=True,
        sharey="row",
        squeeze=False,
    )
    for c, f in enumerate(layout):
        v = f["vehicle"]
        for r, (key, label) in enumerate(rows):
            ax = axes[r, c]
            ax.plot(result.time, result.focus_series(f"v{v}_{key}"), lw=0.8)
            ax.grid(True, alpha=0.3)
            if c == 0:
                ax.set_ylabel(label)
        kind = "locomotive" if f["wheelsets"] > 4 else "wagon"
        axes[0, c].set_title(f"vehicle {v} ({kind})", fontsize=9)
        axes[-1, c].set_xlabel("time [s]")
    fig.suptitle(f"Wheel–rail quantities of the focused vehicles\n{result.label}", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def plot_sweep(path: Path, sweep: ScenarioSet, rows: list[dict]) -> None:
    """Peak coupler forces against the varied value; with the focus on also the focused
    vehicles' peak Q/P and the live couplers' peak swing angles."""
    plt = _pyplot()
    values = [r["value"] for r in rows]
    qp_keys = [k for k in rows[0] if k.endswith("max Q/P")]
    swing_keys = [k for k in rows[0] if k.endswith("max |swing| [deg]")]
    n_axes = 1 + bool(qp_keys) + bool(swing_keys)
    fig, axes = plt.subplots(n_axes, 1, figsize=(8, 4.2 * n_axes), sharex=True, squeeze=False)
    ax = axes[0, 0]
    ax.plot(values, [r["peak tension [kN]"] for r in rows], "o-", color="tab:red",
            label="peak tension")
    ax.plot(values, [r["peak compression [kN]"] for r in rows], "s-", color="tab:blue",
            label="peak compression")
    if not all(math.isnan(r["mid-loco compression [kN]"]) for r in rows):
        ax.plot(values, [r["mid-loco compression [kN]"] for r in rows], "^--",
                color="tab:purple", label="compression at the middle locomotive")
    for r in rows:
        ax.annotate(str(r["compression coupler"]), (r["value"], r["peak compression [kN]"]),
                    xytext=(3, 3), textcoords="offset points", fontsize=7, color="tab:blue")
    ax.set_ylabel("coupler force [kN]")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title(f"{sweep.title}\n(numbers: coupler of the peak compression)", fontsize=10)
    panel = 1
    for keys, suffix, ylabel in (
        (qp_keys, " max Q/P", "peak Q/P"),
        (swing_keys, " max |swing| [deg]", "peak |swing angle| [deg]"),
    ):
        if not keys:
            continue
        ax = axes[panel, 0]
        panel += 1
        for key in keys:
            name = key.replace(suffix, "")
            name = f"vehicle {name[1:]}" if name.startswith("v") else f"coupler {name[1:]}"
            ax.plot(values, [r[key] for r in rows], "o-", label=name)
        ax.set_ylabel(ylabel)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8, ncol=3)
    axes[-1, 0].set_xlabel(sweep.label or sweep.vary)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


# --------------------------------------------------------------------------------------------
# Driver
# --------------------------------------------------------------------------------------------


def write_outputs(result: RunResult, formation: Formation, out: Path) -> dict:
    """Write one scenario's files; returns its summary row."""
    out.mkdir(parents=True, exist_ok=True)
    spec = result.spec
    couplers = selected_couplers(result, formation, spec.couplers)
    couplers = sorted(set(couplers) | set(middle_locomotive_couplers(formation)))
    write_timeseries(out / "timeseries.csv", result, couplers)
    write_envelope_csv(out / "envelope.csv", result)
    write_positions(out / "positions.csv", result, formation)
    row = summary_row(result, formation)
    metadata = {
        "scenario": spec.name,
        "title": spec.title,
        "description": spec.description,
        "file": str(spec.path),
        "formation_file": str(spec.formation),
        "fmu": str(result.fmu_path),
        "fmu_guid": result.guid,
        "brake_input": spec.brake.describe(),
        "scenario_fields": spec.data,
        "fmu_parameters": result.parameters,
        "resource_overrides": [
            {"file": f, "table": t, "key": k, "value": v}
            for (f, t, k), v in spec.resource_overrides.items()
        ],
        "profile": result.profile,
        "communication_step_s": spec.step,
        "stop_time_limit_s": spec.stop_time,
        "stopped": result.stop_time is not None,
        "stopping_time_s": result.stop_time,
        "stopping_distance_m": result.stop_distance,
        "train_maxima": result.train_maxima,
        "focus_maxima": result.focus_maxima,
        "focus_peaks": {str(k): v for k, v in focus_peaks(result).items()},
        "swing_peaks_deg": {str(k): v for k, v in swing_peaks(result).items()},
        "recorded_couplers": couplers,
        "wall_time_s": result.wall_time,
        "consistency_findings": result.checks,
        "failure": result.failure,
    }
    (out / "scenario.json").write_text(json.dumps(metadata, indent=2, default=str) + "\n")
    if spec.plots:
        plot_envelope(out / "envelope.png", result, formation)
        plot_coupler_forces(out / "coupler_forces.png", result, couplers)
        plot_middle_locomotive(out / "middle_locomotive.png", result, formation)
        plot_speed_distance(out / "speed_distance.png", result)
        plot_brake_inputs(out / "brake_inputs.png", result, formation)
        plot_profile_positions(out / "profile_positions.png", result, formation)
        if result.focus_layout:
            plot_wheel_rail(out / "wheel_rail.png", result)
    return row


_FMU_OBJECTS: dict[tuple, TrainFMU] = {}


def train_fmu(path: Path, overrides: dict | None = None) -> TrainFMU:
    """One extracted FMU per path, resource overrides and process.

    Overrides ((file, table, key) -> value) are written into the extracted copy of the
    resources, which the FMU reads when it is instantiated; the .fmu file is not touched."""
    overrides = overrides or {}
    cache_key = (path, tuple(sorted(overrides.items())))
    if cache_key not in _FMU_OBJECTS:
        fmu = TrainFMU(path)
        for (file, table, key), value in overrides.items():
            target = fmu.unzipdir / "resources" / file
            try:
                text = target.read_text(encoding="utf-8")
                target.write_text(patch_toml_value(text, table, key, value), encoding="utf-8")
            except (OSError, ValueError) as err:
                raise RuntimeError(f"cannot set {file} [{table}] {key} in {path}: {err}") from err
        _FMU_OBJECTS[cache_key] = fmu
    return _FMU_OBJECTS[cache_key]


@dataclass
class Job:
    scenario: Scenario
    fmu: Path
    out: Path
    label: str
    live: bool
    keep_result: bool = False  # return the whole RunResult (large) besides the summary


def run_job(job: Job) -> dict:
    """Run and write one scenario; returns what the set-level outputs need."""
    fmu = train_fmu(job.fmu, job.scenario.resource_overrides)
    progress = Progress(job.label, job.scenario.stop_time, job.live)
    result = run_scenario(fmu, job.scenario, progress)
    row = write_outputs(result, fmu.formation, job.out)
    if result.failure is not None:
        stop = f"FAILED, {result.failure}; results up to t = {result.time[-1]:.2f} s"
    elif result.stop_time is not None:
        stop = f"stopped at {result.stop_time:.2f} s after {result.stop_distance:.1f} m"
    else:
        stop = f"NOT stopped by {result.time[-1]:.1f} s"
    tm = result.train_maxima
    progress.done(
        f"{stop}; peak tension {tm['train.max_tension'] / 1e3:.0f} kN (coupler "
        f"{tm['train.max_tension_coupler']}), compression {tm['train.max_compression'] / 1e3:.0f}"
        f" kN (coupler {tm['train.max_compression_coupler']}); {result.time[-1]:.1f} s simulated"
        f" in {result.wall_time:.1f} s wall"
    )
    return {
        "row": row,
        "formation": fmu.formation,
        "formation_name": fmu.formation.name,
        "envelope": {
            "name": job.scenario.name,
            "title": job.scenario.title,
            "label": job.scenario.title,
            "wave_speed": result.wave_speed,
            "max_tension": result.max_tension,
            "max_compression": result.max_compression,
        },
        "result": result if job.keep_result else None,
        "findings": [f"{job.scenario.name}: {c}" for c in result.checks],
        "failure": result.failure,
    }


def plan(
    sets: list[ScenarioSet], cache: FmuCache, out: Path, live: bool, keep: bool = False
) -> list[Job]:
    jobs, seen = [], set()
    total = sum(len(s.scenarios) for s in sets)
    for s in sets:
        for scenario in s.scenarios:
            if scenario.name in seen:
                raise ScenarioError(
                    s.path, None, f"scenario name {scenario.name!r} occurs twice in this run"
                )
            seen.add(scenario.name)
            folder = out / s.name / scenario.name if s.vary else out / scenario.name
            label = f"[{len(jobs) + 1}/{total}] {scenario.name}"
            fmu = cache.path_for(scenario.formation)
            jobs.append(Job(scenario, fmu, folder, label, live, keep))
    return jobs


def run_all(
    sets: list[ScenarioSet],
    cache: FmuCache,
    out: Path,
    jobs_n: int = 1,
    keep_results: bool = False,
) -> list[dict]:
    """Run every scenario of the sets, write their outputs, the sweeps' and the summary."""
    out.mkdir(parents=True, exist_ok=True)
    live = sys.stdout.isatty() and jobs_n == 1
    jobs = plan(sets, cache, out, live, keep_results)
    if jobs_n > 1:
        with ProcessPoolExecutor(max_workers=jobs_n) as pool:
            outcomes = list(pool.map(run_job, jobs))
    else:
        outcomes = [run_job(job) for job in jobs]
    by_name = {job.scenario.name: o for job, o in zip(jobs, outcomes)}

    for s in sets:
        if not s.vary:
            continue
        rows = []
        for scenario in s.scenarios:
            row = dict(by_name[scenario.name]["row"])
            rows.append({"value": scenario.sweep_value, **row})
        folder = out / s.name
        folder.mkdir(parents=True, exist_ok=True)
        with (folder / "sweep.csv").open("w", newline="") as f:
            writer = csv.DictWriter(f, fieldnames=list(rows[0]))
            writer.writeheader()
            writer.writerows(rows)
        plot_sweep(folder / "sweep.png", s, rows)
        variants = [by_name[scenario.name] for scenario in s.scenarios]
        plot_envelope_overlay(
            folder / "envelopes.png",
            [
                {**o["envelope"], "label": f"{s.vary} = {scenario.sweep_value:g}"}
                for scenario, o in zip(s.scenarios, variants)
            ],
            variants[0]["formation"],
            f"Coupler force envelopes: {s.title}",
            note="brake inputs as named in the base scenario (synthetic unless measured)",
        )
        print(f"  sweep {s.name}: wrote {folder / 'sweep.csv'}, sweep.png and envelopes.png")

    # The overlay of the single scenarios (sweeps have their own, above).
    swept = {scenario.name for s in sets if s.vary for scenario in s.scenarios}
    formations: dict[str, list[dict]] = {}
    for job, o in zip(jobs, outcomes):
        if job.scenario.name not in swept:
            formations.setdefault(o["formation_name"], []).append(o)
    for name, group in formations.items():
        if len(group) > 1:
            file = "envelopes.png" if len(formations) == 1 else f"envelopes_{name}.png"
            plot_envelope_overlay(
                out / file,
                [o["envelope"] for o in group],
                group[0]["formation"],
                f"Coupler force envelopes, emergency braking, formation {name}",
                note="brake inputs as named in each scenario (synthetic unless measured)",
            )
    table = write_summary([o["row"] for o in outcomes], out, SUMMARY_NOTE)
    print(f"\nSummary:\n{table}\n\nwrote {out / 'summary.csv'} and {out / 'summary.md'}")
    for job, o in zip(jobs, outcomes):
        if o["failure"] is not None:
            print(f"\nFAILED {job.scenario.name} ({job.scenario.path}): {o['failure']}")
    findings = [f for o in outcomes for f in o["findings"]]
    if findings:
        print("\nFMU consistency findings:")
        for finding in findings:
            print(f"  {finding}")
    return outcomes


# --------------------------------------------------------------------------------------------
# Reference results
# --------------------------------------------------------------------------------------------


def _sig(x: float) -> float:
    """10 significant digits: far below the test's tolerances, and files stay small."""
    return float(f"{x:.10g}")


def reference_record(result: RunResult, formation: Formation) -> dict:
    """What tests/python/test_reference.py holds a rerun to (SI units)."""
    stride = max(1, round(REFERENCE_INTERVAL / result.step))
    rows = np.arange(0, len(result.time), stride)
    tm = result.train_maxima
    couplers = sorted(
        set(middle_locomotive_couplers(formation))
        | {1, formation.n_couplers}
        | {int(tm["train.max_tension_coupler"]), int(tm["train.max_compression_coupler"])}
    )
    spec = result.spec
    return {
        "scenario_file": spec.path.relative_to(ROOT).as_posix(),
        "title": spec.title,
        "brake_input": spec.brake.describe(),
        "fmu_guid": result.guid,
        "communication_step_s": spec.step,
        "stopping_time_s": result.stop_time,
        "stopping_distance_m": _sig(result.stop_distance) if result.stop_time else None,
        "peak_tension_N": _sig(tm["train.max_tension"]),
        "peak_tension_coupler": int(tm["train.max_tension_coupler"]),
        "peak_compression_N": _sig(tm["train.max_compression"]),
        "peak_compression_coupler": int(tm["train.max_compression_coupler"]),
        "envelope_max_tension_N": [_sig(x) for x in result.max_tension],
        "envelope_max_compression_N": [_sig(x) for x in result.max_compression],
        "timeseries": {
            "interval_s": REFERENCE_INTERVAL,
            "time_s": [_sig(x) for x in result.time[rows]],
            "speed_m_s": [_sig(x) for x in result.speed[rows]],
            "distance_m": [_sig(x) for x in result.distance[rows]],
            "coupler_force_N": {
                str(j): [_sig(x) for x in result.forces[rows, j - 1]] for j in couplers
            },
        },
    }


REFERENCE_COLUMNS = (
    "scenario",
    "title",
    "formation",
    "peak_tension_kN",
    "tension_coupler",
    "peak_compression_kN",
    "compression_coupler",
    "stopping_distance_m",
    "stopping_time_s",
)

REFERENCE_README = """# Reference results (generated — do not edit by hand)

Emergency braking of the 2x10^4 t combined train from 80 km/h on the six line conditions of
MODEL.md §5, focus OFF (longitudinal model only), with the SYNTHETIC brake curves of
MODEL.md §10, as given by the scenario files named in each `<scenario>.json`.

Each `<scenario>.json` pins: stopping time and distance, the train's peak tension and compression
with their coupler, the max tension/compression envelope of every coupler, and time series of
speed, distance and a few coupler forces (the middle locomotive's, the end couplers, the peak
couplers) sampled every {interval} s. `summary.md` lists the headline numbers (`summary.tsv`
the same for fmu-build's documentation page); the PNG files are figures of these runs.
fmu-build packages this folder into the FMU's `extra/reference/`, and
`tests/python/test_reference.py` reruns the scenarios on the built FMU and holds them to these
files (its docstring gives the tolerances and why).

Regenerate (after an intended change of the model, and say why in the commit):

    python examples/run_scenarios.py --write-reference
"""


def write_reference(cache: FmuCache, folder: Path, set_path: Path) -> None:
    sets = load_any(set_path)
    scenarios = [s for st in sets for s in st.scenarios]
    for s in scenarios:
        if s.focus:
            raise ScenarioError(
                s.path, "focus.enabled", "reference scenarios run with the focus off", True
            )
    folder.mkdir(parents=True, exist_ok=True)
    for old in folder.glob("*.json"):
        old.unlink()
    figures = folder / "runs"
    outcomes = run_all(sets, cache, figures, keep_results=True)
    failed = [o["row"]["scenario"] for o in outcomes if o["failure"] is not None]
    if failed:
        raise RuntimeError(f"no reference written: the FMU refused a step in {failed}")
    tsv = ["\t".join(REFERENCE_COLUMNS)]
    for scenario, o in zip(scenarios, outcomes):
        record = reference_record(o["result"], o["formation"])
        (folder / f"{scenario.name}.json").write_text(json.dumps(record, indent=1) + "\n")
        stopped = record["stopping_time_s"] is not None
        cells = [
            scenario.name,
            scenario.title,
            o["formation_name"],
            f"{record['peak_tension_N'] / 1e3:.1f}",
            str(record["peak_tension_coupler"]),
            f"{record['peak_compression_N'] / 1e3:.1f}",
            str(record["peak_compression_coupler"]),
            f"{record['stopping_distance_m']:.1f}" if stopped else "not stopped",
            f"{record['stopping_time_s']:.2f}" if stopped else "not stopped",
        ]
        tsv.append("\t".join(c.replace("\t", " ") for c in cells))
    # For fmu-build's documentation page (fmu-build/src/doc.rs reads exactly these columns).
    (folder / "summary.tsv").write_text("\n".join(tsv) + "\n", encoding="utf-8")
    md = ["| " + " | ".join(REFERENCE_COLUMNS) + " |", "|" + "---|" * len(REFERENCE_COLUMNS)]
    md += ["| " + line.replace("\t", " | ") + " |" for line in tsv[1:]]
    (folder / "summary.md").write_text(
        "# Reference results: summary\n\nSYNTHETIC brake curves (MODEL.md §10), focus off; "
        "compression as a positive magnitude.\n\n" + "\n".join(md) + "\n",
        encoding="utf-8",
    )
    # Keep only the figures and tables worth shipping in the FMU.
    keep = {
        figures / "envelopes.png": folder / "envelopes_line_conditions.png",
        figures / "level" / "middle_locomotive.png": folder / "level_middle_locomotive.png",
        figures / "level" / "profile_positions.png": folder / "level_profile_positions.png",
        figures / "convex" / "profile_positions.png": folder / "convex_profile_positions.png",
        figures / "level" / "envelope.png": folder / "level_envelope.png",
    }
    for source, dest in keep.items():
        if source.is_file():
            dest.write_bytes(source.read_bytes())

    shutil.rmtree(figures)
    (folder / "README.md").write_text(REFERENCE_README.format(interval=REFERENCE_INTERVAL))
    print(f"\nwrote the reference results of {len(scenarios)} scenarios to {folder}")


# --------------------------------------------------------------------------------------------
# Command line
# --------------------------------------------------------------------------------------------


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        description="Run emergency-braking scenario files (TOML) through the HeavyHaulTrain "
        "FMU with fmpy; write CSV, PNG and a summary.",
        formatter_class=argparse.RawDescriptionHelpFormatter,
        epilog="See scenarios/README.md for the file format.",
    )
    parser.add_argument("paths", nargs="*", type=Path, help="scenario files, set files, folders")
    parser.add_argument("--fmu", type=Path, default=None,
                        help="FMU of the default formation (default: $HHT_FMU, else "
                        "$CARGO_TARGET_DIR or target/ /fmu/HeavyHaulTrain.fmu)")
    parser.add_argument("--out", type=Path, default=Path("results/scenarios"),
                        help="results folder (default: %(default)s)")
    parser.add_argument("--jobs", type=int, default=1, help="scenarios run in parallel")
    parser.add_argument("--no-build", action="store_true",
                        help="fail instead of building a missing FMU with fmu-build")
    parser.add_argument("--check", action="store_true",
                        help="only read and check the scenario files, run nothing")
    parser.add_argument("--write-reference", nargs="?", const=REFERENCE_DIR, type=Path,
                        metavar="DIR", help="run the line-condition set (or the given paths) "
                        "and write the reference results to DIR (default: reference/)")
    args = parser.parse_args(argv)
    cache = FmuCache(args.fmu or default_fmu(), build=not args.no_build)
    try:
        if args.write_reference is not None:
            if len(args.paths) > 1:
                parser.error("--write-reference takes at most one set")
            write_reference(cache, args.write_reference,
                            args.paths[0] if args.paths else LINE_CONDITIONS_SET)
            return 0
        if not args.paths:
            parser.error("give at least one scenario file, set file or folder")
        sets = [s for p in args.paths for s in load_any(p)]
        n = sum(len(s.scenarios) for s in sets)
        if args.check:
            for s in sets:
                for scenario in s.scenarios:
                    print(f"  ok  {scenario.name}: {scenario.title}")
            print(f"{n} scenarios checked")
            return 0
        print(f"Running {n} scenarios -> {args.out}")
        outcomes = run_all(sets, cache, args.out, max(1, args.jobs))
        if any(o["failure"] is not None for o in outcomes):
            return 1
    except ScenarioError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
