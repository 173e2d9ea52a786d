#!/usr/bin/python3
"""What individual (block) time steps could save on a run, before they exist.

    scripts/block-steps.py TIDY.csv [A]

TIDY.csv is a run's snapshots as one table (`sphtube run --every DT --tidy`,
time and step its first columns, dv_dt among them). At each snapshot the
script takes every particle's own step as the run's conditions give it:

    dt_i = min(C h_i / v_sig,i, C_F sqrt(h_i / |dv_dt,i|)),
    v_sig,i = max(cs_i, max_j (cs_i + cs_j - beta min(w_ij, 0))),

w_ij = v_ij . x_ij / |x_ij| over the pairs within either particle's support
(the Courant condition with Monaghan's 1997 signal velocity, J. Comput.
Phys. 136, 298, sect. 4; the force condition of Monaghan 1992, ARA&A 30,
543: the scheme's time terms), the global step being min_i dt_i. It then
puts each particle on a power-of-two level and limits the levels as
Saitoh & Makino's limiter does (2009, ApJ 697, L99): no particle's step
more than A times (default 4) a neighbour's, here on one snapshot's
levels, where the limiter proper also wakes a particle mid-step. It
prints the run's step count beside the global steps this model predicts
(a check on the model) and the particle updates (one force and density
evaluation each) of global and block steps over each snapshot interval,
summed over the snapshots, in two quantisations:

  - down from the snapshot interval: dt_i' = DT / 2^k, the largest not
    above dt_i (the usual fixed hierarchy);
  - up from the smallest step: dt_i' = dt_min 2^k, the largest not above
    dt_i (the hierarchy rebuilt at each synchronisation).

The ratio global / block is an upper bound of the cpu gain: the drift of
every particle, the ghosts and the passes' fixed costs are paid at each
smallest step whatever the levels. Ghosts at walls are left out of v_sig;
frozen and periodic ends are not modelled, and the script refuses them.
Only time.courant_speed = signal is modelled, and A a power of two (the
levels' ratio). The model's global steps can be checked against a run
without outputs: an output every DT adds steps that land on it.
"""
import math
import sys

import numpy as np

# kernel.hpp's kSupport of each sph.kernel
SUPPORT = {"m4": 2.0, "m5": 2.5, "m6": 3.0, "wendland-c2": 2.0, "wendland-c4": 2.0, "wendland-c6": 2.0}


def read_table(path):
    meta, lines = {}, []
    with open(path) as fh:
        for line in fh:
            if line.startswith("#"):
                if " = " in line:
                    key, value = line[2:].strip().split(" = ", 1)
                    meta[key] = value
            else:
                lines.append(line)
    names = lines[0].strip().split(",")
    data = np.loadtxt(lines[1:], delimiter=",", ndmin=2)
    return meta, {name: data[:, c] for c, name in enumerate(names)}


def pairs(x, h, support):
    """(offset d, mask of the neighbours k, k + d) for d = 1, 2, ... up to the
    first offset with none: x sorted, so none lies farther."""
    for d in range(1, len(x)):
        r = x[d:] - x[:-d]
        near = (r < support * h[:-d]) | (r < support * h[d:])
        if not near.any():
            return
        yield d, near


def own_steps(near_pairs, v, h, cs, dv_dt, courant, force, beta):
    v_sig = cs.copy()
    for d, near in near_pairs:
        w = v[d:] - v[:-d]  # v_ij . x_ij / r, i the left particle: x_ij < 0
        pair = np.where(near, cs[:-d] + cs[d:] - beta * np.minimum(w, 0.0), 0.0)
        v_sig[:-d] = np.maximum(v_sig[:-d], pair)
        v_sig[d:] = np.maximum(v_sig[d:], pair)
    dt = courant * h / v_sig
    if force > 0.0:
        dt = np.minimum(dt, force * np.sqrt(h / np.maximum(np.abs(dv_dt), np.finfo(float).tiny)))
    return dt


def limited(level, near_pairs, a):
    """Saitoh & Makino's limiter on levels (a level one up halves the step)."""
    shift = round(math.log2(a))
    while True:
        need = level.copy()
        for d, near in near_pairs:
            need[:-d] = np.maximum(need[:-d], np.where(near, level[d:] - shift, -np.inf))
            need[d:] = np.maximum(need[d:], np.where(near, level[:-d] - shift, -np.inf))
        if np.array_equal(need, level):
            return level
        level = need


def main():
    if len(sys.argv) not in (2, 3):
        sys.exit("usage: block-steps.py TIDY.csv [A]")
    path = sys.argv[1]
    a = float(sys.argv[2]) if len(sys.argv) == 3 else 4.0
    if not (a >= 1.0 and math.log2(a) == round(math.log2(a))):
        sys.exit(f"block-steps.py: A = {sys.argv[2]}: the limiter's factor must be a power of two, 1 or more")
    meta, col = read_table(path)
    for key in ("time", "step", "x", "v", "h", "cs", "dv_dt"):
        if key not in col:
            sys.exit(f"{path}: no column '{key}': write it with sphtube run --every DT --tidy")
    for end in ("domain.left", "domain.right"):
        if meta.get(end) in ("frozen", "periodic"):
            sys.exit(f"{path}: {end} = {meta[end]}: only wall and open ends are modelled")
    if meta.get("time.courant_speed", "signal") != "signal":
        sys.exit(f"{path}: time.courant_speed = {meta['time.courant_speed']}: only 'signal' is modelled")
    courant, force = float(meta["time.courant"]), float(meta["time.force"])
    beta = meta["viscosity.beta"]
    beta = float(beta) if beta != "auto" else (1.0 if meta["viscosity.form"] == "worksheet" else 2.0)
    support = SUPPORT[meta["sph.kernel"]]
    times = np.unique(col["time"])
    if len(times) < 3:
        sys.exit(f"{path}: {len(times)} snapshots; a few tens are needed")
    interval = times[1] - times[0]
    global_updates = down_updates = up_updates = predicted = 0.0
    for s, t in enumerate(times):
        sel = col["time"] == t
        order = np.argsort(col["x"][sel])
        x, v, h, cs, dv_dt = (col[k][sel][order] for k in ("x", "v", "h", "cs", "dv_dt"))
        near_pairs = list(pairs(x, h, support))  # one search for the steps and both limiters' sweeps
        dt = own_steps(near_pairs, v, h, cs, dv_dt, courant, force, beta)
        dt_min = dt.min()
        global_updates += len(x) * interval / dt_min
        down = limited(np.ceil(np.log2(interval / dt)).clip(0.0), near_pairs, a)
        down_updates += np.sum(2.0**down)
        up = limited(-np.floor(np.log2(dt / dt_min)), near_pairs, a)
        up_updates += np.sum(interval / (dt_min * 2.0**-up))
        if s > 0:
            predicted += (t - times[s - 1]) / dt_min
    steps = col["step"][col["time"] == times[-1]][0] - col["step"][col["time"] == times[0]][0]
    print("file,particles,snapshots,steps,steps_predicted,ratio_down_from_interval,ratio_up_from_dt_min")
    print(f"{path},{np.sum(col['time'] == times[-1])},{len(times)},{steps:.0f},{predicted:.0f},"
          f"{global_updates / down_updates:.2f},{global_updates / up_updates:.2f}")


if __name__ == "__main__":
    main()
