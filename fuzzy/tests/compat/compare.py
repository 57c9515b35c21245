#!/usr/bin/env python3
"""List every cell where the fuzzylite 6 and pyfuzzylite 8 references differ.

Usage: compare.py [TOLERANCE]   (default 1e-9; run from this folder)

Two cells agree when both are nan, both are the same infinity, or they differ by
at most TOLERANCE. Prints one line per differing cell:
ENGINE ROW OUTPUT INPUTS fuzzylite6=VALUE pyfuzzylite8=VALUE diff=DELTA
where ROW counts data rows from 1 (the header is row 0).
"""

import glob
import math
import os
import sys


def read(path):
    with open(path, encoding="utf-8") as reader:
        lines = [line.split() for line in reader if line.strip()]
    return lines[0], [[float(x) for x in row] for row in lines[1:]]


def same(a, b, tol):
    if math.isnan(a) or math.isnan(b):
        return math.isnan(a) and math.isnan(b)
    if math.isinf(a) or math.isinf(b):
        return a == b
    return abs(a - b) <= tol


def main(tol):
    count = 0
    for inputs in sorted(glob.glob("[0-9][0-9]_*.inputs.fld")):
        base = inputs[: -len(".inputs.fld")]
        if any(os.path.exists(f"{base}.{tool}.none") for tool in ("fuzzylite6", "pyfuzzylite")):
            continue
        try:
            h6, r6 = read(base + ".fuzzylite6.fld")
            h8, r8 = read(base + ".pyfuzzylite.fld")
        except FileNotFoundError as missing:
            print(f"{base} missing {missing.filename}")
            continue
        if h6 != h8 or len(r6) != len(r8):
            print(f"{base} headers or row counts differ: {h6} {len(r6)} vs {h8} {len(r8)}")
            count += 1
            continue
        n_in = len(read(inputs)[0])
        for i, (a, b) in enumerate(zip(r6, r8), start=1):
            for j in range(len(h6)):
                if not same(a[j], b[j], tol):
                    ins = ",".join(repr(v) for v in b[:n_in])
                    d = abs(a[j] - b[j]) if not (math.isnan(a[j]) or math.isnan(b[j])) else math.nan
                    print(f"{base} {i} {h6[j]} ({ins}) fuzzylite6={a[j]!r} pyfuzzylite8={b[j]!r} diff={d:.3g}")
                    count += 1
    print(f"# {count} cells differ by more than {tol:g}")


if __name__ == "__main__":
    main(float(sys.argv[1]) if len(sys.argv) > 1 else 1e-9)
