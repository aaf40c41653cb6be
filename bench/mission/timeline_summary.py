#!/usr/bin/env python3
"""Per-robot summary of a twin timeline (centibots_twin --timeline FILE), issue 5.

For every robot: seconds spent driving to jobs, sweeping, driving back (returning), idle or
waiting; the distance it drove to jobs and its mean speed while doing so; how many jobs it did
and when it did the last; and when, after that, it was next in radio contact with the base
(hops_to_base >= 0), how far from the start (TG metres) - the lag between the two is what its
report waited for. The robots are listed by that contact time, latest first: the top line is
who ended the mission.

Usage: timeline_summary.py TIMELINE.csv [TOP]
"""
import collections
import csv
import math
import sys


def main(path, top):
    rows = list(csv.DictReader(open(path, newline="")))
    seconds = collections.defaultdict(list)
    done = collections.defaultdict(list)
    for r in rows:
        if r["row"] == "done":
            done[int(r["robot"])].append((float(r["t_s"]), float(r["tg_from_start_m"])))
        elif r["row"] == "second":
            seconds[int(r["robot"])].append(r)
    lines = []
    for robot, rs in seconds.items():
        spent = collections.Counter()
        drove_m = 0.0
        for a, b in zip(rs, rs[1:]):
            dt = float(b["t_s"]) - float(a["t_s"])
            what = a["phase"] if a["mode"] == "working" else a["mode"]
            spent[what] += dt
            if what == "travelling":
                drove_m += math.hypot(float(b["x_m"]) - float(a["x_m"]),
                                      float(b["y_m"]) - float(a["y_m"]))
        last_s, last_tg = max(done[robot]) if done[robot] else (0.0, 0.0)
        heard = next((r for r in rs if float(r["t_s"]) >= last_s and int(r["hops_to_base"]) >= 0),
                     None)
        heard_s = float(heard["t_s"]) if heard else float("nan")
        heard_tg = float(heard["tg_from_start_m"]) if heard else float("nan")
        drive_s = spent["travelling"]
        lines.append((heard_s if heard else math.inf, robot, drive_s, spent["sweeping"],
                      spent["returning"], spent["idle"] + spent["waiting"], drove_m,
                      drove_m / drive_s if drive_s > 0 else 0.0, len(done[robot]), last_s, last_tg,
                      heard_s, heard_tg))
    lines.sort(reverse=True)
    print("robot drive_s sweep_s return_s idle_s drove_m v_mps jobs last_done_s@tg_m "
          "next_contact_s@tg_m lag_s")
    for (_, robot, drive_s, sweep_s, return_s, idle_s, drove_m, v, n, last_s, last_tg, heard_s,
         heard_tg) in lines[:top]:
        print(f"{robot:5d} {drive_s:7.1f} {sweep_s:7.1f} {return_s:8.1f} {idle_s:6.1f} "
              f"{drove_m:7.1f} {v:5.2f} {n:4d} {last_s:7.1f}@{last_tg:4.0f} "
              f"{heard_s:11.1f}@{heard_tg:4.0f} {heard_s - last_s:5.1f}")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1], int(sys.argv[2]) if len(sys.argv) > 2 else 1000)
