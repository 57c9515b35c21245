"""Checks of `reference.py` against independent float64 code (numpy).

- `selfcheck`: f(0, 0), mirror symmetry, closed form vs mp.quad, dps sensitivity, and a
  dense-grid (default 10^7 + 1 points) brute force on a few hundred of the CSV's inputs;
- `compare_sampled`: the CSV against n-point sampling as the crate does it today.

Run through `reference.py --selfcheck` / `--sampled N`; see README.md beside this file.
"""

import math
import random
import sys
import time

import mpmath
from mpmath import mp, mpf

from reference import CSV, DPS, INPUTS, OUTPUT, RULES, SEED, clamp, inputs, reference


def _np_gauss2(np, x, t):
    ca, sa, cb, sb = t
    v = np.ones_like(x)
    if math.isfinite(ca):
        v = np.where(x < ca, np.exp(-0.5 * ((x - ca) / sa) ** 2), v)
    if math.isfinite(cb):
        v = v * np.where(x > cb, np.exp(-0.5 * ((x - cb) / sb) ** 2), 1.0)
    return v


def _f64_gauss2(x, t):
    ca, sa, cb, sb = t
    v = 1.0
    if x < ca:
        v *= math.exp(-0.5 * ((x - ca) / sa) ** 2)
    if x > cb:
        v *= math.exp(-0.5 * ((x - cb) / sb) ** 2)
    return v


def sampled(np, e, de, n):
    """Centroid and bisector from n samples including both ends (float64), as the crate's
    Linear integration: exact integrals of the piecewise-linear interpolant, and the
    bisector solved inside its crossing cell on that interpolant."""
    (lo, hi), terms = OUTPUT
    me = {k: _f64_gauss2(clamp(e, INPUTS["e"][0]), t) for k, t in INPUTS["e"][1].items()}
    md = {k: _f64_gauss2(clamp(de, INPUTS["de"][0]), t) for k, t in INPUTS["de"][1].items()}
    al = {k: 0.0 for k in terms}
    for a, b, u in RULES:
        al[u] = max(al[u], min(me[a], md[b]))
    i = np.arange(n, dtype=np.float64)
    x = lo + i * ((hi - lo) / (n - 1))
    x[-1] = hi
    mu = np.zeros(n)
    for k, t in terms.items():
        np.maximum(mu, np.minimum(al[k], _np_gauss2(np, x, t)), out=mu)
    dx = (hi - lo) / (n - 1)
    m0, m1, x0, x1 = mu[:-1], mu[1:], x[:-1], x[1:]
    cells = 0.5 * dx * (m0 + m1)
    area = float(np.sum(cells))
    moment = float(np.sum(dx / 6 * (x0 * (2 * m0 + m1) + x1 * (m0 + 2 * m1))))
    cum = np.cumsum(cells.astype(np.longdouble))
    half = cum[-1] / 2
    k = int(np.searchsorted(cum, half))
    r = float(half - (cum[k - 1] if k > 0 else 0))  # area still missing inside cell k
    a0, a1 = float(m0[k]), float(m1[k])
    # area of the linear interpolant over [0, t dx]: dx (a0 t + (a1 - a0) t^2 / 2) = r
    R = 2 * r / dx
    t = R / (a0 + math.sqrt(a0 * a0 + (a1 - a0) * R))
    return moment / area, float(x0[k]) + t * dx


def selfcheck(n_brute, points, only_brute=False):
    import numpy as np

    print(f"python {sys.version.split()[0]}, mpmath {mpmath.__version__}, "
          f"numpy {np.__version__}, dps {mp.dps}")
    print(f"controller: {len(RULES)} rules, output terms {list(OUTPUT[1])}")
    t0 = time.time()
    rows = inputs()
    if not only_brute:
        _mp_checks(rows)
    _brute(np, rows, n_brute, points)
    print(f"selfcheck took {time.time() - t0:.0f} s")


def _mp_checks(rows):
    c, b, q = reference(0.0, 0.0)
    print(f"(c) f(0, 0): centroid {mpmath.nstr(c, 5)}, bisector {mpmath.nstr(b, 5)}")
    rng = random.Random(SEED + 1)
    sym, qmax = mpf(0), q
    for k in range(100):
        e, de = (rng.uniform(-1, 1), rng.uniform(-1, 1)) if k < 60 else \
            (rng.uniform(-0.05, 0.05), rng.uniform(-0.05, 0.05))
        c1, b1, q1 = reference(e, de)
        c2, b2, q2 = reference(-e, -de)
        sym = max(sym, abs(c1 + c2), abs(b1 + b2))
        qmax = max(qmax, q1, q2)
    print(f"(b) symmetry, 100 random pairs: max |f(e,de) + f(-e,-de)| = {mpmath.nstr(sym, 3)}")
    print(f"    closed form vs mp.quad, same 201 inputs: max |diff| = {mpmath.nstr(qmax, 3)}")
    sub = rows[:: max(1, len(rows) // 40)][:40]
    worst = mpf(0)
    for e, de in sub:
        c1, b1, _ = reference(e, de, check_quad=False)
        with mp.workdps(DPS + 15):
            c2, b2, _ = reference(e, de, check_quad=False)
        worst = max(worst, abs(c1 - c2), abs(b1 - b2))
    print(f"    dps {DPS} vs dps {DPS + 15}, 40 inputs: max |diff| = {mpmath.nstr(worst, 3)}")


def _brute(np, rows, n_brute, points):
    """(a) brute force on a dense grid, float64, independent code path."""
    step = max(1, len(rows) // n_brute)
    sub = rows[::step][:n_brute]
    dc = db = 0.0
    where = None
    for n, (e, de) in enumerate(sub):
        if n % 10 == 0:
            print(f"  {n}/{len(sub)}: max so far {dc:.2e}, {db:.2e}", file=sys.stderr, flush=True)
        cr, br, _ = reference(e, de, check_quad=False)
        cs, bs = sampled(np, e, de, points)
        d = max(abs(cs - float(cr)), abs(bs - float(br)))
        if d > max(dc, db):
            where = (e, de)
        dc, db = max(dc, abs(cs - float(cr))), max(db, abs(bs - float(br)))
    print(f"(a) {points}-point float64 grid, {len(sub)} inputs: max |diff| centroid {dc:.2e}, "
          f"bisector {db:.2e} (worst at {where})")


def compare_sampled(points):
    """Max |difference| between the CSV and `points`-point sampling (the crate today)."""
    import numpy as np

    groups = {"all": lambda e, de: True,
              "in range": lambda e, de: abs(e) <= 1 and abs(de) <= 1,
              "|e|, |de| >= 0.1": lambda e, de: 0.1 <= abs(e) <= 1 and 0.1 <= abs(de) <= 1}
    worst = {k: [0.0, 0.0, None, None, 0] for k in groups}
    with open(CSV) as f:
        next(f)
        for line in f:
            e, de, c, b = map(float, line.split(","))
            cs, bs = sampled(np, e, de, points)
            for k, keep in groups.items():
                if keep(e, de):
                    w = worst[k]
                    w[4] += 1
                    if abs(cs - c) > w[0]:
                        w[0], w[2] = abs(cs - c), (e, de)
                    if abs(bs - b) > w[1]:
                        w[1], w[3] = abs(bs - b), (e, de)
    for k, (c, b, wc, wb, n) in worst.items():
        print(f"{points} points vs reference, {k} ({n} rows): max |diff| centroid {c:.2e} "
              f"at {wc}, bisector {b:.2e} at {wb}")
