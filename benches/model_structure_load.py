"""Benchmark: what an importer pays at load time for the FMU's declared dependencies (issue 21).

OMSimulator, on instantiating a co-simulation FMU, builds a directed graph with an edge from
every known to every initial unknown that depends on it and finds its strongly connected
components (ComponentFMUCS::initializeDependencyGraph_initialUnknowns; DirectedGraph::addEdge,
getSCCs), and the same for the outputs. An <Unknown> without a `dependencies` attribute depends
on every known (FMI 2.0 §2.2.8). This script does that with networkx, for the FMU's own
modelDescription.xml and for the same with the attribute removed from the initial unknowns
(this FMU's declaration before issue 21), and times each. It then times fmpy's way in:
reading the model description, extracting the FMU and instantiating it, through initialization.

Usage::

    .venv/bin/python benches/model_structure_load.py [--fmu target/fmu/HeavyHaulTrain.fmu]
"""

from __future__ import annotations

import argparse
import shutil
import time
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

import networkx as nx

ROOT = Path(__file__).resolve().parents[1]


def knowns_and_structure(root: ET.Element, drop_initial_dependencies: bool):
    """(indices of the knowns, [(element, unknown index, dependency indices)])."""
    variables = list(root.find("ModelVariables"))
    knowns = [
        k + 1
        for k, sv in enumerate(variables)
        if sv.get("causality") == "input"
        or (sv.get("causality") == "parameter" and sv.get("initial", "exact") == "exact")
    ]
    inputs = [k + 1 for k, sv in enumerate(variables) if sv.get("causality") == "input"]
    structure = []
    for element in ("Outputs", "InitialUnknowns"):
        node = root.find("ModelStructure").find(element)
        if node is None:
            continue
        # For outputs of a co-simulation FMU the knowns are the inputs; for initial unknowns,
        # the inputs and the parameters with initial="exact".
        every = inputs if element == "Outputs" else knowns
        for u in node:
            deps = u.get("dependencies")
            if element == "InitialUnknowns" and drop_initial_dependencies:
                deps = None
            listed = every if deps is None else [int(k) for k in deps.split()]
            structure.append((element, int(u.get("index")), listed))
    return knowns, structure


def build_and_scc(structure) -> tuple[int, int]:
    """The importer's work: the two graphs and their strongly connected components."""
    edges, components = 0, 0
    for element in ("Outputs", "InitialUnknowns"):
        graph = nx.DiGraph()
        for e, unknown, deps in structure:
            if e != element:
                continue
            graph.add_node(("unknown", unknown))
            for k in deps:
                graph.add_edge(("known", k), ("unknown", unknown))
        edges += graph.number_of_edges()
        components += sum(1 for _ in nx.strongly_connected_components(graph))
    return edges, components


def time_declaration(xml: bytes, drop: bool) -> dict:
    t0 = time.perf_counter()
    root = ET.fromstring(xml)
    knowns, structure = knowns_and_structure(root, drop)
    t1 = time.perf_counter()
    edges, components = build_and_scc(structure)
    t2 = time.perf_counter()
    return {
        "knowns": len(knowns),
        "unknowns": len(structure),
        "edges": edges,
        "components": components,
        "parse_s": t1 - t0,
        "graph_s": t2 - t1,
    }


def time_fmpy(fmu: Path) -> dict:
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    t0 = time.perf_counter()
    md = read_model_description(str(fmu), validate=True)
    t1 = time.perf_counter()
    unzipdir = extract(str(fmu))
    t2 = time.perf_counter()
    slave = FMU2Slave(
        guid=md.guid,
        unzipDirectory=unzipdir,
        modelIdentifier=md.coSimulation.modelIdentifier,
        instanceName="load",
    )
    slave.instantiate()
    t3 = time.perf_counter()
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    slave.exitInitializationMode()
    t4 = time.perf_counter()
    slave.terminate()
    slave.freeInstance()
    shutil.rmtree(unzipdir, ignore_errors=True)
    return {
        "read_model_description_s": t1 - t0,
        "extract_s": t2 - t1,
        "instantiate_s": t3 - t2,
        "initialize_s": t4 - t3,
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--fmu", type=Path, default=ROOT / "target" / "fmu" / "HeavyHaulTrain.fmu")
    args = parser.parse_args()
    with zipfile.ZipFile(args.fmu) as z:
        xml = z.read("modelDescription.xml")

    declared = time_declaration(xml, drop=False)
    undeclared = time_declaration(xml, drop=True)
    print(f"{args.fmu}: {declared['knowns']} knowns, {declared['unknowns']} unknowns "
          "(outputs and initial unknowns)")
    for label, r in [("declared dependencies", declared),
                     ("initial unknowns without the attribute", undeclared)]:
        print(f"  {label:40s} {r['edges']:9d} edges, {r['components']:6d} SCCs: "
              f"parse {r['parse_s']:.3f} s, graph + SCCs {r['graph_s']:.3f} s")
    ratio = (undeclared["parse_s"] + undeclared["graph_s"]) / (
        declared["parse_s"] + declared["graph_s"])
    print(f"  load-time ratio, without / with the declaration: {ratio:.1f}x")
    f = time_fmpy(args.fmu)
    print("  fmpy: " + ", ".join(f"{k[:-2]} {v:.3f} s" for k, v in f.items()))


if __name__ == "__main__":
    main()
