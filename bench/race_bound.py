#!/usr/bin/env python3
"""How much racing a second search can win (bench/README.md, "Racing").

For each seed: the search alone, the search with the seed a race derives for
its second search alone, the race (--threads 2), and two processes planning
the seed at once, interleaved so the machine's load falls on all alike. The
best case of a race is the faster of the two searches alone; the measured race
also pays for running two searches side by side, which the two processes show
without sharing one address space.

    python3 bench/race_bound.py scenes/holonomic-push.json [--runs 10] [--planner kpiece]
"""
import argparse
import json
import os
import statistics
import subprocess

MASK = (1 << 64) - 1


def race_seed(seed, k):
    """The seed of race search k, as raceSeed() in src/session/planner_session.cpp derives it."""
    if k == 0:
        return seed
    z = (((seed << 32) | k) + 0x9E3779B97F4A7C15) & MASK
    z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & MASK
    z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & MASK
    z ^= z >> 31
    return (z & 0xFFFFFFFF) or 1


def plan_command(args, scene, seed, threads):
    return [args.kpmp, "plan", scene, "--planner", args.planner, "--mode", args.mode, "--seed", str(seed),
            "--time-limit", str(args.time_limit), "--threads", str(threads), "--no-shortcut", "--json"]


def planning_times(args, scene, seed, threads=1, processes=1):
    """The planning time of each of `processes` plans started together."""
    runs = [subprocess.Popen(plan_command(args, scene, seed, threads), stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, text=True) for _ in range(processes)]
    times = []
    for run in runs:
        out, err = run.communicate()
        if run.returncode not in (0, 1):
            raise SystemExit(f"kpmp plan {scene} --seed {seed}: {err.strip()}")
        times.append(json.loads(out)["planning_time_s"])
    return times


def planning_time(args, scene, seed, threads):
    return planning_times(args, scene, seed, threads)[0]


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("scenes", nargs="+")
    p.add_argument("--runs", type=int, default=10, help="seeds 1..N")
    p.add_argument("--planner", default="kpiece")
    p.add_argument("--mode", default="kappa")
    p.add_argument("--time-limit", type=float, default=20.0)
    p.add_argument("--kpmp", default=os.path.join("build", "cli", "kpmp"))
    args = p.parse_args()
    print("| scene | seeds | alone s | best case (faster of the two) s | ratio | race, measured s | ratio "
          "| two processes at once s | slowdown |")
    print("|---|---|---|---|---|---|---|---|---|")
    for scene in args.scenes:
        alone, best, race, pair = [], [], [], []
        for seed in range(1, args.runs + 1):
            a = planning_time(args, scene, seed, 1)
            b = planning_time(args, scene, race_seed(seed, 1), 1)
            race.append(planning_time(args, scene, seed, 2))
            pair.append(statistics.mean(planning_times(args, scene, seed, processes=2)))
            alone.append(a)
            best.append(min(a, b))
        m_alone, m_best, m_race, m_pair = (statistics.median(v) for v in (alone, best, race, pair))
        name = os.path.splitext(os.path.basename(scene))[0]
        print(f"| {name} | 1–{args.runs} | {m_alone:.4f} | {m_best:.4f} | {m_alone / m_best:.2f} "
              f"| {m_race:.4f} | {m_alone / m_race:.2f} | {m_pair:.4f} | {m_pair / m_alone:.2f} |")


if __name__ == "__main__":
    main()
