#!/usr/bin/python3
"""The report generator (scripts/lib/report, issue 7) on a small synthetic run folder: a
record with a torn last line, a ground-truth CSV, the commander's and sim_world's logs, a
map and a TG give a report folder with the summary (stages, jobs, OOI, failures read back
from the inputs), every plot and a multi-frame GIF; a run folder that lost its inputs still
gives a summary naming what is missing."""
from __future__ import annotations

import json
import sys
import tempfile
import unittest
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "scripts" / "lib"))

from report.make import make_report  # noqa: E402


def write_map(path: Path, w: int = 40, h: int = 30) -> None:
    """A 4 x 3 m room at 0.1 m: free inside, a wall ring."""
    from PIL import Image
    img = Image.new("L", (w, h), 254)
    px = img.load()
    for x in range(w):
        px[x, 0] = px[x, h - 1] = 0
    for y in range(h):
        px[0, y] = px[w - 1, y] = 0
    img.save(path.with_suffix(".pgm"))
    path.write_text(f"image: {path.with_suffix('.pgm').name}\nresolution: 0.1\norigin: [0.0, 0.0, 0]\n"
                    "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\nmode: trinary\n")


def event(t, kind, **kw) -> str:
    return json.dumps({"time_s": t, "kind": kind, **kw})


def synthetic_run(d: Path) -> None:
    rec = d / "record"
    (rec / "map_publisher").mkdir(parents=True)
    (d / "logs").mkdir()
    write_map(d / "building.yaml")
    write_map(rec / "mission_map.yaml")
    write_map(rec / "map_publisher" / "map.yaml")
    (d / "mission.yaml").write_text(f"mission:\n  map: {d / 'building.yaml'}\n")
    (d / "run.json").write_text(json.dumps({"robots": 3, "mappers": 1, "dispatchers": 1, "seed": 77,
                                            "config": str(d / "mission.yaml")}))
    (d / "run_meta.json").write_text(json.dumps({"command_line": "scripts/run --robots 3", "wall_s": 12.5,
                                                 "end_reason": "mission over", "sets": []}))
    events = [event(1.0, "stage_change", detail="mapping"), event(30.0, "stage_change", detail="search"),
              event(41.0, "job_completed", job=0, team=0), event(45.0, "ooi_found", robot=2),
              event(52.0, "robot_death", robot=1, detail="left the registry"),
              event(60.0, "job_completed", job=1, team=0), event(60.5, "stage_change", detail="protect"),
              event(70.0, "job_completed", job=100000, team=0), event(95.0, "stage_change", detail="done")]
    # The commander was killed while writing its last line: no newline after it.
    (rec / "events.jsonl").write_text("\n".join(events) + '\n{"time_s": 96.0, "kin')
    # The team dispatcher's own part of the record, merged into the commander's by time.
    (rec / "dispatcher-0").mkdir()
    (rec / "dispatcher-0" / "events.jsonl").write_text("\n".join([
        event(35.0, "job_assigned", robot=2, job=0, team=0, detail="search_for"),
        event(50.0, "job_requeued", robot=1, job=1, team=0, detail="silent"),
        event(52.0, "job_requeued", robot=2, job=0, team=0, detail="silent"),
        event(75.0, "replacement", robot=0, job=100000, team=0, detail="by 2")]) + "\n")
    (rec / "summary.json").write_text(json.dumps({
        "reason": "protect held", "end_s": 95.0, "search_jobs": 2, "search_jobs_done": 2, "guard_posts": 1,
        "guard_posts_occupied": 1, "robots_registered": 2, "robots_lost": 1, "dispatchers_lost": 0,
        "seed": 77, "search_complete_s": 60.0, "protect_complete_s": 72.0, "ooi_found_s": 45.0,
        "ooi_found_by": 2, "duplicate_completions": 0}))
    (rec / "mapping.json").write_text(json.dumps({"end_s": 28.0, "final": True, "status": {
        "known_fraction": 0.8, "scans_fused": 40, "mappers_heard": 1, "mappers_done": 1, "end_reason": "done"}}))
    (rec / "search_jobs.json").write_text(json.dumps([{"id": 0, "x_m": 1.0, "y_m": 1.0}, {"id": 1, "x_m": 3.0, "y_m": 2.0}]))
    (rec / "guard_posts.json").write_text(json.dumps([{"id": 100000, "x_m": 2.5, "y_m": 1.5}]))
    (rec / "tg.json").write_text(json.dumps({
        "vertices": [{"id": 0, "x_m": 1.05, "y_m": 1.05}, {"id": 1, "x_m": 3.05, "y_m": 2.05}],
        "edges": [{"id": 0, "a": 0, "b": 1, "cells": [[10, 10], [20, 15], [30, 20]]}],
        "resolution_m": 0.1, "command_center_m": [0.5, 0.5]}))
    rows = ["sim_s,robot,x_m,y_m,yaw_rad,battery,alive", "0.00,-1,2.500,1.500,0,1,1"]
    for t in range(0, 100, 2):
        for r in range(3):
            dead = r == 1 and t >= 52
            rows.append(f"{t:.2f},{r},{0.5 + 0.02 * t + r * 0.3:.3f},{0.5 + 0.01 * t:.3f},0,{1 - t / 200:.3f},"
                        f"{0 if dead else 1}")
    (d / "truth.csv").write_text("\n".join(rows) + "\n99.00,0,1.0")  # torn last row
    prog = [f"[info] progress: stage mapping | scans {4 * k} | mappers 1 (0 done) | known {10.0 * k:.1f} % | "
            f"mapping {5.0 * k:.0f} s | sim {5.0 * k:.1f} s" for k in range(1, 6)]
    prog += [f"[info] progress: stage search | search jobs {min(k, 2)}/2 | guard posts 0/0 | robots 3 | "
             f"sim {30.0 + 10 * k:.1f} s | rtf 4.0" for k in range(4)]
    prog += ["[info] progress: stage protect | search jobs 2/2 | guard posts 1/1 | robots 2 | sim 80.0 s | rtf 4.0"]
    (d / "logs" / "commander-0.log").write_text("\n".join(prog) + "\n")
    stats = [f"[info] sim {10.0 * k:.1f} s: 3 bodies; radio sent {100 * k} delivered {90 * k} dropped {10 * k} "
             "(no route 0, channel full 0, loss 0, dead 0); relay in 1 out 1 malformed 0 overloaded 0; bad body commands 0"
             for k in range(10)]
    (d / "logs" / "sim_world-0.log").write_text("\n".join(stats) + "\n")
    (d / "kills.tsv").write_text("wall_time_s\trole\tid\tpid\treason\n1.0\trobot_agent\t1\t4242\tscripts/kill\n")


class ReportTest(unittest.TestCase):
    def test_full_run_folder_gives_summary_plots_and_gif(self):
        with tempfile.TemporaryDirectory() as tmp:
            d = Path(tmp)
            synthetic_run(d)
            out = make_report(d, max_frames=12)
            s = json.loads((out / "summary.json").read_text())
            self.assertEqual(s["failed_steps"], [])
            stages = {st["name"]: st for st in s["stages"]}
            self.assertEqual(list(stages), ["mapping", "search", "protect"])
            self.assertEqual((stages["mapping"]["start_s"], stages["mapping"]["end_s"]), (1.0, 28.0))
            self.assertEqual((stages["search"]["start_s"], stages["search"]["end_s"]), (30.0, 60.0))
            self.assertEqual((stages["search"]["jobs_done"], stages["search"]["jobs_total"]), (2, 2))
            self.assertEqual((stages["protect"]["start_s"], stages["protect"]["end_s"]), (60.5, 95.0))
            self.assertEqual(s["ooi"]["found_by_robot"], 2)
            self.assertEqual(s["ooi"]["found_s"], 45.0)
            self.assertEqual(s["ooi"]["position_m"], [2.5, 1.5])
            self.assertEqual(s["seed"], 77)
            self.assertEqual(s["command_line"], "scripts/run --robots 3")
            self.assertEqual(s["failures"]["robots_lost"], 1)
            self.assertEqual(s["failures"]["dead_bodies_at_end"], 1)
            self.assertEqual(len(s["failures"]["kills"]), 1)
            self.assertEqual(s["failures"]["replacements"], 1)  # from the dispatcher's record
            self.assertEqual([r["sim_s"] for r in s["failures"]["jobs_requeued"]], [50.0, 52.0])
            self.assertEqual(s["failures"]["jobs_requeued_by_reason"], {"silent": 2})
            self.assertAlmostEqual(s["map_vs_building"]["known_of_free"], 1.0)
            self.assertTrue(any("torn last line" in m for m in s["missing_inputs"]))
            for name in ("jobs.png", "timeline.png", "radio.png", "mapping.png", "map.png", "tg.png", "run.gif"):
                self.assertIn(name, s["figures"])
                self.assertGreater((out / name).stat().st_size, 1000, name)
            from PIL import Image
            with Image.open(out / "run.gif") as gif:
                self.assertEqual(gif.n_frames, 12)
            md = (out / "summary.md").read_text()
            self.assertIn("robot 2", md)
            self.assertIn("| search | 30.0 | 60.0 | 2/2 done", md)
            self.assertIn("50.0 s: job 1 taken back from robot 1 (team 0): silent", md)
            self.assertIn("jobs re-queued: 2 (silent 2)", md)

    def test_a_run_folder_without_its_inputs_still_gets_a_summary(self):
        with tempfile.TemporaryDirectory() as tmp:
            d = Path(tmp)
            (d / "run.json").write_text(json.dumps({"robots": 5, "mappers": 0, "seed": 3}))
            out = make_report(d)
            s = json.loads((out / "summary.json").read_text())
            self.assertEqual(s["failed_steps"], [])
            self.assertEqual(s["figures"], [])
            self.assertEqual(s["stages"], [])
            missing = "\n".join(s["missing_inputs"])
            for what in ("record/events.jsonl", "record/summary.json", "truth.csv", "commander-0.log"):
                self.assertIn(what, missing)
            md = (out / "summary.md").read_text()
            self.assertIn("## Missing inputs and failed steps", md)
            self.assertIn("truth.csv: not written", md)

    def test_a_malformed_record_line_is_named_and_the_rest_is_drawn(self):
        with tempfile.TemporaryDirectory() as tmp:
            d = Path(tmp)
            synthetic_run(d)
            text = (d / "record" / "events.jsonl").read_text().split("\n")
            text[2] = "not json"
            (d / "record" / "events.jsonl").write_text("\n".join(text))
            out = make_report(d, max_frames=4)
            s = json.loads((out / "summary.json").read_text())
            self.assertTrue(any("events.jsonl" in m and "line 3" in m for m in s["missing_inputs"]))
            self.assertIn("run.gif", s["figures"])
            self.assertIn("map.png", s["figures"])


class RunOptionsTest(unittest.TestCase):
    """scripts/run's driver refuses bad options with one line naming the option, status 2,
    before it starts anything."""

    def run_driver(self, *args: str):
        import subprocess
        return subprocess.run([sys.executable, str(REPO / "scripts" / "lib" / "report" / "run_mission.py"), *args],
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                              timeout=600)  # a guard against a hang, not a time limit: a loaded machine is slow

    def test_bad_options_are_named(self):
        for args, word in [(["--robots", "0"], "--robots"), (["--no-mapping", "--mappers", "3"], "--no-mapping"),
                           (["--robots", "5", "--mappers", "6"], "--mappers"), (["--rtf", "0"], "--rtf"),
                           (["--set", "novalue"], "--set novalue"), (["--config", "/nonexistent.yaml"], "--config"),
                           (["--mappers", "0"], "--mappers")]:
            r = self.run_driver(*args)
            self.assertEqual(r.returncode, 2, (args, r.stderr))
            self.assertIn(word, r.stderr.strip().splitlines()[-1], args)

    def test_report_only_remakes_a_report(self):
        with tempfile.TemporaryDirectory() as tmp:
            d = Path(tmp)
            synthetic_run(d)
            r = self.run_driver("--report-only", str(d), "--out", str(d / "again"))
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertTrue((d / "again" / "summary.md").exists())


if __name__ == "__main__":
    unittest.main()
