"""SPARE's figures 3-7 on a chosen map (default: the shipped office), drawn by the spare
library (spare_tool: spare::draw_png) and laid out here: the skeleton, the TG (room edges
green, corridor edges blue), each edge's skeleton component (the typed edges), the TG with
the vertices added after filtering, and the search and protect placements (backbone orange,
articulation points purple). The TG and placements are written as JSON next to the PNG."""
from __future__ import annotations

import json
import math
import subprocess
from pathlib import Path

from . import common

PANELS = [("fig4_skeleton.png", "skeleton (Voronoi/thinning of free space)"),
          ("fig5_tg.png", "topological graph TG (rooms green, corridors blue)"),
          ("fig6_components.png", "typed edges: each edge's skeleton component"),
          ("fig7_added.png", "filtered TG with the added vertices"),
          ("placements_search.png", "search placement"),
          ("placements_protect.png", "protect placement (OOI pink, backbone orange)")]


def spare_tool(args, mission: str, out: Path, extra: list[str]) -> str:
    if not (args.build_dir / "bin" / "spare_tool").exists():
        raise SystemExit(f"error: {args.build_dir}/bin/spare_tool: not built")
    cmd = [str(args.build_dir / "bin" / "spare_tool"), "--map", str(args.map), "--mission", mission,
           "--robots", str(args.robots or 100), "--seed", str(args.seeds[0]), "--out", str(out)] + extra
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if r.returncode != 0:
        raise SystemExit(f"error: {' '.join(cmd)}:\n{r.stdout}")
    return r.stdout


def make(args, outdir: Path) -> dict:
    search_dir, protect_dir = outdir / "spare_search", outdir / "spare_protect"
    # A first build on its own gives the TG; the command center is then its vertex nearest the
    # vertices' centroid, and the OOI the vertex farthest from it (a far room, so the protect
    # placement has a long backbone to show).
    log = spare_tool(args, "search", search_dir, [])
    tg = json.loads((search_dir / "tg.json").read_text())
    vs = tg["vertices"]
    cx = sum(v["x_m"] for v in vs) / len(vs)
    cy = sum(v["y_m"] for v in vs) / len(vs)
    center = min(vs, key=lambda v: math.hypot(v["x_m"] - cx, v["y_m"] - cy))
    far = max(vs, key=lambda v: math.hypot(v["x_m"] - center["x_m"], v["y_m"] - center["y_m"]))
    cc = f"{center['x_m']:.2f},{center['y_m']:.2f}"
    ooi = f"{far['x_m']:.2f},{far['y_m']:.2f}"
    log = spare_tool(args, "search", search_dir, ["--command-center", cc])
    log += spare_tool(args, "protect", protect_dir, ["--command-center", cc, "--ooi", ooi])
    (outdir / "spare_tool.log").write_text(log)
    plt = common.plt()
    fig, axes = plt.subplots(2, 3, figsize=(15, 9.5))
    for ax, (name, title) in zip(axes.flat, PANELS):
        src = (protect_dir if "protect" in name else search_dir) / name
        ax.imshow(plt.imread(str(src)))
        ax.set_title(title, fontsize=9)
        ax.set_xlabel("x (map pixels)")
        ax.set_ylabel("y (map pixels)")
        ax.tick_params(labelsize=6)
    caption = (f"SPARE figs. 3-7: {args.map.name}, {args.robots or 100} robots wanted (N_R*), seed {args.seeds[0]}, "
               f"command center {cc} m, protect OOI at {ooi} m; drawn by spare_tool (spare::draw_png); TG: {len(vs)} vertices, "
               f"{len(tg.get('edges', []))} edges")
    common.save(fig, outdir, "spare", caption)
    data = {"caption": caption, "map": str(args.map), "ooi_m": ooi, "command_center_m": cc, "tg": str(search_dir / "tg.json"),
            "placements": {"search": str(search_dir / "placements_search.json"),
                           "protect": str(protect_dir / "placements_protect.json")},
            "spare_tool_output": log.splitlines()}
    common.write_json(outdir / "spare.json", data)
    return {"vertices": len(vs)}
