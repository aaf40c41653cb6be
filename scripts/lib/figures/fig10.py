"""Paper figure 10: search completion time against the number of robots (5..100), with and
without congestion, in the twin on the office. The paper's claim: no faster past ~20 robots.

With congestion the twin's last one or two jobs are often never done (two robots jammed in a
corridor, see the report), so beside the completion time (filled markers, only for runs that
finish) the figure plots the time at which 95 % of the search jobs were done (lines): a
measure that one jam does not hide. Runs stop at max_sim_s (default 2400 s: 5 robots with congestion need about 1530 s)."""
from __future__ import annotations

import math
from pathlib import Path

from . import common

ROBOTS = [5, 10, 20, 40, 60, 80, 100]
QUANTILE = 0.95


def points(args) -> list[dict]:
    robots = args.robot_counts or ROBOTS
    return [{"robots": n, "strategy": args.strategy or "clustering", "mode": "managed", "congestion": c,
             "seed": seed, "max_sim_s": args.max_sim or 2400.0}
            for n in sorted(robots, reverse=True) for c in ("on", "off") for seed in args.seeds]


def make(args, outdir: Path) -> dict:
    pts = points(args)
    res = common.run_points(pts, args.build_dir, outdir / "runs_fig10", args.jobs)
    plt = common.plt()
    fig, ax = plt.subplots(figsize=(7.5, 4.8))
    rows = []
    for cong, color in (("on", "tab:red"), ("off", "tab:blue")):
        q: dict[int, list[float]] = {}
        full: dict[int, list[float]] = {}
        bound: dict[int, float] = {}
        for r in res:
            p = r["point"]
            if p["congestion"] != cong or r["status"] != 0:
                continue
            res_ = r["result"]
            times = common.completions(common.read_events(Path(r["dir"]) / "events.jsonl"))
            need = math.ceil(QUANTILE * res_["jobs"])
            tq = times[need - 1] if len(times) >= need else -1.0
            rows.append([cong, p["robots"], p["seed"], res_["completion_s"], tq, res_["jobs_done"], res_["jobs"],
                         res_["lower_bound_s"], res_["sim_s"]])
            if tq > 0:
                q.setdefault(p["robots"], []).append(tq)
            if res_["completion_s"] > 0:
                full.setdefault(p["robots"], []).append(res_["completion_s"])
            bound[p["robots"]] = res_["lower_bound_s"]
        ns = sorted(q)
        ax.plot(ns, [sum(q[n]) / len(q[n]) for n in ns], "-", color=color,
                label=f"congestion {cong}: {int(QUANTILE * 100)} % of jobs done")
        nf = sorted(full)
        ax.plot(nf, [sum(full[n]) / len(full[n]) for n in nf], "o", color=color,
                label=f"congestion {cong}: all jobs done")
        if cong == "on":
            nb = sorted(bound)
            ax.plot(nb, [bound[n] for n in nb], ":", color="grey", label="lower bound (TG metric)")
    ax.set_xlabel("robots")
    ax.set_ylabel("search time (sim s)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    caption = (f"Fig. 10 (twin): office, strategy {pts[0]['strategy']}, managed, seeds {args.seeds} (mean); "
               f"runs cut at {pts[0]['max_sim_s']:.0f} s sim; a missing marker = a run that never finished "
               "(jammed robots); configs in runs_fig10/*/config.yaml")
    common.save(fig, outdir, "fig10", caption)
    header = ["congestion", "robots", "seed", "completion_s", "t95_s", "jobs_done", "jobs", "lower_bound_s", "sim_s"]
    common.write_csv(outdir / "fig10.csv", header, rows)
    common.write_json(outdir / "fig10.json", {"caption": caption, "rows": [dict(zip(header, r)) for r in rows]})
    return {"rows": rows}
