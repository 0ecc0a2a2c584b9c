"""Sweeps (examples/sweep_file.py, examples/run_sweep.py): a bad sweep file is refused naming
the field; expansion (factorial, paired, ranges, Monte-Carlo draws) is as documented; a
LocalCluster of 2 workers gives the serial run's table bit for bit, a failing case among them
recorded with its error; a rerun skips what the table holds. Runs are 4 simulated seconds of
the longitudinal train with the built-in air brake (focus off)."""

from __future__ import annotations

import math
import struct
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

import run_sweep
from run_scenarios import FmuCache
from scenario_file import ROOT, ScenarioError, load_any
from sweep_file import load_sweep

LEVEL = ROOT / "scenarios" / "line_conditions" / "level.toml"
CONVEX = ROOT / "scenarios" / "line_conditions" / "convex.toml"


def _write(path: Path, text: str) -> Path:
    path.write_text(text, encoding="utf-8")
    return path


def _sweep(tmp_path: Path, body: str, name: str = "sw") -> Path:
    """A sweep of the level line with the air brake, 4 s; ``body``'s lines up to its first
    table go into [sweep] itself."""
    top, tables = (body, "") if "[" not in body.split("\n")[0] else ("", body)
    if top and "\n[" in top:
        top, rest = top.split("\n[", 1)
        top, tables = top + "\n", "[" + rest
    head = (f'[sweep]\nbase = "{LEVEL}"\nreplace = ["brake"]\n{top}'
            '[sweep.override.brake]\ninput = "air"\n[sweep.override.run]\nstop_time_s = 4.0\n')
    return _write(tmp_path / f"{name}.toml", head + tables)


def test_every_shipped_sweep_reads():
    files = sorted((ROOT / "scenarios" / "sweeps").glob("*.toml"))
    assert files
    for f in files:
        sweep = load_sweep(f)
        assert sweep.cases and all(c.scenario.uses_air_brake for c in sweep.cases)
    quick = load_sweep(ROOT / "scenarios" / "sweeps" / "air_radio_delay_quick.toml")
    assert len(quick.cases) == 18
    assert {c.base for c in quick.cases} == {
        "level", "convex", "concave", "ramp_up_4", "ramp_down_4", "ramp_down_12"
    }


@pytest.mark.parametrize(
    "body, field, fragment",
    [
        ('[sweep.fields]\n"brake.radio_delay" = [1.0]\n', "sweep.fields.brake.radio_delay",
         "not a scenario field"),
        ('[sweep.fields]\n"brake.radio_delay_s" = []\n', "sweep.fields.brake.radio_delay_s",
         "empty"),
        ('[sweep.fields]\n"brake.radio_delay_s" = [1.0, -2.0]\n',
         "sweep.fields.brake.radio_delay_s", "must not be negative"),
        ('[sweep.fields]\n"brake.radio_delay_s" = {start = 0.0, stop = 2.0}\n',
         "sweep.fields.brake.radio_delay_s", "either step or num"),
        ('[sweep.fields]\n"brake.radio_delay_s" = {start = 0.0, stop = 2.0, num = 0}\n',
         "sweep.fields.brake.radio_delay_s.num", "positive integer"),
        ('combine = "zip"\n', "sweep.combine", "'factorial' or 'paired'"),
        ('colour = "red"\n', "sweep.colour", "unknown field"),
        ('[sweep.monte_carlo]\ndraws = 4\n[sweep.monte_carlo.fields]\n'
         '"coupler.slack_mm" = {distribution = "uniform", low = 10.0, high = 30.0}\n',
         "sweep.monte_carlo.seed", "reproducible"),
        ('[sweep.monte_carlo]\ndraws = 4\nseed = 1\n[sweep.monte_carlo.fields]\n'
         '"coupler.slack_mm" = {distribution = "gamma", k = 2.0}\n',
         "sweep.monte_carlo.fields.coupler.slack_mm.distribution", "unknown distribution"),
        ('[sweep.monte_carlo]\ndraws = 4\nseed = 1\n[sweep.monte_carlo.fields]\n'
         '"coupler.slack_mm" = {distribution = "normal", mean = 19.0}\n',
         "sweep.monte_carlo.fields.coupler.slack_mm.std", "required by normal"),
        ('[sweep.monte_carlo]\ndraws = 4\nseed = 1\n[sweep.monte_carlo.fields]\n'
         '"coupler.slack_mm" = {distribution = "normal", mean = 19.0, std = 30.0}\n',
         "sweep.monte_carlo.fields.coupler.slack_mm", "must not be negative"),
        ('[sweep.output]\nseries = "train.speed"\n', "sweep.output.series", "list"),
        ('[sweep.study]\ncompression_limit_kN = -1.0\n', "sweep.study.compression_limit_kN",
         "positive"),
    ],
)
def test_a_bad_sweep_file_is_refused_naming_the_field(tmp_path, body, field, fragment):
    path = _sweep(tmp_path, body)
    with pytest.raises(ScenarioError) as info:
        load_sweep(path)
    message = str(info.value)
    assert str(path) in message
    assert f"field '{field}'" in message, message
    assert fragment in message, message


def test_paired_fields_need_equal_lengths_and_override_mixing_inputs_is_refused(tmp_path):
    path = _sweep(tmp_path, 'combine = "paired"\n[sweep.fields]\n"brake.radio_delay_s" = [0, 1]\n'
                  '"coupler.slack_mm" = [10.0, 20.0, 30.0]\n')
    with pytest.raises(ScenarioError, match=r"field 'sweep.fields.coupler.slack_mm'.*equal"):
        load_sweep(path)
    # Without replace, the base's synthetic-curve fields meet input = "air": refused.
    text = path.read_text().replace('replace = ["brake"]\n', "")
    _write(path, text.replace('combine = "paired"\n', "").replace("[10.0, 20.0, 30.0]", "[10.0]"))
    with pytest.raises(ScenarioError, match=r"field 'sweep.override'.*wave_speed_m_s"):
        load_sweep(path)


def test_expansion_factorial_paired_ranges_and_reproducible_draws(tmp_path):
    sweep = load_sweep(_write(
        tmp_path / "f.toml",
        f'[sweep]\nbase = ["{LEVEL}", "{CONVEX}"]\nreplace = ["brake"]\n'
        '[sweep.override.brake]\ninput = "air"\n'
        '[sweep.fields]\n"brake.radio_delay_s" = {start = 0.0, stop = 0.3, step = 0.1}\n'
        '[sweep.monte_carlo]\ndraws = 3\nseed = 7\n[sweep.monte_carlo.fields]\n'
        '"brake.switch_scatter_kPa" = {distribution = "uniform", low = 0.0, high = 30.0}\n'
        '"brake.scatter_seed" = {distribution = "integers", low = 0, high = 1000}\n',
    ))
    assert sweep.grid_fields == ["base", "brake.radio_delay_s"]
    assert len(sweep.cases) == 2 * 4 * 3
    assert sorted({c.values["brake.radio_delay_s"] for c in sweep.cases}) == [0.0, 0.1, 0.2, 0.3]
    first = sweep.cases[0].scenario
    assert first.parameters["air.radio_delay"] == 0.0
    assert first.parameters["air.switch_scatter"] == pytest.approx(
        sweep.cases[0].values["brake.switch_scatter_kPa"] * 1e3
    )
    draws = {(c.draw, c.values["brake.switch_scatter_kPa"], c.values["brake.scatter_seed"])
             for c in sweep.cases}
    assert len(draws) == 3  # common random numbers: draw d is the same at every grid point
    again = load_sweep(sweep.path)
    assert [c.id for c in again.cases] == [c.id for c in sweep.cases]
    assert [c.values for c in again.cases] == [c.values for c in sweep.cases]
    rng = np.random.default_rng([7, 1])
    assert sweep.cases[1].values["brake.switch_scatter_kPa"] == rng.uniform(0.0, 30.0)

    paired = load_sweep(_sweep(tmp_path, 'combine = "paired"\n[sweep.fields]\n'
                               '"brake.radio_delay_s" = [0.0, 2.0]\n'
                               '"coupler.slack_mm" = [10.0, 20.0]\n', "paired"))
    assert [(c.values["brake.radio_delay_s"], c.values["coupler.slack_mm"])
            for c in paired.cases] == [(0.0, 10.0), (2.0, 20.0)]
    with pytest.raises(ScenarioError, match="run it with examples/run_sweep.py"):
        load_any(paired.path)


def _bits(value):
    """A cell as bytes/values compared exactly (floats by their bits, NaN included)."""
    if isinstance(value, (list, np.ndarray)):
        return np.asarray(value, dtype=float).tobytes()
    if isinstance(value, (float, np.floating)):
        return struct.pack("<d", float(value))
    return value


def _assert_same_table(a: pd.DataFrame, b: pd.DataFrame) -> None:
    a = a.drop(columns=list(run_sweep.TIMING_COLUMNS))
    b = b.drop(columns=list(run_sweep.TIMING_COLUMNS))
    assert list(a.columns) == list(b.columns)
    assert len(a) == len(b)
    for column in a.columns:
        for i, (x, y) in enumerate(zip(a[column], b[column])):
            assert _bits(x) == _bits(y), f"{column}, row {i}: {x!r} != {y!r}"


SMALL = ('[sweep.fields]\n"brake.radio_delay_s" = [0.0, 2.0, 12.0]\n'
         '"coupler.slack_mm" = [10.0, 30.0]\n'
         '[sweep.output]\nseries = ["coupler[107].force", "train.speed", "vehicle[108].air.bc"]\n'
         'series_interval_s = 0.5\ncouplers = [107]\n')


def test_a_local_cluster_of_two_gives_the_serial_table_and_records_the_failing_case(
    fmu_path, tmp_path
):
    sweep_path = _sweep(tmp_path, SMALL)
    cache = FmuCache(fmu_path, build=False)
    serial = run_sweep.run_sweep(load_sweep(sweep_path), cache, tmp_path / "serial",
                                 serial=True, plots=False)
    dask = run_sweep.run_sweep(load_sweep(sweep_path), cache, tmp_path / "dask", workers=2)
    a = pd.read_parquet(tmp_path / "serial" / run_sweep.TABLE)
    b = pd.read_parquet(tmp_path / "dask" / run_sweep.TABLE)
    assert len(a) == len(serial) == len(dask) == 6
    _assert_same_table(a, b)
    assert set(b["worker"]) == {0, 1} or set(b["worker"]) == {"0", "1"}  # both workers ran

    failed = b[b["status"] != "ok"]
    assert list(failed["brake.radio_delay_s"]) == [12.0, 12.0]
    for error in failed["error"]:
        assert "brake.radio_delay_s" in error and "12" in error and "range" in error
    ok = b[b["status"] == "ok"]
    assert len(ok) == 4 and all(math.isfinite(x) for x in ok["peak_compression_kN"])
    # The swept values reach the FMU: the remote's 2 s later application changes the peaks.
    assert ok["peak_compression_kN"].nunique() == 4
    row = ok.iloc[0]
    assert len(row["series_time_s"]) == 9 and row["series_time_s"][-1] == 4.0
    assert len(row["envelope_max_compression_kN"]) == 211
    assert row["coupler_107_max_compression_kN"] == pytest.approx(
        row["envelope_max_compression_kN"][106]
    )
    assert max(row["series:vehicle[108].air.bc"]) > 100e3
    assert 0.0 < row["peak_compression_time_s"] <= 4.0
    assert 0.0 < row["peak_compression_from_head_m"] < 2700.0
    for name in ("peaks.png", "exceedance.png", "worst_envelope.png"):
        assert (tmp_path / "dask" / name).stat().st_size > 0


def test_a_rerun_skips_the_cases_in_the_table(fmu_path, tmp_path, capsys):
    sweep_path = _sweep(tmp_path, SMALL.replace("[0.0, 2.0, 12.0]", "[0.0, 12.0]")
                        .replace("[10.0, 30.0]", "[10.0]"))
    out = tmp_path / "out"
    args = [str(sweep_path), "--out", str(out), "--fmu", str(fmu_path), "--no-build", "--serial",
            "--no-plots"]
    assert run_sweep.main(args) == 1  # a case failed
    first = pd.read_parquet(out / run_sweep.TABLE)
    assert list(first["status"]) == ["ok", "error"]
    capsys.readouterr()

    assert run_sweep.main(args) == 1
    printed = capsys.readouterr().out
    assert "2 cases, 2 in" in printed and "0 to run" in printed
    again = pd.read_parquet(out / run_sweep.TABLE)
    assert list(again["wall_s"]) == list(first["wall_s"])  # nothing ran again

    # A grown sweep runs only its new case; --retry-failed runs the failed one again.
    _write(sweep_path, sweep_path.read_text().replace("[0.0, 12.0]", "[0.0, 1.0, 12.0]"))
    assert run_sweep.main(args + ["--retry-failed"]) == 1
    printed = capsys.readouterr().out
    assert "3 cases, 1 in" in printed and "2 to run" in printed
    grown = pd.read_parquet(out / run_sweep.TABLE)
    assert list(grown["brake.radio_delay_s"]) == [0.0, 1.0, 12.0]
    assert grown["wall_s"].iloc[0] == first["wall_s"].iloc[0]
    assert grown["wall_s"].iloc[2] != first["wall_s"].iloc[1]
    # The resumed table is the table of one uninterrupted run, bit for bit.
    fresh = tmp_path / "fresh"
    assert run_sweep.main([args[0], "--out", str(fresh), *args[3:]]) == 1
    _assert_same_table(grown, pd.read_parquet(fresh / run_sweep.TABLE))


def test_a_rerun_with_another_fmu_file_runs_the_cases_again(fmu_path, tmp_path, capsys):
    """Resuming keys on the FMU file's hash, not on its guid (which a model change keeps)."""
    sweep_path = _sweep(tmp_path, '[sweep.fields]\n"brake.radio_delay_s" = [0.0]\n')
    out = tmp_path / "out"
    copy = tmp_path / "HeavyHaulTrain.fmu"
    copy.write_bytes(fmu_path.read_bytes())
    args = [str(sweep_path), "--out", str(out), "--no-build", "--serial", "--no-plots"]
    assert run_sweep.main(args + ["--fmu", str(copy)]) == 0
    import zipfile

    with zipfile.ZipFile(copy, "a") as z:  # the same guid, another file
        z.writestr("documentation/changed.txt", "a rebuilt FMU")
    capsys.readouterr()
    assert run_sweep.main(args + ["--fmu", str(copy)]) == 0
    assert "1 cases, 0 in" in capsys.readouterr().out
