"""Failure experiment: a fraction of the robots killed during the search; search jobs
completed against time with and without the kill, and the robots alive."""
from __future__ import annotations

from pathlib import Path

from . import common

KILL_AT_S = 150.0
FRACTIONS = [0.0, 0.25, 0.5]


def points(args) -> list[dict]:
    out = []
    for seed in args.seeds:
        for f in FRACTIONS:
            p = {"robots": args.robots or 40, "strategy": args.strategy or "clustering", "mode": "managed",
                 "congestion": "on", "seed": seed, "max_sim_s": 3600.0, "tag": f"kill{int(f * 100)}"}
            if f > 0:
                p["failures"] = [{"at_s": KILL_AT_S, "kill": {"role": "robot_agent", "fraction": f}}]
            out.append(p)
    return out


def make(args, outdir: Path) -> dict:
    pts = points(args)
    res = common.run_points(pts, args.build_dir, outdir / "runs_failures", args.jobs)
    plt = common.plt()
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(9, 7), sharex=True, gridspec_kw={"height_ratios": [3, 1]})
    rows = []
    summary = []
    for r in res:
        if r["status"] != 0:
            continue
        p = r["point"]
        ev = common.read_events(Path(r["dir"]) / "events.jsonl")
        end = r["result"]["sim_s"]
        times = common.completions(ev)
        xs, ys = common.step_xy(times, end)
        label = f"{p['tag'][4:]} % killed" + (f" seed {p['seed']}" if len(args.seeds) > 1 else "")
        line, = ax1.plot(xs, ys, label=label)
        deaths = sorted(e["time_s"] for e in ev if e["kind"] == "robot_death")
        dx, dy = common.step_xy(deaths, end)
        ax2.plot(dx, [p["robots"] - y for y in dy], color=line.get_color(), label=label)
        rows += [[p["tag"], p["seed"], "job_completed", t, k] for k, t in enumerate(times, 1)]
        rows += [[p["tag"], p["seed"], "robot_death", t, k] for k, t in enumerate(deaths, 1)]
        summary.append({"run": p["tag"], "seed": p["seed"], "robots": p["robots"],
                        "robots_killed": r["result"]["robots_killed"], "completion_s": r["result"]["completion_s"],
                        "jobs_done": r["result"]["jobs_done"], "jobs": r["result"]["jobs"]})
    ax1.axvline(KILL_AT_S, color="red", lw=0.8)
    ax2.axvline(KILL_AT_S, color="red", lw=0.8)
    ax1.set_ylabel("search jobs completed")
    ax2.set_ylabel("robots alive")
    ax2.set_xlabel("sim time (s)")
    for ax in (ax1, ax2):
        ax.grid(alpha=0.3)
    ax1.legend(fontsize=8, loc="lower right")
    caption = (f"Failures (twin): office, {pts[0]['robots']} robots, {pts[0]['strategy']}, managed, congestion on, "
               f"seeds {args.seeds}; mission.failures kill a fraction of the robots at {KILL_AT_S:.0f} s "
               "(victims from the master seed)")
    common.save(fig, outdir, "failures", caption)
    common.write_csv(outdir / "failures.csv", ["run", "seed", "event", "time_s", "count"], rows)
    common.write_json(outdir / "failures.json", {"caption": caption, "runs": summary})
    return {"runs": summary}
