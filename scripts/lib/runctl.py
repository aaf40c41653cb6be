"""Run folders: what `launch` started, so that `stop` and `kill` find it again.

A run folder holds
  run.json   the launch parameters (Discovery Server port, build dir, start time, seed)
  pids.tsv   one line per process: role, id, pid, participant_id, log file
  kills.tsv  every process killed by failure injection: wall time, role, id, pid
  logs/      one log file per process
"""
from __future__ import annotations

import csv
import json
import os
import signal
import subprocess
import time
from dataclasses import dataclass
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
RUNS = REPO / "runs"


@dataclass
class Proc:
    role: str
    id: int
    pid: int
    participant_id: int
    log: str


def resolve_run_dir(arg: str | None) -> Path:
    """The given run folder, or the latest one (runs/latest)."""
    if arg:
        p = Path(arg)
    else:
        p = RUNS / "latest"
    if not (p / "run.json").exists():
        raise SystemExit(f"error: {p}: not a run folder (no run.json); launch one with scripts/launch")
    return p.resolve()


def read_procs(run_dir: Path) -> list[Proc]:
    procs = []
    with open(run_dir / "pids.tsv", newline="") as f:
        for row in csv.DictReader(f, delimiter="\t"):
            procs.append(Proc(row["role"], int(row["id"]), int(row["pid"]), int(row["participant_id"]), row["log"]))
    return procs


def append_proc(run_dir: Path, p: Proc) -> None:
    path = run_dir / "pids.tsv"
    new = not path.exists()
    with open(path, "a", newline="") as f:
        w = csv.writer(f, delimiter="\t")
        if new:
            w.writerow(["role", "id", "pid", "participant_id", "log"])
        w.writerow([p.role, p.id, p.pid, p.participant_id, p.log])
        f.flush()
        os.fsync(f.fileno())


def alive(pid: int) -> bool:
    """True while `pid` runs and is not a zombie."""
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().split(")")[-1].split()[0] != "Z"
    except (FileNotFoundError, ProcessLookupError, IndexError):
        return False


def signal_pid(pid: int, sig: int) -> bool:
    try:
        os.kill(pid, sig)
        return True
    except ProcessLookupError:
        return False


def record_kill(run_dir: Path, p: Proc, reason: str) -> None:
    path = run_dir / "kills.tsv"
    new = not path.exists()
    with open(path, "a", newline="") as f:
        w = csv.writer(f, delimiter="\t")
        if new:
            w.writerow(["wall_time_s", "role", "id", "pid", "reason"])
        w.writerow([f"{time.time():.3f}", p.role, p.id, p.pid, reason])


def clean_shm() -> None:
    """Removes shared-memory files of dead Fast DDS participants (DDS_NOTES pitfall 5).
    `fastdds shm clean` only removes segments whose owners are gone, so live runs are safe."""
    try:
        subprocess.run(["fastdds", "shm", "clean"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                       timeout=60, check=False)
    except (FileNotFoundError, subprocess.TimeoutExpired):
        pass


def remove_orphan_ports(domain: int, participant_ids: list[int]) -> int:
    """Removes the shared-memory port files of a stopped run's participants.

    A sender re-creates a peer's port file when it writes to a peer that has just removed it
    (the SHM transport opens ports with open-or-create), and such a file has no lock file, so
    `fastdds shm clean` does not see it. Call only when every process of the run is gone."""
    removed = 0
    for pid in participant_ids:
        if pid < 0:
            continue
        for port in (7400 + 250 * domain + 10 + 2 * pid, 7400 + 250 * domain + 11 + 2 * pid):
            if os.path.exists(f"/dev/shm/fastrtps_port{port}_el"):
                continue  # locked by a live participant of another run: not ours to remove
            for name in (f"fastrtps_port{port}", f"sem.fastrtps_port{port}_mutex"):
                try:
                    os.unlink(f"/dev/shm/{name}")
                    removed += 1
                except FileNotFoundError:
                    pass
    return removed


def shm_entries() -> int:
    """Fast DDS entries in /dev/shm (segments, port files, locks)."""
    try:
        return sum(1 for n in os.listdir("/dev/shm") if "fastrtps" in n or n.startswith("sem.fastrtps"))
    except FileNotFoundError:
        return 0


def stop_procs(procs: list[Proc], term_timeout_s: float = 10.0) -> dict:
    """SIGTERM robots first, then services, then the Discovery Server; SIGKILL stragglers."""
    order = {"robot_agent": 0, "discovery_server": 2}
    waves: dict[int, list[Proc]] = {}
    for p in procs:
        waves.setdefault(order.get(p.role, 1), []).append(p)
    killed = 0
    for wave in sorted(waves):
        group = [p for p in waves[wave] if alive(p.pid)]
        for p in group:
            signal_pid(p.pid, signal.SIGTERM)
        deadline = time.time() + term_timeout_s
        while time.time() < deadline and any(alive(p.pid) for p in group):
            time.sleep(0.1)
        for p in group:
            if alive(p.pid):
                signal_pid(p.pid, signal.SIGKILL)
                killed += 1
    return {"forced": killed}
