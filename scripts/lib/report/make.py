"""Writes a run's report folder from its run folder: summary.md and summary.json, the plots,
the map and TG images and the animated GIF. Every step fails soft: a missing input or a step
that breaks becomes a line of summary.md, and the steps after it still run.

  /usr/bin/python3 scripts/lib/report/make.py RUN_DIR [--out DIR]     # default RUN_DIR/report
"""
from __future__ import annotations

import argparse
import sys
import traceback
from pathlib import Path

if __package__ in (None, ""):  # run as a script: make the package importable
    sys.path.insert(0, str(Path(__file__).resolve().parent.parent))
    __package__ = "report"

from report import animation, plots, summary  # noqa: E402
from report.inputs import RunInputs  # noqa: E402

# (file, step): drawn in this order; each gets (inputs, summary, path) and returns a caption.
STEPS = [
    ("jobs.png", plots.jobs),
    ("timeline.png", plots.timeline),
    ("radio.png", plots.radio),
    ("mapping.png", plots.mapping),
    ("map.png", plots.fused_map),
    ("tg.png", plots.tg),
    ("run.gif", animation.make),
]


def make_report(run_dir: Path, out_dir: Path | None = None, max_frames: int | None = None) -> Path:
    run_dir = Path(run_dir)
    out_dir = Path(out_dir) if out_dir else run_dir / "report"
    out_dir.mkdir(parents=True, exist_ok=True)
    inp = RunInputs(run_dir)
    failed: list[str] = []
    try:
        s = summary.build(inp)
    except Exception as e:  # noqa: BLE001 - the summary must still be written
        failed.append(f"summary: {type(e).__name__}: {e}")
        s = {"run_dir": str(run_dir), "stages": [], "ooi": {"found": False}, "failures": {
            "robot_deaths": [], "robots_lost": None, "dead_bodies_at_end": None, "kills": [], "failures_fired": [],
            "dispatchers_lost": None, "jobs_requeued": [], "replacements": 0, "duplicate_completions": None}}
    figures: list[tuple[str, str]] = []
    for name, step in STEPS:
        path = out_dir / name
        try:
            if step is animation.make and max_frames:
                caption = step(inp, s, path, max_frames=max_frames)
            else:
                caption = step(inp, s, path)
            figures.append((name, caption))
        except plots.Missing as e:
            inp.note(str(e))
        except plots.NotApplicable:
            pass
        except Exception as e:  # noqa: BLE001 - one broken figure must not cost the others
            failed.append(f"{name}: {type(e).__name__}: {e} ({traceback.format_exc(limit=2).splitlines()[-2].strip()})")
    summary.write(out_dir, s, figures, inp.missing, failed)
    return out_dir


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run_dir", type=Path)
    ap.add_argument("--out", type=Path, help="report folder (default RUN_DIR/report)")
    ap.add_argument("--max-frames", type=int, help=f"GIF frames at most (default {animation.MAX_FRAMES})")
    a = ap.parse_args()
    if not a.run_dir.is_dir():
        ap.error(f"{a.run_dir}: not a folder")
    out = make_report(a.run_dir, a.out, a.max_frames)
    print(f"report: {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
