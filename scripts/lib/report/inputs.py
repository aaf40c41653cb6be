"""What a run folder holds, read fail-soft: each reader returns None (and notes what is
missing or broken, for summary.md) instead of raising, so one lost file never costs the rest
of the report.

A run folder of scripts/run (scripts/launch's layout plus the mission's record):
  run.json, pids.tsv, kills.tsv, logs/       scripts/launch and scripts/kill (runctl.py)
  run_meta.json                               scripts/run: command line, options, wall times, why it ended
  truth.csv                                   centibots_truth: sim_s,robot,x_m,y_m,yaw_rad,battery,alive
  record/events.jsonl                         the commander's streamed record (one JSON event a line)
  record/dispatcher-<team>/events.jsonl       each dispatcher's: assignments, re-queues, replacements
  record/summary.json                         written when the mission ends
  record/mapping.json                         the mapping stage's end and map_publisher's last status
  record/mission_map.yaml, record/tg.json     the map and TG the mission was planned on
  record/search_jobs.json, guard_posts.json   the jobs of each stage (spare's placements)
  record/map_publisher/map.yaml               the fused map (mapping missions)
"""
from __future__ import annotations

import csv
import json
import re
from pathlib import Path

from figures.common import PROTECT_FIRST_JOB_ID  # noqa: F401 (re-exported for plots and summary)

from . import maps

REPO = Path(__file__).resolve().parents[3]
OFFICE = REPO / "config" / "buildings" / "office.yaml"

_PROGRESS = re.compile(r"progress: (.*)$")
_SIM = re.compile(r"sim (-?[\d.]+) s")
_RADIO = re.compile(r"sim ([\d.]+) s: (\d+) bodies; radio sent (\d+) delivered (\d+) dropped (\d+)")


def parse_progress(text: str) -> dict | None:
    """A commander progress line's fields ('progress: stage search | search jobs 3/40 | ...')."""
    m = _PROGRESS.search(text)
    if not m:
        return None
    out: dict = {"line": m.group(1).strip()}
    for part in m.group(1).split("|"):
        part = part.strip()
        if part.startswith("stage "):
            out["stage"] = part[6:].strip()
        elif part.startswith("search jobs "):
            done, _, total = part[12:].partition("/")
            out["jobs_done"], out["jobs_total"] = int(done), int(total)
        elif part.startswith("guard posts "):
            done, _, total = part[12:].partition("/")
            out["posts_occupied"], out["posts_total"] = int(done), int(total)
        elif part.startswith("robots "):
            out["robots"] = int(part[7:])
        elif part.startswith("sim "):
            out["sim_s"] = float(_SIM.match(part).group(1)) if _SIM.match(part) else None
        elif part.startswith("rtf "):
            out["rtf"] = float(part[4:])
        elif part.startswith("known "):
            out["known_pct"] = float(part[6:].rstrip(" %"))
        elif part.startswith("scans "):
            out["scans"] = int(part[6:])
        elif part.startswith("mappers "):
            out["mappers"] = part[8:]
    return out


class RunInputs:
    def __init__(self, run_dir: Path):
        self.run_dir = Path(run_dir)
        self.record = self.run_dir / "record"
        self.missing: list[str] = []
        self._cache: dict = {}

    def note(self, what: str) -> None:
        if what not in self.missing:
            self.missing.append(what)

    def _once(self, key, fn):
        if key not in self._cache:
            try:
                self._cache[key] = fn()
            except Exception as e:  # noqa: BLE001 - fail soft: the report names it and goes on
                self.note(f"{key}: {type(e).__name__}: {e}")
                self._cache[key] = None
        return self._cache[key]

    def _json(self, path: Path, what: str):
        if not path.exists():
            self.note(f"{path.relative_to(self.run_dir) if path.is_relative_to(self.run_dir) else path}: "
                      f"not written ({what})")
            return None
        return json.loads(path.read_text())

    def run_json(self) -> dict | None:
        return self._once("run.json", lambda: self._json(self.run_dir / "run.json", "scripts/launch's parameters"))

    def meta(self) -> dict | None:
        return self._once("run_meta.json", lambda: self._json(self.run_dir / "run_meta.json", "scripts/run's own notes"))

    def mission_summary(self) -> dict | None:
        return self._once("record/summary.json", lambda: self._json(
            self.record / "summary.json", "the commander writes it when the mission ends; the run stopped before"))

    def is_mapping(self) -> bool:
        """Whether the run had a mapping stage (the commander recorded its start)."""
        return any(e["kind"] == "stage_change" and e.get("detail") == "mapping" for e in self.events() or []) or \
            (self.record / "mapping.json").exists()

    def mapping(self) -> dict | None:
        return self._once("record/mapping.json", lambda: self._json(
            self.record / "mapping.json", "written when the mapping stage ends"))

    def tg(self) -> dict | None:
        return self._once("record/tg.json", lambda: self._json(
            self.record / "tg.json", "written when the commander has the map"))

    def search_jobs(self) -> list | None:
        return self._once("record/search_jobs.json", lambda: self._json(
            self.record / "search_jobs.json", "written when the search stage starts"))

    def guard_posts(self) -> list | None:
        return self._once("record/guard_posts.json", lambda: self._json(
            self.record / "guard_posts.json", "written when the protect stage starts"))

    def events(self) -> list[dict] | None:
        """The run record: record/events.jsonl (the commander's) merged in time order with
        record/dispatcher-*/events.jsonl (each dispatcher's). A torn last line (a killed
        writer) is dropped, as twin::read_record_jsonl does; a malformed line before it is an
        error."""
        def read():
            path = self.record / "events.jsonl"
            if not path.exists():
                self.note("record/events.jsonl: not written (the commander never started its record)")
                return None
            events = self._event_lines(path, "the commander")
            for part in sorted(self.record.glob("dispatcher-*/events.jsonl")):
                events += self._event_lines(part, "its dispatcher")
            events.sort(key=lambda e: e["time_s"])  # stable: one writer's order is kept on ties
            return events
        return self._once("record/events.jsonl", read)

    def _event_lines(self, path: Path, writer: str) -> list[dict]:
        rel = path.relative_to(self.run_dir)
        lines = path.read_text().split("\n")
        tail = lines.pop()  # '' after the final newline, or a torn line
        if tail:
            self.note(f"{rel}: torn last line dropped ({writer} was killed while writing)")
        events = []
        for n, line in enumerate(lines, 1):
            if not line:
                continue
            try:
                events.append(json.loads(line))
            except json.JSONDecodeError as e:
                raise ValueError(f"{rel} line {n}: not a record event") from e
        return events

    def truth(self) -> dict | None:
        """truth.csv as {'sim_s': [...], 'robot': [...], ...} numpy arrays, and the OOI (robot -1)."""
        def read():
            import numpy as np
            path = self.run_dir / "truth.csv"
            if not path.exists():
                self.note("truth.csv: not written (centibots_truth did not run); no animation")
                return None
            cols: dict[str, list] = {k: [] for k in ("sim_s", "robot", "x_m", "y_m", "battery", "alive")}
            ooi = None
            with open(path, newline="") as f:
                for row in csv.DictReader(f):
                    try:
                        vals = {k: float(row[k]) for k in cols}
                    except (KeyError, TypeError, ValueError):
                        continue  # a torn last row of a killed recorder
                    if vals["robot"] < 0:
                        ooi = (vals["x_m"], vals["y_m"])
                        continue
                    for k in cols:
                        cols[k].append(vals[k])
            if not cols["sim_s"]:
                self.note("truth.csv: no samples (sim_world never published ground truth)")
                return None
            out = {k: np.array(v) for k, v in cols.items()}
            out["robot"] = out["robot"].astype(int)
            out["ooi"] = ooi
            return out
        return self._once("truth.csv", read)

    def kills(self) -> list[dict]:
        def read():
            path = self.run_dir / "kills.tsv"
            if not path.exists():
                return []
            with open(path, newline="") as f:
                return list(csv.DictReader(f, delimiter="\t"))
        return self._once("kills.tsv", read) or []

    def _log(self, name: str) -> Path | None:
        path = self.run_dir / "logs" / name
        if not path.exists():
            self.note(f"logs/{name}: missing")
            return None
        return path

    def progress(self) -> list[dict]:
        """Every progress line of the commander's log, in order, with the wall time of none
        (the log's own timestamp is not needed: each line carries its sim time)."""
        def read():
            path = self._log("commander-0.log")
            if path is None:
                return []
            out = []
            with open(path, errors="replace") as f:
                for line in f:
                    p = parse_progress(line)
                    if p and p.get("sim_s") is not None:
                        out.append(p)
            return out
        return self._once("commander progress", read) or []

    def radio_stats(self) -> list[dict]:
        """sim_world's periodic stats lines: cumulative radio frames sent, delivered, dropped."""
        def read():
            path = self._log("sim_world-0.log")
            if path is None:
                return []
            out = []
            with open(path, errors="replace") as f:
                for line in f:
                    m = _RADIO.search(line)
                    if m:
                        out.append({"sim_s": float(m.group(1)), "bodies": int(m.group(2)), "sent": int(m.group(3)),
                                    "delivered": int(m.group(4)), "dropped": int(m.group(5))})
            return out
        return self._once("sim_world radio stats", read) or []

    def _map(self, path: Path, what: str):
        if not path.exists():
            self.note(f"{path.relative_to(self.run_dir) if path.is_relative_to(self.run_dir) else path}: "
                      f"not written ({what})")
            return None
        return maps.load(path)

    def fused_map(self):
        if not self.is_mapping() and not (self.record / "map_publisher" / "map.yaml").exists():
            return None  # a known-map run has none, and nothing is missing
        return self._once("record/map_publisher/map.yaml", lambda: self._map(
            self.record / "map_publisher" / "map.yaml", "map_publisher saves it while fusing; no mapping stage ran"))

    def mission_map(self):
        return self._once("record/mission_map.yaml", lambda: self._map(
            self.record / "mission_map.yaml", "the commander saves it when it has the map"))

    def building(self):
        """The ground-truth building: mission.map of the run's config, else the shipped office."""
        def read():
            path = OFFICE
            cfg = (self.run_json() or {}).get("config")
            if cfg:
                try:
                    import yaml
                    doc = yaml.safe_load(Path(cfg).read_text()) or {}
                    m = (doc.get("mission") or {}).get("map")
                    if m:
                        path = Path(m) if Path(m).is_absolute() else REPO / m
                except (OSError, ValueError):
                    pass
            for s in (self.meta() or {}).get("sets", []):
                k, _, v = s.partition("=")
                if k == "mission.map" and v:
                    path = Path(v) if Path(v).is_absolute() else REPO / v
            return self._map(path, "the building's map file")
        return self._once("building map", read)

    def mappers(self) -> int:
        return int((self.run_json() or {}).get("mappers", 0))
