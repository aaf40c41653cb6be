"""The run as an animated GIF, from ground truth (centibots_truth's CSV): every robot's
position over the building, coloured by role and state, the OOI marked (and when it was
found), the stage of the mission in the title. matplotlib's PillowWriter (python3-pil)."""
from __future__ import annotations

from pathlib import Path

import numpy as np

from . import maps
from .inputs import RunInputs
from .plots import Missing, plt

MAX_FRAMES = 160
FPS = 8
GUARD_RADIUS_M = 0.6  # a robot this close to a guard post is taken to hold it


def _stage_at(t: float, stages: list[dict]) -> str:
    name = "waiting"
    for st in stages:
        if st.get("start_s") is not None and t >= st["start_s"]:
            name = st["name"]
    return name


def make(inp: RunInputs, summary: dict, path: Path, max_frames: int = MAX_FRAMES) -> str:
    from matplotlib.animation import FuncAnimation, PillowWriter
    truth = inp.truth()
    if truth is None:
        raise Missing("animation: no ground truth (truth.csv)")
    m = inp.building() or inp.mission_map() or inp.fused_map()
    times = np.unique(truth["sim_s"])
    keep = times if len(times) <= max_frames else times[np.linspace(0, len(times) - 1, max_frames).round().astype(int)]
    mappers = inp.mappers()
    posts = np.array([[j["x_m"], j["y_m"]] for j in (inp.guard_posts() or [])]).reshape(-1, 2)
    search = np.array([[j["x_m"], j["y_m"]] for j in (inp.search_jobs() or [])]).reshape(-1, 2)
    protect_s = next((st.get("start_s") for st in summary["stages"] if st["name"] == "protect"), None)
    search_s = next((st.get("start_s") for st in summary["stages"] if st["name"] == "search"), None)
    ooi = truth.get("ooi")
    found_s = (summary.get("ooi") or {}).get("found_s")

    fig, ax = plt().subplots(figsize=(8, 6))
    if m is not None:
        maps.draw(ax, m, alpha=0.8)
    else:
        ax.set_aspect("equal")
        ax.set_xlim(truth["x_m"].min() - 2, truth["x_m"].max() + 2)
        ax.set_ylim(truth["y_m"].min() - 2, truth["y_m"].max() + 2)
    search_dots = ax.scatter([], [], s=14, facecolors="none", edgecolors="tab:blue", lw=0.5, alpha=0.5, zorder=2)
    post_marks = ax.scatter([], [], s=22, marker="s", facecolors="none", edgecolors="tab:orange", lw=0.8, zorder=2)
    styles = {"mapper": ("tab:purple", "o"), "explorer": ("tab:green", "o"), "on guard post": ("tab:orange", "o"),
              "low battery (<25 %)": ("gold", "o"), "dead": ("dimgray", "x")}
    dots = {k: ax.scatter([], [], s=22 if k != "dead" else 26, c=c, marker=mk, zorder=4, label=k,
                          lw=1 if mk == "x" else 0.3, edgecolors="black" if mk != "x" else None)
            for k, (c, mk) in styles.items()}
    ooi_mark = None
    if ooi:
        ooi_mark = ax.scatter([ooi[0]], [ooi[1]], s=160, marker="*", c="red", edgecolors="black", zorder=5,
                              label="OOI")
    ax.legend(fontsize=7, loc="upper right", framealpha=0.85)
    title = ax.set_title("")
    frames = [np.flatnonzero(truth["sim_s"] == t) for t in keep]

    def update(i):
        t = keep[i]
        idx = frames[i]
        rob, x, y = truth["robot"][idx], truth["x_m"][idx], truth["y_m"][idx]
        alive, batt = truth["alive"][idx] > 0, truth["battery"][idx]
        xy = np.column_stack([x, y])
        on_post = np.zeros(len(idx), dtype=bool)
        if protect_s is not None and t >= protect_s and len(posts):
            d = np.linalg.norm(xy[:, None, :] - posts[None, :, :], axis=2)
            on_post = d.min(axis=1) <= GUARD_RADIUS_M
        groups = {"dead": ~alive}
        groups["on guard post"] = alive & on_post
        groups["low battery (<25 %)"] = alive & ~on_post & (batt < 0.25)
        rest = alive & ~on_post & (batt >= 0.25)
        groups["mapper"] = rest & (rob < mappers)
        groups["explorer"] = rest & (rob >= mappers)
        for k, sc in dots.items():
            sc.set_offsets(xy[groups[k]] if groups[k].any() else np.empty((0, 2)))
        search_dots.set_offsets(search if search_s is not None and t >= search_s and len(search) else np.empty((0, 2)))
        post_marks.set_offsets(posts if protect_s is not None and t >= protect_s and len(posts) else np.empty((0, 2)))
        if ooi_mark is not None:
            ooi_mark.set_alpha(1.0 if found_s is not None and t >= found_s else 0.35)
        found = f" | OOI found at {found_s:.0f} s" if found_s is not None and t >= found_s else ""
        title.set_text(f"sim {t:.0f} s | stage {_stage_at(t, summary['stages'])} | {int(alive.sum())}/{len(idx)} "
                       f"robots alive{found}")
        return []

    anim = FuncAnimation(fig, update, frames=len(keep), blit=False)
    anim.save(str(path), writer=PillowWriter(fps=FPS), dpi=80)
    plt().close(fig)
    return (f"the run from ground truth: {len(keep)} frames over {keep[0]:.0f}–{keep[-1]:.0f} sim s; robots coloured "
            f"by role ({f'robots 0..{mappers - 1} mappers, the rest explorers' if mappers else 'no mappers'}) and state "
            "(on a guard post, low battery, dead); "
            "OOI faint until found; search jobs and guard posts as open markers once their stage starts")
