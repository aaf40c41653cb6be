"""The report's plots: jobs completed against sim time, radio load over time, the stage
timeline, and the map and TG images. Each function draws one PNG from the run's inputs and
returns its caption, or raises Missing with what it lacked (make.py turns that into a line
of summary.md)."""
from __future__ import annotations

from pathlib import Path

from figures.common import step_xy

from . import maps
from .inputs import PROTECT_FIRST_JOB_ID, RunInputs

STAGE_COLOURS = {"mapping": "tab:purple", "search": "tab:blue", "protect": "tab:orange"}


class Missing(Exception):
    """An input the step needs is not in the run folder."""


class NotApplicable(Exception):
    """The step has nothing to draw for this kind of run (a mapping plot of a known-map run)."""


def plt():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as pyplot
    return pyplot


def _save(fig, path: Path) -> None:
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt().close(fig)


def _end_s(inp: RunInputs, summary: dict) -> float | None:
    me = summary.get("mission_end")
    if me and me.get("sim_s") is not None:
        return me["sim_s"]
    ev = inp.events() or []
    prog = inp.progress()
    return max([e["time_s"] for e in ev] + [p["sim_s"] for p in prog], default=None)


def _stage_lines(ax, summary: dict) -> None:
    for st in summary["stages"]:
        if st.get("start_s") is not None:
            ax.axvline(st["start_s"], color=STAGE_COLOURS.get(st["name"], "grey"), lw=0.8, ls="--")
            ax.text(st["start_s"], 0.01, f" {st['name']}", transform=ax.get_xaxis_transform(), fontsize=7,
                    va="bottom", color=STAGE_COLOURS.get(st["name"], "grey"))


def jobs(inp: RunInputs, summary: dict, path: Path) -> str:
    ev = inp.events()
    prog = inp.progress()
    if not ev and not prog:
        raise Missing("jobs plot: no record events and no commander progress lines")
    end = _end_s(inp, summary)
    search_ids = {j["id"] for j in (inp.search_jobs() or [])}
    done: dict[int, float] = {}
    for e in ev or []:
        if e["kind"] == "job_completed" and "job" in e:
            done.setdefault(e["job"], e["time_s"])
    is_search = (lambda j: j in search_ids) if search_ids else (lambda j: j < PROTECT_FIRST_JOB_ID)
    search_t = [t for j, t in done.items() if is_search(j)]
    guard_t = [t for j, t in done.items() if not is_search(j)]
    fig, ax = plt().subplots(figsize=(8, 4.5))
    xs, ys = step_xy(sorted(search_t), end)
    ax.plot(xs, ys, label="search jobs completed", color="tab:blue")
    if guard_t:
        xs, ys = step_xy(sorted(guard_t), end)
        ax.plot(xs, ys, label="guard jobs reported completed", color="tab:orange", lw=0.9)
    posts = [(p["sim_s"], p["posts_occupied"]) for p in prog if p.get("posts_total")]
    if posts:
        ax.plot([p[0] for p in posts], [p[1] for p in posts], label="guard posts occupied", color="tab:red",
                marker=".", ms=3, lw=0.8)
    total = next((st.get("jobs_total") for st in summary["stages"] if st["name"] == "search"), None)
    if total:
        ax.axhline(total, color="tab:blue", lw=0.6, ls=":")
    _stage_lines(ax, summary)
    ax.set_xlabel("sim time (s)")
    ax.set_ylabel("jobs")
    ax.set_title("Jobs completed against sim time")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="upper left")
    _save(fig, path)
    return (f"search jobs completed ({len(search_t)}/{total if total else '?'}) and guard posts occupied against "
            "sim time; dashed lines: stage starts")


def radio(inp: RunInputs, summary: dict, path: Path) -> str:
    ev = inp.events() or []
    rows = []
    for e in ev:  # the twin records radio load per second; processes do not
        if e["kind"] == "radio_load":
            kv = dict(x.partition("=")[::2] for x in e.get("detail", "").split())
            rows.append((e["time_s"], int(kv.get("frames_sent", 0)), int(kv.get("delivered", 0)),
                         int(kv.get("dropped", 0))))
    source = "record radio_load events (per second)"
    if not rows:
        stats = inp.radio_stats()
        if len(stats) < 2:
            raise Missing("radio plot: no radio_load events and fewer than two sim_world stats lines in "
                          "logs/sim_world-0.log")
        for a, b in zip(stats, stats[1:]):
            dt = b["sim_s"] - a["sim_s"]
            if dt <= 0:
                continue
            rows.append((b["sim_s"], (b["sent"] - a["sent"]) / dt, (b["delivered"] - a["delivered"]) / dt,
                         (b["dropped"] - a["dropped"]) / dt))
        source = "sim_world's radio counters (logs/sim_world-0.log), rates over each stats period"
    fig, ax = plt().subplots(figsize=(8, 4))
    t = [r[0] for r in rows]
    ax.plot(t, [r[1] for r in rows], label="frames sent / sim s")
    ax.plot(t, [r[2] for r in rows], label="frames delivered / sim s")
    ax.plot(t, [r[3] for r in rows], label="frames dropped / sim s")
    _stage_lines(ax, summary)
    ax.set_xlabel("sim time (s)")
    ax.set_ylabel("radio frames per sim second")
    ax.set_title("Radio load")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    _save(fig, path)
    return f"radio frames sent, delivered and dropped per sim second, from {source}"


def timeline(inp: RunInputs, summary: dict, path: Path) -> str:
    if not summary["stages"]:
        raise Missing("stage timeline: no stage started (no record events)")
    end = _end_s(inp, summary) or 0.0
    fig, ax = plt().subplots(figsize=(8, 2.8))
    names = [st["name"] for st in summary["stages"]]
    for i, st in enumerate(summary["stages"]):
        a = st.get("start_s")
        if a is None:
            continue
        b = st.get("end_s")
        if st["name"] == "protect" and st.get("end_s") is None:
            b = None
        reached = b is not None
        b = b if reached else end
        ax.barh(i, max(b - a, 0.5), left=a, color=STAGE_COLOURS.get(st["name"], "grey"),
                alpha=0.85 if reached else 0.35, hatch=None if reached else "//", edgecolor="black", lw=0.5)
        ax.text(a + max(b - a, 0.5) / 2, i, f"{a:.0f}–{b:.0f} s" + ("" if reached else " (not finished)"),
                ha="center", va="center", fontsize=7)
    ev = inp.events() or []
    marks = [(e["time_s"], "x", "black", "robot left") for e in ev if e["kind"] == "robot_death"]
    marks += [(e["time_s"], "*", "red", "OOI found") for e in ev if e["kind"] == "ooi_found"]
    marks += [(e["time_s"], "v", "brown", "jobs re-queued") for e in ev if e["kind"] == "job_requeued"]
    marks += [(e["time_s"], "D", "magenta", "failure fired") for e in ev if e["kind"] == "failure"]
    seen = set()
    for t, m, c, label in marks:
        ax.plot([t], [len(names)], marker=m, color=c, ls="", ms=7 if m == "*" else 5,
                label=None if label in seen else label)
        seen.add(label)
    ax.set_yticks(range(len(names) + (1 if marks else 0)), names + (["events"] if marks else []))
    ax.set_xlim(0, max(end, 1.0) * 1.02)
    ax.set_xlabel("sim time (s)")
    ax.set_title("Stage timeline")
    if seen:
        ax.legend(fontsize=7, loc="lower right")
    ax.grid(alpha=0.3, axis="x")
    _save(fig, path)
    return "stages against sim time (hatched: not finished when the run ended), and the record's events"


def mapping(inp: RunInputs, summary: dict, path: Path) -> str:
    if not inp.is_mapping():
        raise NotApplicable("no mapping stage in this run")
    rows = [(p["sim_s"], p["known_pct"]) for p in inp.progress() if p.get("stage") == "mapping" and "known_pct" in p]
    if len(rows) < 2:
        raise Missing("mapping plot: fewer than two mapping progress lines in the commander's log")
    fig, ax = plt().subplots(figsize=(7, 3.5))
    ax.plot([r[0] for r in rows], [r[1] for r in rows], marker=".", ms=3)
    ax.set_xlabel("sim time (s)")
    ax.set_ylabel("grid known (%)")
    ax.set_title("Mapping: fused map's known cells")
    ax.grid(alpha=0.3)
    _save(fig, path)
    return "the fused map's known fraction of the grid against sim time, from the commander's progress lines"


def fused_map(inp: RunInputs, summary: dict, path: Path) -> str:
    m = inp.fused_map()
    source = "record/map_publisher/map.yaml (the fused map)"
    if m is None:
        m = inp.mission_map()
        source = "record/mission_map.yaml (the map the mission was planned on; no fused map)"
    if m is None:
        raise Missing("map image: neither a fused map nor the mission map was saved")
    fig, ax = plt().subplots(figsize=(8, 6))
    maps.draw(ax, m)
    cmp = summary.get("map_vs_building")
    ax.set_title(("Fused map" if "fused" in source else "Mission map")
                 + (f" — {100 * cmp['known_of_free']:.0f} % of the building's free space known" if cmp else ""))
    _save(fig, path)
    return source + " (white free, black walls, grey unknown)"


def tg(inp: RunInputs, summary: dict, path: Path) -> str:
    g = inp.tg()
    m = inp.mission_map() or inp.fused_map() or inp.building()
    if g is None:
        raise Missing("TG image: no record/tg.json")
    fig, ax = plt().subplots(figsize=(9, 6.5))
    if m is not None:
        maps.draw(ax, m, alpha=0.6)
    res = g.get("resolution_m", m.resolution_m if m else 0.1)
    ox, oy = (m.origin if m else (0.0, 0.0))
    verts = g.get("vertices", [])
    for e in g.get("edges", []):
        cells = e.get("cells")
        if cells:
            ax.plot([ox + (c[0] + 0.5) * res for c in cells], [oy + (c[1] + 0.5) * res for c in cells],
                    color="tab:green", lw=0.7)
        else:
            a, b = verts[e["a"]], verts[e["b"]]
            ax.plot([a["x_m"], b["x_m"]], [a["y_m"], b["y_m"]], color="tab:green", lw=0.7)
    ax.plot([v["x_m"] for v in verts], [v["y_m"] for v in verts], "o", color="tab:green", ms=2.5,
            label=f"TG: {len(verts)} vertices, {len(g.get('edges', []))} edges")
    sj = inp.search_jobs() or []
    if sj:
        ax.plot([j["x_m"] for j in sj], [j["y_m"] for j in sj], "o", mfc="none", color="tab:blue", ms=6,
                label=f"search jobs ({len(sj)})")
    gp = inp.guard_posts() or []
    if gp:
        ax.plot([j["x_m"] for j in gp], [j["y_m"] for j in gp], "s", color="tab:orange", ms=5,
                label=f"guard posts ({len(gp)})")
    cc = g.get("command_center_m")
    if cc:
        ax.plot([cc[0]], [cc[1]], "P", color="black", ms=9, label="command center")
    ooi = (summary.get("ooi") or {}).get("position_m")
    if ooi:
        ax.plot([ooi[0]], [ooi[1]], "*", color="red", ms=13, label="OOI")
    ax.legend(fontsize=7, loc="upper right", framealpha=0.85)
    ax.set_title("Topological graph and placements (spare)")
    _save(fig, path)
    return ("the commander's TG on the mission map (record/tg.json), spare's search placements and guard posts "
            "(record/search_jobs.json, guard_posts.json), the command center and the OOI")
