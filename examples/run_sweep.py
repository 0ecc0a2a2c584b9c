"""Run a sweep file (parameter and Monte-Carlo studies) of the HeavyHaulTrain FMU on Dask.

The sweep file (``scenarios/README.md``, "Sweep file"; read by ``sweep_file.py``) is expanded
into cases; each case is one FMU instance run by ``run_scenarios.run_scenario`` in a Dask
worker — a ``LocalCluster`` with one single-threaded worker process per core by default, or
the cluster behind ``--scheduler ADDRESS`` — while a progress line counts the cases done. The
results go to one table, ``<out>/results.parquet``: one row per case with its swept values, its
status (``ok``; ``failed``: the FMU refused a step, results up to there; ``error``: the case
did not run, e.g. a value outside the FMU's range) and error text, the train's peak tension and
compression with the coupler, where it sat in the train and when it occurred, stopping time and
distance, the peaks of chosen couplers, every coupler's envelope and the chosen time series
decimated (list columns). A failing case does not stop the others. The table is rewritten
(atomically) every few seconds and at the end, and a rerun skips the cases it holds (the same
case id, i.e. scenario and outputs, run by the same FMU file: its sha256), failed ones too
unless ``--retry-failed``: an interrupted sweep resumes.

Why Parquet and not CSV: the table must hold floats exactly (a resumed or parallel sweep
equals the serial one bit for bit, which a decimal CSV would only approximate), typed columns
(integers, booleans, strings, NaN for a case without a result) and the per-case envelopes and
time series as list columns in the same row; pandas reads it back in one call
(``pandas.read_parquet``). ``summary.csv`` beside it repeats the scalar columns for a
spreadsheet.

At the end the runner writes, from the table: ``peaks.png`` (peak compression and tension
against each swept field), ``exceedance.png`` (the fraction of cases whose peak exceeds a
force, with the sweep's limit marked) and ``worst_envelope.png`` (the envelope of the case
with the largest compression, over the band of all cases).

Usage::

    python examples/run_sweep.py scenarios/sweeps/air_radio_delay.toml --out results/sweeps
    python examples/run_sweep.py SWEEP --workers 2                  # LocalCluster of 2
    python examples/run_sweep.py SWEEP --scheduler tcp://host:8786  # an existing cluster
    python examples/run_sweep.py SWEEP --serial                     # in this process, no Dask
"""

from __future__ import annotations

import argparse
import hashlib
import math
import os
import socket
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

from run_scenarios import (  # noqa: E402
    FmuCache,
    _pyplot,
    default_fmu,
    output_rows,
    run_scenario,
    summary_row,
    train_fmu,
)
from scenario_file import ScenarioError  # noqa: E402
from sweep_file import Case, Sweep, load_sweep  # noqa: E402

EXAMPLES = Path(__file__).resolve().parent
TABLE = "results.parquet"
#: Columns that differ from one run to the next (everything else is reproducible bit for bit).
TIMING_COLUMNS = ("wall_s", "worker")
#: summary_row's columns as the table names them (the others it has are per scenario file).
SUMMARY_COLUMNS = {
    "peak tension [kN]": "peak_tension_kN",
    "tension coupler": "peak_tension_coupler",
    "peak compression [kN]": "peak_compression_kN",
    "compression coupler": "peak_compression_coupler",
    "mid-loco compression [kN]": "mid_loco_compression_kN",
    "stopping distance [m]": "stopping_distance_m",
    "stopping time [s]": "stopping_time_s",
    "simulated [s]": "simulated_s",
}
SUMMARY_DROPPED = {"scenario", "title", "formation", "v0 [km/h]", "wall [s]", "FMU refused a step"}
#: Series taken from what run_scenario records anyway (the rest are recorded on request).
BUILT_IN_SERIES = {"train.speed": "speed", "train.distance": "distance"}
FLUSH_SECONDS = 5.0


# --------------------------------------------------------------------------------------------
# One case (runs in a worker)
# --------------------------------------------------------------------------------------------


def _coupler_of(name: str) -> int | None:
    if name.startswith("coupler[") and name.endswith("].force"):
        return int(name[len("coupler["):-len("].force")])
    return None


def _peak(result, j: int, sign: float) -> dict:
    """When and where coupler j's recorded force was largest in tension (sign +1) or
    compression (-1): the communication point, and the coupler's distance behind the head's
    front at t = 0 (between the centres of vehicles j and j + 1)."""
    k = int(np.argmax(sign * result.forces[:, j - 1]))
    x = 0.5 * (result.positions_start[j - 1] + result.positions_start[j])
    return {"time_s": float(result.time[k]), "from_head_m": float(-x)}


def case_columns(case: Case) -> dict:
    row = {"case": case.id, "name": case.name, "base": case.base}
    if case.draw is not None:
        row["draw"] = case.draw
    row.update(case.values)
    return row


def run_case(case: Case, series: list[str], couplers: list[int]) -> dict:
    """Run one case; returns its table row. Never raises for a bad case: its status and error
    say what went wrong."""
    started = time.perf_counter()
    row = case_columns(case)
    row.update({"status": "ok", "error": "", "fmu_sha256": case.fmu_digest, "fmu_guid": ""})
    try:
        fmu = train_fmu(case.fmu, case.scenario.resource_overrides)
        row["fmu_guid"] = fmu.guid
        for j in couplers + [c for c in map(_coupler_of, series) if c is not None]:
            if not 1 <= j <= fmu.n_couplers:
                raise ScenarioError(case.scenario.path, "sweep.output", f"coupler {j} beyond "
                                    f"the train's {fmu.n_couplers}", j)
        record = tuple(s for s in series if _coupler_of(s) is None and s not in BUILT_IN_SERIES)
        result = run_scenario(fmu, case.scenario, record=record)
        if result.failure is not None:
            row["status"], row["error"] = "failed", result.failure
        summary = summary_row(result, fmu.formation)
        for key, value in summary.items():
            if key not in SUMMARY_DROPPED:
                row[SUMMARY_COLUMNS.get(key, key)] = math.nan if value is None else value
        for kind, sign in (("tension", 1.0), ("compression", -1.0)):
            where = _peak(result, int(row[f"peak_{kind}_coupler"]), sign)
            row[f"peak_{kind}_time_s"] = where["time_s"]
            row[f"peak_{kind}_from_head_m"] = where["from_head_m"]
        for j in couplers:
            row[f"coupler_{j}_max_tension_kN"] = float(result.max_tension[j - 1]) / 1e3
            row[f"coupler_{j}_max_tension_time_s"] = _peak(result, j, 1.0)["time_s"]
            row[f"coupler_{j}_max_compression_kN"] = float(result.max_compression[j - 1]) / 1e3
            row[f"coupler_{j}_max_compression_time_s"] = _peak(result, j, -1.0)["time_s"]
        row["envelope_max_tension_kN"] = (result.max_tension / 1e3).tolist()
        row["envelope_max_compression_kN"] = (result.max_compression / 1e3).tolist()
        if series:
            rows = output_rows(result)
            row["series_time_s"] = result.time[rows].tolist()
            for name in series:
                j = _coupler_of(name)
                if j is not None:
                    values = result.forces[rows, j - 1]
                elif name in BUILT_IN_SERIES:
                    values = getattr(result, BUILT_IN_SERIES[name])[rows]
                else:
                    values = result.focus_series(name)[rows]
                row[f"series:{name}"] = values.tolist()
    except Exception as err:  # noqa: BLE001 - a bad case is recorded, the sweep goes on
        row["status"], row["error"] = "error", f"{type(err).__name__}: {err}"
    row["wall_s"] = time.perf_counter() - started
    row["worker"] = _worker_name()
    return row


def _worker_name() -> str:
    try:
        from distributed import get_worker

        return str(get_worker().name)
    except (ImportError, ValueError):
        return f"serial@{socket.gethostname()}:{os.getpid()}"


def _error_row(case: Case, err: BaseException) -> dict:
    """The row of a case whose task itself failed (e.g. its worker died)."""
    row = case_columns(case)
    row.update({"status": "error", "error": f"{type(err).__name__}: {err}",
                "fmu_sha256": case.fmu_digest, "fmu_guid": "", "wall_s": math.nan, "worker": ""})
    return row


# --------------------------------------------------------------------------------------------
# The table
# --------------------------------------------------------------------------------------------


def read_table(path: Path):
    import pandas as pd

    return pd.read_parquet(path) if path.is_file() else None


def make_table(sweep: Sweep, new_rows: list[dict], old):
    """The table: the sweep's cases in expansion order (new rows replace old ones), then the
    old rows of cases the sweep no longer has (kept, not plotted)."""
    import pandas as pd

    by_id = {}
    if old is not None:
        for record in old.to_dict("records"):
            by_id[record["case"]] = record
    for row in new_rows:
        by_id[row["case"]] = row
    ordered = [by_id.pop(c.id) for c in sweep.cases if c.id in by_id]
    ordered += list(by_id.values())
    return pd.DataFrame.from_records(ordered)


def write_table(table, out: Path) -> None:
    """Parquet, written to a temporary file and renamed: a reader never sees half a table."""
    path = out / TABLE
    tmp = path.with_name(f".{TABLE}.tmp")
    table.to_parquet(tmp, index=False)
    os.replace(tmp, path)


def fmu_digest(path: Path) -> str:
    """The FMU file's sha256 (16 hex digits). Not its guid: fmu-build derives the guid from the
    variables and the formation, so a changed model with the same variables keeps it."""
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()[:16]


def done_ids(old, cases: list[Case], retry_failed: bool) -> set[str]:
    """The cases the table holds already, run by the same FMU file (failed ones too, unless
    retried)."""
    if old is None or old.empty:
        return set()
    keep = set()
    wanted = {c.id: c.fmu_digest for c in cases}
    for case, digest, status in zip(old["case"], old["fmu_sha256"], old["status"]):
        if wanted.get(case) == digest and (status == "ok" or not retry_failed):
            keep.add(case)
    return keep


# --------------------------------------------------------------------------------------------
# Running
# --------------------------------------------------------------------------------------------


class SweepProgress:
    """Cases done of all, failures, elapsed and remaining time; one line per case in a log, a
    line redrawn in place on a terminal."""

    def __init__(self, total: int, live: bool):
        self.total, self.live = total, live
        self.done = self.failed = 0
        self.started = time.perf_counter()

    def __call__(self, row: dict) -> None:
        self.done += 1
        self.failed += row["status"] != "ok"
        elapsed = time.perf_counter() - self.started
        eta = elapsed / self.done * (self.total - self.done)
        if row["status"] == "ok":
            what = (f"compression {row['peak_compression_kN']:.0f} kN (coupler "
                    f"{row['peak_compression_coupler']}, {row['peak_compression_time_s']:.1f} s),"
                    f" tension {row['peak_tension_kN']:.0f} kN")
        else:
            what = f"{row['status'].upper()}: {row['error'][:160]}"
        line = (f"[{self.done}/{self.total}] {elapsed:6.1f} s, ~{eta:5.0f} s left, "
                f"{self.failed} failed | {row['name']}: {what}")
        if self.live:
            print(f"\r{line[:150]:<150}", end="", flush=True)
        else:
            print(f"  {line}", flush=True)

    def close(self) -> None:
        if self.live:
            print(flush=True)


def _setup_workers(client, fmus: set[Path]) -> None:
    """Workers import the examples' modules from this checkout and must see the FMUs; the
    scheduler unpickles the tasks (the cases), so it needs the modules too."""
    try:
        client.run_on_scheduler(exec, "import sweep_file, run_sweep")
    except ImportError as err:
        raise RuntimeError(
            f"the Dask scheduler cannot import the sweep's modules ({err}): start it and the "
            f"workers from the project's environment with PYTHONPATH={EXAMPLES}"
        ) from err
    client.run(exec, f"import sys\nif {str(EXAMPLES)!r} not in sys.path: "
                     f"sys.path.insert(0, {str(EXAMPLES)!r})")
    for fmu in fmus:
        seen = client.run(os.path.isfile, str(fmu))
        blind = [w for w, ok in seen.items() if not ok]
        if blind:
            raise RuntimeError(f"workers {blind} cannot see {fmu}: run them on a file system "
                               "that holds the project and its FMUs at the same paths")


def _case_function():
    """run_case as an attribute of the module run_sweep (also when this file is __main__),
    so that Dask sends workers a reference to it, not its pickled code."""
    import run_sweep

    return run_sweep.run_case


def execute(
    sweep: Sweep,
    cases: list[Case],
    on_row,
    scheduler: str | None = None,
    workers: int | None = None,
    serial: bool = False,
) -> list[dict]:
    """Run the cases (in this process, on a LocalCluster, or on the cluster at `scheduler`);
    ``on_row(row)`` is called as each finishes. Returns the rows in completion order."""
    rows: list[dict] = []
    if serial or not cases:
        for case in cases:
            row = run_case(case, sweep.series, sweep.couplers)
            rows.append(row)
            on_row(row)
        return rows

    from distributed import Client, LocalCluster, as_completed

    cluster = None
    if scheduler:
        client = Client(scheduler)
    else:
        n = workers or len(os.sched_getaffinity(0))
        cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True,
                               dashboard_address=None)
        client = Client(cluster)
    try:
        _setup_workers(client, {c.fmu for c in cases})
        function = _case_function()
        futures = {
            client.submit(function, case, sweep.series, sweep.couplers, pure=False): case
            for case in cases
        }
        for future in as_completed(futures):
            try:
                row = future.result()
            except Exception as err:  # noqa: BLE001 - e.g. KilledWorker: record it, go on
                row = _error_row(futures[future], err)
            rows.append(row)
            on_row(row)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    return rows


def run_sweep(
    sweep: Sweep,
    cache: FmuCache,
    out: Path,
    scheduler: str | None = None,
    workers: int | None = None,
    serial: bool = False,
    retry_failed: bool = False,
    plots: bool = True,
):
    """Run the sweep's cases not yet in ``out/results.parquet``; returns the table."""
    out.mkdir(parents=True, exist_ok=True)
    digests = {}
    for case in sweep.cases:
        case.fmu = cache.path_for(case.scenario.formation)
        if case.fmu not in digests:
            digests[case.fmu] = fmu_digest(case.fmu)
        case.fmu_digest = digests[case.fmu]
    old = read_table(out / TABLE)
    skip = done_ids(old, sweep.cases, retry_failed)
    todo = [c for c in sweep.cases if c.id not in skip]
    where = "serially" if serial else (f"on {scheduler}" if scheduler else "on a LocalCluster")
    print(f"Sweep {sweep.name}: {len(sweep.cases)} cases, {len(skip)} in {out / TABLE} already,"
          f" {len(todo)} to run {where}", flush=True)

    new_rows: list[dict] = []
    progress = SweepProgress(len(todo), sys.stdout.isatty())
    last_flush = [time.perf_counter()]

    def on_row(row: dict) -> None:
        new_rows.append(row)
        progress(row)
        if time.perf_counter() - last_flush[0] > FLUSH_SECONDS:
            write_table(make_table(sweep, new_rows, old), out)
            last_flush[0] = time.perf_counter()

    try:
        execute(sweep, todo, on_row, scheduler, workers, serial)
    finally:
        progress.close()
        table = make_table(sweep, new_rows, old)
        if len(table):
            write_table(table, out)
    current = table[table["case"].isin([c.id for c in sweep.cases])]
    scalar = [c for c in table.columns if not (c.startswith(("series", "envelope_")))]
    table[scalar].to_csv(out / "summary.csv", index=False)
    bad = current[current["status"] != "ok"]
    print(f"wrote {out / TABLE} ({len(table)} rows) and summary.csv; "
          f"{len(current) - len(bad)} of {len(sweep.cases)} cases ok")
    for name, status, error in zip(bad["name"], bad["status"], bad["error"]):
        print(f"  {status.upper()} {name}: {error}")
    if plots:
        write_plots(sweep, current, out)
    return table


# --------------------------------------------------------------------------------------------
# Study plots
# --------------------------------------------------------------------------------------------


def _group_field(sweep: Sweep, field: str, table) -> str | None:
    """Another swept grid field with few values to draw one line per value (base first)."""
    for other in sweep.grid_fields:
        if other != field and 1 < table[other].nunique() <= 10:
            return other
    return None


def _sortable(values) -> bool:
    return all(isinstance(v, (int, float, np.integer, np.floating)) and not isinstance(v, bool)
               for v in values)


def plot_peaks(path: Path, sweep: Sweep, table) -> None:
    """Peak compression (top) and tension (bottom) against each swept field."""
    plt = _pyplot()
    fields = sweep.swept or ["base"]
    fig, axes = plt.subplots(2, len(fields), figsize=(5.2 * len(fields) + 1.5, 8.2),
                             squeeze=False)
    for c, field in enumerate(fields):
        group = _group_field(sweep, field, table)
        groups = [(None, table)] if group is None else [
            (g, table[table[group] == g]) for g in dict.fromkeys(table[group])
        ]
        categories = list(dict.fromkeys(table[field]))
        numeric = _sortable(categories)
        for r, (kind, limit) in enumerate((("compression", sweep.compression_limit),
                                           ("tension", sweep.tension_limit))):
            ax = axes[r, c]
            for g, part in groups:
                x = part[field].to_numpy()
                y = part[f"peak_{kind}_kN"].to_numpy(dtype=float)
                if numeric:
                    order = np.argsort(x, kind="stable")
                    x, y = x[order].astype(float), y[order]
                else:
                    x = np.array([categories.index(v) for v in x], dtype=float)
                style = "o-" if (sweep.combine == "factorial" and not sweep.mc_fields) else "o"
                ax.plot(x, y, style, ms=4, lw=1.0, label=None if g is None else str(g))
            if not numeric:
                ax.set_xticks(range(len(categories)), [str(v) for v in categories],
                              rotation=30, ha="right", fontsize=8)
            ax.axhline(limit / 1e3, color="k", ls="--", lw=0.8)
            ax.set_ylabel(f"peak {kind} [kN]")
            ax.grid(True, alpha=0.3)
            if group is not None and r == 0:
                ax.legend(fontsize=7, title=group, title_fontsize=7)
        axes[1, c].set_xlabel(field)
    fig.suptitle(f"{sweep.title}: peak coupler forces of {len(table)} cases (dashed: the "
                 "study's limit)", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def plot_exceedance(path: Path, sweep: Sweep, table) -> None:
    """The fraction of cases whose peak exceeds a force, against the force."""
    plt = _pyplot()
    group = sweep.grid_fields[0] if sweep.grid_fields else None
    if group is not None and not 1 < table[group].nunique() <= 8:
        group = None
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.8))
    for ax, (kind, limit) in zip(axes, (("compression", sweep.compression_limit),
                                        ("tension", sweep.tension_limit))):
        parts = [("all cases", table)]
        if group is not None:
            parts += [(f"{group} = {g}", table[table[group] == g])
                      for g in dict.fromkeys(table[group])]
        for label, part in parts:
            peaks = np.sort(part[f"peak_{kind}_kN"].to_numpy(dtype=float))
            if not len(peaks):
                continue
            above = 1.0 - np.arange(1, len(peaks) + 1) / len(peaks)
            p = float(np.mean(peaks > limit / 1e3))
            lw, colour = (2.0, "k") if label == "all cases" else (1.0, None)
            ax.step(np.r_[peaks[0], peaks], np.r_[1.0, above], where="post", lw=lw,
                    color=colour, label=f"{label} (P = {p:.2f} at the limit)")
        ax.axvline(limit / 1e3, color="tab:red", ls="--", lw=1.0)
        ax.set_xlabel(f"peak {kind} F [kN] (dashed: limit {limit / 1e3:g} kN)")
        ax.set_ylabel("fraction of cases with a peak > F")
        ax.set_ylim(-0.02, 1.02)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7)
    kind = "Monte-Carlo draws" if sweep.mc_fields else "cases of the grid"
    fig.suptitle(f"{sweep.title}: exceedance of the peak forces over {len(table)} {kind}",
                 fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def plot_worst_envelope(path: Path, sweep: Sweep, table) -> None:
    """The envelope of the case with the largest peak compression (and of the one with the
    largest tension), over the band that all cases' envelopes span."""
    plt = _pyplot()
    tension = np.stack(table["envelope_max_tension_kN"].to_numpy())
    compression = np.stack(table["envelope_max_compression_kN"].to_numpy())
    j = np.arange(1, tension.shape[1] + 1)
    worst_c = int(np.argmax(table["peak_compression_kN"].to_numpy(dtype=float)))
    worst_t = int(np.argmax(table["peak_tension_kN"].to_numpy(dtype=float)))
    fig, ax = plt.subplots(figsize=(11, 5.5))
    ax.fill_between(j, tension.min(axis=0), tension.max(axis=0), color="tab:red", alpha=0.15,
                    label=f"max tension, band of all {len(table)} cases")
    ax.fill_between(j, -compression.max(axis=0), -compression.min(axis=0), color="tab:blue",
                    alpha=0.15, label="max compression (−), band of all cases")

    def describe(k: int) -> str:
        row = table.iloc[k]
        values = ", ".join(f"{f} = {row[f]:g}" if isinstance(row[f], float) else f"{f} = {row[f]}"
                           for f in sweep.swept if f in row)
        return f"{row['name']}" + (f" ({values})" if values else "")

    ax.plot(j, -compression[worst_c], color="tab:blue", lw=1.4,
            label=f"worst compression: {describe(worst_c)}")
    ax.plot(j, tension[worst_c], color="tab:red", lw=1.4, label="its max tension")
    if worst_t != worst_c:
        ax.plot(j, tension[worst_t], color="tab:orange", lw=1.0, ls="--",
                label=f"worst tension: {describe(worst_t)}")
    ax.axhline(-sweep.compression_limit / 1e3, color="k", ls=":", lw=0.8)
    ax.axhline(sweep.tension_limit / 1e3, color="k", ls=":", lw=0.8)
    ax.axhline(0.0, color="k", lw=0.6)
    ax.set_xlabel("coupler index (from the head)")
    ax.set_ylabel("coupler force [kN] (tension +; dotted: limits)")
    ax.set_xlim(1, len(j))
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7, loc="lower left")
    ax.set_title(f"{sweep.title}: the worst case's coupler force envelope", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def write_plots(sweep: Sweep, table, out: Path) -> None:
    ok = table[table["status"] == "ok"]
    if ok.empty:
        print("  no case ran to a result: no plots")
        return
    plot_peaks(out / "peaks.png", sweep, ok)
    plot_exceedance(out / "exceedance.png", sweep, ok)
    plot_worst_envelope(out / "worst_envelope.png", sweep, ok)
    print(f"  wrote {out / 'peaks.png'}, exceedance.png and worst_envelope.png")


# --------------------------------------------------------------------------------------------
# Command line
# --------------------------------------------------------------------------------------------


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        description="Run a sweep file (parameter / Monte-Carlo study) of the HeavyHaulTrain FMU "
        "on Dask; write results.parquet and the study plots.",
        epilog="See scenarios/README.md (Sweep file) for the format.",
    )
    parser.add_argument("sweep", type=Path, help="sweep file (TOML with a [sweep] table)")
    parser.add_argument("--out", type=Path, default=None,
                        help="results folder (default: results/sweeps/<sweep name>)")
    parser.add_argument("--fmu", type=Path, default=None,
                        help="FMU of the default formation (default: as run_scenarios.py)")
    parser.add_argument("--scheduler", default=None, metavar="ADDRESS",
                        help="an existing Dask scheduler (e.g. tcp://host:8786) instead of a "
                        "LocalCluster; its workers must see this checkout at the same path")
    parser.add_argument("--workers", type=int, default=None,
                        help="LocalCluster workers (default: one per core)")
    parser.add_argument("--serial", action="store_true",
                        help="run the cases one after the other in this process, without Dask")
    parser.add_argument("--retry-failed", action="store_true",
                        help="run again the cases that the table holds as failed")
    parser.add_argument("--no-build", action="store_true",
                        help="fail instead of building a missing FMU with fmu-build")
    parser.add_argument("--no-plots", action="store_true", help="write only the table")
    parser.add_argument("--check", action="store_true",
                        help="only read the sweep file and list its cases")
    args = parser.parse_args(argv)
    if args.workers is not None and args.workers < 1:
        parser.error("--workers must be at least 1")
    try:
        sweep = load_sweep(args.sweep)
        if args.check:
            for case in sweep.cases:
                print(f"  ok  {case.name}")
            print(f"{len(sweep.cases)} cases checked")
            return 0
        out = args.out or Path("results/sweeps") / sweep.name
        cache = FmuCache(args.fmu or default_fmu(), build=not args.no_build)
        table = run_sweep(sweep, cache, out, args.scheduler, args.workers, args.serial,
                          args.retry_failed, plots=not args.no_plots)
    except (ScenarioError, RuntimeError, FileNotFoundError) as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    current = table[table["case"].isin([c.id for c in sweep.cases])]
    return 0 if (current["status"] == "ok").all() else 1


if __name__ == "__main__":
    sys.exit(main())
