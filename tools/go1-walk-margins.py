"""How near go1-walk's episodes came to missing: for each trajectory (`mpc --task go1-walk
--trajectory T.csv ...`), the trunk's lowest height against the course's 0.18 m floor,
and its distance to the goal at each of the three checks (5.98 s, 11.98 s and 18 s:
steps 298, 598 and 899), against the 0.15 m the course allows. Prints one JSON line a
file, in the order given.

    python tools/go1-walk-margins.py T0.csv T1.csv ...

Needs only Python's standard library."""

import csv
import json
import sys

CHECKS = (298, 598, 899)  # the steps ending at 5.98 s, 11.98 s and 18 s (20 ms each)


def margins(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if len(rows) <= CHECKS[-1]:
        raise SystemExit(f"{path}: {len(rows)} steps, not go1-walk's 900")
    heights = [float(r["qpos_2"]) for r in rows]
    # the task's progress readout is minus the trunk's distance to the goal
    distances = [-float(rows[k]["progress"]) for k in CHECKS]
    return {
        "file": path,
        "lowest_trunk_m": round(min(heights), 4),
        "lowest_at_step": heights.index(min(heights)),
        "goal_distance_at_checks_m": [round(d, 4) for d in distances],
    }


if __name__ == "__main__":
    if len(sys.argv) < 2:
        raise SystemExit(__doc__)
    for path in sys.argv[1:]:
        print(json.dumps(margins(path)))
