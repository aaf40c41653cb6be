"""Shared helpers of scripts/figure and scripts/sweep: twin points, parallel runs, records, plots.

A *point* is one twin configuration (a dict): robots, strategy, mode, congestion, seed,
dispatchers, failures (the mission.failures list), max_sim_s, protect. Each point gets a
mission config file (config.yaml) that both the twin (centibots_twin --config) and a
multi-process run (scripts/launch --config ... --inject) read, so any point can be re-run
multi-process with the command line multiprocess_command() prints.

Records are the twin's events.jsonl; read_events() drops a torn last line (a killed writer)
and refuses a malformed line before it.
"""
from __future__ import annotations

import concurrent.futures
import json
import os
import subprocess
import sys
import threading
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[3]
DEFAULT_MAP = REPO / "config" / "buildings" / "office.yaml"
PROTECT_FIRST_JOB_ID = 100000  # twin::CommanderConfig::protect_first_id: search ids are below


def default_build_dir() -> Path:
    return Path(os.environ.get("CENTIBOTS_BUILD_DIR", REPO / "build"))


def ensure_built(build_dir: Path, targets: list[str]) -> None:
    """Builds the tools incrementally (-j2: the machine is shared)."""
    if not (build_dir / "build.ninja").exists():
        raise SystemExit(f"error: {build_dir}: not a configured build dir (run scripts/build first)")
    r = subprocess.run(["cmake", "--build", str(build_dir), "-j2", "--target", *targets],
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if r.returncode != 0:
        raise SystemExit(f"error: building {' '.join(targets)} failed:\n{r.stdout[-3000:]}")


def point_label(p: dict) -> str:
    parts = [f"{p['robots']}r", p["strategy"], p["mode"], f"cong-{p['congestion']}", f"seed{p['seed']}"]
    if p.get("dispatchers", 1) != 1:
        parts.append(f"{p['dispatchers']}disp")
    if p.get("failures"):
        parts.append(f"{len(p['failures'])}fail")
    if p.get("tag"):
        parts.append(p["tag"])
    return "_".join(str(x) for x in parts)


def mission_config(p: dict) -> dict:
    """The mission document of a point: the sections every process of a launch reads."""
    mission = {"dispatchers": p.get("dispatchers", 1), "wait_for_robots": p["robots"],
               "protect": bool(p.get("protect", False)), "max_sim_s": p.get("max_sim_s", 3600.0)}
    if p.get("map"):
        mission["map"] = str(p["map"])
    if p.get("failures"):
        mission["failures"] = p["failures"]
    return {"clock": "sim", "mission": mission,
            "dispatcher": {"mode": p["mode"], "strategy": p["strategy"]},
            "sim_world": {"world": {"congestion": p["congestion"] == "on"}}}


def write_config(p: dict, path: Path) -> None:
    # JSON is YAML (1.2 flow style): yaml-cpp reads it, and no YAML writer is needed here.
    path.write_text("# centibots mission config written by scripts/lib/figures/common.py\n" +
                    json.dumps(mission_config(p), indent=1) + "\n")


def multiprocess_command(p: dict, config: Path) -> str:
    """The scripts/launch line that re-runs the point with real processes over DDS."""
    return (f"scripts/launch --robots {p['robots']} --dispatchers {p.get('dispatchers', 1)} --seed {p['seed']} "
            f"--config {config}" + (" --inject" if p.get("failures") else ""))


def twin_command(p: dict, build_dir: Path, config: Path, out: Path) -> list[str]:
    cmd = [str(build_dir / "bin" / "centibots_twin"), "--config", str(config), "--map", str(p.get("map", DEFAULT_MAP)),
           "--robots", str(p["robots"]), "--seed", str(p["seed"]), "--mode", p["mode"], "--strategy", p["strategy"],
           "--congestion", p["congestion"], "--dispatchers", str(p.get("dispatchers", 1)),
           "--max-sim", str(p.get("max_sim_s", 3600.0)), "--json", "--out", str(out)]
    if not p.get("protect", False):
        cmd.append("--no-protect")
    return cmd


def run_point(p: dict, build_dir: Path, work: Path) -> dict:
    """Runs one point in the twin; its folder holds config.yaml, events.* and twin.log."""
    d = work / point_label(p)
    d.mkdir(parents=True, exist_ok=True)
    config = d / "config.yaml"
    write_config(p, config)
    t0 = time.time()
    r = subprocess.run(twin_command(p, build_dir, config, d), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    (d / "twin.log").write_text(r.stdout + r.stderr)
    out = {"point": {k: v for k, v in p.items() if k != "map"}, "label": point_label(p), "dir": str(d),
           "config": str(config), "multiprocess": multiprocess_command(p, config),
           "wall_s": round(time.time() - t0, 2), "status": r.returncode}
    if r.returncode == 0:
        try:
            out["result"] = json.loads(r.stdout.strip().splitlines()[-1])
        except (json.JSONDecodeError, IndexError):
            out["status"] = -1
    if r.returncode != 0:
        out["error"] = (r.stderr or r.stdout)[-500:]
    return out


def run_points(points: list[dict], build_dir: Path, work: Path, jobs: int = 2,
               on_done=None) -> list[dict]:
    """Runs the points at most `jobs` at a time, printing k/N as each ends; results in order."""
    results: list[dict | None] = [None] * len(points)
    lock = threading.Lock()
    done = 0
    t0 = time.time()
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, jobs)) as pool:
        futures = {pool.submit(run_point, p, build_dir, work): i for i, p in enumerate(points)}
        for f in concurrent.futures.as_completed(futures):
            i = futures[f]
            res = f.result()
            results[i] = res
            with lock:
                done += 1
                r = res.get("result", {})
                print(f"[{done}/{len(points)}] {res['label']}: "
                      + (f"completion {r.get('completion_s')} s, jobs {r.get('jobs_done')}/{r.get('jobs')}"
                         if res["status"] == 0 else f"FAILED ({res.get('error', '').strip()[:200]})")
                      + f" ({res['wall_s']} s wall, {time.time() - t0:.0f} s elapsed)", file=sys.stderr, flush=True)
                if on_done:
                    on_done(res)
    return [r for r in results if r is not None]


def read_events(path: Path) -> list[dict]:
    """events.jsonl as dicts. The writer flushes whole lines, so only the last line can be
    torn (no newline after it: the writer was killed); it is dropped. A malformed line before
    it is an error naming the file and line."""
    lines = Path(path).read_text().split("\n")
    lines.pop()  # '' after the final newline, or the torn tail
    events = []
    for n, line in enumerate(lines, 1):
        try:
            events.append(json.loads(line))
        except json.JSONDecodeError:
            raise SystemExit(f"error: {path}:{n}: not a record event")
    return events


def completions(events: list[dict], team: int | None = None) -> list[float]:
    """Sorted sim times of search-job completions (optionally of one team)."""
    return sorted(e["time_s"] for e in events if e["kind"] == "job_completed"
                  and e.get("job", 0) < PROTECT_FIRST_JOB_ID and (team is None or e.get("team") == team))


def step_xy(times: list[float], t_end: float | None = None) -> tuple[list[float], list[int]]:
    """A cumulative count as a step curve starting at (0, 0)."""
    xs, ys = [0.0], [0]
    for k, t in enumerate(times, 1):
        xs += [t, t]
        ys += [k - 1, k]
    if t_end is not None and t_end > xs[-1]:
        xs.append(t_end)
        ys.append(ys[-1])
    return xs, ys


def radio_load(events: list[dict]) -> list[dict]:
    """Per-second radio load rows from radio_load events ({time_s, frames_sent, ...})."""
    rows = []
    for e in events:
        if e["kind"] != "radio_load":
            continue
        row = {"time_s": e["time_s"]}
        for kv in e.get("detail", "").split():
            k, _, v = kv.partition("=")
            row[k] = int(v)
        rows.append(row)
    return rows


def plt():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as pyplot
    return pyplot


def save(fig, outdir: Path, name: str, caption: str) -> Path:
    """PNG with the caption line under the axes (seeds and config named)."""
    fig.text(0.01, 0.005, caption, fontsize=7, ha="left", va="bottom", wrap=True)
    fig.tight_layout(rect=(0, 0.06, 1, 1))
    path = outdir / f"{name}.png"
    fig.savefig(path, dpi=120)
    (outdir / f"{name}.caption.txt").write_text(caption + "\n")
    return path


def write_json(path: Path, data) -> None:
    path.write_text(json.dumps(data, indent=1) + "\n")


def write_csv(path: Path, header: list[str], rows: list[list]) -> None:
    with open(path, "w") as f:
        f.write(",".join(header) + "\n")
        for r in rows:
            f.write(",".join(str(x) for x in r) + "\n")
