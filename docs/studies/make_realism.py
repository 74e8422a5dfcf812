#!/usr/bin/env python3
"""Tables and SVG figures of docs/studies/realism.md from the sweeps of study/examples/realism*.toml.

    for f in study/examples/realism*.toml; do build/fieldcov sweep "$f" --jobs 2; done
    python3 docs/studies/make_realism.py sweeps docs/studies > docs/studies/realism-tables.md

Each sweep's results.csv gives one table (mean and population standard deviation over the trials
of a configuration: seeds x failure seeds) and one figure (mean, with a band of one standard
deviation) of the steps to full coverage against the sweep's first varied key, one line per
policy (and learner).
"""
import csv
import math
import os
import sys
from collections import OrderedDict

COLOURS = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"]


def read(path):
    """The rows of a results.csv; a varied scenario `seed` (the noise sweeps' seed axis) shares
    its name with the trial's seed column, so it is read as "scenario seed"."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header = rows[0]
    if header.count("seed") > 1:
        header[header.index("seed")] = "scenario seed"
    return [dict(zip(header, r)) for r in rows[1:]]


def stats(values):
    values = [v for v in values if v is not None]
    if not values:
        return None, None
    m = sum(values) / len(values)
    return m, math.sqrt(sum((v - m) ** 2 for v in values) / len(values))


def num(text):
    return float(text) if text not in ("", None) else None


def is_number(text):
    try:
        float(text)
        return True
    except ValueError:
        return False


def label(row):
    p = row["policy"]
    if p == "qlearning":
        return "learner " + row["learner"]
    return p


def group(rows, axis, extra):
    out = OrderedDict()
    for r in rows:
        key = (label(r),) + tuple(r[e] for e in extra)
        out.setdefault(key, OrderedDict()).setdefault(r[axis], []).append(r)
    return out


def svg(path, title, axis, series, y_label):
    w, h, ml, mr, mt, mb = 640, 360, 60, 170, 30, 45
    seen = list(OrderedDict.fromkeys(x for s in series.values() for x in s))
    if all(is_number(x) for x in seen):  # numeric axes in order, inf last; others as they come
        seen.sort(key=lambda v: (v == "inf", num(v) if v != "inf" else 0))
    xs = seen
    ys = [m + (sd or 0) for s in series.values() for (m, sd) in s.values() if m is not None]
    y_max = max(ys) * 1.1 if ys else 1.0
    px = lambda i: ml + (w - ml - mr) * (i / max(1, len(xs) - 1))
    py = lambda v: mt + (h - mt - mb) * (1 - v / y_max)
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" font-family="sans-serif" font-size="12">',
           f'<rect width="{w}" height="{h}" fill="white"/>',
           f'<text x="{ml}" y="18" font-size="14">{title}</text>',
           f'<line x1="{ml}" y1="{h-mb}" x2="{w-mr}" y2="{h-mb}" stroke="black"/>',
           f'<line x1="{ml}" y1="{mt}" x2="{ml}" y2="{h-mb}" stroke="black"/>',
           f'<text x="{(ml+w-mr)/2}" y="{h-8}" text-anchor="middle">{axis}</text>',
           f'<text x="14" y="{(mt+h-mb)/2}" transform="rotate(-90 14 {(mt+h-mb)/2})" text-anchor="middle">{y_label}</text>']
    for k in range(6):
        v = y_max * k / 5
        out.append(f'<text x="{ml-6}" y="{py(v)+4}" text-anchor="end">{v:.0f}</text>')
        out.append(f'<line x1="{ml}" y1="{py(v)}" x2="{w-mr}" y2="{py(v)}" stroke="#ddd"/>')
    for i, x in enumerate(xs):
        out.append(f'<text x="{px(i)}" y="{h-mb+16}" text-anchor="middle">{x}</text>')
    for n, (name, s) in enumerate(series.items()):
        c = COLOURS[n % len(COLOURS)]
        pts = [(px(xs.index(x)), m, sd) for x, (m, sd) in s.items() if m is not None]
        if pts:
            upper = " ".join(f"{x},{py(m + (sd or 0))}" for x, m, sd in pts)
            lower = " ".join(f"{x},{py(max(0, m - (sd or 0)))}" for x, m, sd in reversed(pts))
            out.append(f'<polygon points="{upper} {lower}" fill="{c}" fill-opacity="0.15" stroke="none"/>')
            out.append('<polyline fill="none" stroke="%s" stroke-width="2" points="%s"/>'
                       % (c, " ".join(f"{x},{py(m)}" for x, m, _ in pts)))
        out.append(f'<rect x="{w-mr+10}" y="{mt+18*n}" width="12" height="12" fill="{c}"/>')
        out.append(f'<text x="{w-mr+28}" y="{mt+18*n+10}">{name}</text>')
    out.append("</svg>")
    with open(path, "w") as f:
        f.write("\n".join(out) + "\n")


def main(sweeps, out_dir):
    # A sweep "X-tuned" holds the tuned learner's trials of sweep X: one table and figure for both.
    merged = OrderedDict()
    for name in sorted(os.listdir(sweeps)):
        path = os.path.join(sweeps, name, "results.csv")
        if not name.startswith("realism") or not os.path.exists(path):
            continue
        tuned = name.endswith("-tuned") or "office" in name or "warehouse" in name
        rows = read(path)
        for r in rows:
            r["learner"] = "tuned" if tuned else "paper"
        merged.setdefault(name[: -len("-tuned")] if name.endswith("-tuned") else name, []).extend(rows)
    for name, rows in merged.items():
        fixed = {"trial", "config", "world", "policy", "seed", "learner", "free_cells", "bound_counting",
                 "bound_parity", "steps", "completed", "coverage", "train_steps_max", "train_steps_min",
                 "train_steps_avg_after_500", "q_states", "sim_time_s", "failed_robots", "lost_cells",
                 "messages", "bytes", "redundant_cells", "path_length", "idle_steps", "failures.seed",
                 "scenario seed", "failed_blocked", "failed_robot", "failed_corner", "failed_stalled",
                 "failed_timed_out", "turn_time_s", "turn_energy_j"}
        varied = [c for c in rows[0].keys() if c not in fixed]
        axis, extra = varied[0], varied[1:]
        groups = group(rows, axis, extra)
        # Physics sweeps are drawn in simulated seconds (of the completed trials), others in steps.
        physics = all(r["world"] == "physics" for r in rows)
        print(f"### {name}\n")
        cols = ["policy"] + extra + [axis, "trials", "completed", "steps mean ± sd", "coverage"]
        has = lambda c: c in rows[0]
        for c in ("sim_time_s", "turn_time_s", "failed_blocked", "failed_robot", "failed_stalled",
                  "failed_timed_out", "failed_robots", "lost_cells", "messages", "redundant_cells"):
            if has(c) and any(num(r[c]) for r in rows):  # a column only where it is ever nonzero
                cols.append(c + " (mean)")
        print("| " + " | ".join(cols) + " |")
        print("|" + "---|" * len(cols))
        figures = OrderedDict()
        for key, by_x in groups.items():
            line = figures.setdefault(" ".join(k for k in key if k), OrderedDict())
            for x, rs in by_x.items():
                m, sd = stats([num(r["steps"]) for r in rs])
                tm, tsd = stats([num(r["sim_time_s"]) if r["completed"] == "1" else None for r in rs])
                cm, _ = stats([num(r["coverage"]) for r in rs])
                done, _ = stats([num(r["completed"]) for r in rs])
                line[x] = (tm, tsd) if physics else (m, sd)
                cells = list(key) + [x, str(len(rs)), f"{done:.2f}",
                                     "—" if m is None else f"{m:.1f} ± {sd:.1f}", f"{cm:.3f}"]
                for c in cols[len(key) + 5:]:
                    cm2, _ = stats([num(r[c.split(' ')[0]]) for r in rs])
                    cells.append("—" if cm2 is None else f"{cm2:.1f}")
                print("| " + " | ".join(cells) + " |")
        print()
        svg(os.path.join(out_dir, name + ".svg"), name, axis, figures,
            "simulated s to full coverage" if physics else "steps to full coverage")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
