"""Scenario files of the emergency-braking studies: reading, checking, expanding sets.

A **scenario file** (TOML, see ``scenarios/README.md``) describes one run of the FMU: which
formation, the built-in line condition, the brake input (the synthetic curves of MODEL.md §10
with their parameters, measured curves at the brake stations from a CSV, or the FMU's built-in
air brake of BRAKE.md with its handle, radio and EOT settings), the initial speed,
coupler and wheel–rail parameters, the 3D focus, the run length and what to write. Values carry
their unit in the key (``grade_before_permille``, ``initial_speed_kmh``, ``slack_mm``) because a
brake engineer reads ‰, km/h and mm; :class:`Scenario` holds them converted to the FMU's SI.

A **set file** has a ``[set]`` table: either a list of scenario files (``scenarios = [...]``)
or a sweep (``base``, ``vary``, ``values``) that makes one variant of a base scenario per value.
A folder stands for every ``*.toml`` in it.

Every problem is reported as a :class:`ScenarioError` naming the file, the field and the value.
"""

from __future__ import annotations

import copy
import csv
import math
import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
FORMATIONS_DIR = ROOT / "resources" / "formations"
DEFAULT_FORMATION = "combined_2x10kt"

PERMILLE = 1e-3
KMH = 1 / 3.6
KPA = 1e3
MM = 1e-3
KN_PER_MM = 1e6


class ScenarioError(ValueError):
    """A bad scenario or set file: the message names the file, the field and the value."""

    def __init__(self, path: Path | str, field_name: str | None, message: str, value: Any = None):
        where = f"{path}"
        if field_name is not None:
            where += f": field '{field_name}'"
            if value is not None:
                where += f" = {value!r}"
        super().__init__(f"{where}: {message}")
        self.path = Path(path)
        self.field = field_name
        self.value = value


# --------------------------------------------------------------------------------------------
# Schema: table -> key -> (kind, check); kinds are "number", "integer", "bool", "string",
# "couplers" (a list of positive integers). Checks return an error text or None.
# --------------------------------------------------------------------------------------------


def _positive(x):
    return None if x > 0 else "must be positive"


def _non_negative(x):
    return None if x >= 0 else "must not be negative"


def _fraction(x):
    return None if 0 <= x <= 1 else "must lie in [0, 1]"


def _grade(x):
    return None if abs(x) <= 50 else "must lie within ±50 ‰ (the FMU's limit)"


def _brake_input(x):
    return None if x in BRAKE_INPUTS else "must be 'synthetic', 'stations' or 'air'"


def _handle(x):
    return None if x in AIR_HANDLES else f"must be one of {', '.join(map(repr, AIR_HANDLES))}"


BRAKE_INPUTS = ("synthetic", "stations", "air")
#: The lead locomotive's handle positions a scenario can start from -> loco[1].brake_handle.
AIR_HANDLES = {"emergency": 4, "service": 3}
#: [brake] fields of each input kind ("radio_delay_s" is the synthetic curves' and the air
#: brake's: the delay of the remote locomotives in both).
SYNTHETIC_FIELDS = {"wave_speed_m_s", "radio_delay_s", "jump_fraction", "jump_time_s",
                    "rise_time_s", "p_max_wagon_kPa", "p_max_loco_kPa"}
STATION_FIELDS = {"csv"}
AIR_FIELDS = {"handle", "service_reduction_kPa", "radio_delay_s", "radio_lost", "eot_vent",
              "eot_delay_s", "regulated_pressure_kPa", "switch_pressure_kPa",
              "switch_scatter_kPa", "scatter_seed"}


SCHEMA: dict[str, dict[str, tuple[str, Any]]] = {
    "": {
        "title": ("string", None),
        "description": ("string", None),
        "formation": ("string", None),
    },
    "line": {
        "grade_before_permille": ("number", _grade),
        "grade_after_permille": ("number", _grade),
        "change_point_m": ("number", None),
        "vertical_curve_radius_m": ("number", _positive),
    },
    "brake": {
        "input": ("string", _brake_input),
        "wave_speed_m_s": ("number", _positive),
        "radio_delay_s": ("number", _non_negative),
        "jump_fraction": ("number", _fraction),
        "jump_time_s": ("number", _positive),
        "rise_time_s": ("number", _positive),
        "p_max_wagon_kPa": ("number", _positive),
        "p_max_loco_kPa": ("number", _positive),
        "csv": ("string", None),
        "handle": ("string", _handle),
        "service_reduction_kPa": ("number", _positive),
        "radio_lost": ("bool", None),
        "eot_vent": ("bool", None),
        "eot_delay_s": ("number", _non_negative),
        "regulated_pressure_kPa": ("number", _positive),
        "switch_pressure_kPa": ("number", _positive),
        "switch_scatter_kPa": ("number", _non_negative),
        "scatter_seed": ("integer", _non_negative),
        "shoe_friction_scale": ("number", _non_negative),
    },
    "train": {
        "initial_speed_kmh": ("number", _non_negative),
    },
    "coupler": {
        "slack_mm": ("number", _non_negative),
        "switching_speed_m_s": ("number", _positive),
        "chassis_stiffness_kN_mm": ("number", _positive),
        "loco_free_swing_deg": ("number", _positive),
    },
    "focus": {
        "enabled": ("bool", None),
        "irregularities": ("bool", None),
        "irregularity_scale": ("number", _non_negative),
        "elastic_track": ("bool", None),
        "wheel_rail_friction": ("number", _positive),
    },
    "run": {
        "stop_time_s": ("number", _positive),
        "communication_step_s": ("number", _positive),
        "solver_step_s": ("number", _positive),
    },
    "output": {
        "couplers": ("couplers", None),
        "timeseries_interval_s": ("number", _positive),
        "plots": ("bool", None),
    },
}
#: Free table of raw FMU parameters by FMI name (SI units), for what the schema does not name.
RAW_PARAMETERS = "parameters"

#: Scenario field -> (FMU parameter, factor from the file's unit to SI).
FIELD_TO_PARAMETER = {
    "line.grade_before_permille": ("profile.grade_before", PERMILLE),
    "line.grade_after_permille": ("profile.grade_after", PERMILLE),
    "line.change_point_m": ("profile.change_point", 1.0),
    "line.vertical_curve_radius_m": ("profile.vertical_curve_radius", 1.0),
    "brake.shoe_friction_scale": ("brake.shoe_friction_scale", 1.0),
    "train.initial_speed_kmh": ("v0", KMH),
    "coupler.slack_mm": ("coupler.slack", MM),
    "coupler.switching_speed_m_s": ("coupler.switching_speed", 1.0),
    "coupler.chassis_stiffness_kN_mm": ("coupler.chassis_stiffness", KN_PER_MM),
    "focus.enabled": ("focus.enabled", None),
    "focus.irregularities": ("irregularity.enabled", None),
    "focus.irregularity_scale": ("irregularity.scale", 1.0),
    "focus.elastic_track": ("track.elastic", None),
    "focus.wheel_rail_friction": ("wheel_rail.friction", 1.0),
    "run.solver_step_s": ("solver.step_size", 1.0),
}

#: With brake.input = "air": scenario field -> (FMU parameter of the air brake, factor to SI).
AIR_FIELD_TO_PARAMETER = {
    "brake.radio_delay_s": ("air.radio_delay", 1.0),
    "brake.radio_lost": ("air.radio_lost", None),
    "brake.eot_delay_s": ("air.eot_delay", 1.0),
    "brake.regulated_pressure_kPa": ("air.regulated_pressure", KPA),
    "brake.switch_pressure_kPa": ("air.switch_pressure", KPA),
    "brake.switch_scatter_kPa": ("air.switch_scatter", KPA),
    "brake.scatter_seed": ("air.scatter_seed", None),
}


#: Scenario fields that the FMU has no parameter for but reads from a resource file when it is
#: instantiated: field -> (table, key) in the formation's 3D coupler file
#: (resources/vehicles_3d/<[focus] couplers>.toml). The runner writes the value into the
#: extracted FMU's copy of that file before instantiating, so the FMU file itself is unchanged.
COUPLER_3D_FIELDS = {
    "coupler.loco_free_swing_deg": ("locomotive", "free_angle"),
}


def _check_value(path: Path, name: str, kind: str, check, value):
    if kind == "number":
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ScenarioError(path, name, "must be a number", value)
        if not math.isfinite(value):
            raise ScenarioError(path, name, "must be finite", value)
    elif kind == "integer":
        if isinstance(value, bool) or not isinstance(value, int):
            raise ScenarioError(path, name, "must be an integer", value)
    elif kind == "bool":
        if not isinstance(value, bool):
            raise ScenarioError(path, name, "must be true or false", value)
    elif kind == "string":
        if not isinstance(value, str):
            raise ScenarioError(path, name, "must be a string", value)
    elif kind == "couplers":
        if not isinstance(value, list) or not all(
            isinstance(j, int) and not isinstance(j, bool) and j >= 1 for j in value
        ):
            raise ScenarioError(path, name, "must be a list of coupler indices (1, 2, ...)", value)
    if check is not None:
        problem = check(value)
        if problem:
            raise ScenarioError(path, name, problem, value)


def validate(path: Path, data: dict) -> None:
    """Refuse unknown tables and keys, wrong types and out-of-range values."""
    for key, value in data.items():
        if key == RAW_PARAMETERS:
            if not isinstance(value, dict):
                raise ScenarioError(path, key, "must be a table of FMU parameter = value", value)
            for name, raw in value.items():
                if isinstance(raw, bool) or isinstance(raw, (int, float)):
                    continue
                raise ScenarioError(path, f"{key}.{name}", "must be a number or a boolean", raw)
            continue
        if key in SCHEMA and key != "":
            if not isinstance(value, dict):
                raise ScenarioError(path, key, "must be a table", value)
            for sub, sub_value in value.items():
                if sub not in SCHEMA[key]:
                    known = ", ".join(SCHEMA[key])
                    raise ScenarioError(
                        path, f"{key}.{sub}", f"unknown field (known in [{key}]: {known})"
                    )
                kind, check = SCHEMA[key][sub]
                _check_value(path, f"{key}.{sub}", kind, check, sub_value)
        elif key in SCHEMA[""]:
            kind, check = SCHEMA[""][key]
            _check_value(path, key, kind, check, value)
        else:
            known = ", ".join([*SCHEMA[""], *(k for k in SCHEMA if k), RAW_PARAMETERS])
            raise ScenarioError(path, key, f"unknown field (known at the top level: {known})")
    brake = data.get("brake", {})
    kind = brake.get("input", "synthetic")
    own = {"synthetic": SYNTHETIC_FIELDS, "stations": STATION_FIELDS, "air": AIR_FIELDS}[kind]
    owners = (("synthetic", "the synthetic curves", SYNTHETIC_FIELDS),
              ("stations", "the station curves", STATION_FIELDS),
              ("air", "the air brake", AIR_FIELDS))
    for key in brake:
        if key in ("input", "shoe_friction_scale") or key in own:
            continue
        other, what = next((k, w) for k, w, f in owners if key in f)
        raise ScenarioError(
            path, f"brake.{key}", f"belongs to {what} (brake.input = '{other}'), not to "
            f"brake.input = '{kind}'", brake[key],
        )
    if kind == "stations" and "csv" not in brake:
        raise ScenarioError(path, "brake.csv", "is required when brake.input = 'stations'")
    if "service_reduction_kPa" in brake and brake.get("handle", "emergency") != "service":
        raise ScenarioError(
            path, "brake.service_reduction_kPa", "acts only with brake.handle = 'service'",
            brake["service_reduction_kPa"],
        )
    if "eot_delay_s" in brake and not brake.get("eot_vent", False):
        raise ScenarioError(
            path, "brake.eot_delay_s", "acts only with brake.eot_vent = true", brake["eot_delay_s"]
        )


# --------------------------------------------------------------------------------------------
# Scenarios
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class SyntheticBrake:
    """The synthetic emergency curves of MODEL.md §10 (SI units)."""

    wave_speed: float = 250.0
    radio_delay: float = 0.5
    jump_fraction: float = 0.40
    jump_time: float = 1.5
    rise_time: float = 10.0
    p_max_wagon: float = 420e3
    p_max_loco: float = 450e3

    def describe(self) -> str:
        return (
            f"SYNTHETIC curves (MODEL.md §10): wave {self.wave_speed:g} m/s, radio delay "
            f"{self.radio_delay:g} s, {self.jump_fraction * 100:g} % in {self.jump_time:g} s, "
            f"max in +{self.rise_time:g} s"
        )


@dataclass(frozen=True)
class StationCurves:
    """Measured brake-cylinder pressures at stations: vehicle indices and a time table (Pa).

    The CSV has a column ``time_s`` and one column per station named ``vehicle_<i>_kPa`` (the
    vehicle the pressure was measured on, 1-based from the head), rows in increasing time;
    lines starting with ``#`` are comments. Between rows the pressure is interpolated linearly,
    after the last row it is held."""

    path: Path
    vehicles: tuple[int, ...]
    time: np.ndarray
    pressures: np.ndarray  # (n_times, n_stations) Pa

    def at(self, t: float) -> np.ndarray:
        return np.array(
            [np.interp(t, self.time, self.pressures[:, k]) for k in range(len(self.vehicles))]
        )

    def describe(self) -> str:
        return f"measured curves at stations {list(self.vehicles)} from {self.path.name}"


def load_station_csv(path: Path, scenario_path: Path) -> StationCurves:
    field_name = "brake.csv"
    if not path.is_file():
        raise ScenarioError(scenario_path, field_name, "file not found", str(path))
    with path.open(newline="", encoding="utf-8") as f:
        # Lines starting with '#' are comments (where the curves came from, units, ...).
        rows = [row for row in csv.reader(f) if row and not row[0].lstrip().startswith("#")]
    if not rows or rows[0][:1] != ["time_s"]:
        raise ScenarioError(
            scenario_path, field_name, "the CSV's first column must be 'time_s'", str(path)
        )
    header = rows[0]
    vehicles = []
    for name in header[1:]:
        parts = name.split("_")
        if len(parts) != 3 or parts[0] != "vehicle" or parts[2] != "kPa" or not parts[1].isdigit():
            raise ScenarioError(
                scenario_path,
                field_name,
                f"column {name!r} of {path.name}: station columns are named vehicle_<i>_kPa",
            )
        vehicles.append(int(parts[1]))
    if not vehicles:
        raise ScenarioError(scenario_path, field_name, f"{path.name} has no station column")
    if sorted(set(vehicles)) != vehicles:
        raise ScenarioError(
            scenario_path,
            field_name,
            f"{path.name}: station vehicles must increase along the train, got {vehicles}",
        )
    try:
        table = np.array([[float(x) for x in row] for row in rows[1:] if row], dtype=float)
    except ValueError as err:
        raise ScenarioError(scenario_path, field_name, f"{path.name}: {err}") from err
    if table.ndim != 2 or table.shape[0] < 1 or table.shape[1] != len(header):
        raise ScenarioError(scenario_path, field_name, f"{path.name}: ragged or empty table")
    if not np.all(np.isfinite(table)) or np.any(table[:, 1:] < 0):
        raise ScenarioError(
            scenario_path, field_name, f"{path.name}: values must be finite, pressures >= 0"
        )
    if np.any(np.diff(table[:, 0]) <= 0):
        raise ScenarioError(scenario_path, field_name, f"{path.name}: time_s must increase")
    return StationCurves(path, tuple(vehicles), table[:, 0], table[:, 1:] * KPA)


@dataclass(frozen=True)
class AirBrake:
    """The FMU's built-in air brake (brake.source = 3, BRAKE.md): the lead's handle from t = 0
    and the remotes following by radio. The air brake's FMU parameters are in
    :attr:`Scenario.parameters`; this holds the inputs set at initialization and a label."""

    handle: str = "emergency"
    service_reduction: float | None = None  # Pa; None: the FMU's start value
    eot_vent: bool = False
    radio_delay: float | None = None  # s, for the label; None: the FMU's default
    radio_lost: bool = False

    def inputs(self) -> dict[str, float | int | bool]:
        """The air brake's inputs at initialization (FMI names; the handle acts at t = 0)."""
        values: dict[str, float | int | bool] = {"loco[1].brake_handle": AIR_HANDLES[self.handle]}
        if self.service_reduction is not None:
            values["loco[1].service_reduction"] = self.service_reduction
        if self.eot_vent:
            values["brake.eot_vent"] = True
        return values

    def describe(self) -> str:
        text = f"built-in AIR BRAKE (BRAKE.md): {self.handle}"
        if self.service_reduction is not None:
            text += f" with a {self.service_reduction / KPA:g} kPa reduction"
        if self.radio_lost:
            text += ", radio LOST"
        else:
            delay = "FMU default" if self.radio_delay is None else f"{self.radio_delay:g} s"
            text += f", radio delay {delay}"
        return text + (", EOT vent" if self.eot_vent else "")


@dataclass
class Scenario:
    """One run, ready for the runner (SI units)."""

    name: str
    path: Path  # the file it came from (a set file for sweep variants)
    title: str
    description: str
    formation: Path  # formation .toml
    parameters: dict[str, float | bool]  # FMU parameters (besides brake/profile sources)
    parameter_fields: dict[str, str]  # FMU parameter -> the scenario field that set it
    brake: SyntheticBrake | StationCurves | AirBrake
    stop_time: float = 150.0
    step: float = 0.01
    couplers: tuple[int, ...] = ()
    timeseries_interval: float = 0.1
    plots: bool = True
    focus: bool = False
    #: (resource file below resources/, table, key) -> value, written into the FMU's resources
    resource_overrides: dict[tuple[str, str, str], float] = field(default_factory=dict)
    data: dict = field(default_factory=dict)  # the file's tables as read (for scenario.json)
    sweep_value: float | None = None  # set by a sweep

    @property
    def uses_stations(self) -> bool:
        return isinstance(self.brake, StationCurves)

    @property
    def uses_air_brake(self) -> bool:
        return isinstance(self.brake, AirBrake)


def _resolve_formation(path: Path, value: str) -> Path:
    """A formation name (resources/formations/<name>.toml) or a path relative to the file."""
    candidates = [FORMATIONS_DIR / f"{value}.toml", (path.parent / value)]
    for candidate in candidates:
        if candidate.is_file():
            return candidate.resolve()
    known = ", ".join(sorted(p.stem for p in FORMATIONS_DIR.glob("*.toml")))
    raise ScenarioError(
        path, "formation", f"no such formation (shipped: {known}, or a path to a .toml)", value
    )


def scenario_from_data(path: Path, data: dict, name: str) -> Scenario:
    validate(path, data)
    get = lambda table, key, default=None: data.get(table, {}).get(key, default)  # noqa: E731

    parameters: dict[str, float | bool] = {}
    fields: dict[str, str] = {}
    mapping = dict(FIELD_TO_PARAMETER)
    if get("brake", "input", "synthetic") == "air":
        mapping.update(AIR_FIELD_TO_PARAMETER)
    for dotted, (parameter, factor) in mapping.items():
        table, key = dotted.split(".")
        if key in data.get(table, {}):
            value = data[table][key]
            parameters[parameter] = value if factor is None else value * factor
            fields[parameter] = dotted
    for parameter, value in data.get(RAW_PARAMETERS, {}).items():
        if parameter in parameters:
            raise ScenarioError(
                path,
                f"{RAW_PARAMETERS}.{parameter}",
                f"is set already by the field '{fields[parameter]}'",
            )
        if parameter in ("brake.source", "profile.source"):
            raise ScenarioError(
                path,
                f"{RAW_PARAMETERS}.{parameter}",
                "is chosen by the runner from [brake] input and [line]",
            )
        parameters[parameter] = value
        fields[parameter] = f"{RAW_PARAMETERS}.{parameter}"

    if get("brake", "input", "synthetic") == "stations":
        csv_path = (path.parent / get("brake", "csv")).resolve()
        brake: SyntheticBrake | StationCurves | AirBrake = load_station_csv(csv_path, path)
    elif get("brake", "input") == "air":
        reduction = get("brake", "service_reduction_kPa")
        brake = AirBrake(
            handle=get("brake", "handle", "emergency"),
            service_reduction=None if reduction is None else reduction * KPA,
            eot_vent=get("brake", "eot_vent", False),
            radio_delay=get("brake", "radio_delay_s"),
            radio_lost=get("brake", "radio_lost", False),
        )
    else:
        defaults = SyntheticBrake()
        brake = SyntheticBrake(
            wave_speed=get("brake", "wave_speed_m_s", defaults.wave_speed),
            radio_delay=get("brake", "radio_delay_s", defaults.radio_delay),
            jump_fraction=get("brake", "jump_fraction", defaults.jump_fraction),
            jump_time=get("brake", "jump_time_s", defaults.jump_time),
            rise_time=get("brake", "rise_time_s", defaults.rise_time),
            p_max_wagon=get("brake", "p_max_wagon_kPa", defaults.p_max_wagon / KPA) * KPA,
            p_max_loco=get("brake", "p_max_loco_kPa", defaults.p_max_loco / KPA) * KPA,
        )

    formation = _resolve_formation(path, data.get("formation", DEFAULT_FORMATION))
    overrides = {}
    for dotted, (table_name, key_name) in COUPLER_3D_FIELDS.items():
        table, key = dotted.split(".")
        if key not in data.get(table, {}):
            continue
        value = data[table][key]
        if not get("focus", "enabled", False):
            raise ScenarioError(
                path, dotted, "acts only in the 3D focused vehicles: set focus.enabled = true",
                value,
            )
        couplers = tomllib.loads(formation.read_text(encoding="utf-8")).get("focus", {}).get(
            "couplers"
        )
        if not couplers:
            raise ScenarioError(
                path, dotted, f"formation {formation.stem} has no 3D couplers ([focus] couplers)",
                value,
            )
        overrides[(f"vehicles_3d/{couplers}.toml", table_name, key_name)] = float(value)

    step = get("run", "communication_step_s", 0.01)
    stop_time = get("run", "stop_time_s", 150.0)
    if step > stop_time:
        raise ScenarioError(path, "run.communication_step_s", "exceeds run.stop_time_s", step)
    interval = get("output", "timeseries_interval_s", 0.1)
    if interval < step * (1 - 1e-9):
        raise ScenarioError(
            path,
            "output.timeseries_interval_s",
            f"is shorter than the communication step {step:g} s",
            interval,
        )
    return Scenario(
        name=name,
        path=path,
        title=data.get("title", name),
        description=data.get("description", ""),
        formation=formation,
        parameters=parameters,
        parameter_fields=fields,
        brake=brake,
        stop_time=stop_time,
        step=step,
        couplers=tuple(get("output", "couplers", [])),
        timeseries_interval=interval,
        plots=get("output", "plots", True),
        focus=bool(get("focus", "enabled", False)),
        resource_overrides=overrides,
        data=data,
    )


def read_toml(path: Path) -> dict:
    try:
        return tomllib.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError as err:
        raise ScenarioError(path, None, "file not found") from err
    except tomllib.TOMLDecodeError as err:
        raise ScenarioError(path, None, f"not valid TOML: {err}") from err


def load_scenario(path: Path) -> Scenario:
    path = Path(path)
    return scenario_from_data(path, read_toml(path), path.stem)


# --------------------------------------------------------------------------------------------
# Sets
# --------------------------------------------------------------------------------------------


@dataclass
class ScenarioSet:
    """Scenarios run together; a sweep also knows the varied field and its values."""

    name: str
    title: str
    path: Path
    scenarios: list[Scenario]
    vary: str | None = None  # "table.key" of the scenario field varied by a sweep
    label: str | None = None  # axis label of the varied value


def _set_dotted(data: dict, dotted: str, value) -> None:
    parts = dotted.split(".")
    table = data
    for part in parts[:-1]:
        table = table.setdefault(part, {})
    table[parts[-1]] = value


def _value_tag(value) -> str:
    text = f"{value:g}" if isinstance(value, float) else str(value)
    return text.replace("-", "m").replace(".", "p").replace("+", "")


def _deep_merge(base: dict, override: dict) -> dict:
    merged = copy.deepcopy(base)
    for key, value in override.items():
        if isinstance(value, dict) and isinstance(merged.get(key), dict):
            merged[key] = _deep_merge(merged[key], value)
        else:
            merged[key] = copy.deepcopy(value)
    return merged


SET_KEYS = {"title", "scenarios", "base", "vary", "values", "label", "override", "suffix"}


def load_set(path: Path, data: dict) -> ScenarioSet:
    spec = data["set"]
    if not isinstance(spec, dict):
        raise ScenarioError(path, "set", "must be a table")
    extra = set(data) - {"set"}
    if extra:
        raise ScenarioError(path, sorted(extra)[0], "a set file holds only the [set] table")
    for key in spec:
        if key not in SET_KEYS:
            raise ScenarioError(
                path, f"set.{key}", f"unknown field (known: {', '.join(sorted(SET_KEYS))})"
            )
    title = spec.get("title", path.stem)
    if "scenarios" in spec:
        if any(k in spec for k in ("base", "vary", "values")):
            raise ScenarioError(path, "set.scenarios", "a list set has no base/vary/values")
        files = spec["scenarios"]
        if not isinstance(files, list) or not all(isinstance(f, str) for f in files) or not files:
            raise ScenarioError(path, "set.scenarios", "must be a list of file names", files)
        override = spec.get("override", {})
        suffix = spec.get("suffix", "")
        if not isinstance(override, dict):
            raise ScenarioError(path, "set.override", "must be a table of scenario fields")
        if not isinstance(suffix, str) or (override and not suffix):
            # Overridden copies need their own names beside the files' own runs.
            raise ScenarioError(path, "set.suffix", "a list set with an override needs a suffix")
        scenarios = []
        for name in files:
            target = (path.parent / name).resolve()
            if not target.is_file():
                raise ScenarioError(path, "set.scenarios", "file not found", name)
            if not override:
                scenarios.append(load_scenario(target))
                continue
            data = _deep_merge(read_toml(target), override)
            try:
                scenario = scenario_from_data(target, data, target.stem + suffix)
            except ScenarioError as err:
                raise ScenarioError(path, "set.override", f"applied to {name}: {err}") from err
            scenarios.append(scenario)
        return ScenarioSet(path.stem, title, path, scenarios)

    for key in ("base", "vary", "values"):
        if key not in spec:
            raise ScenarioError(path, f"set.{key}", "is required in a sweep (or give scenarios)")
    base_path = (path.parent / spec["base"]).resolve()
    if not base_path.is_file():
        raise ScenarioError(path, "set.base", "file not found", spec["base"])
    base = read_toml(base_path)
    if "set" in base:
        raise ScenarioError(path, "set.base", "must be a scenario file, not a set", spec["base"])
    override = spec.get("override", {})
    if not isinstance(override, dict):
        raise ScenarioError(path, "set.override", "must be a table of scenario fields", override)
    base = _deep_merge(base, override)
    vary = spec["vary"]
    if not isinstance(vary, str) or vary.count(".") != 1:
        raise ScenarioError(path, "set.vary", "must name a scenario field as 'table.key'", vary)
    table, key = vary.split(".")
    if table not in SCHEMA or key not in SCHEMA[table] or SCHEMA[table][key][0] != "number":
        if table != RAW_PARAMETERS:
            raise ScenarioError(path, "set.vary", "is not a numeric scenario field", vary)
    values = spec["values"]
    if (
        not isinstance(values, list)
        or not values
        or not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in values)
    ):
        raise ScenarioError(path, "set.values", "must be a non-empty list of numbers", values)
    scenarios = []
    for value in values:
        variant = copy.deepcopy(base)
        _set_dotted(variant, vary, value)
        variant["title"] = f"{base.get('title', base_path.stem)}, {vary} = {value:g}"
        name = f"{path.stem}_{_value_tag(value)}"
        try:
            scenario = scenario_from_data(base_path, variant, name)
        except ScenarioError as err:
            # Name the set and the value that made the variant bad, not only the base file.
            raise ScenarioError(path, "set.values", f"variant {vary} = {value}: {err}", value)
        scenario.path = path
        scenario.sweep_value = float(value)
        scenarios.append(scenario)
    return ScenarioSet(path.stem, title, path, scenarios, vary=vary, label=spec.get("label", vary))


def load_any(path: Path) -> list[ScenarioSet]:
    """A scenario file (a set of one), a set file, or a folder (each *.toml in it, sorted)."""
    path = Path(path)
    if path.is_dir():
        files = sorted(path.glob("*.toml"))
        if not files:
            raise ScenarioError(path, None, "the folder holds no *.toml scenario or set file")
        return [s for f in files for s in load_any(f)]
    data = read_toml(path)
    if "sweep" in data:
        raise ScenarioError(path, "sweep", "this is a sweep file: run it with "
                            "examples/run_sweep.py (scenarios/README.md, Sweep file)")
    if "set" in data:
        return [load_set(path, data)]
    scenario = scenario_from_data(path, data, path.stem)
    return [ScenarioSet(path.stem, scenario.title, path, [scenario])]


def patch_toml_value(text: str, table: str, key: str, value: float) -> str:
    """``text`` with the value of ``key`` in ``[table]`` replaced (its comment kept).

    A line-based edit, so that the rest of the file stays as written; the key must occur
    exactly once in the table, as ``key = number``."""
    lines = text.splitlines(keepends=True)
    current, hits = None, []
    for i, line in enumerate(lines):
        stripped = line.strip()
        if stripped.startswith("[") and not stripped.startswith("[["):
            current = stripped.split("]")[0].strip("[ ")
        elif current == table and stripped.split("=")[0].strip() == key and "=" in stripped:
            hits.append(i)
    if len(hits) != 1:
        raise ValueError(f"[{table}] {key} occurs {len(hits)} times, expected once")
    line = lines[hits[0]]
    head, _, rest = line.partition("=")
    comment = rest[rest.index("#"):].rstrip("\n") if "#" in rest else ""
    old = rest.split("#")[0].strip()
    try:
        float(old)
    except ValueError as err:
        raise ValueError(f"[{table}] {key} = {old!r} is not a number") from err
    new = f"{head.rstrip()} = {value!r}"
    if comment:
        new = f"{new.ljust(len(head) + 2 + len(old))} {comment}"
    lines[hits[0]] = new + "\n"
    patched = "".join(lines)
    if tomllib.loads(patched)[table][key] != value:
        raise ValueError(f"[{table}] {key}: the edit did not take")
    return patched
