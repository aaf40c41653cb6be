"""The report's summary: stages with their sim times, jobs per stage, the OOI (when, by
whom), failures and recoveries, mapping, the seed and command line; as summary.json and as
summary.md. Every field it cannot know is None, and summary.md says which input was missing."""
from __future__ import annotations

import json
from pathlib import Path

from . import maps
from .inputs import PROTECT_FIRST_JOB_ID, RunInputs


def _first(events: list[dict], kind: str, detail: str | None = None) -> dict | None:
    for e in events:
        if e["kind"] == kind and (detail is None or e.get("detail", "").split(" ")[0] == detail):
            return e
    return None


def stages(inp: RunInputs) -> list[dict]:
    """mapping, search, protect: start and end sim times and their jobs."""
    ev = inp.events() or []
    s = inp.mission_summary() or {}
    mapping = inp.mapping() if inp.is_mapping() else None
    completed = {}
    for e in ev:
        if e["kind"] == "job_completed" and "job" in e:
            completed.setdefault(e["job"], e["time_s"])
    search_ids = [j["id"] for j in (inp.search_jobs() or [])]
    guard_ids = [j["id"] for j in (inp.guard_posts() or [])]
    if not search_ids:
        search_ids = sorted(j for j in completed if j < PROTECT_FIRST_JOB_ID)
    done_ev = _first(ev, "stage_change", "done")
    end_s = s.get("end_s", done_ev["time_s"] if done_ev else (ev[-1]["time_s"] if ev else None))
    out = []
    m0 = _first(ev, "stage_change", "mapping")
    if m0 or mapping:
        st = (mapping or {}).get("status") or {}
        out.append({"name": "mapping", "start_s": m0["time_s"] if m0 else None,
                    # Stopped while mapping: mapping.json says when, but the stage never ended.
                    "end_s": (mapping or {}).get("end_s") if (mapping or {}).get("final") else None,
                    "stopped_s": None if (mapping or {}).get("final") else (mapping or {}).get("end_s"),
                    "final": (mapping or {}).get("final"),
                    "known_fraction": st.get("known_fraction"), "scans_fused": st.get("scans_fused"),
                    "mappers_heard": st.get("mappers_heard"), "mappers_done": st.get("mappers_done"),
                    "end_reason": st.get("end_reason")})
    s0 = _first(ev, "stage_change", "search")
    if s0 or search_ids:
        done_times = sorted(completed[j] for j in search_ids if j in completed)
        total = s.get("search_jobs", len(search_ids))
        complete_s = s.get("search_complete_s")
        if complete_s is None and total and len(done_times) >= total:
            complete_s = done_times[-1]
        out.append({"name": "search", "start_s": s0["time_s"] if s0 else None, "end_s": complete_s,
                    "jobs_total": total, "jobs_done": s.get("search_jobs_done", len(done_times)),
                    "first_job_done_s": done_times[0] if done_times else None})
    p0 = _first(ev, "stage_change", "protect")
    if p0 or guard_ids:
        done_times = sorted(completed[j] for j in guard_ids if j in completed)
        out.append({"name": "protect", "start_s": p0["time_s"] if p0 else None,
                    "all_posts_held_s": s.get("protect_complete_s"),
                    "end_s": done_ev["time_s"] if done_ev and s.get("protect_complete_s") is not None else None,
                    "posts_total": s.get("guard_posts", len(guard_ids)),
                    "posts_occupied_at_end": s.get("guard_posts_occupied"),
                    "guard_jobs_reported_done": len(done_times)})
    if end_s is not None:
        for st in out:
            st["ended_by_run_end"] = st.get("end_s") is None
    return out


def build(inp: RunInputs) -> dict:
    run = inp.run_json() or {}
    meta = inp.meta() or {}
    s = inp.mission_summary()
    ev = inp.events() or []
    truth = inp.truth()
    out: dict = {
        "run_dir": str(inp.run_dir),
        "command_line": meta.get("command_line"),
        "seed": run.get("seed", (s or {}).get("seed")),
        "robots": run.get("robots"),
        "mappers": run.get("mappers"),
        "dispatchers": run.get("dispatchers"),
        "config": run.get("config"),
        "sets": meta.get("sets"),
        "wall_s": meta.get("wall_s"),
        "run_ended_because": meta.get("end_reason"),
        "mission_end": None if s is None else {"reason": s.get("reason"), "sim_s": s.get("end_s")},
        "stages": stages(inp),
    }
    ooi = _first(ev, "ooi_found")
    found_s = (s or {}).get("ooi_found_s", ooi["time_s"] if ooi else None)
    by = (s or {}).get("ooi_found_by", ooi.get("robot") if ooi else None)
    out["ooi"] = {"found": found_s is not None, "found_s": found_s, "found_by_robot": by,
                  "position_m": list(truth["ooi"]) if truth and truth.get("ooi") else None}
    deaths = [{"sim_s": e["time_s"], "robot": e.get("robot"), "detail": e.get("detail", "")}
              for e in ev if e["kind"] == "robot_death"]
    requeues = [{"sim_s": e["time_s"], "team": e.get("team"), "robot": e.get("robot"), "job": e.get("job"),
                 "detail": e.get("detail", "")} for e in ev if e["kind"] == "job_requeued"]
    dead_at_end = None
    if truth is not None:
        import numpy as np
        last = truth["sim_s"] == truth["sim_s"].max()
        dead_at_end = int(np.sum(truth["alive"][last] == 0))
    out["failures"] = {
        "robot_deaths": deaths,
        "robots_lost": (s or {}).get("robots_lost", len(deaths)),
        "dead_bodies_at_end": dead_at_end,
        "kills": inp.kills(),
        "failures_fired": [{"sim_s": e["time_s"], "detail": e.get("detail", "")} for e in ev if e["kind"] == "failure"],
        "dispatchers_lost": (s or {}).get("dispatchers_lost"),
        "jobs_requeued": requeues,
        "jobs_requeued_by_reason": requeue_reasons(requeues),
        "replacements": sum(1 for e in ev if e["kind"] == "replacement"),
        "duplicate_completions": (s or {}).get("duplicate_completions"),
    }
    fused, building = inp.fused_map(), None
    if fused is not None:
        building = inp.building()
        if building is not None:
            try:
                out["map_vs_building"] = maps.compare(fused, building)
            except ValueError as e:
                inp.note(f"map comparison: {e}")
    if s is not None:
        out["robots_registered_at_end"] = s.get("robots_registered")
    return out


def _fmt(v, unit: str = "", digits: int = 1) -> str:
    if v is None:
        return "—"
    if isinstance(v, float):
        return f"{v:.{digits}f}{unit}"
    return f"{v}{unit}"


def markdown(summary: dict, figures: list[tuple[str, str]], missing: list[str], failed: list[str]) -> str:
    s = summary
    L = [f"# Run report: {Path(s['run_dir']).name}", ""]
    L += [f"- command: `{s['command_line']}`" if s.get("command_line") else "- command: — (run_meta.json missing)",
          f"- master seed: {_fmt(s.get('seed'))}; robots {_fmt(s.get('robots'))} "
          f"({_fmt(s.get('mappers'))} mappers), dispatchers {_fmt(s.get('dispatchers'))}",
          f"- config: {_fmt(s.get('config'))}" + (f"; overrides: {', '.join(s['sets'])}" if s.get("sets") else ""),
          f"- wall time: {_fmt(s.get('wall_s'), ' s', 0)}; the run ended because: {_fmt(s.get('run_ended_because'))}"]
    me = s.get("mission_end")
    L.append(f"- mission: {me['reason']} at sim {_fmt(me['sim_s'], ' s')}" if me else
             "- mission: no record/summary.json (the mission did not end by itself)")
    L += ["", "## Stages", "", "| stage | start (sim s) | end (sim s) | jobs | notes |", "|---|---|---|---|---|"]
    for st in s["stages"]:
        if st["name"] == "mapping":
            jobs = f"{_fmt(st.get('scans_fused'))} scans"
            note = (f"known {_fmt(100 * st['known_fraction'] if st.get('known_fraction') is not None else None, ' %')} "
                    f"of the grid; {_fmt(st.get('mappers_done'))}/{_fmt(st.get('mappers_heard'))} mappers done; "
                    f"{_fmt(st.get('end_reason') or None)}"
                    + (f"; stopped at {st['stopped_s']:.1f} s before the map was final" if st.get("stopped_s") else ""))
        elif st["name"] == "search":
            jobs = f"{_fmt(st.get('jobs_done'))}/{_fmt(st.get('jobs_total'))} done"
            note = f"first job done at {_fmt(st.get('first_job_done_s'), ' s')}"
        else:
            jobs = f"{_fmt(st.get('posts_occupied_at_end'))}/{_fmt(st.get('posts_total'))} posts occupied"
            note = f"every post held from {_fmt(st.get('all_posts_held_s'), ' s')}"
        end = _fmt(st.get("end_s")) if st.get("end_s") is not None else "not reached"
        L.append(f"| {st['name']} | {_fmt(st.get('start_s'))} | {end} | {jobs} | {note} |")
    if not s["stages"]:
        L.append("| — | | | | no stage started (no record events) |")
    o = s["ooi"]
    L += ["", "## Object of interest", ""]
    if o["found"]:
        L.append(f"Found at sim {_fmt(o['found_s'])} s by robot {_fmt(o['found_by_robot'])}"
                 + (f"; it is at ({o['position_m'][0]:.1f}, {o['position_m'][1]:.1f}) m." if o.get("position_m") else "."))
    else:
        L.append("Not found" + (f" (it is at ({o['position_m'][0]:.1f}, {o['position_m'][1]:.1f}) m)." if o.get("position_m") else "."))
    f = s["failures"]
    L += ["", "## Failures and recoveries", "",
          f"- robots that left the registry: {_fmt(f['robots_lost'])}; dead bodies in the last ground-truth sample: "
          f"{_fmt(f['dead_bodies_at_end'])}",
          f"- processes killed by failure injection (kills.tsv): {len(f['kills'])}"
          + (" — " + ", ".join(f"{k.get('role')} {k.get('id')}" for k in f["kills"][:20]) if f["kills"] else ""),
          f"- failure-spec events: {len(f['failures_fired'])}; dispatchers lost: {_fmt(f['dispatchers_lost'])}",
          f"- jobs re-queued: {len(f['jobs_requeued'])}" + _reason_counts_text(f.get("jobs_requeued_by_reason", {}))
          + "".join(f"\n  - {r['sim_s']:.1f} s: {_requeue_text(r)}" for r in f["jobs_requeued"][:10]),
          f"- replacements: {f['replacements']}; duplicate completions: {_fmt(f['duplicate_completions'])}"]
    if f["robot_deaths"]:
        L.append("- robot deaths: " + ", ".join(f"{d['robot']} at {d['sim_s']:.0f} s" for d in f["robot_deaths"][:30])
                 + (" ..." if len(f["robot_deaths"]) > 30 else ""))
    if "map_vs_building" in s:
        m = s["map_vs_building"]
        L += ["", "## Fused map against the building", "",
              f"Of the building's {m['truth_free_cells']} free cells the fused map knows {100 * m['known_of_free']:.1f} % "
              f"({100 * m['free_of_free']:.1f} % as free); {100 * m['wrong_free']:.2f} % of its free cells are walls."]
    L += ["", "## Figures", ""]
    for name, caption in figures:
        L.append(f"- [{name}]({name}): {caption}")
    if not figures:
        L.append("None could be drawn.")
    if missing or failed:
        L += ["", "## Missing inputs and failed steps", ""]
        L += [f"- {m}" for m in missing]
        L += [f"- step failed: {m}" for m in failed]
    return "\n".join(L) + "\n"


def write(out_dir: Path, summary: dict, figures, missing, failed) -> None:
    doc = dict(summary)
    doc["figures"] = [n for n, _ in figures]
    doc["missing_inputs"] = list(missing)
    doc["failed_steps"] = list(failed)
    (out_dir / "summary.json").write_text(json.dumps(doc, indent=1, default=str) + "\n")
    (out_dir / "summary.md").write_text(markdown(summary, figures, missing, failed))


def requeue_reasons(requeues: list[dict]) -> dict[str, int]:
    """How many re-queues each reason caused, most frequent first. A dispatcher's re-queue
    names its reason (silent, disowned, replanned, taken over, done by another); the
    commander's, which moves a dead dispatcher's jobs, counts as "dispatcher died"."""
    counts: dict[str, int] = {}
    for r in requeues:
        reason = (r.get("detail") or "unknown") if r.get("job") is not None else "dispatcher died"
        counts[reason] = counts.get(reason, 0) + 1
    return dict(sorted(counts.items(), key=lambda kv: (-kv[1], kv[0])))


def _reason_counts_text(counts: dict[str, int]) -> str:
    return " (" + ", ".join(f"{reason} {n}" for reason, n in counts.items()) + ")" if counts else ""


def _requeue_text(r: dict) -> str:
    """A re-queue as the summary lists it: the commander's say why (a dispatcher died), a
    dispatcher's which job it took back from which robot, and why (silent, disowned, ...)."""
    if r.get("job") is None:
        return r.get("detail") or "jobs re-queued"
    why = f": {r['detail']}" if r.get("detail") else ""
    return f"job {r.get('job')} taken back from robot {r.get('robot')} (team {r.get('team')}){why}"
