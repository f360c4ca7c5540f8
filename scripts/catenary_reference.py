#!/usr/bin/env python3
"""High-precision reference solutions of the elastic catenary (models.md 6.2) for the Rust tests.

Writes sim/tests/fixtures/catenary_mp50.csv: a few hundred cases, each re-solved with mpmath at
50 significant digits (and checked to agree with a second solve at 80 digits to 1e-45 of the peak tension), straight from the
textbook equations of models.md 6.2:

    F1(H,V) = H L/EA + (H/W) [asinh(V/H) - asinh(V_A/H)]                          - l = 0
    F2(H,V) = (V L - W L^2/2)/EA + (H/W) [sqrt(1 + (V/H)^2) - sqrt(1 + (V_A/H)^2)] - h = 0
    V_A = V - W L,  T_A = sqrt(H^2 + V_A^2),  T_B = sqrt(H^2 + V^2)

The Rust solver evaluates these in cancellation-free and series forms in f64; here the
cancellation is absorbed by the working precision instead, so the two share no formula beyond the
equations themselves. The inextensible limit (EA -> infinity, the L/EA terms dropped) is solved
for the stiff-line regression.

Inputs are IEEE doubles written with repr() (exact round trip), drawn with a seeded splitmix64
(the generator of sim/src/towline/random_cases.rs) so the file is the same on every run:

    property   the property-test domain: L 10-300 m, chord 0.1-1.2 L, |h| <= min(0.5 L, chord),
               |W| 5-500 N/m log-uniform with either sign, EA 1e6-1e10 N log-uniform
    extended   the same geometry with EA 1e6-1e20 N and |W| 1e-9-500 N/m (both log-uniform)
    stiff      span 79 m, height -6.6 m, L 80 m, W 31.13 N/m with EA 1e8 ... 1e20 N,
               and the inextensible limit (ea = inf)
    near_taut  chord/L - 1 = +-1e-3, +-1e-5 (and +-1e-7 for EA <= 1e12) on stiff lines
    neutral    near-neutral weights (|W| 1e-6-1e-2 N/m, the solver's series branch)
    escort     80 mm HMPE on escort geometry (W 31.1 or -1.60 N/m, EA 2.265e8 N)

Usage (from the repository root; needs `pip install mpmath`):

    python3 scripts/catenary_reference.py            # rewrites the fixture
    python3 scripts/catenary_reference.py --check    # re-solves and compares with the file

Columns: family, span_m, height_m, length_m, weight_n_m, ea_n (inputs, exact doubles), then
th_n, tv_b_n, va_n, t_a_n, t_b_n (the reference, 20 significant digits).
"""

import math
import sys
from pathlib import Path

import mpmath
from mpmath import mp, mpf

OUT = Path(__file__).resolve().parent.parent / "sim" / "tests" / "fixtures" / "catenary_mp50.csv"
HEADER = "family,span_m,height_m,length_m,weight_n_m,ea_n,th_n,tv_b_n,va_n,t_a_n,t_b_n"
MASK = (1 << 64) - 1


class SplitMix64:
    """splitmix64 (Steele, Lea & Flood 2014), as in sim/src/towline/random_cases.rs."""

    def __init__(self, seed):
        self.s = seed & MASK

    def next_u64(self):
        self.s = (self.s + 0x9E3779B97F4A7C15) & MASK
        z = self.s
        z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & MASK
        z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & MASK
        return z ^ (z >> 31)

    def unit(self):
        return (self.next_u64() >> 11) / float(1 << 53)

    def range(self, lo, hi):
        return lo + (hi - lo) * self.unit()

    def log_range(self, lo, hi):
        return math.exp(math.log(lo) + (math.log(hi) - math.log(lo)) * self.unit())


def case_from_chord(chord, height, length, weight, ea):
    return (math.sqrt(max(chord * chord - height * height, 0.0)), height, length, weight, ea)


def random_case(rng, ea_range, w_range):
    length = rng.range(10.0, 300.0)
    chord = rng.range(0.1, 1.2) * length
    hmax = min(0.5 * length, chord)
    height = rng.range(-hmax, hmax)
    sign = -1.0 if rng.unit() < 0.5 else 1.0
    weight = sign * rng.log_range(*w_range)
    ea = rng.log_range(*ea_range)
    return case_from_chord(chord, height, length, weight, ea)


def cases():
    out = []
    rng = SplitMix64(0x5EED_CA7E_0001)
    out += [("property", random_case(rng, (1e6, 1e10), (5.0, 500.0))) for _ in range(160)]
    rng = SplitMix64(0x5EED_CA7E_0002)
    out += [("extended", random_case(rng, (1e6, 1e20), (1e-9, 500.0))) for _ in range(160)]
    for ea in [1e8, 1e12, 1e14, 1e16, 1e17, 1e18, 1e19, 1e20, math.inf]:
        out.append(("stiff", (79.0, -6.6, 80.0, 31.13, ea)))
    for ea in [1e8, 1e10, 1e12, 1e16, 1e20]:
        for excess in [1e-3, -1e-3, 1e-5, -1e-5] + ([1e-7, -1e-7] if ea <= 1e12 else []):
            for w, h in [(31.13, -6.6), (-1.6, 3.0), (1e-9, 10.0)]:
                out.append(("near_taut", case_from_chord(80.0 * (1.0 + excess), h, 80.0, w, ea)))
    rng = SplitMix64(0x5EED_CA7E_0003)
    for _ in range(30):
        length = rng.range(20.0, 200.0)
        chord = rng.range(0.5, 1.05) * length
        height = rng.range(-0.3, 0.3) * chord
        weight = (-1.0 if rng.unit() < 0.5 else 1.0) * rng.log_range(1e-6, 1e-2)
        out.append(("neutral", case_from_chord(chord, height, length, weight, 2.265e8)))
    rng = SplitMix64(0x5EED_CA7E_0004)
    for _ in range(40):
        length = rng.range(40.0, 120.0)
        chord = rng.range(0.95, 1.005) * length
        height = min(max(rng.range(-15.0, 5.0), -chord), chord)
        weight = 31.1 if rng.unit() < 0.5 else -1.60
        out.append(("escort", case_from_chord(chord, height, length, weight, 2.265e8)))
    return out


def residual(c, hh, v):
    """(F1, F2) at (H, V) in the current precision; EA = inf drops the elastic terms."""
    l, h, length, w, ea = c
    va = v - w * length
    f1 = (hh / w) * (mpmath.asinh(v / hh) - mpmath.asinh(va / hh)) - l
    f2 = (hh / w) * (mpmath.sqrt(1 + (v / hh) ** 2) - mpmath.sqrt(1 + (va / hh) ** 2)) - h
    if ea is not None:
        f1 += hh * length / ea
        f2 += (v * length - w * length * length / 2) / ea
    return f1, f2


def jacobian(c, hh, v):
    _, _, length, w, ea = c
    a = v / hh
    b = (v - w * length) / hh
    sa = mpmath.sqrt(1 + a * a)
    sb = mpmath.sqrt(1 + b * b)
    le = length / ea if ea is not None else mpf(0)
    j11 = le + (mpmath.asinh(a) - mpmath.asinh(b) - (a / sa - b / sb)) / w
    j12 = (1 / sa - 1 / sb) / w
    j22 = le + (a / sa - b / sb) / w
    return j11, j12, j22


def seed(c):
    """Peyrot & Goulois (1979) seed, floored as in models.md 6.4."""
    l, h, length, w, ea = c
    chord = math.hypot(l, h)
    lam = 0.2 if length <= chord else math.sqrt(3.0 * ((length * length - h * h) / (l * l) - 1.0))
    strain = max(chord / length - 1.0, 0.0)
    h0 = max(abs(w) * l / (2.0 * lam), (ea * strain if ea != math.inf else 0.0), 1e-6 * abs(w) * length)
    lam = abs(w) * l / (2.0 * h0)
    coth = 1.0 / math.tanh(lam) if lam > 1e-8 else 1.0 / lam
    return h0, 0.5 * abs(w) * h * coth + 0.5 * w * length


def solve(c, dps):
    """Damped Newton; returns (H, V) once the Newton step is below 10^-dps of the peak tension.

    The working precision is dps + 30 digits: up to ~20 digits go to the cancellation in
    asinh(V/H) - asinh(V_A/H) of nearly weightless, very taut lines (W L/H down to 1e-20) and to the
    conditioning of (H, V) in the position residual of stiff, nearly taut lines.
    """
    with mp.workdps(dps + 30):
        l, h, length, w, ea = c
        cm = (mpf(l), mpf(h), mpf(length), mpf(w), None if ea == math.inf else mpf(ea))
        h0, v0 = seed(c)
        hh, v = mpf(h0), mpf(v0)
        f1, f2 = residual(cm, hh, v)
        fn = max(abs(f1), abs(f2))
        tol = mpf(10) ** (-dps)
        for _ in range(2000):
            j11, j12, j22 = jacobian(cm, hh, v)
            det = j11 * j22 - j12 * j12
            dh = (j12 * f2 - j22 * f1) / det
            dv = (j12 * f1 - j11 * f2) / det
            t = max(mpmath.sqrt(hh * hh + v * v), mpmath.sqrt(hh * hh + (v - cm[3] * cm[2]) ** 2))
            if max(abs(dh), abs(dv)) < tol * t:
                return hh + dh, v + dv
            s = mpf(1)
            if hh + dh < hh / 10:
                s = (hh / 10 - hh) * 0.999 / dh
            while True:
                ht, vt = hh + s * dh, v + s * dv
                g1, g2 = residual(cm, ht, vt)
                gn = max(abs(g1), abs(g2))
                if gn < fn or s < mpf(10) ** -30:
                    break
                s /= 2
            hh, v, f1, f2, fn = ht, vt, g1, g2, gn
        raise RuntimeError(f"no convergence for {c}")


def reference(c):
    hh, v = solve(c, 50)
    h2, v2 = solve(c, 80)
    with mp.workdps(110):
        _, _, length, w, _ = c
        va = v - mpf(w) * mpf(length)
        ta = mpmath.sqrt(hh * hh + va * va)
        tb = mpmath.sqrt(hh * hh + v * v)
        # the 50-digit solve agrees with the 80-digit one far below the tests' 1e-9
        agree = max(abs(hh - h2), abs(v - v2)) / max(ta, tb)
        if agree > mpf(10) ** -45:
            raise RuntimeError(f"50 and 80 digits disagree by {agree} for {c}")
        return [hh, v, va, ta, tb]


def row(family, c, ref):
    inputs = ",".join(repr(float(x)) for x in c)
    return f"{family},{inputs}," + ",".join(mpmath.nstr(x, 20, min_fixed=1, max_fixed=0) for x in ref)


def main():
    lines = [HEADER]
    for family, c in cases():
        lines.append(row(family, c, reference(c)))
    text = "\n".join(lines) + "\n"
    if "--check" in sys.argv:
        old = OUT.read_text()
        if old != text:
            sys.exit(f"{OUT} differs from a fresh solve")
        print(f"{OUT}: {len(lines) - 1} cases, identical")
        return
    OUT.parent.mkdir(parents=True, exist_ok=True)
    OUT.write_text(text)
    print(f"wrote {OUT}: {len(lines) - 1} cases")


if __name__ == "__main__":
    main()
