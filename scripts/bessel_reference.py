#!/usr/bin/env python3
"""Reference values and approximation coefficients for src/numerics/special/bessel_{i,k}.rs.

Usage:
    python3 scripts/bessel_reference.py table         # writes src/numerics/special/data/*.txt
    python3 scripts/bessel_reference.py coefficients  # prints the Rust coefficient consts

Everything is computed with mpmath at mp.dps = 40.

`table` writes two files:
  * bessel_reference.txt: columns x, K0, K1, e^x K0, e^x K1, I0, I1, e^-x I0,
    e^-x I1 at more than 2000 doubles x in [1e-300, 700]: log-spaced from 1e-300,
    dense in (0, 10], log-spaced through 700, and every interval endpoint of the
    approximations together with its neighbouring doubles;
  * bessel_k_orders.txt: columns x, K0 .. K5 at a few points, for the recurrence test.
Each x is an exact double (written with repr, which round-trips); each value is
written with 21 significant digits.

`coefficients` prints, for each interval of the method described in the Rust
file headers, the coefficients as Rust consts with their bit patterns:
  * power-series coefficients (Taylor series in t = x^2/4), exact rationals and
    digamma values rounded once to double;
  * Chebyshev coefficients of g(x) = sqrt(x) e^{-+x} I/K(x) on [a, b] (in x) or on
    [X, inf) (in u = 1/x), computed by interpolation at 64 Chebyshev points and
    truncated where the sum of the dropped |c_j| is below 1e-18 times min |g|.
"""
import struct
import sys
from pathlib import Path

import mpmath as mp

mp.mp.dps = 40

ROOT = Path(__file__).resolve().parent.parent
DATA = ROOT / "src" / "special" / "data"

# Interval endpoints of the method (must agree with the Rust code).
K_SERIES_END = 1.0  # K0, K1: power series on (0, 1]
K_MID_END = 2.0  # K0, K1: Chebyshev in x on (1, 2], in 1/x on (2, inf)
I_SERIES_END = 8.0  # I0, I1: power series on [0, 8], Chebyshev in 1/x beyond

TRUNCATION = mp.mpf("1e-18")
NODES = 64


def hexbits(v):
    return "0x%016x" % struct.unpack("<Q", struct.pack("<d", v))[0]


def rust_array(name, values, doc):
    lines = ["/// " + d for d in doc]
    lines.append("const %s: [f64; %d] = [" % (name, len(values)))
    for v in values:
        f = float(v)
        lines.append("    %r, // %s" % (f, hexbits(f)))
    lines.append("];")
    return "\n".join(lines)


def chebyshev(g, a, b):
    """Chebyshev coefficients of g on [a, b], s = (2y - a - b)/(b - a)."""
    n = NODES
    nodes = [mp.cos(mp.pi * (k + mp.mpf(1) / 2) / n) for k in range(n)]
    vals = [g((b - a) / 2 * s + (a + b) / 2) for s in nodes]
    coeffs = []
    for j in range(n):
        acc = mp.fsum(vals[k] * mp.cos(mp.pi * j * (k + mp.mpf(1) / 2) / n) for k in range(n))
        coeffs.append(2 * acc / n)
    coeffs[0] /= 2
    floor = min(abs(v) for v in vals)
    for d in range(n):
        if mp.fsum(abs(c) for c in coeffs[d + 1 :]) < TRUNCATION * floor:
            return coeffs[: d + 1]
    raise RuntimeError("Chebyshev series did not converge on [%s, %s]" % (a, b))


def taylor(term, t_max, scale):
    """Coefficients term(k) until the tail term(k) t_max^k drops below 1e-19 * scale."""
    coeffs = []
    k = 0
    while True:
        c = term(k)
        coeffs.append(c)
        if abs(c) * mp.mpf(t_max) ** k < mp.mpf("1e-19") * scale and k > 2:
            return coeffs
        k += 1


def scaled_k(n):
    return lambda x: mp.sqrt(x) * mp.exp(x) * mp.besselk(n, x)


def scaled_k_of_u(n):
    # u = 1/x; at u = 0 the limit sqrt(pi/2).
    return lambda u: mp.sqrt(mp.pi / 2) if u == 0 else scaled_k(n)(1 / u)


def scaled_i_of_u(n):
    return lambda u: 1 / mp.sqrt(2 * mp.pi) if u == 0 else (
        mp.exp(-1 / u) * mp.besseli(n, 1 / u) / mp.sqrt(u)
    )


def coefficients():
    fac = mp.factorial
    ln2 = mp.log(2)
    out = []
    t_i = (mp.mpf(I_SERIES_END) / 2) ** 2
    t_k = (mp.mpf(K_SERIES_END) / 2) ** 2
    out.append(rust_array(
        "I0_SERIES",
        taylor(lambda k: 1 / fac(k) ** 2, t_i, mp.besseli(0, I_SERIES_END)),
        ["I0(x) = sum_k t^k / (k!)^2, t = x^2/4, on |x| <= 8."]))
    out.append(rust_array(
        "I1_SERIES",
        taylor(lambda k: 1 / (fac(k) * fac(k + 1)), t_i,
               mp.besseli(1, I_SERIES_END) * 2 / I_SERIES_END),
        ["I1(x) = (x/2) sum_k t^k / (k! (k+1)!), t = x^2/4, on |x| <= 8."]))
    out.append(rust_array(
        "I0_TAIL",
        chebyshev(scaled_i_of_u(0), mp.mpf(0), 1 / mp.mpf(I_SERIES_END)),
        ["sqrt(x) e^-x I0(x) on x > 8: Chebyshev series in s = 16/x - 1."]))
    out.append(rust_array(
        "I1_TAIL",
        chebyshev(scaled_i_of_u(1), mp.mpf(0), 1 / mp.mpf(I_SERIES_END)),
        ["sqrt(x) e^-x I1(x) on x > 8: Chebyshev series in s = 16/x - 1."]))
    out.append(rust_array(
        "K0_SERIES",
        taylor(lambda k: (ln2 + mp.digamma(k + 1)) / fac(k) ** 2, t_k, mp.mpf("0.1")),
        ["K0(x) + ln(x) I0(x) = sum_k (ln 2 + psi(k+1)) t^k / (k!)^2, t = x^2/4,",
         "on 0 < x <= 1; every coefficient is positive."]))
    out.append(rust_array(
        "K1_SERIES",
        taylor(lambda k: -(ln2 + (mp.digamma(k + 1) + mp.digamma(k + 2)) / 2)
               / (fac(k) * fac(k + 1)), t_k, mp.mpf("0.5")),
        ["(K1(x) - 1/x - ln(x) I1(x)) / (x/2) =",
         "-sum_k (ln 2 + (psi(k+1) + psi(k+2))/2) t^k / (k! (k+1)!), t = x^2/4, on 0 < x <= 1."]))
    for n in (0, 1):
        out.append(rust_array(
            "K%d_MID" % n,
            chebyshev(scaled_k(n), mp.mpf(K_SERIES_END), mp.mpf(K_MID_END)),
            ["sqrt(x) e^x K%d(x) on [1, 2]: Chebyshev series in s = 2x - 3." % n]))
        out.append(rust_array(
            "K%d_TAIL" % n,
            chebyshev(scaled_k_of_u(n), mp.mpf(0), 1 / mp.mpf(K_MID_END)),
            ["sqrt(x) e^x K%d(x) on x > 2: Chebyshev series in s = 4/x - 1." % n]))
    print("\n\n".join(out))


def fmt(v):
    return mp.nstr(v, 21, min_fixed=0, max_fixed=0, strip_zeros=False)


def sample_points():
    xs = set()
    # log-spaced from 1e-300 up to 1e-2: tiny arguments
    for k in range(400):
        xs.add(float(mp.mpf(10) ** (-300 + k * (298 / mp.mpf(399)))))
    # dense in (0, 10]
    for k in range(1, 1601):
        xs.add(k / 160)
    # log-spaced from 10 to 700
    for k in range(401):
        xs.add(float(10 * (mp.mpf(70) ** (mp.mpf(k) / 400))))
    # pseudo-random points in (0, 10] and (10, 700] (fixed linear congruential seed)
    state = 2024
    for k in range(400):
        state = (6364136223846793005 * state + 1442695040888963407) % 2**64
        r = state / 2**64
        xs.add(10 * r if k % 2 == 0 else 10 + 690 * r)
    # interval endpoints and their neighbouring doubles
    for e in (K_SERIES_END, K_MID_END, I_SERIES_END, 700.0):
        for d in (-2, -1, 0, 1, 2):
            bits = struct.unpack("<q", struct.pack("<d", e))[0] + d
            xs.add(struct.unpack("<d", struct.pack("<q", bits))[0])
    return sorted(x for x in xs if 0 < x <= 700)


def table():
    DATA.mkdir(parents=True, exist_ok=True)
    xs = sample_points()
    with open(DATA / "bessel_reference.txt", "w") as f:
        f.write("# Generated by scripts/bessel_reference.py (mpmath, mp.dps = 40).\n")
        f.write("# x K0 K1 exp(x)K0 exp(x)K1 I0 I1 exp(-x)I0 exp(-x)I1\n")
        for x in xs:
            m = mp.mpf(x)
            k0, k1 = mp.besselk(0, m), mp.besselk(1, m)
            i0, i1 = mp.besseli(0, m), mp.besseli(1, m)
            ep, em = mp.exp(m), mp.exp(-m)
            row = [k0, k1, ep * k0, ep * k1, i0, i1, em * i0, em * i1]
            f.write(repr(x) + " " + " ".join(fmt(v) for v in row) + "\n")
    with open(DATA / "bessel_k_orders.txt", "w") as f:
        f.write("# Generated by scripts/bessel_reference.py (mpmath, mp.dps = 40).\n")
        f.write("# x K0 K1 K2 K3 K4 K5\n")
        for x in (0.01, 0.1, 0.5, 1.0, 1.5, 2.0, 3.7, 8.0, 25.0, 100.0, 600.0):
            m = mp.mpf(x)
            f.write(repr(x) + " " + " ".join(fmt(mp.besselk(n, m)) for n in range(6)) + "\n")
    print("wrote %d points" % len(xs))


if __name__ == "__main__":
    mode = sys.argv[1] if len(sys.argv) > 1 else "table"
    if mode == "table":
        table()
    elif mode == "coefficients":
        coefficients()
    else:
        sys.exit(__doc__)
