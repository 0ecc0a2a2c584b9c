"""The scenario runner (examples/run_scenarios.py, examples/scenario_file.py): every shipped
scenario file reads; bad files fail with the file, field and value named; short runs of a
scenario, a sweep and a station-CSV input write their results. Runs are a few simulated
seconds with the focus off, so the whole module takes seconds."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import numpy as np
import pytest

import run_scenarios
from run_scenarios import FmuCache, profile_height, run_scenario
from scenario_file import ROOT, ScenarioError, load_any, load_scenario

SCENARIOS = ROOT / "scenarios"
LEVEL = SCENARIOS / "line_conditions" / "level.toml"


def _write(path: Path, text: str) -> Path:
    path.write_text(text, encoding="utf-8")
    return path


def test_every_shipped_scenario_and_set_reads():
    # Sweep files (scenarios/sweeps, run by examples/run_sweep.py) are read in test_sweeps.py.
    files = sorted(f for f in SCENARIOS.rglob("*.toml") if f.parent.name != "sweeps")
    assert len(files) >= 15
    names = []
    for f in files:
        for s in load_any(f):
            names += [sc.name for sc in s.scenarios]
    for required in ("level", "convex", "concave", "ramp_up_4", "ramp_down_4", "ramp_down_12",
                     "level_slow_wave", "unit_1x10kt", "empty_wagons"):
        assert required in names


@pytest.mark.parametrize(
    "body, field, fragment",
    [
        ('[line]\ngrade_befor_permille = 4.0\n', "line.grade_befor_permille", "unknown field"),
        ('[line]\ngrade_before_permille = "4"\n', "line.grade_before_permille", "a number"),
        ('[line]\ngrade_before_permille = 80.0\n', "line.grade_before_permille", "±50"),
        ('[brake]\nwave_speed_m_s = -250.0\n', "brake.wave_speed_m_s", "positive"),
        ('[brake]\ninput = "measured"\n', "brake.input", "'synthetic', 'stations' or 'air'"),
        ('[brake]\ninput = "stations"\n', "brake.csv", "required"),
        ('[brake]\ninput = "stations"\ncsv = "x.csv"\nwave_speed_m_s = 70.0\n',
         "brake.wave_speed_m_s", "synthetic"),
        ('formation = "triple_30kt"\n', "formation", "no such formation"),
        ('[focus]\nenabled = 1\n', "focus.enabled", "true or false"),
        ('[focus]\nirregularity_scale = -0.5\n', "focus.irregularity_scale", "-0.5"),
        ('[output]\ncouplers = [0, 5]\n', "output.couplers", "coupler indices"),
        ('[run]\nstop_time_s = 1.0\ncommunication_step_s = 2.0\n', "run.communication_step_s",
         "exceeds"),
        ('[parameters]\n"brake.source" = 2\n', "parameters.brake.source", "chosen by the runner"),
        ('[train]\ninitial_speed_kmh = 80.0\n[parameters]\nv0 = 10.0\n', "parameters.v0",
         "set already"),
        ('colour = "red"\n', "colour", "unknown field"),
        ('[brake]\ninput = "air"\nwave_speed_m_s = 70.0\n', "brake.wave_speed_m_s",
         "not to brake.input = 'air'"),
        ('[brake]\nradio_lost = true\n', "brake.radio_lost", "belongs to the air brake"),
        ('[brake]\ninput = "air"\nhandle = "full"\n', "brake.handle", "'emergency'"),
        ('[brake]\ninput = "air"\nservice_reduction_kPa = 80.0\n',
         "brake.service_reduction_kPa", "only with brake.handle = 'service'"),
        ('[brake]\ninput = "air"\neot_delay_s = 1.0\n', "brake.eot_delay_s", "eot_vent"),
        ('[brake]\ninput = "air"\nscatter_seed = 1.5\n', "brake.scatter_seed", "an integer"),
    ],
)
def test_bad_scenario_files_name_file_field_and_value(tmp_path, body, field, fragment):
    path = _write(tmp_path / "bad.toml", body)
    with pytest.raises(ScenarioError) as info:
        load_scenario(path)
    message = str(info.value)
    assert str(path) in message
    assert f"field '{field}'" in message
    assert fragment in message


def test_not_toml_is_reported_with_the_file(tmp_path):
    path = _write(tmp_path / "broken.toml", "[line\n")
    with pytest.raises(ScenarioError, match="broken.toml: not valid TOML"):
        load_scenario(path)


def test_bad_station_csv_is_reported(tmp_path):
    _write(tmp_path / "p.csv", "time_s,vehicle_36_kPa,vehicle_1_kPa\n0,0,0\n1,100,100\n")
    path = _write(tmp_path / "s.toml", '[brake]\ninput = "stations"\ncsv = "p.csv"\n')
    with pytest.raises(ScenarioError, match=r"field 'brake.csv'.*must increase along the train"):
        load_scenario(path)
    _write(tmp_path / "p.csv", "time_s,vehicle_1_kPa\n0,0\n0,100\n")
    with pytest.raises(ScenarioError, match="time_s must increase"):
        load_scenario(path)


def test_a_sweep_makes_one_variant_per_value_and_names_a_bad_one(tmp_path):
    base = _write(tmp_path / "base.toml", LEVEL.read_text())
    sweep = _write(
        tmp_path / "vf.toml",
        '[set]\nbase = "base.toml"\nvary = "coupler.switching_speed_m_s"\nvalues = [0.01, 0.05]\n',
    )
    (s,) = load_any(sweep)
    assert [sc.name for sc in s.scenarios] == ["vf_0p01", "vf_0p05"]
    assert [sc.parameters["coupler.switching_speed"] for sc in s.scenarios] == [0.01, 0.05]
    assert s.scenarios[0].parameter_fields["coupler.switching_speed"] == (
        "coupler.switching_speed_m_s"
    )
    _write(sweep, '[set]\nbase = "base.toml"\nvary = "brake.wave_speed_m_s"\nvalues = [70, -1]\n')
    with pytest.raises(ScenarioError, match=r"vf.toml: field 'set.values' = -1.*wave_speed"):
        load_any(sweep)
    assert base.is_file()


def test_values_outside_the_fmus_range_name_the_scenario_field(fmu, tmp_path):
    path = _write(tmp_path / "slack.toml", "[coupler]\nslack_mm = 500.0\n")
    with pytest.raises(ScenarioError) as info:
        run_scenario(fmu, load_scenario(path))
    message = str(info.value)
    assert "field 'coupler.slack_mm' = 500.0" in message and "coupler.slack" in message


def test_station_curves_interpolate_in_time_and_hold_after_the_last_row(tmp_path):
    _write(tmp_path / "p.csv", "# a comment\ntime_s,vehicle_1_kPa,vehicle_9_kPa\n0,0,0\n2,100,50\n")
    path = _write(tmp_path / "s.toml", '[brake]\ninput = "stations"\ncsv = "p.csv"\n')
    brake = load_scenario(path).brake
    assert brake.vehicles == (1, 9)
    np.testing.assert_allclose(brake.at(1.0), [50e3, 25e3])
    np.testing.assert_allclose(brake.at(7.0), [100e3, 50e3])


def test_profile_height_is_the_parabola_of_model_md_section_5():
    profile = {
        "profile.grade_before": 0.004,
        "profile.grade_after": -0.004,
        "profile.change_point": -1000.0,
        "profile.vertical_curve_radius": 10_000.0,
    }
    start = -1040.0  # L_ta = R * 8 permille / 2000 = 40 m before the change point
    for x in (0.0, 5.0, 40.0, 80.0):
        tangent = 0.004 * (start + x + 1000.0)
        offset = profile_height(profile, start + x) - tangent
        assert offset == pytest.approx(-x * x / 2e4, abs=1e-12)
    s = np.array([-1100.0, -1020.0, -900.0])
    slope = (profile_height(profile, s + 1e-4) - profile_height(profile, s - 1e-4)) / 2e-4
    np.testing.assert_allclose(slope, [0.004, 0.002, -0.004], atol=1e-7)


def _short(tmp_path: Path, source: Path, name: str, stop: float = 3.0) -> Path:
    text = source.read_text().replace("stop_time_s = 150.0", f"stop_time_s = {stop}")
    assert f"stop_time_s = {stop}" in text
    return _write(tmp_path / f"{name}.toml", text.replace('csv = "', f'csv = "{source.parent}/'))


def test_the_runner_writes_results_of_a_scenario_a_sweep_and_a_station_input(
    fmu_path, tmp_path, capsys
):
    level = _short(tmp_path, LEVEL, "short_level")
    stations = _short(tmp_path, SCENARIOS / "measured_example" / "level_stations.toml",
                      "short_stations")
    _write(
        tmp_path / "delay.toml",
        '[set]\nbase = "short_level.toml"\nvary = "brake.radio_delay_s"\nvalues = [0.0, 2.0]\n'
        'label = "radio delay [s]"\n',
    )
    out = tmp_path / "out"
    code = run_scenarios.main(
        [str(level), str(stations), str(tmp_path / "delay.toml"), "--out", str(out),
         "--fmu", str(fmu_path), "--no-build"]
    )
    assert code == 0
    printed = capsys.readouterr().out
    assert "short_level" in printed and "simulated in" in printed

    for folder in (out / "short_level", out / "short_stations", out / "delay" / "delay_2"):
        for name in ("timeseries.csv", "envelope.csv", "positions.csv", "scenario.json",
                     "envelope.png", "middle_locomotive.png", "profile_positions.png"):
            assert (folder / name).stat().st_size > 0, folder / name
    meta = json.loads((out / "short_stations" / "scenario.json").read_text())
    assert meta["fmu_parameters"]["brake.source"] == 2
    assert meta["fmu_parameters"]["brake.station[2].vehicle"] == 36
    with (out / "short_level" / "timeseries.csv").open() as f:
        rows = list(csv.DictReader(f))
    assert float(rows[-1]["time_s"]) == pytest.approx(3.0)
    assert float(rows[-1]["speed_kmh"]) < 80.0  # the brakes act within 3 s

    with (out / "delay" / "sweep.csv").open() as f:
        sweep = list(csv.DictReader(f))
    assert [float(r["value"]) for r in sweep] == [0.0, 2.0]
    assert (out / "delay" / "sweep.png").stat().st_size > 0
    assert (out / "delay" / "envelopes.png").stat().st_size > 0
    with (out / "summary.csv").open() as f:
        summary = list(csv.DictReader(f))
    assert [r["scenario"] for r in summary] == ["short_level", "short_stations", "delay_0",
                                                "delay_2"]
    # Within 3 s a 2 s later middle locomotive leaves the rear half unbraked for longer: the
    # runs differ, i.e. the swept field reaches the FMU.
    assert summary[2]["peak compression [kN]"] != summary[3]["peak compression [kN]"]
    assert (out / "envelopes.png").stat().st_size > 0


def test_a_formation_other_than_the_fmus_gets_its_own_cached_fmu(fmu_path, tmp_path):
    cache = FmuCache(fmu_path, build=False)
    assert cache.path_for(ROOT / "resources" / "formations" / "combined_2x10kt.toml") == fmu_path
    with pytest.raises(FileNotFoundError, match="--no-build"):
        FmuCache(tmp_path / "HeavyHaulTrain.fmu", build=False).path_for(
            ROOT / "resources" / "formations" / "unit_1x10kt.toml"
        )


def test_a_resource_value_is_replaced_in_its_table_only():
    from scenario_file import patch_toml_value

    text = (
        "[wagon]\nfree_angle = 13.0   # deg wagon\n\n[locomotive]\n"
        "coupler_length = 1.0\nfree_angle = 3.0            # deg [R] SEED\n"
    )
    patched = patch_toml_value(text, "locomotive", "free_angle", 4.5)
    assert "free_angle = 13.0   # deg wagon" in patched
    assert "# deg [R] SEED" in patched
    import tomllib

    data = tomllib.loads(patched)
    assert data["locomotive"]["free_angle"] == 4.5 and data["wagon"]["free_angle"] == 13.0
    with pytest.raises(ValueError, match="occurs 0 times"):
        patch_toml_value(text, "locomotive", "stop_stiffness", 1.0)


def test_the_locomotive_swing_limit_needs_the_focus(tmp_path):
    path = _write(tmp_path / "swing.toml", "[coupler]\nloco_free_swing_deg = 4.0\n")
    with pytest.raises(ScenarioError, match="field 'coupler.loco_free_swing_deg' = 4.0.*focus"):
        load_scenario(path)
    _write(path, "[coupler]\nloco_free_swing_deg = 4.0\n[focus]\nenabled = true\n")
    assert load_scenario(path).resource_overrides == {
        ("vehicles_3d/couplers_3d.toml", "locomotive", "free_angle"): 4.0
    }


def test_resource_overrides_go_into_the_extracted_copy_not_the_fmu(fmu_path):
    import tomllib
    import zipfile

    from run_scenarios import train_fmu

    key = ("vehicles_3d/couplers_3d.toml", "locomotive", "free_angle")
    fmu = train_fmu(fmu_path, {key: 5.5})
    extracted = tomllib.loads((fmu.unzipdir / "resources" / key[0]).read_text())
    assert extracted["locomotive"]["free_angle"] == 5.5
    with zipfile.ZipFile(fmu_path) as z:
        shipped = tomllib.loads(z.read(f"resources/{key[0]}").decode())
    assert shipped["locomotive"]["free_angle"] != 5.5
    assert train_fmu(fmu_path) is not fmu  # runs without the override get a clean copy


def test_a_list_set_with_an_override_makes_renamed_copies(tmp_path):
    (s,) = load_any(SCENARIOS / "focus" / "line_conditions_3d.toml")
    assert [sc.name for sc in s.scenarios] == [
        "level_3d", "convex_3d", "concave_3d", "ramp_up_4_3d", "ramp_down_4_3d", "ramp_down_12_3d"
    ]
    assert all(sc.focus and sc.parameters["focus.enabled"] for sc in s.scenarios)
    assert s.scenarios[1].parameters["profile.grade_after"] == pytest.approx(-0.004)
    path = _write(
        tmp_path / "set.toml",
        f'[set]\nscenarios = ["{LEVEL}"]\n[set.override.focus]\nenabled = true\n',
    )
    with pytest.raises(ScenarioError, match="field 'set.suffix'"):
        load_any(path)


def test_air_brake_fields_become_fmu_parameters_and_inputs(tmp_path):
    path = _write(
        tmp_path / "air.toml",
        '[brake]\ninput = "air"\nhandle = "service"\nservice_reduction_kPa = 100.0\n'
        'radio_delay_s = 2.0\nswitch_scatter_kPa = 20.0\nscatter_seed = 7\n',
    )
    scenario = load_scenario(path)
    assert scenario.uses_air_brake
    assert scenario.parameters == {
        "air.radio_delay": 2.0, "air.switch_scatter": 20e3, "air.scatter_seed": 7
    }
    assert scenario.parameter_fields["air.radio_delay"] == "brake.radio_delay_s"
    assert scenario.brake.inputs() == {
        "loco[1].brake_handle": 3, "loco[1].service_reduction": 100e3
    }


def test_air_brake_values_outside_the_fmus_range_name_the_scenario_field(fmu, tmp_path):
    for body, field in [
        ('radio_delay_s = 20.0\n', "brake.radio_delay_s"),
        ('handle = "service"\nservice_reduction_kPa = 300.0\n', "brake.service_reduction_kPa"),
    ]:
        path = _write(tmp_path / "air.toml", '[brake]\ninput = "air"\n' + body)
        with pytest.raises(ScenarioError, match=f"field '{field}'.*outside the FMU's range"):
            run_scenario(fmu, load_scenario(path))


def test_the_radio_delay_of_the_air_brake_reaches_the_fmu(fmu, tmp_path):
    """The middle locomotive's next wagon (108) applies after the radio delay; the lost radio
    leaves the remote to the emergency it senses in the pipe, later still."""
    times = {}
    for name, extra in [("d0", "radio_delay_s = 0.0"), ("d2", "radio_delay_s = 2.0"),
                        ("lost", "radio_lost = true")]:
        path = _write(tmp_path / f"{name}.toml",
                      f'[brake]\ninput = "air"\n{extra}\n[run]\nstop_time_s = 4.0\n')
        result = run_scenario(fmu, load_scenario(path), record=("vehicle[108].air.bc",))
        assert result.parameters["brake.source"] == 3
        bc = result.focus_series("vehicle[108].air.bc")
        assert bc.max() > 50e3 or name == "lost"
        times[name] = result.time[np.argmax(bc > 20e3)] if bc.max() > 20e3 else np.inf
    assert times["d0"] + 1.5 < times["d2"] < times["d0"] + 2.5
    assert times["lost"] > times["d2"]
