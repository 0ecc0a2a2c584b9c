"""Golden test: the six shipped line-condition scenarios, rerun on the built FMU, reproduce the
reference results in ``reference/`` (which fmu-build ships in the FMU's ``extra/reference/``).

What it pins, per scenario (``scenarios/line_conditions/*.toml``: emergency braking from 80 km/h
of the 2x10^4 t train, SYNTHETIC brake curves, focus off): the stopping time and distance, the
train's peak tension and compression and the coupler of each, the max tension / compression
envelope of all 211 couplers, and time series (every 0.5 s) of speed, distance and the forces
of the middle locomotive's couplers, the end couplers and the peak couplers.

Why: these are the numbers a user of the FMU sees first (README, documentation/index.html).
Any change of the longitudinal model, its parameters or resources, or of the example brake
curves moves them far beyond the tolerances below, and the test then fails on purpose. If the
change is intended, regenerate the references and say why in the commit::

    python examples/run_scenarios.py --write-reference

The focus (3D vehicles) stays off so that the references depend only on the longitudinal model.

Tolerances. The model is deterministic (fixed steps, no randomness in these runs), so a rerun on
the same build reproduces the references to the 10 significant digits they are stored with. The
tolerances cover only floating-point differences of another machine, compiler or libm. How much
the draft gears' hysteresis amplifies such differences was measured by rerunning with the
initial speed perturbed by 1e-12 and 1e-9 (relative; an operation's rounding is ~1e-16):

* stopping time: never moved -> must be the same communication point (exact);
* stopping distance, peak tension and compression: moved by <= 2e-9 (relative) -> 1e-6 relative;
* peak couplers: never moved -> exact;
* envelope and time series of coupler forces: moved by <= 4.6e-7 of the scenario's peak force
  (a coupler between hysteresis branches at a sample time) -> 1e-5 of the peak force (~3-6 N on
  300-600 kN), which still fails on any model change of practical size (they move forces by
  percent);
* speed and distance time series: moved by <= 3e-8 m/s and 2e-6 m -> 1e-6 m/s and 1e-4 m.
"""

from __future__ import annotations

import json
import zipfile
from pathlib import Path

import numpy as np
import pytest

from run_scenarios import REFERENCE_DIR, reference_record, run_scenario
from scenario_file import ROOT, load_any, load_scenario

LINE_CONDITIONS = ["level", "convex", "concave", "ramp_up_4", "ramp_down_4", "ramp_down_12"]

REL_PEAK = 1e-6  # stopping distance, peak tension / compression (relative)
REL_FORCE_OF_PEAK = 1e-5  # envelope and force time series, as a fraction of the peak force
ABS_SPEED = 1e-6  # m/s
ABS_DISTANCE = 1e-4  # m


def _reference(name: str) -> dict:
    path = REFERENCE_DIR / f"{name}.json"
    if not path.is_file():
        pytest.fail(f"{path} missing: python examples/run_scenarios.py --write-reference")
    return json.loads(path.read_text())


def test_the_references_are_the_six_shipped_line_conditions():
    """The shipped set and the reference files name the same six scenarios, so that deleting a
    reference (or a scenario) cannot make the golden test pass by testing less."""
    shipped = [s.name for st in load_any(ROOT / "scenarios" / "line_conditions.toml")
               for s in st.scenarios]
    assert shipped == LINE_CONDITIONS
    assert sorted(p.stem for p in REFERENCE_DIR.glob("*.json")) == sorted(LINE_CONDITIONS)
    for name in LINE_CONDITIONS:
        assert _reference(name)["scenario_file"] == f"scenarios/line_conditions/{name}.toml"


def test_the_fmu_ships_the_current_references(fmu_path: Path):
    """extra/reference/ of the FMU holds exactly the repository's reference/ files, and the
    documentation lists them."""
    with zipfile.ZipFile(fmu_path) as z:
        shipped = {
            n[len("extra/reference/"):]: z.read(n)
            for n in z.namelist()
            if n.startswith("extra/reference/")
        }
        html = z.read("documentation/index.html").decode("utf-8")
    repo = {p.name: p.read_bytes() for p in REFERENCE_DIR.iterdir() if p.is_file()}
    assert shipped.keys() == repo.keys()
    for name, data in repo.items():
        assert shipped[name] == data, f"extra/reference/{name} differs: rebuild the FMU"
    assert "<h2>Reference results</h2>" in html
    for png in (n for n in repo if n.endswith(".png")):
        assert f"../extra/reference/{png}" in html


def _close_relative(new: float, ref: float, rel: float, what: str) -> None:
    assert abs(new - ref) <= rel * abs(ref), f"{what}: {new!r} vs reference {ref!r}"


@pytest.mark.parametrize("name", LINE_CONDITIONS)
def test_scenario_reproduces_its_reference(fmu, name):
    ref = _reference(name)
    scenario = load_scenario(ROOT / ref["scenario_file"])
    assert not scenario.focus, "reference scenarios run with the focus off"
    assert fmu.formation.name == "combined_2x10kt"
    new = reference_record(run_scenario(fmu, scenario), fmu.formation)

    assert new["communication_step_s"] == ref["communication_step_s"]
    assert new["stopping_time_s"] == ref["stopping_time_s"], "stopped at another step"
    _close_relative(new["stopping_distance_m"], ref["stopping_distance_m"], REL_PEAK,
                    "stopping distance")
    for what in ("tension", "compression"):
        _close_relative(new[f"peak_{what}_N"], ref[f"peak_{what}_N"], REL_PEAK, f"peak {what}")
        assert new[f"peak_{what}_coupler"] == ref[f"peak_{what}_coupler"], f"{what} coupler"

    peak = max(ref["peak_tension_N"], ref["peak_compression_N"])
    force_tol = REL_FORCE_OF_PEAK * peak
    for key in ("envelope_max_tension_N", "envelope_max_compression_N"):
        a, b = np.array(new[key]), np.array(ref[key])
        assert a.shape == b.shape
        worst = int(np.argmax(np.abs(a - b)))
        assert abs(a[worst] - b[worst]) <= force_tol, (
            f"{key} at coupler {worst + 1}: {a[worst]:.6g} N vs reference {b[worst]:.6g} N"
        )

    ts_new, ts_ref = new["timeseries"], ref["timeseries"]
    assert ts_new["time_s"] == ts_ref["time_s"]
    for key, tol in (("speed_m_s", ABS_SPEED), ("distance_m", ABS_DISTANCE)):
        diff = np.max(np.abs(np.array(ts_new[key]) - np.array(ts_ref[key])))
        assert diff <= tol, f"{key} time series differs by {diff:.3g}"
    assert ts_new["coupler_force_N"].keys() == ts_ref["coupler_force_N"].keys()
    for j, series in ts_ref["coupler_force_N"].items():
        diff = np.abs(np.array(ts_new["coupler_force_N"][j]) - np.array(series))
        k = int(np.argmax(diff))
        assert diff[k] <= force_tol, (
            f"coupler {j} force at t = {ts_ref['time_s'][k]} s differs by {diff[k]:.3g} N"
        )
