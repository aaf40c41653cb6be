"""Hierarchical dispatching (paper 4.2) with a dispatcher killed: 3 team dispatchers, team 1's
killed at KILL_AT; search jobs completed against time per team (the team whose dispatcher
heard the completion), and the same run without the kill for comparison."""
from __future__ import annotations

from pathlib import Path

from . import common

KILL_AT_S = 150.0


def points(args) -> list[dict]:
    base = {"robots": args.robots or 30, "strategy": args.strategy or "clustering", "mode": "managed",
            "congestion": "on", "dispatchers": 3, "max_sim_s": 3600.0}
    out = []
    for seed in args.seeds:
        out.append(dict(base, seed=seed, tag="nokill"))
        out.append(dict(base, seed=seed, tag="kill1",
                        failures=[{"at_s": KILL_AT_S, "kill": {"role": "dispatcher", "id": 1}}]))
    return out


def make(args, outdir: Path) -> dict:
    pts = points(args)
    res = common.run_points(pts, args.build_dir, outdir / "runs_hierarchical", args.jobs)
    plt = common.plt()
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.8), sharey=True)
    rows = []
    summary = []
    for ax, tag in zip(axes, ("nokill", "kill1")):
        for r in res:
            p = r["point"]
            if p.get("tag") != tag or r["status"] != 0:
                continue
            ev = common.read_events(Path(r["dir"]) / "events.jsonl")
            end = r["result"]["sim_s"]
            for team in range(3):
                times = common.completions(ev, team)
                xs, ys = common.step_xy(times, end)
                ax.plot(xs, ys, label=f"team {team}" + (f" seed {p['seed']}" if len(args.seeds) > 1 else ""))
                rows += [[tag, p["seed"], team, t, k] for k, t in enumerate(times, 1)]
            allt = common.completions(ev)
            xs, ys = common.step_xy(allt, end)
            ax.plot(xs, ys, "k--", lw=0.8, label="all teams")
            moved = [e for e in ev if e["kind"] == "job_requeued" and "dispatcher died" in e.get("detail", "")]
            summary.append({"tag": tag, "seed": p["seed"], "completion_s": r["result"]["completion_s"],
                            "jobs_done": r["result"]["jobs_done"], "jobs": r["result"]["jobs"],
                            "handover": [{"time_s": e["time_s"], "detail": e["detail"]} for e in moved]})
        if tag == "kill1":
            ax.axvline(KILL_AT_S, color="red", lw=0.8)
            ax.text(KILL_AT_S, ax.get_ylim()[1] * 0.95, " dispatcher 1 killed", color="red", fontsize=8, va="top")
        ax.set_title("no failure" if tag == "nokill" else f"team 1's dispatcher killed at {KILL_AT_S:.0f} s",
                     fontsize=9)
        ax.set_xlabel("sim time (s)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="lower right")
    axes[0].set_ylabel("search jobs completed")
    caption = (f"Hierarchical (twin): office, {pts[0]['robots']} robots, 3 dispatchers, {pts[0]['strategy']}, "
               f"managed, congestion on, seeds {args.seeds}; a killed dispatcher's jobs move to the live teams "
               f"after the {5.0:.0f} s lease")
    common.save(fig, outdir, "hierarchical", caption)
    common.write_csv(outdir / "hierarchical.csv", ["run", "seed", "team", "time_s", "jobs_completed"], rows)
    common.write_json(outdir / "hierarchical.json", {"caption": caption, "runs": summary})
    return {"runs": summary}
