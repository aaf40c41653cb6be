"""scripts/run after setup and build: launches the default mission (the shipped office,
100 robots, mapping then search then protect, every robot and service its own process over
DDS), records ground truth beside it, shows one progress line, stops every process it
started however it ends, and writes the report folder.

  scripts/run                                   # the default mission: 100 robots, 6 mappers
  scripts/run --robots 20 --mappers 4 --rtf 4   # smaller and faster
  scripts/run --no-mapping --robots 30          # search and protect the known building
  scripts/run --config my.yaml --set dispatcher.strategy=closest --max-sim-s 1200
  scripts/run --report-only runs/20261216-221500   # (re)make the report of a run folder

The run folder (runs/<time>, also runs/latest) holds scripts/launch's files (run.json,
pids.tsv, logs/), the commander's streamed record (record/), ground truth (truth.csv) and
run_meta.json; the report goes to <run folder>/report unless --out says otherwise.
"""
from __future__ import annotations

import argparse
import json
import os
import shlex
import signal
import subprocess
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))
import runctl  # noqa: E402
from report.inputs import parse_progress  # noqa: E402
from report.make import make_report  # noqa: E402

REPO = runctl.REPO
MAPPING_CONFIG = REPO / "config" / "missions" / "mapping.yaml"
KNOWN_MAP_CONFIG = REPO / "config" / "missions" / "default.yaml"
PAPER_MAPPERS = 6  # the paper's mapping team: 6 Pioneer robots with lasers (section 2)
POLL_S = 1.0
PROGRESS_S = 5.0  # the commander logs a progress line every 5 wall s
NON_TTY_PROGRESS_S = 30.0


def parse_args(argv: list[str]) -> argparse.Namespace:
    ap = argparse.ArgumentParser(prog="scripts/run", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--robots", type=int, default=100, help="robot processes (default 100)")
    ap.add_argument("--mappers", type=int,
                    help=f"how many of them map first (default {PAPER_MAPPERS}, the paper's team; 0 with --no-mapping)")
    ap.add_argument("--dispatchers", type=int, default=1, help="team dispatchers (default 1)")
    ap.add_argument("--rtf", type=float, default=2.0,
                    help="sim_world's real-time factor (default 2; the clock runs slower when 2 cores cannot keep up)")
    ap.add_argument("--seed", type=int, help="master seed (default: drawn, recorded in the report)")
    ap.add_argument("--config", type=Path,
                    help="mission YAML (default config/missions/mapping.yaml, or default.yaml with --no-mapping)")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                    help="config override for every process, after the run's own (repeatable)")
    ap.add_argument("--no-mapping", action="store_true", help="search and protect the known building, no mapping stage")
    ap.add_argument("--max-sim-s", type=float, help="end the mission at this sim time (mission.max_sim_s)")
    ap.add_argument("--max-wall-s", type=float, default=7200.0,
                    help="stop the run after this many wall seconds (default 7200)")
    ap.add_argument("--out", type=Path, help="report folder (default <run folder>/report)")
    ap.add_argument("--run-dir", type=Path, help="run folder (default runs/<date-time>)")
    ap.add_argument("--build-dir", type=Path, default=Path(os.environ.get("CENTIBOTS_BUILD_DIR", REPO / "build")),
                    help="where bin/ is (default build/, or $CENTIBOTS_BUILD_DIR)")
    ap.add_argument("--ds-port", type=int, default=int(os.environ.get("CENTIBOTS_DS_PORT", 11811)),
                    help="Discovery Server port (default 11811, or $CENTIBOTS_DS_PORT)")
    ap.add_argument("--domain", type=int, default=int(os.environ.get("CENTIBOTS_DOMAIN", 0)),
                    help="DDS domain (default 0, or $CENTIBOTS_DOMAIN)")
    ap.add_argument("--inject", action="store_true", help="fire the config's mission.failures (centibots_inject)")
    ap.add_argument("--truth-every", type=float, default=2.0, help="ground truth kept every this many sim s (default 2)")
    ap.add_argument("--report-only", type=Path, metavar="RUN_DIR", help="only (re)make the report of a run folder")
    ap.add_argument("--no-build", action="store_true", help="(scripts/run) skip setup and build")
    a = ap.parse_args(argv)
    if a.report_only:
        return a
    if a.robots < 1:
        ap.error("--robots must be >= 1")
    if a.mappers is None:
        a.mappers = 0 if a.no_mapping else min(PAPER_MAPPERS, a.robots)
    if a.no_mapping and a.mappers:
        ap.error("--no-mapping: no mapper robots (leave --mappers out)")
    if not 0 <= a.mappers <= a.robots:
        ap.error("--mappers must be in [0, robots]")
    if a.rtf <= 0:
        ap.error("--rtf must be > 0")
    if a.max_sim_s is not None and a.max_sim_s <= 0:
        ap.error("--max-sim-s must be > 0")
    if a.max_wall_s <= 0 or a.truth_every <= 0:
        ap.error("--max-wall-s and --truth-every must be > 0")
    for s in a.set:
        if "=" not in s or s.startswith("="):
            ap.error(f"--set {s}: expected key.path=value")
    if a.config is None:
        a.config = KNOWN_MAP_CONFIG if a.no_mapping else MAPPING_CONFIG
    if not a.config.is_file():
        ap.error(f"--config {a.config}: no such file")
    a.config = a.config.resolve()
    if not a.no_mapping and a.mappers == 0 and _config_maps(a.config, a.set):
        ap.error("the mission maps first (mission.mapping: true) but --mappers is 0; give --mappers N or --no-mapping")
    return a


def _config_maps(config: Path, sets: list[str]) -> bool:
    """Whether the mission starts with a mapping stage: mission.mapping of the file or a --set."""
    maps = False
    try:
        import yaml
        maps = bool(((yaml.safe_load(config.read_text()) or {}).get("mission") or {}).get("mapping", False))
    except Exception:  # noqa: BLE001 - the processes report a bad config with its key path
        pass
    for s in sets:
        k, _, v = s.partition("=")
        if k == "mission.mapping":
            maps = v.strip().lower() in ("true", "yes", "on", "1")
    return maps


class Runner:
    def __init__(self, a: argparse.Namespace, argv: list[str]):
        self.a = a
        self.argv = argv
        self.run_dir = (a.run_dir or runctl.RUNS / time.strftime("%Y%m%d-%H%M%S")).resolve()
        self.seed = a.seed if a.seed is not None else int.from_bytes(os.urandom(4), "little")
        self.stop_reason: str | None = None
        self.t0 = time.time()
        self.sets = self._sets()
        self.last_print = 0.0
        self.history: list[tuple[float, float]] = []  # (wall, sim) of progress lines, for the rtf
        self.tty = sys.stdout.isatty()
        self.last_line = ""

    def _sets(self) -> list[str]:
        a = self.a
        s = [f"mission.wait_for_robots={a.robots}", f"mission.dispatchers={a.dispatchers}",
             f"mission.record_dir={self.run_dir / 'record'}", f"sim_world.real_time_factor={a.rtf}"]
        if a.no_mapping:
            s += ["mission.mapping=false", "map_publisher.mode=known"]
        if a.max_sim_s is not None:
            s.append(f"mission.max_sim_s={a.max_sim_s}")
        return s + a.set  # the user's last: they win

    def on_signal(self, signum, _frame) -> None:
        if self.stop_reason is None:
            self.stop_reason = f"interrupted ({signal.Signals(signum).name})"

    def write_meta(self, **extra) -> None:
        meta = {"command_line": "scripts/run " + " ".join(shlex.quote(x) for x in self.argv),
                "options": {k: (str(v) if isinstance(v, Path) else v) for k, v in vars(self.a).items()},
                "seed": self.seed, "sets": self.sets, "start_wall_s": self.t0,
                "ds_port": self.a.ds_port, "domain": self.a.domain, **extra}
        path = self.run_dir / "run_meta.json"
        self.run_dir.mkdir(parents=True, exist_ok=True)
        tmp = path.with_suffix(".tmp")
        tmp.write_text(json.dumps(meta, indent=1) + "\n")
        tmp.replace(path)

    def launch(self) -> bool:
        a = self.a
        cmd = [str(REPO / "scripts" / "launch"), "--robots", str(a.robots), "--mappers", str(a.mappers),
               "--dispatchers", str(a.dispatchers), "--run-dir", str(self.run_dir), "--build-dir", str(a.build_dir),
               "--ds-port", str(a.ds_port), "--domain", str(a.domain), "--config", str(a.config),
               "--seed", str(self.seed)]
        for s in self.sets:
            cmd += ["--set", s]
        if a.inject:
            cmd.append("--inject")
        print(f"run: launching {a.robots} robots ({a.mappers} mappers), {a.dispatchers} dispatcher(s), rtf {a.rtf}, "
              f"seed {self.seed} into {self.run_dir}", flush=True)
        r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        if r.returncode != 0:
            print(r.stdout.rstrip(), file=sys.stderr)
            self.stop_reason = f"scripts/launch failed (status {r.returncode})"
            return False
        return True

    def start_truth(self) -> None:
        exe = Path(self.a.build_dir) / "bin" / "centibots_truth"
        if not exe.exists():
            print(f"run: {exe} missing: no ground truth, no animation", file=sys.stderr)
            return
        log = self.run_dir / "logs" / "centibots_truth-0.log"
        cmd = [str(exe), "--out", str(self.run_dir / "truth.csv"), "--every", str(self.a.truth_every),
               "--discovery-server", f"127.0.0.1:{self.a.ds_port}", "--domain", str(self.a.domain),
               "--seed", str(self.seed), "--log-level", "warn"]
        with open(log, "ab") as out:
            p = subprocess.Popen(cmd, stdout=out, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                                 start_new_session=True)
        # In pids.tsv, so that scripts/stop stops it with the rest.
        runctl.append_proc(self.run_dir, runctl.Proc("centibots_truth", 0, p.pid, -1, str(log)))

    def _procs(self) -> list[runctl.Proc]:
        try:
            return runctl.read_procs(self.run_dir)
        except (OSError, KeyError, ValueError):
            return []

    def _last_progress(self) -> dict | None:
        path = self.run_dir / "logs" / "commander-0.log"
        try:
            with open(path, "rb") as f:
                f.seek(0, os.SEEK_END)
                f.seek(max(0, f.tell() - 16384))
                lines = f.read().decode(errors="replace").splitlines()
        except OSError:
            return None
        for line in reversed(lines):
            p = parse_progress(line)
            if p and p.get("sim_s") is not None:
                return p
        return None

    def _rtf(self, p: dict, now: float) -> float | None:
        if not self.history or self.history[-1][1] != p["sim_s"]:
            self.history.append((now, p["sim_s"]))
        self.history = [h for h in self.history if now - h[0] <= 60.0]
        if p.get("rtf"):
            return p["rtf"]
        if len(self.history) >= 2 and self.history[-1][0] > self.history[0][0]:
            return (self.history[-1][1] - self.history[0][1]) / (self.history[-1][0] - self.history[0][0])
        return None

    def progress_line(self, procs: list[runctl.Proc]) -> str:
        now = time.time()
        wall = time.strftime("%H:%M:%S", time.gmtime(now - self.t0))
        p = self._last_progress()
        if p is None:
            up = sum(runctl.alive(x.pid) for x in procs)
            return f"[{wall}] starting: {up}/{len(procs)} processes up, waiting for the commander's first progress line"
        rtf = self._rtf(p, now)
        stage = p.get("stage", "?")
        if stage == "mapping":
            work = f"map known {p.get('known_pct', 0):.1f} % | scans {p.get('scans', '?')} | mappers {p.get('mappers', '?')}"
        elif "jobs_total" in p:
            work = (f"search jobs {p['jobs_done']}/{p['jobs_total']} | guard posts "
                    f"{p.get('posts_occupied', 0)}/{p.get('posts_total', 0)} | robots {p.get('robots', '?')}")
        else:
            work = p["line"]
        line = f"[{wall}] stage {stage} | {work} | sim {p['sim_s']:.0f} s"
        return line + (f" | rtf {rtf:.1f}" if rtf is not None else "")

    def show(self, line: str, force: bool = False) -> None:
        now = time.time()
        if self.tty:
            sys.stdout.write("\r\x1b[2K" + line[: max(20, os.get_terminal_size().columns - 1)])
            sys.stdout.flush()
        elif force or now - self.last_print >= NON_TTY_PROGRESS_S:
            print(line, flush=True)
            self.last_print = now
        self.last_line = line

    def watch(self) -> str:
        """Until the mission ends, a process it needs dies, a budget runs out or a signal."""
        summary = self.run_dir / "record" / "summary.json"
        next_progress = 0.0
        while self.stop_reason is None:
            procs = self._procs()
            if summary.exists():
                return "mission over"
            by_role = {p.role: p for p in procs}
            for role in ("commander", "sim_world"):
                if role in by_role and not runctl.alive(by_role[role].pid):
                    time.sleep(1.0)  # its summary may be on its way
                    return "mission over" if summary.exists() else f"{role} exited (see logs/{role}-0.log)"
            if time.time() - self.t0 >= self.a.max_wall_s:
                return f"wall budget of {self.a.max_wall_s:.0f} s used up"
            if time.time() >= next_progress:
                next_progress = time.time() + PROGRESS_S
                self.show(self.progress_line(procs))
            time.sleep(POLL_S)
        return self.stop_reason

    def stop(self) -> None:
        if not (self.run_dir / "pids.tsv").exists():
            return
        r = subprocess.run([str(REPO / "scripts" / "stop"), str(self.run_dir)], stdout=subprocess.PIPE,
                           stderr=subprocess.STDOUT, text=True)
        print(f"run: {r.stdout.strip()}", flush=True)

    def run(self) -> int:
        for sig in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP):
            signal.signal(sig, self.on_signal)
        self.write_meta()
        reason = None
        try:
            if self.launch():
                self._latest()
                self.start_truth()
                reason = self.watch()
            else:
                reason = self.stop_reason
        finally:
            if (self.run_dir / "logs").exists():
                self.show(self.progress_line(self._procs()), force=True)
            if self.tty:
                sys.stdout.write("\n")
            # Ctrl-C again must not leave processes behind: the stop runs to its end.
            for sig in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP):
                signal.signal(sig, signal.SIG_IGN)
            reason = reason or self.stop_reason or "driver error"
            print(f"run: ending ({reason}); stopping every process of the run", flush=True)
            self.stop()
            self.write_meta(end_reason=reason, end_wall_s=time.time(), wall_s=round(time.time() - self.t0, 1))
        out = make_report(self.run_dir, self.a.out)
        self.print_outcome(out, reason)
        return 0 if reason == "mission over" else 1

    def _latest(self) -> None:
        if self.a.run_dir:
            return
        latest = runctl.RUNS / "latest"
        try:
            if latest.is_symlink() or latest.exists():
                latest.unlink()
            latest.symlink_to(self.run_dir)
        except OSError:
            pass

    def print_outcome(self, out: Path, reason: str) -> None:
        try:
            s = json.loads((out / "summary.json").read_text())
        except (OSError, ValueError):
            print(f"report: {out}")
            return
        me = s.get("mission_end") or {}
        parts = [f"{st['name']} {st.get('start_s') or 0:.0f}–" + (f"{st['end_s']:.0f} s" if st.get("end_s") is not None
                                                                   else "(not finished)") for st in s["stages"]]
        print(f"run: {reason}; mission: {me.get('reason', 'did not end by itself')}"
              + (f" at sim {me['sim_s']:.0f} s" if me.get("sim_s") is not None else "")
              + f"; wall {time.time() - self.t0:.0f} s")
        if parts:
            print("run: stages " + ", ".join(parts))
        for st in s["stages"]:
            if st["name"] == "search":
                print(f"run: search jobs {st.get('jobs_done')}/{st.get('jobs_total')}")
        o = s.get("ooi") or {}
        if o.get("found"):
            print(f"run: OOI found at sim {o['found_s']:.0f} s by robot {o['found_by_robot']}")
        if s.get("missing_inputs") or s.get("failed_steps"):
            print(f"run: {len(s.get('missing_inputs', []))} inputs missing, {len(s.get('failed_steps', []))} report steps "
                  "failed (listed in summary.md)")
        print(f"report: {out}  (summary.md, {', '.join(s.get('figures', []))})")


def main(argv: list[str]) -> int:
    a = parse_args(argv)
    if a.report_only:
        if not a.report_only.is_dir():
            print(f"error: {a.report_only}: not a run folder", file=sys.stderr)
            return 2
        print(f"report: {make_report(a.report_only, a.out)}")
        return 0
    exe = Path(a.build_dir) / "bin" / "robot_agent"
    if not exe.exists():
        print(f"error: {exe}: missing; build first (scripts/build)", file=sys.stderr)
        return 2
    r = Runner(a, argv)
    if (r.run_dir / "pids.tsv").exists():
        print(f"error: {r.run_dir}: already holds a run", file=sys.stderr)
        return 2
    return r.run()


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
