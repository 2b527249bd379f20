#!/usr/bin/env python3
"""The scipy side of `cargo xtask bench-compare`'s optimiser cases (issue 24).

An independent numpy model and scipy search for

    ride optimize MODEL --free KEY=LO:HI... --objective METRIC [--constraint METRIC<=LIMIT...]
                  (--class C --speed V | --condition class=C,speed=V... [--weights W,...])
    ride pareto   MODEL --free KEY=LO:HI... --objectives A,B --designs N --class C --speed V

on the quarter car, taking the same arguments:

- the model is `sweep.py`'s: read from the same TOML file and assembled from its elements, its
  complex response to the road solved for every frequency at once;
- the road metrics are r.m.s. values of the ISO 8608 road (waviness 2, n0 = 0.1 cycles/m,
  Gd(n0) = 16e-6 * 4^class m^3, spatial band 0.011-2.83 cycles/m) over the temporal band within
  0.5-80 Hz, by Simpson's rule on 4001 log-spaced frequencies (ride's are closed forms);
- the search is scipy's SLSQP (forward-difference gradients, its default) on the free keys
  scaled to the unit box, started from the file's design and from each point of the box's
  3^n grid, the best feasible result kept (within 1e-6 of each limit), with every constraint
  held in every condition, as ride's are;
- a front is the epsilon-constraint method at each of ride's front points: minimise A with
  B <= B of that point, so that the two can be compared point by point.

With --check-against FILE (ride's JSON optimum or CSV front) it compares, prints `agreement ...`
on stderr and exits 1 beyond 1e-6 relative in the objective (and each front point's A). It
prints the compute time (after imports and file reading) on stderr as `compute_s=<seconds>`.
"""

import argparse
import csv
import json
import math
import sys
import time
import tomllib

import numpy as np
from scipy.integrate import simpson
from scipy.optimize import minimize

from sweep import Design, coefficients, set_key

N0 = 0.1
SPATIAL_BAND = (0.011, 2.83)
BAND_HZ = (0.5, 80.0)
POINTS = 4001
# the quarter car's DOF order, as sweep.py builds it
WHEEL, BODY, SEAT = 0, 1, 2
TOLERANCE = 1e-6


def road(spec):
    """(Gd(n0) m^3, speed m/s) of `class=C,speed=V`."""
    kv = dict(p.split("=", 1) for p in spec.split(",") if p)
    cls = "ABCDEFGH".index(kv["class"].strip().upper())
    return 16e-6 * 4.0**cls, float(kv["speed"])


def metrics(doc, roads):
    """{metric: [value per road]} of the design `doc`."""
    d = Design(doc)
    out = {"seat_accel_rms": [], "suspension_travel_rms": []}
    for gd, v in roads:
        lo, hi = max(BAND_HZ[0], v * SPATIAL_BAND[0]), min(BAND_HZ[1], v * SPATIAL_BAND[1])
        u = np.linspace(math.log(lo), math.log(hi), POINTS)
        f = np.exp(u)
        w = 2.0 * np.pi * f
        coef = coefficients(w, d.mc, d.mk)
        dyn = (coef @ d.basis).reshape(-1, d.n, d.n)
        x = np.linalg.solve(dyn, (coef @ d.rhs)[..., None])[..., 0]
        g = gd * (f / v / N0) ** -2.0 / v
        # df = f du: the integrals over log-spaced frequencies
        rms = lambda h2: math.sqrt(simpson(h2 * g * f, x=u))  # noqa: E731
        out["seat_accel_rms"].append(rms(w**4 * np.abs(x[:, SEAT]) ** 2))
        out["suspension_travel_rms"].append(rms(np.abs(x[:, BODY] - x[:, WHEEL]) ** 2))
    return out


class Problem:
    def __init__(self, doc, free, objective, constraints, roads, weights):
        self.doc, self.free, self.objective = doc, free, objective
        self.constraints, self.roads = constraints, roads
        self.weights = weights or [1.0] * len(roads)
        self.cache = {}
        self.evaluations = 0

    def at(self, t):
        key = tuple(np.clip(t, 0.0, 1.0))
        if key not in self.cache:
            self.evaluations += 1
            doc = json.loads(json.dumps(self.doc))
            for (k, lo, hi), ti in zip(self.free, key):
                set_key(doc, k, lo + ti * (hi - lo))
            self.cache[key] = metrics(doc, self.roads)
        return self.cache[key]

    def value(self, t):
        m = self.at(t)[self.objective]
        return sum(w * x for w, x in zip(self.weights, m)) / sum(self.weights)

    def feasible(self, t):
        m = self.at(t)
        return all(m[c][i] <= lim * (1.0 + TOLERANCE)
                   for c, lim in self.constraints for i in range(len(self.roads)))

    def solve(self):
        """The best feasible SLSQP result from the file's design and the 3^n grid of the box."""
        n = len(self.free)
        file = [(self.doc_value(k) - lo) / (hi - lo) for k, lo, hi in self.free]
        grid = np.array(np.meshgrid(*[[0.0, 0.5, 1.0]] * n)).reshape(n, -1).T
        scale = abs(self.value(file)) or 1.0
        cons = [
            {"type": "ineq", "fun": lambda t, m=m, lim=lim, i=i: 1.0 - self.at(t)[m][i] / lim}
            for m, lim in self.constraints
            for i in range(len(self.roads))
        ]
        best = None
        for start in [file, *grid]:
            r = minimize(lambda t: self.value(t) / scale, start, method="SLSQP",
                         bounds=[(0.0, 1.0)] * n, constraints=cons,
                         options={"ftol": 1e-14, "maxiter": 500})
            t = np.clip(r.x, 0.0, 1.0)
            if self.feasible(t) and (best is None or self.value(t) < self.value(best)):
                best = t
        if best is None:
            sys.exit("SLSQP found no feasible design from any start")
        values = {k: lo + ti * (hi - lo) for (k, lo, hi), ti in zip(self.free, best)}
        return values, self.value(best)

    def doc_value(self, key):
        node = self.doc
        for p in key.split("."):
            node = node[p]
        return node


def parse():
    a = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    a.add_argument("command", choices=["optimize", "pareto"])
    a.add_argument("model")
    a.add_argument("--free", action="append", required=True)
    a.add_argument("--objective")
    a.add_argument("--objectives")
    a.add_argument("--constraint", action="append", default=[])
    a.add_argument("--class", dest="cls", default="C")
    a.add_argument("--speed", type=float)
    a.add_argument("--condition", action="append", default=[])
    a.add_argument("--weights")
    a.add_argument("--designs", type=int)
    a.add_argument("--check-against")
    return a.parse_args()


def main():
    a = parse()
    with open(a.model, "rb") as fh:
        doc = tomllib.load(fh)
    start = time.perf_counter()
    free = [(k, float(lo), float(hi))
            for k, r in (f.split("=", 1) for f in a.free) for lo, hi in [r.split(":")]]
    cons = [(m, float(lim)) for m, lim in (c.split("<=") for c in a.constraint)]
    roads = [road(c) for c in a.condition] or [road(f"class={a.cls},speed={a.speed}")]
    weights = [float(w) for w in a.weights.split(",")] if a.weights else None
    if a.command == "optimize":
        p = Problem(doc, free, a.objective, cons, roads, weights)
        values, objective = p.solve()
        result = {"values": values, "objective": objective, "evaluations": p.evaluations}
        compute = time.perf_counter() - start
        json.dump(result, sys.stdout, indent=2)
        print()
        if a.check_against:
            check_optimum(result, a.check_against)
    else:
        oa, ob = a.objectives.split(",")
        with open(a.check_against) as fh:
            ride_front = [{k: float(v) for k, v in row.items()} for row in csv.DictReader(fh)]
        front = []
        for pt in ride_front:
            p = Problem(doc, free, oa, cons + [(ob, pt[ob])], roads, weights)
            front.append(p.solve()[1])
        compute = time.perf_counter() - start
        worst = max(abs(s / pt[oa] - 1.0) for s, pt in zip(front, ride_front))
        print(f"agreement: {oa} at each of ride's {len(front)} front points to {worst:.1e} "
              f"relative (SLSQP, epsilon-constraint on {ob})", file=sys.stderr)
        if worst > TOLERANCE:
            sys.exit(1)
    print(f"compute_s={compute:.6f}", file=sys.stderr)


def check_optimum(result, path):
    with open(path) as fh:
        ride = json.load(fh)
    d_obj = abs(result["objective"] / ride["objective"]["value"] - 1.0)
    d_val = max(abs(v / ride["values"][k] - 1.0) for k, v in result["values"].items())
    print(f"agreement: objective to {d_obj:.1e} relative, keys to {d_val:.1e} "
          f"(ride {ride['evaluations']} designs, SLSQP {result['evaluations']})", file=sys.stderr)
    if d_obj > TOLERANCE:
        sys.exit(1)


if __name__ == "__main__":
    main()
