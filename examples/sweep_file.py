"""Sweep files: parameter and Monte-Carlo studies over scenario files, expanded into cases.

A **sweep file** (TOML, see ``scenarios/README.md``, "Sweep file") names one or more base
scenario files, scenario fields to change in all of them (``[sweep.override.<table>]``), the
swept fields with their values (lists, ranges, evenly spaced values), how they combine
(``factorial``: every combination; ``paired``: the i-th values together), Monte-Carlo draws of
further fields from named distributions with a seed, and what to keep of each case (the peaks
are always kept; chosen time series decimated; per-coupler peaks).

:func:`load_sweep` reads and checks the file and expands it into :class:`Case` objects, each a
ready :class:`scenario_file.Scenario` (every case is validated like a scenario file) with its
swept values and a stable id (a hash of the case's scenario and outputs, so that a rerun of a
grown sweep recognises the cases it has). Every problem is a :class:`ScenarioError` naming the
file, the field and the value.

Monte-Carlo draw d of the sweep uses the generator ``numpy.random.default_rng([seed, d])`` and
draws the fields in the order they are listed: every grid point gets the same draws (common
random numbers), so that differences along the grid are the swept fields' and not sampling
noise, and adding draws or grid values leaves the existing cases as they were.
"""

from __future__ import annotations

import copy
import hashlib
import itertools
import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from scenario_file import (
    RAW_PARAMETERS,
    SCHEMA,
    Scenario,
    ScenarioError,
    _deep_merge,
    _set_dotted,
    _value_tag,
    read_toml,
    scenario_from_data,
)

SWEEP_KEYS = {"title", "description", "base", "combine", "override", "replace", "fields",
              "monte_carlo", "output", "study"}
MONTE_CARLO_KEYS = {"draws", "seed", "fields"}
OUTPUT_KEYS = {"series", "series_interval_s", "couplers"}
STUDY_KEYS = {"compression_limit_kN", "tension_limit_kN"}
RANGE_KEYS = {"start", "stop", "step", "num"}
#: distribution -> (required parameters, optional parameters)
DISTRIBUTIONS = {
    "uniform": ({"low", "high"}, set()),
    "normal": ({"mean", "std"}, {"low", "high"}),
    "lognormal": ({"median", "sigma"}, set()),
    "triangular": ({"low", "mode", "high"}, set()),
    "integers": ({"low", "high"}, set()),
    "choice": ({"values"}, set()),
}
#: A truncated normal draws again while outside [low, high]; this many tries, then refuses.
TRUNCATION_TRIES = 1000
#: Sampling interval of the kept time series [s].
DEFAULT_INTERVAL = 0.5


@dataclass
class Case:
    """One run of a sweep: its scenario and the values that made it."""

    id: str  # stable: a hash of the scenario as run and the outputs kept (case_id)
    index: int  # position in the expansion (the table's order)
    name: str
    base: str  # the base scenario file's stem
    values: dict[str, Any]  # swept field -> value (grid and Monte-Carlo fields)
    draw: int | None  # Monte-Carlo draw, None without draws
    scenario: Scenario
    fmu: Path | None = None  # set by the runner (the FMU of the scenario's formation)
    fmu_digest: str = ""  # set by the runner: sha256 of that FMU file (its first 16 hex digits)


@dataclass
class Sweep:
    """A sweep file, read and expanded."""

    path: Path
    name: str
    title: str
    description: str
    combine: str
    grid_fields: list[str]  # swept fields, "base" first when there are several bases
    mc_fields: list[str]
    draws: int
    seed: int | None
    series: list[str]
    series_interval: float
    couplers: list[int]
    compression_limit: float  # N
    tension_limit: float  # N
    cases: list[Case] = field(default_factory=list)

    @property
    def swept(self) -> list[str]:
        return [*self.grid_fields, *self.mc_fields]


def _is_number(x) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)


def _check_field_name(path: Path, where: str, name) -> None:
    """A swept field is a scenario field ``table.key`` or ``parameters.<FMU name>``."""
    if not isinstance(name, str) or "." not in name:
        raise ScenarioError(path, where, "must name a scenario field as 'table.key'", name)
    table, key = name.split(".", 1)
    if table == RAW_PARAMETERS:
        return
    if table not in SCHEMA or table == "" or key not in SCHEMA[table]:
        raise ScenarioError(
            path, where, "is not a scenario field (table.key of scenarios/README.md, or "
            "parameters.<FMU parameter>)", name,
        )


def _grid_values(path: Path, name: str, spec) -> list:
    """A list, or a range table {start, stop, step} (stop included) / {start, stop, num}."""
    where = f"sweep.fields.{name}"
    if isinstance(spec, list):
        if not spec:
            raise ScenarioError(path, where, "must not be empty", spec)
        return list(spec)
    if not isinstance(spec, dict):
        raise ScenarioError(path, where, "must be a list of values or a range table", spec)
    unknown = set(spec) - RANGE_KEYS
    if unknown:
        raise ScenarioError(path, f"{where}.{sorted(unknown)[0]}",
                            f"unknown range key (known: {', '.join(sorted(RANGE_KEYS))})")
    for key in ("start", "stop"):
        if key not in spec or not _is_number(spec[key]):
            raise ScenarioError(path, f"{where}.{key}", "a range needs a number", spec.get(key))
    start, stop = float(spec["start"]), float(spec["stop"])
    if ("step" in spec) == ("num" in spec):
        raise ScenarioError(path, where, "a range takes either step or num", spec)
    if "num" in spec:
        num = spec["num"]
        if isinstance(num, bool) or not isinstance(num, int) or num < 1:
            raise ScenarioError(path, f"{where}.num", "must be a positive integer", num)
        return [float(v) for v in np.linspace(start, stop, num)]
    step = spec["step"]
    if not _is_number(step) or step <= 0 or stop < start:
        raise ScenarioError(path, f"{where}.step",
                            "must be positive, with stop >= start", step)
    n = math.floor((stop - start) / step + 1e-9) + 1
    if n > 100_000:
        raise ScenarioError(path, f"{where}.step", f"makes {n} values", step)
    # start + k * step, rounded to 12 significant digits so that 0.1 steps read as written
    return [float(f"{start + k * step:.12g}") for k in range(n)]


def _check_distribution(path: Path, name: str, spec) -> dict:
    where = f"sweep.monte_carlo.fields.{name}"
    if not isinstance(spec, dict) or "distribution" not in spec:
        raise ScenarioError(path, where, "must be a table with a distribution", spec)
    kind = spec["distribution"]
    if kind not in DISTRIBUTIONS:
        raise ScenarioError(path, f"{where}.distribution",
                            f"unknown distribution (known: {', '.join(DISTRIBUTIONS)})", kind)
    required, optional = DISTRIBUTIONS[kind]
    given = set(spec) - {"distribution"}
    for key in sorted(given - required - optional):
        raise ScenarioError(path, f"{where}.{key}", f"is not a parameter of {kind} (it takes "
                            f"{', '.join(sorted(required | optional))})")
    for key in sorted(required - given):
        raise ScenarioError(path, f"{where}.{key}", f"is required by {kind}")
    if kind == "choice":
        values = spec["values"]
        if not isinstance(values, list) or not values:
            raise ScenarioError(path, f"{where}.values", "must be a non-empty list", values)
        return spec
    for key in given:
        if not _is_number(spec[key]):
            raise ScenarioError(path, f"{where}.{key}", "must be a finite number", spec[key])
    if kind == "integers":
        for key in ("low", "high"):
            if not isinstance(spec[key], int):
                raise ScenarioError(path, f"{where}.{key}", "must be an integer", spec[key])
    for key in ("std", "sigma"):
        if key in spec and spec[key] <= 0:
            raise ScenarioError(path, f"{where}.{key}", "must be positive", spec[key])
    if kind == "lognormal" and spec["median"] <= 0:
        raise ScenarioError(path, f"{where}.median", "must be positive", spec["median"])
    low, high = spec.get("low", -math.inf), spec.get("high", math.inf)
    if not low < high:
        raise ScenarioError(path, f"{where}.high", "must exceed low", high)
    if kind == "triangular" and not low <= spec["mode"] <= high:
        raise ScenarioError(path, f"{where}.mode", "must lie in [low, high]", spec["mode"])
    return spec


def draw_value(rng: np.random.Generator, spec: dict):
    """One value of a checked distribution table (plain Python types, for TOML fields)."""
    kind = spec["distribution"]
    if kind == "uniform":
        return float(rng.uniform(spec["low"], spec["high"]))
    if kind == "normal":
        low, high = spec.get("low", -math.inf), spec.get("high", math.inf)
        for _ in range(TRUNCATION_TRIES):
            x = float(rng.normal(spec["mean"], spec["std"]))
            if low <= x <= high:
                return x
        raise ValueError(f"no draw within [{low}, {high}] in {TRUNCATION_TRIES} tries")
    if kind == "lognormal":
        return float(spec["median"] * math.exp(rng.normal(0.0, spec["sigma"])))
    if kind == "triangular":
        return float(rng.triangular(spec["low"], spec["mode"], spec["high"]))
    if kind == "integers":
        return int(rng.integers(spec["low"], spec["high"], endpoint=True))
    values = spec["values"]
    return copy.deepcopy(values[int(rng.integers(len(values)))])


def _table(path: Path, spec: dict, key: str, known: set[str]) -> dict:
    value = spec.get(key, {})
    if not isinstance(value, dict):
        raise ScenarioError(path, f"sweep.{key}", "must be a table", value)
    for sub in value:
        if sub not in known:
            raise ScenarioError(path, f"sweep.{key}.{sub}",
                                f"unknown field (known: {', '.join(sorted(known))})")
    return value


def case_id(data: dict, outputs: dict, draw: int | None) -> str:
    """A hash of everything that makes a case's row: its scenario's fields as run (base file,
    override and swept values), the outputs kept and the draw. A changed base file or override
    gives new ids, so that a resumed sweep never keeps rows of another scenario."""
    text = json.dumps({"scenario": data, "outputs": outputs, "draw": draw}, sort_keys=True)
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def load_sweep(path: Path) -> Sweep:
    """Read, check and expand a sweep file (see the module docstring)."""
    path = Path(path)
    data = read_toml(path)
    if "sweep" not in data or not isinstance(data["sweep"], dict):
        raise ScenarioError(path, "sweep", "a sweep file has a [sweep] table")
    extra = set(data) - {"sweep"}
    if extra:
        raise ScenarioError(path, sorted(extra)[0], "a sweep file holds only the [sweep] table")
    spec = data["sweep"]
    for key in spec:
        if key not in SWEEP_KEYS:
            raise ScenarioError(path, f"sweep.{key}",
                                f"unknown field (known: {', '.join(sorted(SWEEP_KEYS))})")
    for key in ("title", "description"):
        if key in spec and not isinstance(spec[key], str):
            raise ScenarioError(path, f"sweep.{key}", "must be a string", spec[key])

    bases = spec.get("base")
    if isinstance(bases, str):
        bases = [bases]
    if not isinstance(bases, list) or not bases or not all(isinstance(b, str) for b in bases):
        raise ScenarioError(path, "sweep.base", "must name a scenario file or a list of them",
                            spec.get("base"))
    base_paths = []
    for b in bases:
        target = (path.parent / b).resolve()
        if not target.is_file():
            raise ScenarioError(path, "sweep.base", "file not found", b)
        if "set" in read_toml(target):
            raise ScenarioError(path, "sweep.base", "must be a scenario file, not a set", b)
        base_paths.append(target)
    stems = [p.stem for p in base_paths]
    if len(set(stems)) != len(stems):
        raise ScenarioError(path, "sweep.base", "base files need distinct names", bases)

    combine = spec.get("combine", "factorial")
    if combine not in ("factorial", "paired"):
        raise ScenarioError(path, "sweep.combine", "must be 'factorial' or 'paired'", combine)
    override = spec.get("override", {})
    if not isinstance(override, dict):
        raise ScenarioError(path, "sweep.override", "must be a table of scenario fields", override)
    replace = spec.get("replace", [])
    if not isinstance(replace, list) or not all(isinstance(t, str) for t in replace):
        raise ScenarioError(path, "sweep.replace", "must be a list of table names", replace)
    for table in replace:
        if table not in override:
            raise ScenarioError(path, "sweep.replace", "names a table [sweep.override] does not "
                                "have", table)

    fields = spec.get("fields", {})
    if not isinstance(fields, dict):
        raise ScenarioError(path, "sweep.fields", "must be a table of field = values", fields)
    grid: dict[str, list] = {}
    for name, values in fields.items():
        _check_field_name(path, f"sweep.fields.{name}", name)
        grid[name] = _grid_values(path, name, values)

    mc = _table(path, spec, "monte_carlo", MONTE_CARLO_KEYS)
    mc_fields = mc.get("fields", {})
    if not isinstance(mc_fields, dict):
        raise ScenarioError(path, "sweep.monte_carlo.fields", "must be a table", mc_fields)
    distributions = {}
    for name, dist in mc_fields.items():
        _check_field_name(path, f"sweep.monte_carlo.fields.{name}", name)
        if name in grid:
            raise ScenarioError(path, f"sweep.monte_carlo.fields.{name}",
                                "is swept in [sweep.fields] already")
        distributions[name] = _check_distribution(path, name, dist)
    draws, seed = mc.get("draws"), mc.get("seed")
    if distributions or mc:
        if isinstance(draws, bool) or not isinstance(draws, int) or draws < 1:
            raise ScenarioError(path, "sweep.monte_carlo.draws", "must be a positive integer",
                                draws)
        if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
            raise ScenarioError(path, "sweep.monte_carlo.seed",
                                "must be a non-negative integer (draws are reproducible)", seed)
        if not distributions:
            raise ScenarioError(path, "sweep.monte_carlo.fields", "names no field to draw")

    output = _table(path, spec, "output", OUTPUT_KEYS)
    series = output.get("series", [])
    if not isinstance(series, list) or not all(isinstance(s, str) and s for s in series):
        raise ScenarioError(path, "sweep.output.series", "must be a list of FMU variable names",
                            series)
    interval = output.get("series_interval_s", DEFAULT_INTERVAL)
    if not _is_number(interval) or interval <= 0:
        raise ScenarioError(path, "sweep.output.series_interval_s", "must be positive", interval)
    couplers = output.get("couplers", [])
    if not isinstance(couplers, list) or not all(
        isinstance(j, int) and not isinstance(j, bool) and j >= 1 for j in couplers
    ):
        raise ScenarioError(path, "sweep.output.couplers",
                            "must be a list of coupler indices (1, 2, ...)", couplers)
    study = _table(path, spec, "study", STUDY_KEYS)
    limits = {}
    for key in STUDY_KEYS:
        value = study.get(key, 2250.0)
        if not _is_number(value) or value <= 0:
            raise ScenarioError(path, f"sweep.study.{key}", "must be positive", value)
        limits[key] = float(value) * 1e3

    axes: list[tuple[str, list]] = []
    if len(base_paths) > 1:
        axes.append(("base", stems))
    axes += list(grid.items())
    if combine == "paired" and axes:
        lengths = {name: len(values) for name, values in axes}
        if len(set(lengths.values())) > 1:
            name = next(n for n, k in lengths.items() if k != lengths[axes[0][0]])
            raise ScenarioError(
                path, f"sweep.fields.{name}" if name != "base" else "sweep.base",
                f"paired fields need equal lengths: {lengths}", lengths[name],
            )
        points = list(zip(*(values for _, values in axes)))
    else:
        points = list(itertools.product(*(values for _, values in axes)))
    names = [name for name, _ in axes]

    sweep = Sweep(
        path=path,
        name=path.stem,
        title=spec.get("title", path.stem),
        description=spec.get("description", ""),
        combine=combine,
        grid_fields=names,
        mc_fields=list(distributions),
        draws=draws if distributions else 0,
        seed=seed if distributions else None,
        series=list(series),
        series_interval=float(interval),
        couplers=list(couplers),
        compression_limit=limits["compression_limit_kN"],
        tension_limit=limits["tension_limit_kN"],
    )
    draw_values: list[dict] = [{}]
    if distributions:
        draw_values = []
        for d in range(draws):
            rng = np.random.default_rng([seed, d])
            try:
                draw_values.append({n: draw_value(rng, s) for n, s in distributions.items()})
            except ValueError as err:
                raise ScenarioError(path, "sweep.monte_carlo.fields", f"draw {d}: {err}") from err

    base_data = {}
    for p in base_paths:
        # A replaced table (e.g. [brake] for another input kind) drops the base's fields.
        data = {k: v for k, v in read_toml(p).items() if k not in replace}
        base_data[p.stem] = _deep_merge(data, override)
    outputs = {"series": sweep.series, "couplers": sweep.couplers}
    for point in points:
        grid_values = dict(zip(names, point))
        base_stem = grid_values.get("base", stems[0])
        base_path = base_paths[stems.index(base_stem)]
        for d, drawn in enumerate(draw_values):
            values = {k: v for k, v in grid_values.items() if k != "base"}
            values.update(drawn)
            variant = copy.deepcopy(base_data[base_stem])
            for name, value in values.items():
                table, key = name.split(".", 1)
                if table == RAW_PARAMETERS:
                    variant.setdefault(RAW_PARAMETERS, {})[key] = value
                else:
                    _set_dotted(variant, name, value)
            # The series are kept at the sweep's interval (validated against the step).
            _set_dotted(variant, "output.timeseries_interval_s", sweep.series_interval)
            _set_dotted(variant, "output.plots", False)
            tag = "_".join(
                [base_stem] + [f"{n.split('.')[-1]}_{_value_tag(v)}" for n, v in grid_values.items()
                               if n != "base"] + ([f"draw{d}"] if distributions else [])
            )
            draw = d if distributions else None
            try:
                scenario = scenario_from_data(base_path, variant, tag)
            except ScenarioError as err:
                bad = err.field if err.field in values else None
                where = (f"sweep.monte_carlo.fields.{bad}" if bad in distributions
                         else f"sweep.fields.{bad}" if bad else "sweep.override")
                raise ScenarioError(path, where, f"case {tag}: {err}",
                                    values.get(bad)) from err
            sweep.cases.append(
                Case(
                    id=case_id(variant, outputs, draw),
                    index=len(sweep.cases),
                    name=tag,
                    base=base_stem,
                    values=values,
                    draw=draw,
                    scenario=scenario,
                )
            )
    ids = [c.id for c in sweep.cases]
    if len(set(ids)) != len(ids):
        raise ScenarioError(path, "sweep.fields", "two cases have the same values")
    return sweep
