#!/usr/bin/env python3
"""Plans a scene with kappa-KPIECE1 through the Python binding and prints the result."""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
import kpmp  # noqa: E402


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: plan.py SCENE.json")
    try:
        scene = kpmp.Scene.load(sys.argv[1])
    except kpmp.KpmpError as e:
        sys.exit(f"plan.py: {type(e).__name__}: {e}")
    for o in scene.objects:
        print(f"{o.name}: {o.object_class}, push force {o.push_force:.2f} N, {o.region_count} mRegions")
    planner = kpmp.Planner(scene, planner="kpiece", mode="kappa", seed=1)
    solution = planner.solve(time_limit=30)
    print(f"{scene.name}: {'solved' if solution.exact else 'not solved'} in {solution.planning_time_s:.2f} s, "
          f"{solution.path_steps} steps, power {solution.power:.1f} W, replay {'ok' if solution.replay_ok else 'FAILED'}")
    poses = solution.robot_poses()
    for (x, y, _), step in zip(poses[::10], solution.steps()[::10]):
        print(f"  robot ({x:5.2f}, {y:5.2f})  {step.location:<11} range [{step.range[0]:5.1f}, {step.range[1]:5.1f}] N")
    x, y, _ = poses[-1]
    print(f"  robot ({x:5.2f}, {y:5.2f})  end")
    return 0 if solution.exact else 1


if __name__ == "__main__":
    sys.exit(main())
