#!/usr/bin/env python3
"""Expected free-decay periods of a floating hull from its hydrodynamic database.

The expectations of the regress catalogue's panel-method decay scenarios
(assets/scenarios/regress/*_panel_*decay*.json, docs/regress.md). For one degree of
freedom j (heave 3, roll 4, pitch 5) of a freely floating body, the undamped natural frequency
solves

    omega_n^2 = C_jj / (M_jj + A_eff(omega_n)),

by fixed-point iteration from A(infinity), with A interpolated linearly in omega between the
database's frequencies. Heave of a body symmetric fore-aft and port-starboard couples with
nothing: A_eff = A33. Roll (pitch) about G couples with the free sway (surge), which has no
stiffness: at omega its equation -omega^2 ((m + A22) x2 + A24 x4) = 0 gives x2 = -A24 x4/(m + A22),
so A_eff = A44 - A24^2/(m + A22) (likewise A55 - A15^2/(m + A11)). The damped period of the
decay is T_d = 2 pi / (omega_n sqrt(1 - zeta^2)), zeta = (B_jj(omega_n) + B_visc) /
(2 (M_jj + A_eff) omega_n) (a single-degree-of-freedom oscillator at omega_n; the radiation
damping's own frequency dependence over the decay's band is not in it).

Input: the WAMIT files of `seaway hydro --hull H --method panel --out DIR` (DIR/H.1, ULEN 1)
and the mass properties: m [kg], the DOF's inertia about G [kg m^2] (heave: m) and C_jj (from
`seaway hydrostatics --hull H`).

With a sixth argument --cummins (after the optional B_VISC and RHO) it also solves the
linear Cummins equation of the released body in the frequency domain, the expectation for a
strongly damped decay (the box barge's heave, zeta 0.15, where the single-frequency T_d is not
enough: the damping varies by 20 % over the decay's band): released from rest at x0, x(t)/x0 =
1 - C_jj s(t), s(t) = (2/pi) int_0^inf Re H(w) sin(wt)/w dw (the step response of a causal
system), H = [Z(w)^-1]_jj with Z = C - w^2 (M + A(w)) + i w (B(w) + B_visc) on the DOF and its
coupled translation; A and B linear between the database's frequencies, A(infinity) and B -> 0
(linearly from the highest frequency to twice it) above them, A and B held and B -> 0 linearly
to w = 0 below the lowest. The period is then taken from x(t) on 0-DURATION s exactly as the
metric does (sim/metrics.cpp zero_crossing_period: 2 (last - first crossing) / (crossings - 1)).

usage: decay_periods.py STEM.1 DOF MASS_KG INERTIA C_JJ [B_VISC [RHO [--cummins DURATION_S]]]
"""
import math
import sys


def read_wamit1(path, rho):
    inf, table = {}, {}
    for line in open(path):
        f = line.split()
        if len(f) < 4:
            continue
        per, i, j, a = float(f[0]), int(f[1]), int(f[2]), float(f[3])
        k = (3 if i <= 3 else 4) + (0 if j <= 3 else 1)  # A/(rho L^k), L = 1
        if per == 0.0:
            inf[(i, j)] = a * rho
        elif per > 0.0:
            w = 2 * math.pi / per
            b = float(f[4]) * rho * w if len(f) > 4 else 0.0
            table.setdefault(w, {})[(i, j)] = (a * rho, b)
    ws = sorted(table)
    return inf, ws, table


def interp(ws, table, key, w, col):
    def val(x):
        return table[x].get(key, (0.0, 0.0))[col]
    if w <= ws[0]:
        return val(ws[0])
    for a, b in zip(ws, ws[1:]):
        if a <= w <= b:
            t = (w - a) / (b - a)
            return (1 - t) * val(a) + t * val(b)
    return val(ws[-1])


def main():
    if len(sys.argv) < 6:
        sys.exit(__doc__)
    path, dof = sys.argv[1], int(sys.argv[2])
    m, inertia, c = float(sys.argv[3]), float(sys.argv[4]), float(sys.argv[5])
    bvisc = float(sys.argv[6]) if len(sys.argv) > 6 else 0.0
    rho = float(sys.argv[7]) if len(sys.argv) > 7 and not sys.argv[7].startswith('--') else 1025.0
    inf, ws, table = read_wamit1(path, rho)
    # the coupled translation of a rotation: roll (4) with sway (2), pitch (5) with surge (1)
    tr = {4: 2, 5: 1}.get(dof)

    def a_eff(w, col=0):
        a = interp(ws, table, (dof, dof), w, col)
        if tr and col == 0:
            atr = interp(ws, table, (tr, tr), w, 0)
            acp = interp(ws, table, (tr, dof), w, 0)
            a -= acp * acp / (m + atr)
        return a

    w = math.sqrt(c / (inertia + inf.get((dof, dof), 0.0)))
    for it in range(200):
        wn = math.sqrt(c / (inertia + a_eff(w)))
        if abs(wn - w) < 1e-12:
            break
        w = wn
    a = a_eff(w)
    b = interp(ws, table, (dof, dof), w, 1)
    zeta = (b + bvisc) / (2 * (inertia + a) * w)
    tn = 2 * math.pi / w
    td = tn / math.sqrt(1 - zeta * zeta)
    if "--cummins" in sys.argv:
        duration = float(sys.argv[sys.argv.index("--cummins") + 1])
        tc, n = cummins_period(ws, table, inf, dof, tr, m, inertia, c, bvisc, duration)
        print(f"dof {dof}: linear Cummins decay over {duration:g} s: period {tc:.4f} s "
              f"({n} zero crossings)")
    print(f"dof {dof}: omega_n {w:.5f} rad/s (iterations {it + 1}), A_eff {a:.6g}, "
          f"A_jj {interp(ws, table, (dof, dof), w, 0):.6g}, B_jj {b:.6g}, zeta {zeta:.5f}, "
          f"T_n {tn:.4f} s, T_d {td:.4f} s")


def cummins_period(ws, table, inf, dof, tr, m, inertia, c, bvisc, duration):
    wmax = ws[-1]

    def ab(key, w):
        if w > wmax:
            a = inf.get(key, 0.0)
            b = interp(ws, table, key, wmax, 1) * max(0.0, 1.0 - (w - wmax) / wmax)
            return a, b
        a, b = interp(ws, table, key, w, 0), interp(ws, table, key, w, 1)
        if w < ws[0]:
            b *= w / ws[0]
        return a, b

    def h(w):
        a, b = ab((dof, dof), w)
        z = c - w * w * (inertia + a) + 1j * w * (b + bvisc)
        if not tr:
            return 1.0 / z
        a2, b2 = ab((tr, tr), w)
        a24, b24 = ab((tr, dof), w)
        z22 = -w * w * (m + a2) + 1j * w * b2
        z24 = -w * w * a24 + 1j * w * b24
        return z22 / (z22 * z - z24 * z24)

    # w grid: fine (0.0005) to 3 w_max, then coarser; trapezoidal
    grid, w = [], 0.0005
    while w < 40.0:
        grid.append(w)
        w += 0.0005 if w < 3 * wmax else 0.01
    hr = [h(x).real for x in grid]
    dws = [grid[1] - grid[0]] + [grid[i + 1] - grid[i - 1] for i in range(1, len(grid) - 1)]
    dws = [d / 2 for d in dws] + [(grid[-1] - grid[-2]) / 2]
    dws[0] = grid[0] + (grid[1] - grid[0]) / 2
    wts = [hr[i] * dws[i] / grid[i] for i in range(len(grid))]
    dt, ts, xs = 0.01, [], []
    t = 0.0
    while t <= duration + 1e-9:
        s_t = (2 / math.pi) * sum(wt * math.sin(x * t) for wt, x in zip(wts, grid))
        ts.append(t)
        xs.append(1.0 - c * s_t)
        t += dt
    first = last = None
    n = 0
    for i in range(1, len(ts)):
        a, b = xs[i - 1], xs[i]
        if not ((a < 0 <= b) or (a > 0 >= b)):
            continue
        tc = ts[i - 1] + (ts[i] - ts[i - 1]) * a / (a - b)
        first = tc if first is None else first
        last = tc
        n += 1
    return 2 * (last - first) / (n - 1), n


if __name__ == "__main__":
    main()
