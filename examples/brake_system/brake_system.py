"""A system of two FMUs: the train's air brake (HeavyHaulBrake.fmu) driving the train
(HeavyHaulTrain.fmu), described by an SSP file and run through fmpy.

The brake FMU's outputs `vehicle[i].air.bc_step_mean` are connected to the train FMU's inputs
`vehicle[i].bc_pressure` (the train at its default `brake.source` = 1). The coupling is one way
(the train's motion does not act on its brake), so a master can step the brake first over
[t, t+h] and then the train over the same interval with the brake's pressures of that interval:
`--master ordered`, this script's own loop over the SSP's components and connections. At 10 ms
communication steps the pair then brakes exactly as the train FMU with its built-in air brake
(`brake.source` = 3), bit for bit. `--master fmpy` runs the same .ssp with fmpy's own SSP master
(`fmpy.ssp.simulate_ssp`), which steps every component from the values of the previous
communication point (Jacobi): the train's brakes lag one step behind.

Usage (after `cargo run --release -p fmu-build`, which builds both FMUs)::

    .venv/bin/python examples/brake_system/brake_system.py [--step 0.01] [--stop-time 70] \
        [--master ordered|fmpy] [--out results/brake_system]

writes `brake_system.ssp`, runs it, runs the train FMU with its built-in air brake for
comparison, and writes `comparison.csv`, `summary.json` and `coupler_forces.png`.
"""

from __future__ import annotations

import argparse
import json
import shutil
import tempfile
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

ROOT = Path(__file__).resolve().parents[2]
FMU_DIR = ROOT / "target" / "fmu"

SSD = "http://ssp-standard.org/SSP1/SystemStructureDescription"
SSC = "http://ssp-standard.org/SSP1/SystemStructureCommon"
FMU_TYPE = "application/x-fmu-sharedlibrary"

#: What the train records at every communication point (outputs of the train FMU).
TRAIN_OUTPUTS = ["train.speed", "train.distance", "train.max_tension", "train.max_compression"]


def ssd_text(train_fmu: Path, brake_fmu: Path) -> str:
    """SystemStructure.ssd (SSP 1.0): the two components, their connectors and connections."""
    train_md = read_model_description(str(train_fmu))
    brake_md = read_model_description(str(brake_fmu))
    n = sum(1 for v in train_md.modelVariables if v.name.endswith(".bc_pressure")
            and v.name.startswith("vehicle["))
    n_brake = sum(1 for v in brake_md.modelVariables if v.name.endswith(".air.bc_step_mean"))
    if n != n_brake:
        raise SystemExit(f"the train FMU has {n} vehicles, the brake FMU {n_brake}: "
                         "they are of different formations")
    ET.register_namespace("ssd", SSD)
    ET.register_namespace("ssc", SSC)
    root = ET.Element(f"{{{SSD}}}SystemStructureDescription",
                      {"version": "1.0", "name": "TrainWithAirBrake"})
    system = ET.SubElement(root, f"{{{SSD}}}System", {"name": "system"})
    elements = ET.SubElement(system, f"{{{SSD}}}Elements")

    def component(name: str, fmu: Path, connectors: list[tuple[str, str]]) -> None:
        c = ET.SubElement(elements, f"{{{SSD}}}Component",
                          {"name": name, "type": FMU_TYPE, "source": f"resources/{fmu.name}"})
        cs = ET.SubElement(c, f"{{{SSD}}}Connectors")
        for connector, kind in connectors:
            e = ET.SubElement(cs, f"{{{SSD}}}Connector", {"name": connector, "kind": kind})
            ET.SubElement(e, f"{{{SSC}}}Real")

    # The brake first: it does not depend on the train.
    component("brake", brake_fmu,
              [(f"vehicle[{i}].air.bc_step_mean", "output") for i in range(1, n + 1)])
    component("train", train_fmu,
              [(f"vehicle[{i}].bc_pressure", "input") for i in range(1, n + 1)]
              + [(name, "output") for name in TRAIN_OUTPUTS])
    connections = ET.SubElement(system, f"{{{SSD}}}Connections")
    for i in range(1, n + 1):
        ET.SubElement(connections, f"{{{SSD}}}Connection", {
            "startElement": "brake", "startConnector": f"vehicle[{i}].air.bc_step_mean",
            "endElement": "train", "endConnector": f"vehicle[{i}].bc_pressure"})
    ET.SubElement(root, f"{{{SSD}}}DefaultExperiment", {"startTime": "0", "stopTime": "70"})
    ET.indent(root)
    return ET.tostring(root, encoding="unicode", xml_declaration=True) + "\n"


def write_ssp(out: Path, train_fmu: Path, brake_fmu: Path) -> Path:
    """The .ssp: SystemStructure.ssd and both FMUs under resources/."""
    out.parent.mkdir(parents=True, exist_ok=True)
    with zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("SystemStructure.ssd", ssd_text(train_fmu, brake_fmu))
        z.write(brake_fmu, f"resources/{brake_fmu.name}")
        z.write(train_fmu, f"resources/{train_fmu.name}")
    return out


class Instance:
    """One FMU of the system, instantiated and initialized with fmpy."""

    def __init__(self, fmu: Path, name: str, parameters: dict | None = None):
        self.md = read_model_description(str(fmu))
        self.unzipped = extract(str(fmu))
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=self.unzipped,
                             modelIdentifier=self.md.coSimulation.modelIdentifier,
                             instanceName=name)
        self.fmu.instantiate()
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()
        for key, value in (parameters or {}).items():
            self.fmu.setInteger([self.vr[key]], [int(value)])
        self.fmu.exitInitializationMode()

    def close(self) -> None:
        self.fmu.terminate()
        self.fmu.freeInstance()
        shutil.rmtree(self.unzipped, ignore_errors=True)


def read_system(ssp: Path, workdir: Path):
    """The components (name, FMU path) in the SSD's order, and the connections."""
    with zipfile.ZipFile(ssp) as z:
        z.extractall(workdir)
    root = ET.parse(workdir / "SystemStructure.ssd").getroot()
    ns = {"ssd": SSD}
    components = [(c.get("name"), workdir / c.get("source"))
                  for c in root.findall("ssd:System/ssd:Elements/ssd:Component", ns)]
    connections = [(c.get("startElement"), c.get("startConnector"),
                    c.get("endElement"), c.get("endConnector"))
                   for c in root.findall("ssd:System/ssd:Connections/ssd:Connection", ns)]
    return components, connections


def run_ordered(ssp: Path, stop_time: float, step: float) -> dict[str, np.ndarray]:
    """The SSP with a master that steps each component after the ones it takes inputs from."""
    with tempfile.TemporaryDirectory() as tmp:
        components, connections = read_system(ssp, Path(tmp))
        instances = {name: Instance(fmu, name) for name, fmu in components}
        try:
            # Connections grouped by (source, destination) component, as value-reference lists.
            links = {}
            for a, a_conn, b, b_conn in connections:
                src, dst = links.setdefault((a, b), ([], []))
                src.append(instances[a].vr[a_conn])
                dst.append(instances[b].vr[b_conn])
            feeds = {name: [(a, src, dst) for (a, b), (src, dst) in links.items() if b == name]
                     for name, _ in components}
            order = topological(list(instances), links)
            train = instances["train"]
            record = [train.vr[n] for n in TRAIN_OUTPUTS]
            n_steps = int(round(stop_time / step))
            rows = np.empty((n_steps, 1 + len(record)))
            for k in range(n_steps):
                t = k * step
                for name in order:
                    inst = instances[name]
                    for a, src, dst in feeds[name]:
                        inst.fmu.setReal(dst, instances[a].fmu.getReal(src))
                    inst.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=step)
                rows[k, 0] = (k + 1) * step
                rows[k, 1:] = train.fmu.getReal(record)
        finally:
            for inst in instances.values():
                inst.close()
    return {name: rows[:, j] for j, name in enumerate(["time"] + TRAIN_OUTPUTS)}


def topological(names: list[str], links: dict) -> list[str]:
    """Components ordered so that each comes after those it takes inputs from (refused if the
    connections form a loop: this master is for one-way couplings)."""
    order, left = [], list(names)
    while left:
        ready = [n for n in left if all(a in order or a == n for (a, b) in links if b == n)]
        if not ready:
            raise SystemExit(f"the connections of {left} form a loop; use --master fmpy")
        order.append(ready[0])
        left.remove(ready[0])
    return order


def run_fmpy(ssp: Path, stop_time: float, step: float) -> dict[str, np.ndarray]:
    """The SSP with fmpy's own master."""
    from fmpy.ssp.simulation import simulate_ssp

    r = simulate_ssp(str(ssp), stop_time=stop_time, step_size=step)
    # fmpy adds up its time (t += h) and may take one step more than stop / h; its rows hold the
    # values after the step from the row's time.
    n = int(round(stop_time / step))
    out = {"time": r["time"][:n] + step}
    for name in TRAIN_OUTPUTS:
        out[name] = r[f"train.{name}"][:n]
    return out


def run_builtin(train_fmu: Path, stop_time: float, step: float) -> dict[str, np.ndarray]:
    """The train FMU alone with its built-in air brake (brake.source = 3, the start values of
    the handles: emergency at the lead, the remote following by radio)."""
    train = Instance(train_fmu, "builtin", {"brake.source": 3})
    try:
        record = [train.vr[n] for n in TRAIN_OUTPUTS]
        n_steps = int(round(stop_time / step))
        rows = np.empty((n_steps, 1 + len(record)))
        for k in range(n_steps):
            train.fmu.doStep(currentCommunicationPoint=k * step, communicationStepSize=step)
            rows[k, 0] = (k + 1) * step
            rows[k, 1:] = train.fmu.getReal(record)
    finally:
        train.close()
    return {name: rows[:, j] for j, name in enumerate(["time"] + TRAIN_OUTPUTS)}


def peaks(run: dict[str, np.ndarray]) -> dict[str, float]:
    return {"max_tension_N": float(run["train.max_tension"][-1]),
            "max_compression_N": float(run["train.max_compression"][-1]),
            "distance_m": float(run["train.distance"][-1]),
            "final_speed_m_s": float(run["train.speed"][-1])}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--train-fmu", type=Path, default=FMU_DIR / "HeavyHaulTrain.fmu")
    parser.add_argument("--brake-fmu", type=Path, default=FMU_DIR / "HeavyHaulBrake.fmu")
    parser.add_argument("--step", type=float, default=0.01, help="communication step [s]")
    parser.add_argument("--stop-time", type=float, default=70.0)
    parser.add_argument("--master", choices=["ordered", "fmpy"], default="ordered")
    parser.add_argument("--out", type=Path, default=ROOT / "results" / "brake_system")
    args = parser.parse_args()
    if not args.step > 0 or not args.stop_time > 0:
        raise SystemExit(f"--step {args.step} and --stop-time {args.stop_time} must be positive")

    args.out.mkdir(parents=True, exist_ok=True)
    ssp = write_ssp(args.out / "brake_system.ssp", args.train_fmu, args.brake_fmu)
    pair = (run_ordered if args.master == "ordered" else run_fmpy)(ssp, args.stop_time, args.step)
    builtin = run_builtin(args.train_fmu, args.stop_time, args.step)
    summary = {"step_s": args.step, "stop_time_s": args.stop_time, "master": args.master,
               "coupled_pair": peaks(pair), "builtin_air_brake": peaks(builtin)}
    summary["relative_difference"] = {
        k: (summary["coupled_pair"][k] - v) / v if v else 0.0
        for k, v in summary["builtin_air_brake"].items() if k != "final_speed_m_s"}
    (args.out / "summary.json").write_text(json.dumps(summary, indent=2) + "\n")
    columns = ["time"] + [f"pair.{n}" for n in TRAIN_OUTPUTS] + [f"builtin.{n}" for n in TRAIN_OUTPUTS]
    table = np.column_stack([pair["time"]] + [pair[n] for n in TRAIN_OUTPUTS]
                            + [builtin[n] for n in TRAIN_OUTPUTS])
    np.savetxt(args.out / "comparison.csv", table, delimiter=",", header=",".join(columns),
               comments="")
    plot(pair, builtin, args, args.out / "coupler_forces.png")
    print(json.dumps(summary, indent=2))


def plot(pair, builtin, args, path: Path) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(8, 4.5))
    for run, label, style in [(builtin, "train FMU, built-in air brake", "-"),
                              (pair, f"brake FMU → train FMU ({args.master} master)", "--")]:
        ax.plot(run["time"], run["train.max_compression"] / 1e3, style, color="C0",
                label=f"largest compression so far — {label}")
        ax.plot(run["time"], run["train.max_tension"] / 1e3, style, color="C3",
                label=f"largest tension so far — {label}")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("coupler force [kN]")
    ax.set_title(f"Emergency braking from 80 km/h, communication step {args.step * 1e3:g} ms")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


if __name__ == "__main__":
    main()
