#!/usr/bin/env python3
"""Writes bench/README.md's results page from one campaign's outputs (bench/campaign.sh).

    python3 bench/results.py OUT bench/README.md

OUT is the campaign's folder. The page replaces what stands between the README's two markers
(`<!-- results: begin -->` and `<!-- results: end -->`); the rest of the README (the notebook's
contents) is left as it is. Every ratio is a ratio of medians; its 95 % interval comes from
2,000 resamples of the seeds, seeded, so the same outputs give the same page on any machine:
each side's runs drawn with replacement on their own for the bundled scenes (runs with one seed
share nothing else), the scene seeds drawn together for a generated family (both sides planned
the same scenes).
"""
import csv
import os
import random
import re
import statistics
import sys

BEGIN, END = "<!-- results: begin -->", "<!-- results: end -->"
RESAMPLES = 2000
PLANNER = {"kpiece": "KPIECE1", "rrt": "RRT"}
# bench/generated_families.sh's codes, in its order.
FAMILY = {"cord": "corridor, disc", "corc": "corridor, car", "gapd": "gap, disc", "gapc": "gap, car",
          "mixd": "mixed shapes, disc", "mixc": "mixed shapes, car", "ringd": "goal ring, disc",
          "ringc": "goal ring, car", "reld": "relocate, disc", "relc": "relocate, car", "sortd": "sort, disc",
          "sortc": "sort, car", "armc": "arm among boxes"}


def runs(out, stage):
    """The campaign stage's runs (kpmp bench's runs.csv), or [] when it has none."""
    path = os.path.join(out, stage, "runs.csv")
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return list(csv.DictReader(f))


def select(rows, **want):
    return [r for r in rows if all(r[k] == v for k, v in want.items())]


def times(rows):
    return [float(r["planning_time_s"]) for r in rows]


def solved_field(rows, field):
    return [float(r[field]) for r in rows if r["solved"] == "1"]


def ratio(a, b):
    """Ratio of medians, or None when a side is empty."""
    if not a or not b:
        return None
    mb = statistics.median(b)
    return statistics.median(a) / mb if mb > 0 else None


def interval(a, b, paired, seed):
    """95 % interval of the ratio of medians over resampled seeds."""
    if not a or not b:
        return None
    rng = random.Random(seed)
    values = []
    for _ in range(RESAMPLES):
        if paired:
            idx = [rng.randrange(len(a)) for _ in a]
            r = ratio([a[i] for i in idx], [b[i] for i in idx])
        else:
            r = ratio([rng.choice(a) for _ in a], [rng.choice(b) for _ in b])
        if r is not None:
            values.append(r)
    values.sort()
    return values[int(0.025 * len(values))], values[min(len(values) - 1, int(0.975 * len(values)))]


def fmt(r, digits=2):
    if r is None:
        return "–"
    return f"{r:.2g}" if 0 < abs(r) < 0.1 and digits == 2 else f"{r:.{digits}f}"


def fmt_interval(iv):
    return "–" if iv is None else f"{fmt(iv[0])}–{fmt(iv[1])}"


def solved(rows):
    return f"{sum(r['solved'] == '1' for r in rows)}/{len(rows)}"


def mean_p(rows):
    p = solved_field(rows, "power")
    return sum(p) / len(p) if p else None


class Page:
    def __init__(self):
        self.lines = []

    def add(self, *lines):
        self.lines.extend(lines)

    def table(self, head, rows):
        self.add("| " + " | ".join(head) + " |", "|" + "---|" * len(head))
        for r in rows:
            self.add("| " + " | ".join(r) + " |")
        self.add("")


def sides(rows, scenes, subject, baseline):
    """(scene, planner, subject's runs, baseline's runs) for each scene and planner both ran."""
    for scene in scenes:
        for planner in ("kpiece", "rrt"):
            k = select(rows, scene=scene, planner=planner, mode=subject)
            b = select(rows, scene=scene, planner=planner, mode=baseline)
            if k and b:
                yield scene, planner, k, b


def versus(rows, scenes, subject, baseline, seed):
    """Rows of `subject` against `baseline` per scene and planner: P, mean power, time, solved."""
    table = []
    for scene, planner, k, b in sides(rows, scenes, subject, baseline):
        pk, pb = mean_p(k), mean_p(b)
        mk, mb = solved_field(k, "mean_power_w"), solved_field(b, "mean_power_w")
        table.append([scene, PLANNER[planner], fmt(pk / pb if pk and pb else None),
                      f"{fmt(ratio(mk, mb))} ({fmt_interval(interval(mk, mb, False, seed))})",
                      f"{fmt(ratio(times(k), times(b)))} ({fmt_interval(interval(times(k), times(b), False, seed))})",
                      f"{solved(k)} / {solved(b)}"])
    return table


def family_rows(rows, seed):
    table = []
    families = sorted({r["scene"].split("-")[0] for r in rows}, key=lambda f: list(FAMILY).index(f) if f in FAMILY else 99)
    for fam in families:
        for planner in ("kpiece", "rrt"):
            by = {m: sorted(select([r for r in rows if r["scene"].split("-")[0] == fam], planner=planner, mode=m),
                            key=lambda r: r["scene"]) for m in ("kappa", "plain", "kappa-first")}
            k, p, f = by["kappa"], by["plain"], by["kappa-first"]
            if not k or not p:
                continue
            won = sum(1 for r in f if r["solved"] == "1" and r["propagations_move"] == "0" and
                      r["propagations_interaction"] == "0" and r["propagations_contact"] == "0")
            cells = [FAMILY.get(fam, fam), PLANNER[planner], f"{solved(k)} / {solved(p)} / {solved(f)}"]
            for side in (k, f):
                cells.append(f"{fmt(ratio(times(side), times(p)))} "
                             f"({fmt_interval(interval(times(side), times(p), True, seed))})")
            for side in (k, f):
                cells.append(fmt(ratio(solved_field(side, "mean_power_w"), solved_field(p, "mean_power_w"))))
            cells.append(str(won))
            table.append(cells)
    return table


def markdown_rows(path, first_cell=None):
    """The data rows of the markdown tables in a log (header and rule rows left out)."""
    if not os.path.exists(path):
        return []
    rows = []
    lines = open(path).read().splitlines()
    for i, line in enumerate(lines):
        header = i + 1 < len(lines) and lines[i + 1].startswith("|---")
        if not line.startswith("| ") or header:
            continue
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if first_cell is None or cells[0] == first_cell:
            rows.append(cells)
    return rows


def seconds(out, stage):
    path = os.path.join(out, stage, "seconds")
    return int(open(path).read()) if os.path.exists(path) else None


def spread(values):
    """'a–b' over the values, or – when there are none."""
    values = [v for v in values if v is not None]
    return "–" if not values else f"{min(values):.2f}–{max(values):.2f}"


def pairs(rows, scenes, subject, baseline, field):
    """(ratio, interval) of `field` (times, or a solved runs' field) per scene and planner."""
    out = []
    for _, _, k, b in sides(rows, scenes, subject, baseline):
        a, c = (times(k), times(b)) if field == "time" else (solved_field(k, field), solved_field(b, field))
        out.append((ratio(a, c), interval(a, c, False, 11)))
    return out


def claims(p, out, paper, scenes):
    """The claims at a glance: one row each, its figure, how far the seeds settle it, its stage."""
    rows = []
    if paper:
        power = pairs(paper, scenes, "kappa", "plain", "mean_power_w")
        time = pairs(paper, scenes, "kappa", "plain", "time")
        below = sum(1 for r, iv in power if iv and iv[1] < 1.0)
        rows.append(["κ draws less mean power than plain on the paper's scenes",
                     f"ratio {spread(r for r, _ in power)} over {len(power)} scene × planner rows",
                     f"interval below 1 in {below} of {len(power)}", "`paper`"])
        slower = sum(1 for r, iv in time if iv and iv[0] > 1.0)
        rows.append(["κ plans no slower than plain there", f"time ratio {spread(r for r, _ in time)}",
                     f"interval above 1 in {slower} of {len(time)}", "`paper`"])
        ks = [r for r in paper if r["mode"] == "kappa" and r["scene"] in scenes]
        bs = [r for r in paper if r["mode"] == "plain" and r["scene"] in scenes]
        rows.append(["κ solves as often as plain there", f"{solved(ks)} against {solved(bs)}", "–", "`paper`"])
    fam = runs(out, "families")
    if fam:
        table = family_rows(fam, 7)
        t = [float(r[4].split()[0]) for r in table if r[4] != "–"]
        w = [float(r[6]) for r in table if r[6] != "–"]
        rows.append(["kappa-first plans no slower than plain on generated families",
                     f"time ratio {spread(t)} over {len(t)} family × planner rows",
                     f"at most 1.25 in {sum(1 for v in t if v <= 1.25)} of {len(t)}", "`families`"])
        rows.append(["kappa-first draws less mean power than plain there", f"ratio {spread(w)}",
                     f"below 1 in {sum(1 for v in w if v < 1.0)} of {len(w)} (medians)", "`families`"])
        kt = [float(r[3].split()[0]) for r in table if r[3] != "–"]
        rows.append(["κ alone on the same families", f"time ratio {spread(kt)}",
                     f"at most 1.25 in {sum(1 for v in kt if v <= 1.25)} of {len(kt)}", "`families`"])
    scaling = markdown_rows(os.path.join(out, "scaling.log"))
    big = [float(r[5]) for r in scaling if r[2] == "1000"]
    if big:
        rows.append(["µs per propagation among 1,000 objects, against 10", f"ratio {spread(big)}",
                     f"at most 1.5 in {sum(1 for v in big if v <= 1.5)} of {len(big)}", "`scaling`"])
    unreached = [float(r[5]) for r in scaling if len(r) == 7]
    if unreached:
        rows.append(["µs per propagation with objects no step reaches, against none (the same search)",
                     f"ratio {spread(unreached)}",
                     f"at most 1.5 in {sum(1 for v in unreached if v <= 1.5)} of {len(unreached)}", "`scaling`"])
    cost = markdown_rows(os.path.join(out, "step-cost.log"))
    if cost:
        step = [float(r[7]) for r in cost]
        body = [float(r[9]) for r in cost]
        rows.append(["κ's cost per Box2D step at most 1.1 × plain's", f"ratio {spread(step)} over {len(step)} scenes; "
                     f"per body and step {spread(body)}", f"at most 1.1 in {sum(1 for v in step if v <= 1.1)} of "
                     f"{len(step)} (per body and step: {sum(1 for v in body if v <= 1.1)})", "`step-cost`"])
    live = markdown_rows(os.path.join(out, "live.log"), "all")
    if live:
        rows.append(["every call of a game loop within 4 ms budgets",
                     f"p99 {live[0][11]} ms, largest {live[0][12]} ms", f"over {live[0][3]} calls", "`live`"])
    robust = markdown_rows(os.path.join(out, "robust.log"))
    if robust:
        rows.append(["robust plans (K = 16, p = 1) succeed in worlds they were not planned in",
                     ", ".join(f"{r[0]} {r[5]} % (nominal {n[5]} %)" for r, n in zip(robust[1::2], robust[0::2])),
                     "least " + ", ".join(r[6] + " %" for r in robust[1::2]), "`robust`"])
    if rows:
        p.add("## At a glance", "",
              "Each claim, its figure, how far the seeds settle it (the 95 % intervals of the tables below), and "
              "the campaign stage that measures it (its command is in bench/campaign.sh).", "")
        p.table(["claim", "figure", "seeds", "stage"], rows)


def page(out):
    commit, state = (open(os.path.join(out, "commit")).read().split() + ["?", "?"])[:2]
    total = open(os.path.join(out, "seconds")).read().strip() if os.path.exists(os.path.join(out, "seconds")) else "?"
    p = Page()
    p.add("# Measurements", "",
          f"The figures of one campaign, `bash bench/campaign.sh` (about {round(int(total) / 60) if total != '?' else '?'} "
          f"min on this machine, 2 shared cores), on commit {commit[:7]} ({state} tree), from a clean build; "
          "`python3 bench/results.py OUT bench/README.md` wrote this page from what it measured. Ratios are "
          "ratios of medians (time: every run, an unsolved one at its limit; power: the solved runs), with a "
          "95 % interval from resampled seeds (bench/results.py). κ = the default mode; plain = the paper's "
          "baseline (docs/metrics.md, \"Baselines\"); kappa-first = a κ and a plain search racing "
          "(docs/metrics.md, \"kappa-first\"). Older measurements, each with its own command and commit, are "
          "in the notebook below; running campaigns across machines: [cluster.md](cluster.md).", "")

    paper = runs(out, "paper")
    scenes = ["holonomic-push", "car-push", "arm-push"]
    head = ["scene", "planner", "P", "mean power (95 %)", "time (95 %)", "solved"]
    claims(p, out, paper, scenes)
    p.add("## The paper's claims: κ against plain", "",
          "Less power, no more time, no less success. Stage `paper`: `kpmp bench` on the three scenes, "
          "KPIECE1 and RRT, seeds 1–10, 20 s. Ratios κ / plain; solved κ / plain.", "")
    p.table(head, versus(paper, scenes, "kappa", "plain", 1))
    p.add("Against plain-narrow (the narrowest fixed range that still pushes), the same runs:", "")
    p.table(head, versus(paper, scenes, "kappa", "plain-narrow", 2))
    rules = runs(out, "paper-rules")
    if rules:
        p.add("The paper's rules exactly (`\"reasoning\": {\"rule\": \"paper\"}` on copies of the scenes; "
              "stage `paper-rules`), κ / plain:", "")
        p.table(head, versus(rules, scenes, "kappa", "plain", 3))
    p.add("kappa-first / plain on the same scenes:", "")
    p.table(head, versus(paper, scenes, "kappa-first", "plain", 4))

    corridor = runs(out, "corridor")
    if corridor:
        p.add("## A corridor of 40 boxes", "",
              "Stage `corridor`: `scenes/clutter/corridor-40.json`, seeds 1–10, 20 s; against plain.", "")
        p.table(["mode", "planner", "P", "mean power (95 %)", "time (95 %)", "solved"],
                [["κ"] + r[1:] for r in versus(corridor, ["corridor-40"], "kappa", "plain", 5)] +
                [["kappa-first"] + r[1:] for r in versus(corridor, ["corridor-40"], "kappa-first", "plain", 6)])

    fam = runs(out, "families")
    if fam:
        p.add("## Generated families", "",
              "Stage `families`: `kpmp generate` scenes, scene seeds 101–110 per family, planning seed 1, 20 s "
              "(corridors and the goal ring 20 boxes, the gap 10, the arm 4). Time and mean power as ratios to "
              "plain's; the interval resamples the scene seeds; \"won by plain\": kappa-first runs whose path "
              "is the plain search's. All thirteen families of bench/generated_families.sh at 60 s, κ against "
              "plain with the bar each row is judged by: `bash bench/families.sh` (about 70 min).", "")
        p.table(["family", "planner", "solved κ / plain / kappa-first", "time κ (95 %)", "time kappa-first (95 %)",
                 "mean power κ", "mean power kappa-first", "won by plain"], family_rows(fam, 7))

    place = runs(out, "place")
    if place:
        p.add("## Objects to place", "",
              "Stage `place`: the bundled placement scenes, KPIECE1, seeds 1–10, 60 s; solved κ / plain and "
              "median planning time.", "")
        rows = []
        for scene in sorted({r["scene"] for r in place}):
            k, b = select(place, scene=scene, mode="kappa"), select(place, scene=scene, mode="plain")
            rows.append([scene, f"{solved(k)} / {solved(b)}",
                         f"{fmt(statistics.median(times(k)), 3)} / {fmt(statistics.median(times(b)), 3)}"])
        p.table(["scene", "solved κ / plain", "median time s κ / plain"], rows)

    scaling = markdown_rows(os.path.join(out, "scaling.log"))
    if scaling:
        p.add("## Among many objects", "",
              "Stage `scaling`: `bench/clutter_scaling.py`, µs per propagation at a 3,000-propagation budget, "
              "KPIECE1, `kpmp generate FAMILY --seed 7` at 10 and 1,000 objects; the ratio is the one the "
              "issue's target (1.5) is about.", "")
        rows = []
        for r in scaling:
            if r[2] == "1000":
                first = next(x for x in scaling if x[:2] == r[:2] and x[3] == r[3])
                rows.append([r[0], r[1], r[3], first[4], r[4], r[5], r[7]])
        p.table(["family", "robot", "mode", "µs at 10", "µs at 1,000", "ratio", "peak MiB at 1,000"], rows)
        same = [r for r in scaling if len(r) == 7]
        if same:
            p.add("The generated families at 1,000 objects are denser than at 10 (the corridor four times), so "
                  "the ratio above mixes what a step can reach with the scene's size. Held to the same search, "
                  "the scene of 10 objects against itself with boxes at rest beyond its north wall, which no "
                  "step reaches (the workspace grown to hold them in both; the stage's log gives how many):", "")
            p.table(["family", "robot", "mode", "µs, 10 objects", "µs, with the unreached", "ratio",
                     "same tree states"], [r[:7] for r in same])

    cost = markdown_rows(os.path.join(out, "step-cost.log"))
    if cost:
        p.add("## What a Box2D step costs", "",
              "Stage `step-cost`: `bench/step_cost`, κ and plain each grow a random tree (a tree state and a "
              "uniform control drawn, one propagation, valid ends kept), 7 alternating rounds of 1,500 "
              "propagations; medians over the rounds. κ holds free-space steps longer, so per propagation the "
              "two differ by design; per Box2D step they compare, and per body and step they compare for the "
              "same world (κ's trees push more objects). The decision is κ's reasoning, timed again apart.", "")
        p.table(["scene", "µs/step κ", "µs/step plain", "κ / plain per step", "bodies a step κ / plain",
                 "κ / plain per body-step", "κ decision µs/propagation"],
                [[r[0], r[5], r[6], r[7], r[8], r[9], r[10]] for r in cost])

    live = markdown_rows(os.path.join(out, "live.log"), "all")
    if live:
        a = live[0]
        p.add("## A game loop's calls", "",
              "Stage `live`: `live_world_bench`, 4 ms per advance, every call a host makes timed (begin, "
              "advances, best every 15 frames, finish, destroy), 7 scenes, κ and plain, 10 seeds.", "")
        p.table(["calls", "best largest ms", "destroy largest ms", "every call p99 ms", "every call largest ms"],
                [[a[3], a[8], a[10], a[11], a[12]]])

    robust = markdown_rows(os.path.join(out, "robust.log"))
    if robust:
        p.add("## Plans that survive a different world", "",
              "Stage `robust`: `robustness_bench`, ±20 % mass and friction and 1 cm of pose noise "
              "(`scenes/uncertainty/objects-20pc-1cm.json`), κ-KPIECE1, 10 seeds, 60 s; each solved plan played "
              "in 200 fresh worlds; K = 0 nominal, K = 16 with p = 1 robust.", "")
        p.table(["scene", "K", "solved", "median time s", "mean success %", "least %"],
                [[r[0], r[1], r[2], r[3], r[5], r[6]] for r in robust])

    stages = [s for s in ("paper", "paper-rules", "corridor", "families", "place", "scaling", "step-cost", "live",
                          "robust")
              if seconds(out, s) is not None]
    p.add("Stage times: " + ", ".join(f"{s} {seconds(out, s)} s" for s in stages) + ".", "")
    return p.lines


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: bench/results.py OUT README")
    out, readme = sys.argv[1], sys.argv[2]
    text = open(readme).read()
    if BEGIN not in text or END not in text:
        sys.exit(f"{readme}: no {BEGIN} ... {END} markers")
    lines = page(out)
    if len(lines) > 200:
        print(f"results.py: the page is {len(lines)} lines (the page should stay within 200)", file=sys.stderr)
    before, rest = text.split(BEGIN, 1)
    after = rest.split(END, 1)[1]
    open(readme, "w").write(before + BEGIN + "\n" + "\n".join(lines) + END + after)
    return 0


if __name__ == "__main__":
    sys.exit(main())
