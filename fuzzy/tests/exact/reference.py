#!/usr/bin/env python3
"""Independent high-precision reference for the paper controller (issue 12).

Computes, for the Mamdani engine of `fuzzy/examples/paper_pd.ron` (AND = min,
implication = min, aggregation = max), the resolution-free centroid and bisector of the
aggregated output set

    mu(x) = max_t min(alpha_t, mu_t(x)),   x in [lo, hi] = [-1, 1],
    alpha_t = max over the rules concluding t of min(mu_e-term(e), mu_de-term(de)),

without sampling the output universe:

1. every breakpoint of mu is found in closed form (in mpmath, `mp.dps` digits): mu is the
   max/min of "atoms" -- the clip levels alpha_t, the constant 1 of a shoulder's plateau
   and the Gaussian branches exp(-(x-c)^2/(2 s^2)) of the terms -- so it can only change
   formula where two atoms cross (constant = Gaussian: x = c +- s sqrt(-2 ln a); Gaussian =
   Gaussian: x = (c1 s2 -+ c2 s1)/(s2 -+ s1)), at a term's own kinks (the finite means of
   a two-sided Gaussian, i.e. where a shoulder's plateau starts) and at the universe ends;
2. on each piece between consecutive breakpoints the set is one atom; the script checks
   that at three interior points of every piece (an incomplete breakpoint list is an error);
3. each piece is integrated with mp.quad (tanh-sinh) and, independently, with the atom's
   closed form (erf); the two must agree to 1e-20 absolute, or the row is an error;
4. centroid = int x mu / int mu; bisector = the b with int_lo^b mu = (1/2) int mu, solved
   inside its piece by safeguarded Newton on the closed form and then checked with mp.quad.

Parameters are read from the RON file (a small regex reader that insists on exactly this
structure) and used at their float64 values, as the Rust engine sees them; inputs are
clamped to the input universes (`out_of_range: Clamp`).

Usage:
    python3 reference.py                 # write paper_reference.csv next to this script
    python3 reference.py --selfcheck     # validate the method (checks.py; numpy needed)
    python3 reference.py --sampled 1001  # the CSV against 1001-point sampling (checks.py)
See README.md beside this file.
"""

import argparse
import math
import os
import random
import re
import sys
import time

import mpmath
from mpmath import mp, mpf

HERE = os.path.dirname(os.path.abspath(__file__))
RON = os.path.join(HERE, "..", "..", "examples", "paper_pd.ron")
CSV = os.path.join(HERE, "paper_reference.csv")
DPS = 30
SEED = 20261215


# ---------------------------------------------------------------------------------------
# The controller, read from the RON file
# ---------------------------------------------------------------------------------------

def _num(s):
    s = s.strip()
    return {"inf": math.inf, "-inf": -math.inf}.get(s, None) if "inf" in s else float(s)


def load_controller(path=RON):
    """Returns (inputs, output, rules) from the RON file, in gauss2mf form.

    Each term is (mean_a, sd_a, mean_b, sd_b); Gaussian(mean: c, sd: s) is (c, s, c, s),
    which is the same function. Refuses anything this reference does not model.
    """
    text = open(path, encoding="utf-8").read()
    text = "\n".join(line.split("//")[0] for line in text.splitlines())  # drop comments
    for key, want in [("conjunction", "Minimum"), ("implication", "Minimum"),
                      ("aggregation", "Maximum")]:
        found = re.findall(key + r"\s*:\s*(\w+)", text)
        assert found == [want], f"{key}: {found}, this reference models {want} only"

    def block(name, nxt):
        m = re.search(r'"%s"\s*:\s*\((.*?)%s' % (name, nxt), text, re.S)
        assert m, f"variable {name} not found"
        return m.group(1)

    def variable(body):
        rng = re.search(r"range:\s*\(min:\s*([-\d.e]+),\s*max:\s*([-\d.e]+)\)", body)
        terms = {}
        num = r"(-?(?:inf|[\d.]+(?:e-?\d+)?))"
        for m in re.finditer(r'"(\w+)"\s*:\s*Gaussian\(mean:\s*%s,\s*sd:\s*%s\)' % (num, num),
                             body):
            c, s = float(m.group(2)), float(m.group(3))
            terms[m.group(1)] = (c, s, c, s)
        for m in re.finditer(r'"(\w+)"\s*:\s*GaussianProduct\(mean_a:\s*%s,\s*sd_a:\s*%s,'
                             r"\s*mean_b:\s*%s,\s*sd_b:\s*%s\)" % (num, num, num, num), body):
            ca, sa, cb, sb = (_num(m.group(i)) for i in range(2, 6))
            assert ca <= cb, "overlapping two-sided Gaussians are not modelled"
            terms[m.group(1)] = (ca, sa, cb, sb)
        n_terms = len(re.findall(r'"\w+"\s*:\s*\w+\(', body))
        assert n_terms == len(terms), "a term shape this reference does not model"
        return (float(rng.group(1)), float(rng.group(2))), terms

    e = variable(block("e", r'"de"\s*:'))
    de = variable(block("de", r"outputs\s*:"))
    u = variable(block("u", r"conjunction\s*:"))
    for body in (block("e", r'"de"\s*:'), block("de", r"outputs\s*:")):
        assert re.search(r"out_of_range:\s*Clamp", body), "inputs must clamp"
    rules = re.findall(r'"if e is (\w+) and de is (\w+) then u is (\w+)"', text)
    all_rules = re.findall(r'"if [^"]*"', text)
    assert len(rules) == len(all_rules) == 25, "rules must be plain 'e and de' rules"
    assert " with " not in " ".join(all_rules), "rule weights are not modelled"
    return {"e": e, "de": de}, u, rules


INPUTS, OUTPUT, RULES = load_controller()


# ---------------------------------------------------------------------------------------
# Memberships in mpmath
# ---------------------------------------------------------------------------------------

def gauss2(x, t):
    """gauss2mf(x; c1, s1, c2, s2) with +-inf means meaning a flat side (as the crate)."""
    ca, sa, cb, sb = t
    v = mpf(1)
    if x < ca:
        v *= mp.exp(-((x - mpf(ca)) / mpf(sa)) ** 2 / 2)
    if x > cb:
        v *= mp.exp(-((x - mpf(cb)) / mpf(sb)) ** 2 / 2)
    return v


def clamp(x, rng):
    return min(max(x, rng[0]), rng[1])


def alphas(e, de):
    """Clip level of every output term (0 for a term no rule fires)."""
    (re_, te), (rd, td) = INPUTS["e"], INPUTS["de"]
    me = {k: gauss2(mpf(clamp(e, re_)), t) for k, t in te.items()}
    md = {k: gauss2(mpf(clamp(de, rd)), t) for k, t in td.items()}
    a = {k: mpf(0) for k in OUTPUT[1]}
    for te_, td_, tu in RULES:
        a[tu] = max(a[tu], min(me[te_], md[td_]))
    return a


# Atoms: ("c", value) for a constant, ("g", c, s) for exp(-(x-c)^2/(2 s^2)).

def atom_value(at, x):
    if at[0] == "c":
        return at[1]
    return mp.exp(-((x - at[1]) / at[2]) ** 2 / 2)


def atom_integrals(at, a, b):
    """(int_a^b atom, int_a^b x atom) in closed form."""
    if at[0] == "c":
        return at[1] * (b - a), at[1] * (b * b - a * a) / 2
    c, s = at[1], at[2]
    r = s * mp.sqrt(2)
    za, zb = (a - c) / r, (b - c) / r
    if za >= 0:
        d = mp.erfc(za) - mp.erfc(zb)
    elif zb <= 0:
        d = mp.erfc(-zb) - mp.erfc(-za)
    else:
        d = mp.erf(zb) - mp.erf(za)
    i0 = s * mp.sqrt(mp.pi / 2) * d
    i1 = c * i0 + s * s * (atom_value(at, a) - atom_value(at, b))
    return i0, i1


def crossings(p, q):
    """Every x where atoms p and q are equal (empty if they never or always are)."""
    if p[0] == "c" and q[0] == "c":
        return []
    if p[0] == "c":
        p, q = q, p
    if q[0] == "c":
        a = q[1]
        if not 0 < a <= 1:
            return []
        w = p[2] * mp.sqrt(-2 * mp.log(a))
        return [p[1] - w, p[1] + w]
    (c1, s1), (c2, s2) = p[1:], q[1:]
    out = []
    if s1 + s2 != 0:
        out.append((c1 * s2 + c2 * s1) / (s1 + s2))
    if s1 != s2:
        out.append((c1 * s2 - c2 * s1) / (s2 - s1))
    return out


class Aggregate:
    """The aggregated output set of one input pair, as pieces of atoms."""

    def __init__(self, e, de):
        (lo, hi), terms = OUTPUT
        self.lo, self.hi = mpf(lo), mpf(hi)
        self.alpha = alphas(e, de)
        atoms, kinks = {("c", mpf(1))}, {self.lo, self.hi}
        for k, t in terms.items():
            a = self.alpha[k]
            if a <= 0:
                continue
            atoms.add(("c", a))
            ca, sa, cb, sb = t
            for c, s in ((ca, sa), (cb, sb)):
                if math.isfinite(c):
                    atoms.add(("g", mpf(c), mpf(s)))
                    kinks.add(mpf(c))
        atoms = sorted(atoms, key=repr)
        pts = set(kinks)
        for i, p in enumerate(atoms):
            for q in atoms[i + 1:]:
                pts.update(x for x in crossings(p, q) if self.lo < x < self.hi)
        pts = sorted(x for x in pts if self.lo <= x <= self.hi)
        self.breakpoints = pts
        self.atoms = atoms
        pieces = []
        for a, b in zip(pts, pts[1:]):
            if b - a <= mpf(10) ** (-DPS + 3):
                continue
            at = self._atom_on(a, b)
            if pieces and pieces[-1][2] == at:
                pieces[-1] = (pieces[-1][0], b, at)
            else:
                pieces.append((a, b, at))
        # Absorb any sliver skipped above into its neighbour: pieces tile [lo, hi].
        tiled = []
        for i, (a, b, at) in enumerate(pieces):
            a = self.lo if i == 0 else tiled[-1][1]
            tiled.append((a, b, at))
        tiled[-1] = (tiled[-1][0], self.hi, tiled[-1][2])
        self.pieces = tiled

    def mu(self, x):
        (_, _), terms = OUTPUT
        return max(min(self.alpha[k], gauss2(x, t)) for k, t in terms.items())

    def _atom_on(self, a, b):
        """The atom equal to mu on (a, b); checked at three interior points."""
        xs = [a + (b - a) * f for f in (mpf(1) / 2, mpf(1) / 7, mpf(6) / 7)]
        vals = [self.mu(x) for x in xs]
        best = min(self.atoms, key=lambda at: abs(atom_value(at, xs[0]) - vals[0]))
        tol = mpf(10) ** (-DPS + 6)
        for x, v in zip(xs, vals):
            if abs(atom_value(best, x) - v) > tol * max(v, mpf(10) ** -300):
                raise RuntimeError(f"breakpoints incomplete on [{a}, {b}]")
        return best

    def defuzzify(self, check_quad=True):
        """(centroid, bisector, max |quad - closed form| over the pieces)."""
        areas, moments, qerr = [], [], mpf(0)
        for a, b, at in self.pieces:
            i0, i1 = atom_integrals(at, a, b)
            if check_quad:
                q0 = mp.quad(lambda x: atom_value(at, x), [a, b])
                q1 = mp.quad(lambda x: x * atom_value(at, x), [a, b])
                qerr = max(qerr, abs(q0 - i0), abs(q1 - i1))
            areas.append(i0)
            moments.append(i1)
        total = mp.fsum(areas)
        centroid = mp.fsum(moments) / total
        half, acc = total / 2, mpf(0)
        for (a, b, at), ar in zip(self.pieces, areas):
            if acc + ar >= half:
                break
            acc += ar
        need = half - acc
        if at[0] == "c":
            bis = a + need / at[1]
        else:
            bis = self._solve(at, a, b, need)
        if check_quad:
            # The half-area condition checked by quadrature alone (no closed form).
            left = mp.fsum(mp.quad(lambda x, at=at2: atom_value(at, x), [p, min(q, bis)])
                           for p, q, at2 in self.pieces if p < bis)
            qerr = max(qerr, abs(left - half))
        return centroid, bis, qerr

    @staticmethod
    def _solve(at, a, b, need):
        """x in [a, b] with int_a^x atom = need: Newton safeguarded by bisection."""
        lo, hi, x = a, b, (a + b) / 2
        tol = mpf(10) ** (-DPS + 2)
        for _ in range(200):
            f = atom_integrals(at, a, x)[0] - need
            if f > 0:
                hi = x
            else:
                lo = x
            d = atom_value(at, x)
            nx = x - f / d if d > 0 else (lo + hi) / 2
            if not lo < nx < hi:
                nx = (lo + hi) / 2
            if abs(nx - x) <= tol * (1 + abs(x)) or hi - lo <= tol:
                return nx
            x = nx
        raise RuntimeError("bisector did not converge")


def reference(e, de, check_quad=True):
    agg = Aggregate(e, de)
    return agg.defuzzify(check_quad)


# ---------------------------------------------------------------------------------------
# Inputs
# ---------------------------------------------------------------------------------------

def inputs():
    """The fixed input set: grid, uniform, near zero, out of range, term centres."""
    rng = random.Random(SEED)
    u = rng.uniform
    rows = [((i - 40) / 40, (j - 40) / 40) for i in range(81) for j in range(81)]
    rows += [(u(-1, 1), u(-1, 1)) for _ in range(2000)]
    rows += [(u(-0.05, 0.05), u(-0.05, 0.05)) for _ in range(700)]
    rows += [(u(-0.005, 0.005), u(-0.005, 0.005)) for _ in range(300)]
    rows += [(u(-0.05, 0.05), u(-1, 1)) for _ in range(200)]
    rows += [(u(-1, 1), u(-0.05, 0.05)) for _ in range(200)]
    far = [1.0000000000000002, 1.001, 1.5, 2.0, 10.0, 1e300]
    far = far + [-f for f in far]
    rows += [(f, u(-1, 1)) for f in far] + [(u(-1, 1), f) for f in far]
    rows += [(f, g) for f in far for g in far[::3]]
    # Exact term centres, their +-sd points, shoulder starts and the universe ends.
    ks = [0.0, 0.015, 0.095, 0.275, 0.455, 0.52, 0.7, 0.88, 1.0]
    ks = sorted(set(ks + [-k for k in ks]))
    rows += [(a, b) for a in ks for b in ks]
    seen, out = set(), []
    for r in rows:
        if r not in seen:
            seen.add(r)
            out.append(r)
    return out


def write_csv(path=CSV, check_quad=True, limit=None):
    rows = inputs()[:limit]
    t0, qmax, done = time.time(), mpf(0), {}
    with open(path + ".tmp", "w") as f:
        f.write("e,de,centroid,bisector\n")
        for n, (e, de) in enumerate(rows):
            c, b, q = reference(e, de, check_quad)
            if q > mpf(10) ** -20:
                raise RuntimeError(f"quadrature disagrees at ({e}, {de}): {q}")
            qmax = max(qmax, q)
            c, b = float(c), float(b)
            done[(e, de)] = (c, b)
            f.write(f"{e!r},{de!r},{c!r},{b!r}\n")
            if n % 500 == 0:
                print(f"{n}/{len(rows)} {time.time() - t0:.0f}s", file=sys.stderr, flush=True)
    os.replace(path + ".tmp", path)
    sym = max((max(abs(c + done[(-e, -de)][0]), abs(b + done[(-e, -de)][1]))
               for (e, de), (c, b) in done.items() if (-e, -de) in done), default=None)
    print(f"rows {len(rows)}, {time.time() - t0:.0f} s, dps {mp.dps}, "
          f"max |quad - closed form| {mpmath.nstr(qmax, 3)}, "
          f"max mirror |f(e,de) + f(-e,-de)| over rows {sym}")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--selfcheck", action="store_true", help="validate the method")
    ap.add_argument("--brute", type=int, default=300, help="inputs for the dense-grid check")
    ap.add_argument("--only-brute", action="store_true", help="selfcheck: dense grid only")
    ap.add_argument("--points", type=int, default=10_000_001, help="dense-grid points")
    ap.add_argument("--sampled", type=int, metavar="N",
                    help="compare the CSV with N-point sampling (the crate uses 1001)")
    ap.add_argument("--no-quad", action="store_true",
                    help="skip the per-row mp.quad cross-check (closed forms only)")
    ap.add_argument("--limit", type=int, help="only the first LIMIT inputs (testing)")
    ap.add_argument("--out", default=CSV)
    args = ap.parse_args()
    mp.dps = DPS
    if args.selfcheck:
        from checks import selfcheck

        selfcheck(args.brute, args.points, args.only_brute)
    elif args.sampled:
        from checks import compare_sampled

        compare_sampled(args.sampled)
    else:
        write_csv(args.out, not args.no_quad, args.limit)


if __name__ == "__main__":
    main()
