#!/usr/bin/env python3
"""Pieces of run_cfd_validation.sh (pure Python, no numpy).

usage:
  cfd_validation.py table SWEEP_PREFIX STRIP_TABLE FIN_CANT OUT.csv
      the coefficient-model table from a flexflight-cfd sweep (<prefix>_coefficients.csv and
      <prefix>_sweep.csv): CX0, CX2, CNa, Cma, CN2, Cm2 of the sweep's fit (CN2, Cm2 are 0
      unless the sweep has two sizes of alpha besides 0); Cld from the sweep's roll
      moment at alpha = 0 (Cl = -CMx in mesh axes, divided by the fin cant in rad); Cmq and
      Clp of the strip model's table (STRIP_TABLE, interpolated in Mach), which a steady sweep
      cannot give.
  cfd_validation.py compare CFD.csv TABLE.csv [TOLERANCE]
      fast and slow epicyclic frequencies and damping of both flights (linear prediction of the
      complex yaw in arc length as plot.py and tests/flow/test_arl_case.cpp, of order 4 on a
      5 cm grid to take the CFD run's spin-frequency component too); exit 1 when a
      frequency differs by more than TOLERANCE (relative, default 0.05).
"""
import cmath
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
from cfd_table import make_table, read_table  # noqa: E402  (scripts/cfd_table.py)


def columns(path):
    rows = read_table(path)
    return {k: [r[k] for r in rows] for k in rows[0]}


def solve(a, b):
    """Gaussian elimination with partial pivoting (complex)."""
    n = len(b)
    m = [row[:] + [b[i]] for i, row in enumerate(a)]
    for k in range(n):
        p = max(range(k, n), key=lambda i: abs(m[i][k]))
        m[k], m[p] = m[p], m[k]
        for i in range(k + 1, n):
            f = m[i][k] / m[k][k]
            for j in range(k, n + 1):
                m[i][j] -= f * m[k][j]
    x = [0j] * n
    for i in reversed(range(n)):
        x[i] = (m[i][n] - sum(m[i][j] * x[j] for j in range(i + 1, n))) / m[i][i]
    return x


def poly_roots(c):
    """Roots of z^n + c[0] z^(n-1) + ... + c[n-1] (Durand-Kerner)."""
    n = len(c)
    z = [(0.4 + 0.9j) ** k for k in range(n)]
    f = lambda x: sum(ci * x ** (n - 1 - i) for i, ci in enumerate(c)) + x ** n  # noqa: E731
    for _ in range(500):
        z = [zi - f(zi) / math.prod(zi - zj for j, zj in enumerate(z) if j != i)
             for i, zi in enumerate(z)]
    return z


def epicyclic(path, ds=0.05, order=4):
    c = columns(path)
    t = c["time"]
    s, xi, speed = [0.0], [], []
    for i in range(len(t)):
        w, x, y, z = (c[f"body.quat[{k}]"][i] for k in range(1, 5))
        e = (1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y))
        v = [c[f"body.v_I[{k}]"][i] for k in range(1, 4)]
        V = math.sqrt(sum(u * u for u in v))
        speed.append(V)
        xi.append(complex(v[1] / V - e[1], v[2] / V - e[2]))
        if i > 0:
            s.append(s[-1] + 0.5 * (V + speed[-2]) * (t[i] - t[i - 1]))
    u, k, g = [], 0, 0.0
    while g <= s[-1]:
        while k + 1 < len(s) - 1 and s[k + 1] < g:
            k += 1
        f = (g - s[k]) / (s[k + 1] - s[k])
        u.append(xi[k] + f * (xi[k + 1] - xi[k]))
        g += ds
    rows = [[u[i + order - 1 - j] for j in range(order)] for i in range(len(u) - order)]
    rhs = [-u[i + order] for i in range(len(u) - order)]
    ata = [[sum(r[a].conjugate() * r[b] for r in rows) for b in range(order)]
           for a in range(order)]
    atb = [sum(r[a].conjugate() * y for r, y in zip(rows, rhs)) for a in range(order)]
    a = solve(ata, atb)
    # Roots per metre. Besides the two epicyclic modes: the slow gravity drift and, in the CFD
    # run, a component at the spin frequency (the mesh's small asymmetry turning with the body);
    # the modes are the two fastest roots slower than half the smallest spin.
    p_min = min(c["body.omega_B[1]"]) / (sum(speed) / len(speed))
    roots = [cmath.log(z) / ds for z in poly_roots(a)]
    roots = [r for r in roots if abs(r.imag) < 0.5 * p_min and abs(r.real) < abs(r.imag)]
    roots = sorted(roots, key=lambda r: -abs(r.imag))[:2]
    roots.sort(key=lambda r: -r.imag)
    Vm = sum(speed) / len(speed)
    return roots, Vm, c


def compare(cfd, table, tol):
    ok = True
    (rc, Vc, cc), (rt, Vt, ct) = epicyclic(cfd), epicyclic(table)
    deg = 180 / math.pi
    for name, c, V in (("CFD", cc, Vc), ("table", ct, Vt)):
        print(f"{name:5s}: {c['time'][-1]:.4f} s, Mach {c['flow.mach'][0]:.3f} -> "
              f"{c['flow.mach'][-1]:.3f}, spin {c['body.omega_B[1]'][0]:.0f} -> "
              f"{c['body.omega_B[1]'][-1]:.0f} rad/s, max total yaw "
              f"{max(c['flow.alpha_total']) * deg:.3f} deg, mean speed {V:.1f} m/s")
    for path, roots in ((cfd, rc), (table, rt)):
        if len(roots) < 2:
            print(f"cfd_validation.py: {path}: the fit of its complex yaw finds {len(roots)} of "
                  "the 2 epicyclic modes (oscillating slower than half the spin and damped or "
                  "growing more slowly than they turn); no frequencies to compare",
                  file=sys.stderr)
            return False
    for i, name in enumerate(("fast", "slow")):
        fc, ft = rc[i].imag * Vc, rt[i].imag * Vt
        dc, dt = rc[i].real * Vc, rt[i].real * Vt
        rel = fc / ft - 1
        print(f"{name} mode: CFD {fc:+.1f} rad/s ({fc / 2 / math.pi:+.2f} Hz), damping "
              f"{dc:+.1f} 1/s; table {ft:+.1f} rad/s ({ft / 2 / math.pi:+.2f} Hz), damping "
              f"{dt:+.1f} 1/s; frequency difference {100 * rel:+.2f} %")
        ok = ok and abs(rel) <= tol
    print(f"frequencies within {100 * tol:.0f} %: {'yes' if ok else 'NO'}")
    return ok


if __name__ == "__main__":
    if len(sys.argv) == 6 and sys.argv[1] == "table":
        make_table(sys.argv[2], sys.argv[3], float(sys.argv[4]), sys.argv[5])
    elif len(sys.argv) in (4, 5) and sys.argv[1] == "compare":
        tol = float(sys.argv[4]) if len(sys.argv) == 5 else 0.05
        sys.exit(0 if compare(sys.argv[2], sys.argv[3], tol) else 1)
    else:
        sys.exit(__doc__)
