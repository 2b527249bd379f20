#!/usr/bin/env python3
"""The numpy side of `cargo xtask bench-compare` (issue 11).

An independent numpy implementation of

    ride sweep MODEL --param KEY=START:STOP:STEP --input heave --output DOF
               --f-min F0 --f-max F1 --points N --reduce peak

written the way a numpy user would write it at their best:

- the model is read from the same TOML file and assembled from its elements (springs, dampers,
  Maxwell corners, roll bar, seat mounts) between points of rigid bodies, with the same DOF order
  and the same ISO 8855 point kinematics as `ride-model` (docs/model.md);
- per design variant, the dynamic matrix D(w) = -w^2 M + jw C + K + sum_m Z_m(w) g_m g_m^T is
  built for every frequency at once by broadcasting (the condensed Maxwell form,
  Z(w) = jwc k / (k + jwc)), and solved with one batched `np.linalg.solve`;
- the peak of |X_dof| on the grid is refined by golden-section search between its neighbouring
  grid points to 1e-7 relative, as `ride::response::golden_max` does, vectorised over all
  variants (one batched solve per golden-section step).

It prints the same CSV as `ride sweep` (key, peak_mag, peak_freq_hz), so that the two can be
compared number by number, and the compute time (after imports and file reading) on stderr as
`compute_s=<seconds>`.
"""

import argparse
import math
import sys
import time
import tomllib

import numpy as np

RATIO = (math.sqrt(5.0) - 1.0) / 2.0


class Builder:
    """Elements between DOFs and road inputs; a linear form is a dict {("d"|"r", index): coeff}."""

    def __init__(self):
        self.names, self.masses, self.roads, self.elements = [], [], [], []

    def dof(self, name, mass):
        self.names.append(name)
        self.masses.append(mass)
        return {("d", len(self.names) - 1): 1.0}

    def road(self, name):
        self.roads.append(name)
        return {("r", len(self.roads) - 1): 1.0}

    def rigid_body(self, heave, pitch, roll, origin):
        """Returns point(x, y): the vertical displacement z - (x - x0) pitch + (y - y0) roll."""
        h = self.dof(*heave)
        p = self.dof(*pitch)
        r = self.dof(*roll)

        def point(x, y):
            return combine(h, (p, -(x - origin[0])), (r, y - origin[1]))

        return point, p, r

    def add(self, kind, value, a, b, k_series=None):
        self.elements.append((kind, value, k_series, a, b))

    def matrices(self):
        """M, C, K (n x n), the road matrices Kr, Cr (n x roads) and the Maxwell terms."""
        n, nr = len(self.names), len(self.roads)
        m = np.diag(self.masses)
        c, k = np.zeros((n, n)), np.zeros((n, n))
        cr, kr = np.zeros((n, nr)), np.zeros((n, nr))
        maxwell = []
        for kind, value, k_series, a, b in self.elements:
            g = combine(a, (b, -1.0))
            gd, gr = np.zeros(n), np.zeros(nr)
            for (where, i), coeff in g.items():
                (gd if where == "d" else gr)[i] += coeff
            if kind == "spring":
                k += value * np.outer(gd, gd)
                kr -= value * np.outer(gd, gr)
            elif kind == "damper":
                c += value * np.outer(gd, gd)
                cr -= value * np.outer(gd, gr)
            else:
                maxwell.append((value, k_series, gd, gr))
        return m, c, k, cr, kr, maxwell


def combine(*terms):
    """a + sum of coeff * form, for terms given as form or (form, coeff)."""
    out = {}
    for t in terms:
        form, coeff = (t, 1.0) if isinstance(t, dict) else t
        for key, v in form.items():
            out[key] = out.get(key, 0.0) + coeff * v
    return out


def corner(b, name, axle, hub, top, road):
    b.add("spring", axle["tyre_stiffness"], hub, road)
    if axle.get("tyre_damping", 0.0) > 0.0:
        b.add("damper", axle["tyre_damping"], hub, road)
    b.add("spring", axle["spring_stiffness"], top, hub)
    kd = axle.get("top_mount_stiffness")
    if kd is not None and axle["damping"] == 0.0:
        return
    if kd is not None and math.isfinite(kd):
        b.add("maxwell", axle["damping"], hub, top, k_series=kd)
    else:
        b.add("damper", axle["damping"], top, hub)


def full_vehicle(p):
    b = Builder()
    s, g = p["seat"], p["geometry"]
    seat, seat_p, seat_r = b.rigid_body(
        ("seat_bounce", s["mass"]),
        ("seat_pitch", s["pitch_inertia"]),
        ("seat_roll", s["roll_inertia"]),
        (s["x"], s["y"]),
    )
    body, body_p, body_r = b.rigid_body(
        ("body_heave", p["body"]["mass"]),
        ("body_pitch", p["body"]["pitch_inertia"]),
        ("body_roll", p["body"]["roll_inertia"]),
        (0.0, 0.0),
    )
    l1, l2 = g["cg_to_front_axle"], -g["cg_to_rear_axle"]
    bl, br = g["cg_to_left_wheels"], -g["cg_to_right_wheels"]
    corners = [("fl", l1, bl, "front"), ("rl", l2, bl, "rear"), ("rr", l2, br, "rear"),
               ("fr", l1, br, "front")]
    hubs = [b.dof(f"wheel_{name}", p[axle]["hub_mass"]) for name, _, _, axle in corners]
    for hub, (name, x, y, axle) in zip(hubs, corners):
        corner(b, name, p[axle], hub, body(x, y), b.road(f"road_{name}"))
    bar = p["roll_bar"]
    left, right = (0, 3) if bar.get("axle", "rear") == "front" else (1, 2)
    lever = (g["cg_to_left_wheels"] + g["cg_to_right_wheels"]
             if bar.get("lever", "track") == "track"
             else g["cg_to_front_axle"] + g["cg_to_rear_axle"])
    k_bar = bar["stiffness"] / lever**2
    if bar.get("kind", "hub_to_hub") == "hub_to_hub":
        b.add("spring", k_bar, hubs[right], hubs[left])
    else:
        tops = [body(x, y) for _, x, y, _ in corners]
        rel = combine(tops[left], (hubs[left], -1.0), (tops[right], -1.0), hubs[right])
        b.add("spring", k_bar, rel, {})
    rp, rr = s["mount_half_spacing_x"], s["mount_half_spacing_y"]
    for dx, dy in [(rp, rr), (-rp, rr), (-rp, -rr), (rp, -rr)]:
        x, y = s["x"] + dx, s["y"] + dy
        b.add("spring", s["mount_stiffness"], seat(x, y), body(x, y))
        b.add("damper", s["mount_damping"], seat(x, y), body(x, y))
    for k, c, a, o in [("pitch_stiffness", "pitch_damping", seat_p, body_p),
                       ("roll_stiffness", "roll_damping", seat_r, body_r)]:
        b.add("spring", s[k], a, o)
        b.add("damper", s[c], a, o)
    return b


def quarter_car(p):
    b = Builder()
    wheel = b.dof("wheel", p["wheel"]["mass"])
    body = b.dof("body", p["body"]["mass"])
    seat = b.dof("seat", p["seat"]["mass"])
    road = b.road("road")
    sus = p["suspension"]
    axle = {"tyre_stiffness": p["tyre"]["stiffness"],
            "tyre_damping": p["tyre"].get("damping", 0.0),
            "spring_stiffness": sus["stiffness"], "damping": sus["damping"],
            "top_mount_stiffness": sus.get("top_mount_stiffness")}
    corner(b, "", axle, wheel, body, road)
    b.add("spring", p["seat"]["stiffness"], seat, body)
    b.add("damper", p["seat"]["damping"], seat, body)
    return b


def build(doc):
    return (full_vehicle if doc["kind"] == "full_vehicle" else quarter_car)(doc).matrices()


class Design:
    """One variant's matrices, reduced to the heave input (every road input in phase, weight 1).

    D(w) and F(w) are linear in the coefficients (-w^2, jw, 1, Z_1(w), ..., Z_m(w)), so both are
    one complex matrix product of the coefficients with the stacked constant matrices.
    """

    def __init__(self, doc):
        m, c, k, cr, kr, maxwell = build(doc)
        n = m.shape[0]
        u = np.ones(kr.shape[1])
        self.n = n
        self.mc = np.array([mc for mc, _, _, _ in maxwell])
        self.mk = np.array([mk for _, mk, _, _ in maxwell])
        gg = [np.outer(gd, gd) for _, _, gd, _ in maxwell]
        gu = [-gd * (gr @ u) for _, _, gd, gr in maxwell]
        self.basis = np.array([m, c, k, *gg]).reshape(3 + len(maxwell), n * n)
        self.rhs = np.array([np.zeros(n), cr @ u, kr @ u, *gu])

    def response(self, w, dof):
        """|X_dof| for every angular frequency in w (one batched solve)."""
        coef = coefficients(w, self.mc, self.mk)
        d = (coef @ self.basis).reshape(-1, self.n, self.n)
        f = coef @ self.rhs
        return np.abs(np.linalg.solve(d, f[..., None])[:, dof, 0])


def coefficients(w, mc, mk):
    """(-w^2, jw, 1, Z_1(w), ..., Z_m(w)) per frequency, with Z(w) = jwc k / (k + jwc)."""
    jw = (1j * w)[:, None]
    z = jw * mc * mk / (mk + jw * mc)
    ones = np.ones((len(w), 1))
    return np.hstack([-(w**2)[:, None] + 0j, jw, ones + 0j, z])


class Stack:
    """Every design's matrices stacked, to evaluate design v at its own frequency w[v]."""

    def __init__(self, designs):
        self.n = designs[0].n
        for name in ("mc", "mk", "basis", "rhs"):
            setattr(self, name, np.array([getattr(d, name) for d in designs]))

    def response(self, idx, w, dof):
        """|X_dof| of design idx[i] at w[i], for all i at once (one batched solve)."""
        coef = coefficients(w, self.mc[idx], self.mk[idx])
        d = np.einsum("vc,vcx->vx", coef, self.basis[idx]).reshape(-1, self.n, self.n)
        f = np.einsum("vc,vci->vi", coef, self.rhs[idx])
        return np.abs(np.linalg.solve(d, f[..., None])[:, dof, 0])


def golden(stack, a, b, dof, rtol=1e-7):
    """Vectorised `ride::response::golden_max`: the best (f, |X|) of each bracket [a, b], with
    the same steps and stopping rule, one batched solve per step for the brackets still open."""
    every = np.arange(len(a))
    g = lambda idx, f: stack.response(idx, 2.0 * np.pi * f, dof)  # noqa: E731
    c, d = b - RATIO * (b - a), a + RATIO * (b - a)
    gc, gd = g(every, c), g(every, d)
    active = (b - a) > rtol * (np.abs(a) + np.abs(b))
    while active.any():
        left = active & (gc > gd)
        right = active & ~(gc > gd)
        a, b = np.where(right, c, a), np.where(left, d, b)
        c, d = (np.where(left, b - RATIO * (b - a), np.where(right, d, c)),
                np.where(left, c, np.where(right, a + RATIO * (b - a), d)))
        gc, gd = np.where(right, gd, gc), np.where(left, gc, gd)
        idx = np.nonzero(active)[0]
        gp = g(idx, np.where(left, c, d)[idx])
        gc[idx] = np.where(left[idx], gp, gc[idx])
        gd[idx] = np.where(right[idx], gp, gd[idx])
        active = (b - a) > rtol * (np.abs(a) + np.abs(b))
    return np.where(gc > gd, c, d), np.where(gc > gd, gc, gd)


def set_key(doc, key, value):
    node = doc
    parts = key.split(".")
    for p in parts[:-1]:
        if not isinstance(node.get(p), dict):
            sys.exit(f"--param {key}: the model file has no table `{p}`")
        node = node[p]
    if parts[-1] not in node:
        sys.exit(f"--param {key}: the model file has no key `{parts[-1]}`")
    node[parts[-1]] = value


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("model")
    ap.add_argument("--param", required=True, help="KEY=START:STOP:STEP")
    ap.add_argument("--output", required=True)
    ap.add_argument("--f-min", type=float, required=True)
    ap.add_argument("--f-max", type=float, required=True)
    ap.add_argument("--points", type=int, required=True)
    ap.add_argument("--check-against", metavar="CSV",
                    help="a `ride sweep` result of the same sweep: print how far it is from this "
                         "one, and exit 1 beyond 1e-9 relative in peak_mag or 1e-6 in "
                         "peak_freq_hz")
    args = ap.parse_args()
    with open(args.model, "rb") as fh:
        doc = tomllib.load(fh)
    key, rng = args.param.split("=")
    start, stop, step = (float(x) for x in rng.split(":"))
    count = int(math.floor((stop - start) / step + 1e-9)) + 1
    values = start + step * np.arange(count)

    t0 = time.perf_counter()
    freqs = np.linspace(args.f_min, args.f_max, args.points)
    w = 2.0 * np.pi * freqs
    designs, best_k, best_m = [], [], []
    names = (full_vehicle if doc["kind"] == "full_vehicle" else quarter_car)(doc).names
    if args.output not in names:
        sys.exit(f"--output {args.output}: expected one of {', '.join(names)}")
    dof = names.index(args.output)
    for v in values:
        set_key(doc, key, float(v))
        design = Design(doc)
        mag = design.response(w, dof)
        k = int(np.argmax(mag))
        designs.append(design)
        best_k.append(k)
        best_m.append(mag[k])
    best_k, best_m = np.array(best_k), np.array(best_m)
    edge = (best_k == 0) | (best_k == len(freqs) - 1)
    inner = np.clip(best_k, 1, len(freqs) - 2)
    f_ref, m_ref = golden(Stack(designs), freqs[inner - 1], freqs[inner + 1], dof)
    better = ~edge & (m_ref >= best_m)
    peak_m = np.where(better, m_ref, best_m)
    peak_f = np.where(better, f_ref, freqs[best_k])
    elapsed = time.perf_counter() - t0

    out = [f"{key},peak_mag,peak_freq_hz"]
    out += [f"{v!r},{m!r},{f!r}" for v, m, f in zip(values.tolist(), peak_m.tolist(),
                                                   peak_f.tolist())]
    sys.stdout.write("\n".join(out) + "\n")
    print(f"compute_s={elapsed:.6f}", file=sys.stderr)
    if args.check_against:
        sys.exit(check(args.check_against, key, values, peak_m, peak_f))


def check(path, key, values, peak_m, peak_f):
    """Compares a `ride sweep` CSV with this result; 0 when they agree."""
    data = np.genfromtxt(path, delimiter=",", names=True)
    if len(data) != len(values) or not np.allclose(data[data.dtype.names[0]], values, rtol=1e-12):
        print(f"{path}: not the same {key} values as this sweep", file=sys.stderr)
        return 1
    mag = np.max(np.abs(data["peak_mag"] / peak_m - 1.0))
    freq = np.max(np.abs(data["peak_freq_hz"] / peak_f - 1.0))
    # peak_mag: two exact solves of one model differ by rounding; peak_freq_hz: both golden
    # sections stop at 1e-7 relative, and may take different sides of a flat top
    ok = mag <= 1e-9 and freq <= 1e-6
    print(f"agreement: peak_mag {mag:.1e}, peak_freq_hz {freq:.1e} relative over "
          f"{len(values)} variants ({'within' if ok else 'BEYOND'} 1e-9 and 1e-6)", file=sys.stderr)
    return 0 if ok else 1


if __name__ == "__main__":
    main()
