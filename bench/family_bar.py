#!/usr/bin/env python3
"""The bar every generated family is judged by, from one `kpmp bench` run of κ against plain
(bench/families.sh writes one):

    python3 bench/family_bar.py OUT [--time-limit S]

For each family (the scene name's prefix, bench/generated_families.sh) and planner, over its scene
seeds: solved κ / plain; median planning time of each (an unsolved run at its limit) and their
ratio; median mean power of the solved runs and its ratio; and whether the row meets the bar: κ
solves at least as many, its median time is at most 1.25 × plain's or within 50 ms of it, and its
median mean power is below plain's (where plain solved none there is no power to compare, and the
row is judged on the first two alone). Prints a markdown table and a count; exit status 0.
"""
import argparse
import os
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from results import FAMILY, PLANNER, fmt, runs, select, solved_field, times  # noqa: E402

TIME_RATIO, TIME_SLACK_S = 1.25, 0.050


def median(values):
    return statistics.median(values) if values else None


def bar_row(k, p):
    """The row's cells after its family and planner, and whether it meets the bar."""
    sk, sp = sum(r["solved"] == "1" for r in k), sum(r["solved"] == "1" for r in p)
    tk, tp = median(times(k)), median(times(p))
    wk, wp = median(solved_field(k, "mean_power_w")), median(solved_field(p, "mean_power_w"))
    time_ok = tk <= TIME_RATIO * tp or tk - tp <= TIME_SLACK_S
    power_ok = wk < wp if wk is not None and wp is not None else sp == 0
    misses = [why for ok, why in ((sk >= sp, "solved"), (time_ok, "time"), (power_ok, "power")) if not ok]
    verdict = ("yes (neither solved)" if sk == sp == 0 else "yes") if not misses else "no: " + ", ".join(misses)
    cells = [f"{sk}/{len(k)} / {sp}/{len(p)}", f"{tk:.3f} / {tp:.3f}", fmt(tk / tp if tp > 0 else None),
             f"{1000 * (tk - tp):+.0f}", "–" if wk is None or wp is None else fmt(wk / wp), verdict]
    return cells, not misses


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out", help="the folder kpmp bench wrote (its runs.csv)")
    ap.add_argument("--time-limit", type=float, help="the runs' limit, printed in the heading")
    args = ap.parse_args()
    rows = runs(args.out, "")
    if not rows:
        sys.exit(f"family_bar.py: no runs.csv in {args.out}")
    failed = [r for r in rows if r["ok"] != "1"]
    if failed:  # a run that failed has no time to judge: its row would look fast
        sys.exit(f"family_bar.py: {len(failed)} runs failed with an error (the first: {failed[0]['scene']} "
                 f"{failed[0]['planner']} {failed[0]['mode']}: {failed[0]['error']})")
    families = sorted({r["scene"].split("-")[0] for r in rows},
                      key=lambda f: (list(FAMILY).index(f) if f in FAMILY else len(FAMILY), f))
    table, met = [], 0
    for fam in families:
        of = [r for r in rows if r["scene"].split("-")[0] == fam]
        for planner in ("kpiece", "rrt"):
            k, p = select(of, planner=planner, mode="kappa"), select(of, planner=planner, mode="plain")
            if not k or not p:
                continue
            cells, ok = bar_row(k, p)
            met += ok
            table.append([FAMILY.get(fam, fam), PLANNER.get(planner, planner)] + cells)
    limit = f", {args.time_limit:g} s" if args.time_limit else ""
    print(f"κ against plain on generated families{limit} (one run per scene seed; time: median, an unsolved run "
          "at its limit; mean power: median of the solved runs)\n")
    head = ["family", "planner", "solved κ / plain", "median time s κ / plain", "time ratio", "κ − plain ms",
            "mean power ratio", "bar met"]
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    for r in table:
        print("| " + " | ".join(r) + " |")
    neither = sum(1 for r in table if r[-1] == "yes (neither solved)")
    print(f"\nthe bar met on {met} of {len(table)} family × planner rows ({neither} of them where neither solved)")


if __name__ == "__main__":
    main()
