"""HeavyHaulBrake.fmu (the train's air brake alone) and the system of the two FMUs described
by examples/brake_system's SSP file (issue 19, items 3 and 4).

What is pinned and why:
- both FMUs pass fmpy's validation of the model description, and the SSD validates against
  the SSP 1.0 schema (fmpy's copy);
- the brake FMU's pressures equal, bit for bit, those the train FMU computes with its built-in
  air brake (`brake.source` = 3): one code, two FMUs;
- the coupled pair with the ordered master (brake first, then the train with the brake's step
  means) at 10 ms gives the built-in run's coupler-force peaks and stopping distance bit for
  bit; fmpy's own SSP master (Jacobi: the train one step behind) at 50 ms within 0.1 %.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description
from fmpy.ssp.ssd import read_ssd

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "examples" / "brake_system"))

import brake_system  # noqa: E402

STOP = 62.0  # s: the peaks of the emergency run are reached by 60 s (standstill)


@pytest.fixture(scope="module")
def brake_fmu(fmu_path: Path) -> Path:
    path = fmu_path.with_name("HeavyHaulBrake.fmu")
    if not path.is_file():
        pytest.fail(f"{path} not found: `cargo run --release -p fmu-build` builds it beside {fmu_path.name}")
    return path


@pytest.fixture(scope="module")
def ssp(tmp_path_factory, fmu_path: Path, brake_fmu: Path) -> Path:
    return brake_system.write_ssp(tmp_path_factory.mktemp("ssp") / "pair.ssp", fmu_path, brake_fmu)


@pytest.fixture(scope="module")
def builtin_10ms(fmu_path: Path):
    return brake_system.run_builtin(fmu_path, STOP, 0.01)


def test_both_fmus_validate(fmu_path: Path, brake_fmu: Path):
    train = read_model_description(str(fmu_path), validate=True)
    brake = read_model_description(str(brake_fmu), validate=True)
    assert brake.modelName == brake.coSimulation.modelIdentifier == "HeavyHaulBrake"
    assert train.coSimulation.modelIdentifier == "HeavyHaulTrain"
    assert brake.guid != train.guid
    names = {v.name for v in brake.modelVariables}
    assert "vehicle[212].air.bc_step_mean" in names and "brake.source" not in names


def test_the_ssd_validates_against_the_ssp_schema(ssp: Path):
    ssd = read_ssd(str(ssp), validate=True)
    assert [c.name for c in ssd.system.elements] == ["brake", "train"]
    assert len(ssd.system.connections) == 212


def test_brake_pressures_equal_the_trains_built_in_air_brake(fmu_path: Path, brake_fmu: Path):
    train = brake_system.Instance(fmu_path, "train", {"brake.source": 3})
    brake = brake_system.Instance(brake_fmu, "brake")
    try:
        names = [f"vehicle[{i}].air.{q}" for i in (2, 53, 106, 107, 160, 212)
                 for q in ("bp", "ar", "bc", "application_time")]
        tv = [train.vr[n] for n in names]
        bv = [brake.vr[n] for n in names]
        for k in range(2000):
            for inst in (train, brake):
                inst.fmu.doStep(currentCommunicationPoint=k * 0.01, communicationStepSize=0.01)
            assert train.fmu.getReal(tv) == brake.fmu.getReal(bv), f"at t = {(k + 1) * 0.01} s"
        arrival_rear = brake.fmu.getReal([brake.vr["vehicle[212].air.application_time"]])[0]
        assert 5.0 < arrival_rear < 7.0
    finally:
        train.close()
        brake.close()


def test_the_ordered_pair_at_10ms_is_the_built_in_run(ssp: Path, builtin_10ms):
    pair = brake_system.run_ordered(ssp, STOP, 0.01)
    for name in brake_system.TRAIN_OUTPUTS:
        np.testing.assert_array_equal(pair[name], builtin_10ms[name], err_msg=name)
    assert builtin_10ms["train.speed"][-1] == 0.0


def test_fmpys_master_at_50ms_lags_one_step(ssp: Path, fmu_path: Path):
    """fmpy's master feeds the train the brake's outputs of the previous communication point:
    every brake acts one step (h = 50 ms) late. A delay common to the whole train leaves the
    coupler forces as they are (peaks within 0.1 %) and lengthens the stop by about v0·h."""
    h = 0.05
    pair = brake_system.run_fmpy(ssp, STOP, h)
    builtin = brake_system.run_builtin(fmu_path, STOP, h)
    for name in ("train.max_tension", "train.max_compression"):
        a, b = pair[name][-1], builtin[name][-1]
        assert abs(a - b) <= 1e-3 * abs(b), f"{name}: {a} against {b}"
    v0 = 80 / 3.6
    longer = pair["train.distance"][-1] - builtin["train.distance"][-1]
    assert abs(longer - v0 * h) < 0.1 * v0 * h, f"the stop is {longer} m longer, v0·h = {v0 * h} m"
