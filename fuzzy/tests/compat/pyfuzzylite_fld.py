#!/usr/bin/env python3
"""Evaluate a fuzzylite FLL engine on an FLD input table with pyfuzzylite.

Usage: pyfuzzylite_fld.py ENGINE.fll INPUTS.fld OUTPUT.fld

The input table has a header line naming the engine's inputs in order, then one
row of whitespace-separated numbers per evaluation. Rows are evaluated one at a
time, in order, without restarting the engine between rows (as the fuzzylite 6
command line does), so `lock-previous` carries values from row to row and every
activation method works (pyfuzzylite's own FldExporter is vectorised and only
supports General activation). The output repeats the header with the outputs
appended and writes every value with Python's shortest round-trip repr.
"""

import sys

import fuzzylite as fl
import numpy as np


def scalar_of(value: object) -> float:
    array = np.asarray(value, dtype=float).reshape(-1)
    if array.size != 1:
        raise SystemExit(f"expected one output value, got {array.size}")
    return float(array[0])


def fmt(value: float) -> str:
    return repr(float(value))


def main(engine_path: str, inputs_path: str, output_path: str) -> None:
    engine = fl.FllImporter().from_file(engine_path)
    with open(inputs_path, encoding="utf-8") as reader:
        lines = [line.strip() for line in reader]
    lines = [line for line in lines if line and not line.startswith("#")]
    header = lines[0].split()
    expected = [iv.name for iv in engine.input_variables]
    if header != expected:
        raise SystemExit(f"{inputs_path}: header {header} does not match inputs {expected}")
    out = [" ".join(expected + [ov.name for ov in engine.output_variables])]
    for number, line in enumerate(lines[1:], start=2):
        values = [fl.to_float(x) for x in line.split()]
        if len(values) != len(expected):
            raise SystemExit(f"{inputs_path}:{number}: expected {len(expected)} values")
        for variable, value in zip(engine.input_variables, values):
            variable.value = value
        engine.process()
        outputs = [scalar_of(ov.value) for ov in engine.output_variables]
        out.append(" ".join(fmt(v) for v in values + outputs))
    with open(output_path, "w", encoding="utf-8") as writer:
        writer.write("\n".join(out) + "\n")


if __name__ == "__main__":
    if len(sys.argv) != 4:
        raise SystemExit(__doc__)
    main(*sys.argv[1:])
