#!/usr/bin/python3
"""Per-query time that planners left uncounted (RRT^X's change detection) in replan traces.

usage: scripts/change_detection_times.py TRACE.json...
Prints, per trace: queries, and the median / 99th percentile / maximum of uncounted_time and
of planning_time (the counted part), in microseconds.
"""
import json
import sys


def quantile(sorted_values, q):
    if not sorted_values:
        return float("nan")
    return sorted_values[min(len(sorted_values) - 1, int(q * len(sorted_values)))]


def main(paths):
    if not paths:
        sys.exit(__doc__)
    for path in paths:
        with open(path) as f:
            trace = json.load(f)
        uncounted, counted = [], []
        for run in trace["runs"]:
            for q in run["query_records"]:
                uncounted.append(q.get("uncounted_time", 0.0) * 1e6)
                counted.append(q["planning_time"] * 1e6)
        uncounted.sort()
        counted.sort()
        print(f"{path}: {len(counted)} queries | uncounted (change detection) p50 "
              f"{quantile(uncounted, 0.5):.2f} us, p99 {quantile(uncounted, 0.99):.1f} us, max "
              f"{uncounted[-1] if uncounted else float('nan'):.1f} us | counted planning p50 "
              f"{quantile(counted, 0.5):.1f} us")


if __name__ == "__main__":
    main(sys.argv[1:])
