"""Paper figure 8: search jobs completed against time for closest, farthest, clustering and
partition (ours), in the twin on the office; two panels: transparent robots (congestion off,
the paper's simulator) and with robot-robot collisions (congestion on, the real runs)."""
from __future__ import annotations

from pathlib import Path

from . import common

STRATEGIES = ["closest", "farthest", "clustering", "partition"]


def points(args) -> list[dict]:
    return [{"robots": args.robots or 20, "strategy": s, "mode": "managed", "congestion": c, "seed": seed,
             "max_sim_s": 3600.0}
            for c in ("off", "on") for s in STRATEGIES for seed in args.seeds]


def make(args, outdir: Path) -> dict:
    pts = points(args)
    res = common.run_points(pts, args.build_dir, outdir / "runs_fig8", args.jobs)
    plt = common.plt()
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.8), sharey=True)
    rows = []
    summary = []
    for ax, cong in zip(axes, ("off", "on")):
        for s in STRATEGIES:
            for r in res:
                p = r["point"]
                if p["strategy"] != s or p["congestion"] != cong or r["status"] != 0:
                    continue
                times = common.completions(common.read_events(Path(r["dir"]) / "events.jsonl"))
                xs, ys = common.step_xy(times, r["result"]["sim_s"])
                label = f"{s}{' (ours)' if s == 'partition' else ''}" + (f" seed {p['seed']}" if len(args.seeds) > 1 else "")
                ax.plot(xs, ys, label=label)
                rows += [[cong, s, p["seed"], t, k] for k, t in enumerate(times, 1)]
                summary.append({"congestion": cong, "strategy": s, "seed": p["seed"],
                                "completion_s": r["result"]["completion_s"], "jobs_done": r["result"]["jobs_done"], "jobs": r["result"]["jobs"],
                                "lower_bound_s": r["result"]["lower_bound_s"]})
        ax.set_title(f"congestion {cong}" + (" (transparent robots, as the paper's simulator)" if cong == "off" else
                                             " (robots collide)"), fontsize=9)
        ax.set_xlabel("sim time (s)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="lower right")
    axes[0].set_ylabel("search jobs completed")
    caption = (f"Fig. 8 (twin): office, {pts[0]['robots']} robots, managed mode, seeds {args.seeds}; "
               f"centibots_twin --no-protect; configs in runs_fig8/*/config.yaml")
    common.save(fig, outdir, "fig8", caption)
    common.write_csv(outdir / "fig8.csv", ["congestion", "strategy", "seed", "time_s", "jobs_completed"], rows)
    common.write_json(outdir / "fig8.json", {"caption": caption, "runs": summary})
    return {"runs": summary}
