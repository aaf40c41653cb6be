"""Radio load over time, auction against managed mode (the twin's per-second radio_load
events: transmissions = frames originated + frames relayed, over every radio node). The
paper (4.2) moved to managed mode because the auction's opening flood jammed the radio."""
from __future__ import annotations

from pathlib import Path

from . import common


def points(args) -> list[dict]:
    return [{"robots": args.robots or 40, "strategy": args.strategy or "clustering", "mode": m, "congestion": "on",
             "seed": seed, "max_sim_s": args.max_sim or 600.0}
            for m in ("auction", "managed") for seed in args.seeds]


def make(args, outdir: Path) -> dict:
    pts = points(args)
    res = common.run_points(pts, args.build_dir, outdir / "runs_radio", args.jobs)
    plt = common.plt()
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(9, 6.5), sharex=True)
    rows = []
    totals = []
    for r in res:
        if r["status"] != 0:
            continue
        p = r["point"]
        load = common.radio_load(common.read_events(Path(r["dir"]) / "events.jsonl"))
        t = [x["time_s"] for x in load]
        tx = [x["frames_sent"] + x["frames_relayed"] for x in load]
        kb = [(x["bytes_sent"] + x["bytes_relayed"]) / 1000.0 for x in load]
        label = p["mode"] + (f" seed {p['seed']}" if len(args.seeds) > 1 else "")
        ax1.plot(t, tx, label=label, lw=0.9)
        ax2.plot(t, kb, label=label, lw=0.9)
        rows += [[p["mode"], p["seed"], x["time_s"], x["frames_sent"], x["frames_relayed"], x["bytes_sent"],
                  x["bytes_relayed"], x["delivered"], x["dropped"]] for x in load]
        first = [v for tt, v in zip(t, tx) if tt <= 60.0]
        totals.append({"mode": p["mode"], "seed": p["seed"], "transmissions": sum(tx),
                       "peak_per_s": max(tx) if tx else 0, "first_60s": sum(first),
                       "completion_s": r["result"]["completion_s"]})
    ax1.set_ylabel("radio transmissions / s")
    ax2.set_ylabel("radio kB / s")
    ax2.set_xlabel("sim time (s)")
    for ax in (ax1, ax2):
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    caption = (f"Radio load (twin): office, {pts[0]['robots']} robots, {pts[0]['strategy']}, congestion on, "
               f"seeds {args.seeds}, first {pts[0]['max_sim_s']:.0f} s of the search; "
               "transmissions = frames sent + relayed by every node")
    common.save(fig, outdir, "radio", caption)
    header = ["mode", "seed", "time_s", "frames_sent", "frames_relayed", "bytes_sent", "bytes_relayed", "delivered",
              "dropped"]
    common.write_csv(outdir / "radio.csv", header, rows)
    common.write_json(outdir / "radio.json", {"caption": caption, "totals": totals})
    return {"totals": totals}
