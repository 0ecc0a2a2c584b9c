"""Benchmark of the sweep runner (examples/run_sweep.py) on a 20-case LTD sweep.

The sweep: emergency braking from 80 km/h on level track with the FMU's built-in air brake,
the radio delay from 0 to 3.8 s in steps of 0.2 s (20 cases), focus off, each to standstill.
It is run four ways, one after the other, and the wall times printed:

* a bare fmpy loop: FMU2Slave, the parameters set, 10 ms steps until train.stopped, the train's
  peak compression read at the end — nothing recorded;
* the runner in this process without Dask (``--serial``): every step records speed, distance
  and all 211 coupler forces, a row per case with envelopes and series, the Parquet table;
* the runner on a LocalCluster of 1 worker and of 2 workers (cluster start, each worker's
  first FMU instantiation and the table included: what the command costs).

Besides the totals it prints each runner's median wall time of one case (the table's wall_s):
when it grows from 1 to 2 workers, the two workers did not have a core each.

The bare loop and the serial runner run after one warm-up instantiation in this process (the
FMU's first instantiation in a process costs seconds, once). Per-case overhead = (runner −
bare loop) / 20. The machine is shared: compare the ratios of one sitting.

    .venv/bin/python benches/sweep_bench.py [--fmu target/fmu/HeavyHaulTrain.fmu]
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "examples"))

from fmpy import extract, read_model_description  # noqa: E402
from fmpy.fmi2 import FMU2Slave  # noqa: E402

import run_sweep  # noqa: E402
from run_scenarios import FmuCache, default_fmu  # noqa: E402
from sweep_file import load_sweep  # noqa: E402

SWEEP = f"""[sweep]
title = "Benchmark: radio delay, level track, built-in air brake"
base = "{ROOT / 'scenarios' / 'line_conditions' / 'level.toml'}"
replace = ["brake"]
[sweep.override.brake]
input = "air"
[sweep.fields]
"brake.radio_delay_s" = {{start = 0.0, stop = 3.8, step = 0.2}}
"""
STEP = 0.01


def bare_loop(fmu: Path, delays: list[float], stop_time: float) -> float:
    """The cases as the plainest fmpy loop; returns the wall time."""
    md = read_model_description(str(fmu))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    unzipped = extract(str(fmu))
    started = time.perf_counter()
    for k, delay in enumerate(delays):
        s = FMU2Slave(guid=md.guid, unzipDirectory=unzipped,
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName=f"bare{k}")
        s.instantiate()
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()
        s.setInteger([vr["profile.source"], vr["brake.source"]], [2, 3])
        s.setReal([vr["air.radio_delay"]], [delay])
        s.exitInitializationMode()
        n = 0
        while n * STEP < stop_time - 1e-9:
            s.doStep(currentCommunicationPoint=n * STEP, communicationStepSize=STEP)
            n += 1
            if s.getBoolean([vr["train.stopped"]])[0]:
                break
        s.getReal([vr["train.max_compression"]])
        s.terminate()
        s.freeInstance()
    return time.perf_counter() - started


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--fmu", type=Path, default=None)
    args = parser.parse_args()
    fmu = args.fmu or default_fmu()
    print("load average at the start: %.2f %.2f %.2f" % os.getloadavg())
    with tempfile.TemporaryDirectory(prefix="sweep-bench-") as tmp:
        tmp = Path(tmp)
        path = tmp / "bench.toml"
        path.write_text(SWEEP, encoding="utf-8")
        sweep = load_sweep(path)
        n = len(sweep.cases)
        delays = [c.values["brake.radio_delay_s"] for c in sweep.cases]
        cache = FmuCache(fmu, build=False)

        warm = time.perf_counter()
        with run_sweep.train_fmu(fmu).instance("warm-up") as inst:
            inst.initialize()
        print(f"first FMU instantiation in a process: {time.perf_counter() - warm:.2f} s")

        times, medians = {}, {}
        times["bare fmpy loop"] = bare_loop(fmu, delays, sweep.cases[0].scenario.stop_time)
        for label, kwargs in (("runner, serial", {"serial": True}),
                              ("runner, LocalCluster 1 worker", {"workers": 1}),
                              ("runner, LocalCluster 2 workers", {"workers": 2})):
            started = time.perf_counter()
            table = run_sweep.run_sweep(load_sweep(path), cache, tmp / label.replace(" ", "_"),
                                        plots=False, **kwargs)
            times[label] = time.perf_counter() - started
            assert (table["status"] == "ok").all(), table[["name", "error"]]
            medians[label] = float(table["wall_s"].median())

    print(f"\n{n} cases (level, air brake, radio delay 0-3.8 s, to standstill):")
    for label, t in times.items():
        median = f", one case {medians[label]:.3f} s (median)" if label in medians else ""
        print(f"  {label:32s} {t:7.2f} s   {t / n:6.3f} s/case{median}")
    bare = times["bare fmpy loop"]
    print(f"\nper-case overhead against the bare loop: serial runner "
          f"{(times['runner, serial'] - bare) / n * 1e3:.0f} ms, 1-worker cluster "
          f"{(times['runner, LocalCluster 1 worker'] - bare) / n * 1e3:.0f} ms")
    print("load average at the end: %.2f %.2f %.2f (on 2 cores, the other users included)"
          % os.getloadavg())
    print(f"speed-up of 2 workers over 1: "
          f"{times['runner, LocalCluster 1 worker'] / times['runner, LocalCluster 2 workers']:.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
