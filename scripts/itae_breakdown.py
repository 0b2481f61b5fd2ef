#!/usr/bin/env python3
"""Splits a run's ITAE (eq. 65) into where it comes from, from the CSV that
`vesseltune simulate --csv FILE` writes (record every sample for exact
figures). Per axis x, y, psi, trapezoid rule as the engine's metrics:

  total      int t |eta_d - eta|     the paper's ITAE (against the true reference)
  loop       int t |eta_d* - eta|    the loop's own error (metrics.itae_vs_filtered)
  lag        int t |eta_d - eta_d*|  the reference filter's lag alone
  transient  the total over t < T_SPLIT, steady: over t >= T_SPLIT (default 60 s)
  loop_transient, loop_steady   the same split of the loop's own error

total <= loop + lag (triangle inequality), with equality when the loop error
and the lag have the same sign. Usage: itae_breakdown.py RUN.csv [T_SPLIT] [--json]
"""
import csv
import json
import math
import sys


def wrap(a):
    w = math.remainder(a, 2 * math.pi)
    return w + 2 * math.pi if w <= -math.pi else w


def itae(t, e, lo=-math.inf, hi=math.inf):
    s = 0.0
    for k in range(1, len(t)):
        if t[k - 1] >= lo and t[k] <= hi:
            s += 0.5 * (t[k] - t[k - 1]) * (t[k - 1] * abs(e[k - 1]) + t[k] * abs(e[k]))
    return s


def breakdown(path, split=60.0):
    rows = list(csv.DictReader(open(path)))
    col = {k: [float(r[k]) for r in rows] for k in rows[0]}
    t = col["t"]
    out = {}
    for axis, (a, ad, af) in {"x": ("x", "x_d", "x_f"), "y": ("y", "y_d", "y_f"), "psi": ("psi", "psi_d", "psi_f")}.items():
        fix = wrap if axis == "psi" else (lambda v: v)
        e = [fix(d - v) for d, v in zip(col[ad], col[a])]
        el = [fix(f - v) for f, v in zip(col[af], col[a])]
        lag = [fix(d - f) for d, f in zip(col[ad], col[af])]
        out[axis] = {
            "total": itae(t, e),
            "loop": itae(t, el),
            "lag": itae(t, lag),
            "transient": itae(t, e, hi=split),
            "steady": itae(t, e, lo=split),
            "loop_transient": itae(t, el, hi=split),
            "loop_steady": itae(t, el, lo=split),
        }
    return out


if __name__ == "__main__":
    args = [a for a in sys.argv[1:] if a != "--json"]
    if not args:
        sys.exit(__doc__)
    result = breakdown(args[0], float(args[1]) if len(args) > 1 else 60.0)
    if "--json" in sys.argv:
        print(json.dumps(result))
    else:
        keys = ("total", "loop", "lag", "transient", "steady", "loop_transient", "loop_steady")
        print(f"{'':6}" + "".join(f"{k:>15}" for k in keys))
        for axis, v in result.items():
            print(f"{axis:6}" + "".join(f"{v[k]:15.4f}" for k in keys))
