"""examples/air_brake_study.py on its --quick set (level emergency, lost radio, EOT vent, service
50/100/170 kPa and release on -12 permille), about 20 s: the figures it writes are held to the
physics BRAKE.md §3 asks for, not only to the files existing.

Expected values are computed from the formation (train length, the remote's position) and the
FMU's own start values (radio and EOT delays), never copied from a run.
"""

from __future__ import annotations

import csv
import json

import air_brake_study as study
import numpy as np
import pytest


@pytest.fixture(scope="module")
def quick(fmu_path, tmp_path_factory):
    out = tmp_path_factory.mktemp("air_brake_study")
    assert study.main(["--fmu", str(fmu_path), "--out", str(out), "--quick"]) == 0
    with (out / "summary.csv").open() as f:
        rows = {r["case"]: r for r in csv.DictReader(f)}
    with (out / "arrival_times.csv").open() as f:
        table = list(csv.DictReader(f))
    arrivals = {key: np.array([float(r[key]) for r in table]) for key in table[0]}
    meta = json.loads((out / "study.json").read_text())
    return out, rows, arrivals, meta


def value(row: dict, column: str) -> float:
    text = row[column]
    assert text != "", f"{row['case']}: no {column}"
    return float(text)


def test_emergency_wave_speed_read_off_the_arrival_times_is_250_to_290_m_s(quick):
    _, rows, arrivals, _ = quick
    speed = value(rows["emergency_level"], "lead wave speed [m/s]")
    assert 250.0 <= speed <= 290.0, f"emergency wave {speed:.1f} m/s"
    # independently of the study's choice of stretch: wagons 2-51, well inside the lead's part
    x = arrivals["position_m"][1:51]
    t = arrivals["emergency_level_s"][1:51]
    assert np.all(np.diff(t) > 0.0), "the application arrives wagon after wagon"
    own = 1.0 / np.polyfit(x, t, 1)[0]
    assert own == pytest.approx(speed, rel=0.02)


def test_lost_radio_brakes_the_rear_by_the_wave_through_the_whole_train(quick, fmu):
    _, rows, arrivals, meta = quick
    formation = fmu.formation
    speed = value(rows["emergency_level"], "lead wave speed [m/s]")
    delay = meta["start_values"]["air.radio_delay"]
    rear = formation.centres[-1]
    remote = formation.centres[formation.locomotive_indices[1]]
    with_radio = value(rows["emergency_level"], "rear application [s]")
    lost = value(rows["radio_lost"], "rear application [s]")
    # with the radio the rear hears the remote: its delay, then the wave over the rear half
    assert with_radio == pytest.approx(delay + (rear - remote) / speed, rel=0.1)
    # without it the lead's wave runs the whole train (the remote vents when it senses it)
    assert lost == pytest.approx(rear / speed, rel=0.1)
    assert lost > with_radio + 2.0
    # the remote's own wagon applies late too, and the run-in of the unbraked rear half into
    # the braked front raises the compression
    assert arrivals["radio_lost_s"][formation.locomotive_indices[1] + 1] > delay + 2.0
    assert value(rows["radio_lost"], "peak compression [kN]") > value(
        rows["emergency_level"], "peak compression [kN]"
    )
    for name in ("emergency_level", "radio_lost", "eot_vent"):
        assert rows[name]["stopping time [s]"] != "", f"{name} did not stop"


def test_eot_vent_brakes_the_rear_just_after_its_delay(quick):
    _, rows, _, meta = quick
    eot_delay = meta["start_values"]["air.eot_delay"]
    rear = value(rows["eot_vent"], "rear application [s]")
    assert eot_delay < rear < eot_delay + 0.5
    assert rear < value(rows["emergency_level"], "rear application [s]") - 2.0
    # braking from both ends and the middle: the last application comes earlier
    assert value(rows["eot_vent"], "last application [s]") < value(
        rows["emergency_level"], "last application [s]"
    )


def test_service_bc_follows_the_reduction_and_laps_before_the_release(quick):
    _, rows, _, meta = quick
    release_at = meta["release_at_s"]
    bc = {r: value(rows[f"service_{r}kPa"], "BC at release [kPa]") for r in (50, 100, 170)}
    assert bc[50] < bc[100] < bc[170]
    # BRAKE.md §3: BC about 2.5 x the reduction; a 50 kPa reduction gives about 125 kPa
    assert bc[50] == pytest.approx(2.5 * 50, rel=0.15)
    assert bc[100] == pytest.approx(2.5 * 100, rel=0.15)
    # full service is capped by the AR-BC equalisation (Boyle, about 420 kPa), as emergency is
    assert 0.9 * 420 < bc[170] < 430
    for r in (50, 100, 170):
        settled = value(rows[f"service_{r}kPa"], "BC settled at [s]")
        assert 0.0 < settled < release_at, f"service {r} kPa still moving at the release"


RELEASE_WITHIN = 90.0  # s after the release handle, for every BC below the arrival threshold


def test_release_brings_every_bc_back_near_zero_front_first(quick):
    _, rows, _, _ = quick
    for r in (50, 100, 170):
        row = rows[f"service_{r}kPa"]
        released = value(row, "all released after [s]")
        assert 0.0 < released < RELEASE_WITHIN, f"service {r} kPa: {released} s"
        # the release travels from the locomotives: the head's first wagon before the rear
        assert value(row, "front released after [s]") < value(row, "rear released after [s]")


def test_plots_and_tables_are_written(quick):
    out, rows, _, meta = quick
    assert set(rows) == set(study.QUICK_CASES)
    for name in meta["plots"]:
        assert (out / name).stat().st_size > 10_000, name
    for name in ("heatmap_emergency_level.png", "arrival_times.png", "service_release.png"):
        assert name in meta["plots"]
    assert "## Service application and release" in (out / "summary.md").read_text()


@pytest.mark.parametrize(
    "args",
    [["--step", "0.015"], ["--step", "0"], ["--release-at", "200"], ["--release-at", "60.05"]],
)
def test_bad_arguments_are_refused(args, tmp_path, capsys):
    with pytest.raises(SystemExit) as exc:
        study.main(["--out", str(tmp_path)] + args)
    assert exc.value.code == 2
    assert "error" in capsys.readouterr().err


def test_unknown_case_is_refused_naming_it(fmu_path, tmp_path, capsys):
    assert study.main(["--fmu", str(fmu_path), "--out", str(tmp_path), "--cases", "nope"]) == 2
    assert "nope" in capsys.readouterr().err


def test_a_case_outside_the_fmu_s_ranges_is_refused_by_the_modeldescription(fmu):
    level = study.SCENARIOS_BY_NAME["level"]
    too_deep = study.Case("deep", "service", "service 300 kPa", level, service_reduction=300e3)
    with pytest.raises(study.StudyError, match="loco\\[1\\].service_reduction range 50-170 kPa"):
        study.check_interface(fmu, [too_deep])
    too_late = study.Case("late", "radio", "radio 60 s", level, radio_delay=60.0)
    with pytest.raises(study.StudyError, match="radio delay 60 s outside"):
        study.check_interface(fmu, [too_late])
    starts = study.check_interface(fmu, [])
    assert starts["loco[1].brake_handle"] == study.EMERGENCY
    assert starts["loco[2].brake_handle"] == study.FOLLOW
