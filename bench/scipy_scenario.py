#!/usr/bin/env python3
"""The benchmark scenario (bench/scenario.hpp) with scipy's RK45, timed against lawsim.

Usage: scipy_scenario.py LAWSIM_JSON
LAWSIM_JSON is `lawsim --json` of the same scenario. The closed loop is written here from the
doc blocks of generated/pvtol/laws/flat_bs.hpp and generated/pvtol/plant.hpp. The final state
must agree with lawsim's before anything is timed (exit 1 otherwise); then one line
`scipy_rk45_ms=<median CPU time of a run in ms> steps=<n> nfev=<n> gap=<max |difference|>`.
"""
import json
import math
import statistics
import sys
import time
import timeit

from scipy.integrate import solve_ivp

PARAMS = dict(g=9.81, eps=0.5, delta=1e-3, c=(1.0, 1.0, 1.0, 1.0), d=(1.0, 1.0, 1.0, 1.0))
START = [1.0, 0.5, 0.0, 0.3, 0.0, 0.5]
T_END = 20.0
AGREEMENT = 1e-8


def chain_coeffs(a1, a2, a3, a4):
    p, q = a1 * a2 + 1.0, a1 + a2
    return (p + a4 * (a1 + a3 * p), q + a1 + a3 * p + a4 * (p + a3 * q + 1.0),
            p + 2.0 + a3 * q + a4 * (q + a3), q + a3 + a4)


def make_rhs(g, eps, delta, c, d):
    kx, ky = chain_coeffs(*c), chain_coeffs(*d)

    def rhs(_t, z):
        x, vx, y, vy, theta, omega, ubar, ubard = z
        s, co = math.sin(theta), math.cos(theta)
        fx = (x - eps * s, vx - eps * omega * co, -ubar * s, -(ubard * s + omega * ubar * co))
        fy = (y + eps * (co - 1.0), vy - eps * omega * s, ubar * co - g, ubard * co - omega * ubar * s)
        ax = sum(k * f for k, f in zip(kx, fx)) - 2.0 * omega * ubard * co + omega * omega * ubar * s
        ay = sum(k * f for k, f in zip(ky, fy)) - 2.0 * omega * ubard * s - omega * omega * ubar * co
        u1 = ubar + eps * omega * omega
        u2 = (co * ax + s * ay) / (ubar + delta * math.copysign(1.0, ubar))
        return [vx, -u1 * s + u2 * eps * co, vy, u1 * co + u2 * eps * s - g, omega, u2, ubard, s * ax - co * ay]

    return rhs


def main():
    with open(sys.argv[1], encoding="utf-8") as f:
        lawsim = json.load(f)
    final = lawsim["summary"]["final_state"]
    names = ["x", "vx", "y", "vy", "theta", "omega"]
    rhs = make_rhs(**PARAMS)
    z0 = START + [PARAMS["g"], 0.0]

    def run():
        return solve_ivp(rhs, (0.0, T_END), z0, method="RK45", rtol=1e-8, atol=1e-10)

    sol = run()
    gap = max(abs(sol.y[i, -1] - final[n]) for i, n in enumerate(names))
    if not sol.success or not gap <= AGREEMENT:
        print(f"scipy_scenario: scipy's final state differs from lawsim's by {gap:g} (> {AGREEMENT:g})", file=sys.stderr)
        return 1
    # CPU time, as the benchmarks report it, so that other load on the machine counts less.
    cpu = statistics.median(timeit.repeat(run, number=1, repeat=5, timer=time.process_time))
    print(f"scipy_rk45_ms={cpu * 1e3:.3f} steps={len(sol.t) - 1} nfev={sol.nfev} gap={gap:.2g}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
