"""The Python binding against the real library (run by CTest with KPMP_LIBRARY set)."""
import gc
import json
import math
import threading
import time
import unittest
from pathlib import Path

import kpmp
from kpmp import _native

ROOT = Path(__file__).resolve().parents[3]
SCENE = ROOT / "scenes" / "holonomic-push.json"


class SceneTest(unittest.TestCase):
    def test_load_and_knowledge(self):
        scene = kpmp.Scene.load(SCENE)
        self.assertEqual(scene.name, "holonomic-push")
        names = [o.name for o in scene.objects]
        self.assertEqual(names, ["blue_cube", "purple_cube"])
        self.assertAlmostEqual(scene.objects[1].push_force, 0.5 * 4.0 * 9.81)
        k = scene.knowledge()
        self.assertEqual(k["objects"][0]["classification"], "free")
        self.assertEqual(len(k["objects"][0]["regions"]), 4)
        self.assertEqual(k["robot"]["dynamic"]["force_range"], [0.0, 12.0])
        g = scene.geometry()
        self.assertEqual(g["robot"]["type"], "disc")
        self.assertEqual(len(g["movable"]), 2)

    def test_an_arm_off_the_origin_hangs_on_its_base(self):
        # The physics description's anchor on the ground is a world point: an arm rebuilt from
        # it hangs on its base, wherever that is (kpmp's own base body is not at the origin).
        text = (ROOT / "scenes" / "arm-push.json").read_text()
        moved = json.loads(text)
        moved["robot"]["base"] = [0.05, -0.04]
        scene = kpmp.Scene.from_string(json.dumps(moved), base_dir=str(ROOT / "scenes"))
        base = [j for j in scene.geometry()["physics"]["joints"] if j["a"] == "ground" and j["type"] == "revolute"]
        self.assertEqual(len(base), 1)
        self.assertAlmostEqual(base[0]["anchor_a"][0], 0.05, places=6)
        self.assertAlmostEqual(base[0]["anchor_a"][1], -0.04, places=6)

    def test_bad_scene_raises_with_the_library_message(self):
        with self.assertRaises(kpmp.SceneError) as cm:
            kpmp.Scene.from_string('{"format": "kpmp-scene", "version": 1, "name": "x", '
                                   '"workspace": {"min": [0, 0], "max": [1, "a"]}}')
        self.assertIn("workspace.max[1]: expected a number", str(cm.exception))
        self.assertEqual(cm.exception.status, -5)

    def test_not_json_and_missing_file(self):
        with self.assertRaises(kpmp.ParseError):
            kpmp.Scene.from_string("{nope")
        with self.assertRaises(kpmp.KpmpIOError) as cm:
            kpmp.Scene.load("/nonexistent.json")
        self.assertIn("/nonexistent.json", str(cm.exception))


class PlanTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.scene = kpmp.Scene.load(SCENE)

    def test_plan_replays_to_goal(self):
        s = kpmp.Planner(self.scene, planner="kpiece", mode="kappa", seed=1).solve(time_limit=30)
        self.assertTrue(s.exact)
        self.assertTrue(s.replay_ok)
        self.assertEqual(s.mode, "kappa")
        poses = s.robot_poses()
        self.assertEqual(len(poses), s.path_steps + 1)
        try:
            import numpy
        except ImportError:
            self.assertIsInstance(poses, list)
        else:  # with NumPy: one (n, 3) array, the same numbers the ABI gives pose by pose
            self.assertIsInstance(poses, numpy.ndarray)
            self.assertEqual(poses.shape, (s.path_steps + 1, 3))
        self.assertLessEqual(math.hypot(poses[-1][0] - 8.5, poses[-1][1] - 3.0), 0.3)
        steps = s.steps()
        self.assertAlmostEqual(sum(st.power for st in steps), s.power, delta=1e-9 * abs(s.power))
        self.assertIn("contact", {st.location for st in steps})
        self.assertEqual(len(s.object_poses(0)), s.path_steps + 1)
        self.assertTrue(s.to_dict()["replay_ok"])
        with self.assertRaises(kpmp.KpmpIndexError):
            s.object_poses(5)

    def test_kappa_first_names_the_winning_mode(self):
        s = kpmp.Planner(self.scene, planner="kpiece", mode="kappa-first", seed=2).solve()
        self.assertIn(s.mode, ("kappa", "plain"))
        self.assertTrue(s.exact and s.replay_ok)
        alone = kpmp.Planner(self.scene, planner="kpiece", mode=s.mode, seed=2).solve()
        self.assertEqual(alone.power, s.power)

    def test_the_narrow_baseline_and_the_path_figures(self):
        s = kpmp.Planner(self.scene, planner="kpiece", mode="plain-narrow", seed=1, max_propagations=40000).solve()
        self.assertEqual(s.mode, "plain-narrow")
        self.assertTrue(s.exact and s.replay_ok)
        self.assertAlmostEqual(s.mean_power_w, s.energy_j / s.path_duration_s, delta=1e-9 * s.mean_power_w)
        self.assertEqual(s.peak_step_power_w, max(st.power for st in s.steps()))
        self.assertGreaterEqual(s.contact_time_s, 0.0)
        self.assertLessEqual(s.contact_time_s, s.path_duration_s + 1e-9)
        with self.assertRaises(kpmp.InvalidArgumentError) as cm:
            kpmp.Planner(self.scene, mode="narrow")
        self.assertIn("plain-narrow", str(cm.exception))
        p = kpmp.Planner(self.scene, planner="kpiece", mode="plain", seed=1, shortcut_cost="power").solve()
        self.assertEqual(p.to_dict()["shortcut_cost"], "power")
        self.assertLessEqual(p.power, p.power_before)
        self.assertLessEqual(p.path_duration_s, p.path_duration_before_s + 1e-9)
        # One vocabulary: the binding's figures carry the JSON's names and values, before shortcutting too.
        doc = p.to_dict()
        for name in ("energy_before_j", "mean_power_before_w", "peak_step_power_before_w", "object_travel_before_m",
                     "peak_object_speed_before_m_s", "contact_time_before_s", "mean_power_w", "shortcut_edits"):
            self.assertEqual(getattr(p, name), doc[name], name)
        uncut = kpmp.Planner(self.scene, planner="kpiece", mode="plain", seed=1, shortcut_budget=-1).solve()
        self.assertEqual(uncut.peak_object_speed_before_m_s, uncut.peak_object_speed_m_s)
        self.assertEqual(uncut.mean_power_before_w, uncut.mean_power_w)
        self.assertGreater(uncut.peak_object_speed_m_s, 0.0)
        even = kpmp.Planner(self.scene, planner="kpiece", mode="plain", seed=1, shortcut_cost="balanced").solve()
        self.assertEqual(even.to_dict()["shortcut_cost"], "balanced")
        self.assertLessEqual(max(even.path_duration_s / even.path_duration_before_s, even.power / even.power_before), 1.0)
        with self.assertRaises(kpmp.InvalidArgumentError):
            kpmp.Planner(self.scene, shortcut_cost="speed")

    def test_replay_checks_a_plan_in_full_worlds(self):
        s = kpmp.Planner(self.scene, planner="kpiece", mode="kappa", seed=1).solve(time_limit=30)
        report = self.scene.replay(s.to_dict(include_path=True))
        self.assertTrue(report["reaches_goal"])
        self.assertEqual(report["invalid_steps"], 0)
        self.assertEqual(report["max_deviation_m"], 0.0)
        self.assertIsNone(report["departs_at_step"])
        self.assertEqual(report["steps"], s.path_steps)
        with self.assertRaises(kpmp.InvalidArgumentError) as caught:
            self.scene.replay({"mode": "kappa"})
        self.assertIn("result.controls", str(caught.exception))

    def test_robustness_plays_the_plan_in_drawn_worlds(self):
        s = kpmp.Planner(self.scene, planner="kpiece", mode="kappa", seed=1).solve(time_limit=30)
        own = s.robustness(samples=4)
        self.assertFalse(own.uncertain)
        self.assertEqual((own.samples, own.succeeded), (4, 4))
        self.assertTrue(own.nominal_succeeds and own.success_share == 1.0)
        self.assertEqual(own.goal_distance_max, s.goal_distance)
        spreads = {"objects": {"mass": {"uniform": [0.8, 1.2], "relative": True}, "position": {"gaussian": 0.01}}}
        drawn = s.robustness(samples=6, seed=2, uncertainty=spreads)
        self.assertTrue(drawn.uncertain)
        low, high = drawn.success_interval
        self.assertTrue(low <= drawn.success_share <= high)
        report = self.scene.robustness(s.to_dict(include_path=True), samples=6, seed=2, uncertainty=spreads)
        self.assertEqual(report["succeeded"], drawn.succeeded)
        self.assertEqual(len(report["worlds"]), 6)
        with self.assertRaises(kpmp.SceneError) as caught:
            s.robustness(samples=2, uncertainty={"objects": {"mass": {"uniform": [2, 1]}}})
        self.assertIn("uncertainty.objects.mass.uniform", str(caught.exception))

    def test_robust_planning_holds_in_its_worlds(self):
        spreads = {"objects": {"ground_friction": {"uniform": [0.8, 1.2], "relative": True}}}
        planner = kpmp.Planner(self.scene, planner="kpiece", mode="kappa", seed=2, max_propagations=60000,
                               params={"robust.particles": 2, "robust.success_share": 1.0}, uncertainty=spreads)
        s = planner.solve()
        self.assertTrue(s.solved)
        robust = s.to_dict()["robust"]
        self.assertEqual((robust["particles"], robust["planned_share"], robust["unknown_states"]), (2, 1.0, 0))
        with self.assertRaises(kpmp.SceneError):
            planner.set_uncertainty({"robot": {"heading": {"uniform": [1, 0]}}})

    def test_unknown_planner_raises(self):
        with self.assertRaises(kpmp.InvalidArgumentError) as cm:
            kpmp.Planner(self.scene, planner="prm")
        self.assertIn("prm", str(cm.exception))

    def test_planner_parameters_and_work_budget(self):
        names = {p["name"]: {q["key"] for q in p["parameters"]} for p in kpmp.planners()}
        self.assertIn("grid_cells", names["sycloprrt"])
        s = kpmp.Planner(self.scene, planner="sycloprrt", seed=1, params={"grid_cells": 6},
                         max_propagations=400).solve(time_limit=120)
        self.assertLessEqual(s.propagations, 400 + 50)  # stops within one expansion of the budget
        with self.assertRaises(kpmp.InvalidArgumentError) as cm:
            kpmp.Planner(self.scene, planner="rrt", params={"grid_cells": 6})
        self.assertIn("grid_cells", str(cm.exception))

    def test_cancel_from_another_thread(self):
        planner = kpmp.Planner(self.scene, planner="kpiece", seed=1, max_control_steps=1)
        timer = threading.Timer(0.2, planner.cancel)
        timer.start()
        t0 = time.monotonic()
        s = planner.solve(time_limit=120)
        timer.join()
        self.assertLess(time.monotonic() - t0, 30)
        self.assertLess(s.planning_time_s, 30)

    def test_progress_callback_stops(self):
        calls = []

        def progress(elapsed, propagations, tree_states):
            calls.append((elapsed, propagations, tree_states))
            return True

        s = kpmp.Planner(self.scene, seed=1, max_control_steps=1, progress=progress,
                         progress_interval=0.01).solve(time_limit=120)
        self.assertEqual(len(calls), 1)
        self.assertGreater(calls[0][1], 0)
        self.assertGreater(calls[0][2], 0)
        self.assertLess(s.planning_time_s, 30)

    def test_children_keep_parents_alive(self):
        planner = kpmp.Planner(kpmp.Scene.load(SCENE), seed=2)
        gc.collect()
        solution = planner.solve(time_limit=30)
        del planner
        gc.collect()
        self.assertEqual(len(solution.robot_poses()), solution.path_steps + 1)


class LiveWorldTest(unittest.TestCase):
    def test_state_edited_planned_in_slices_and_checked(self):
        scene = kpmp.Scene.load(str(ROOT / "scenes" / "holonomic-push.json"))
        state = scene.start_state()
        (x, y, _), _ = state.robot()
        state.set_robot((x + 0.2, y - 0.1), (0.1, 0.0))
        state.set_object(1, (5.0, 4.05, 0.05))
        goal = scene.goal()
        goal.y += 0.2
        planner = kpmp.Planner(scene, planner="kpiece", mode="kappa", seed=4, max_propagations=60000)
        query = planner.query(state, goal)
        slices, work = 1, 0
        while query.advance(propagations=500) == "running":
            slices += 1
            work += query.progress()["last_advance_propagations"]
        work += query.progress()["last_advance_propagations"]
        solution = query.finish()
        self.assertTrue(solution.solved and solution.replay_ok)
        self.assertGreater(slices, 1)
        self.assertEqual(query.progress()["end"], "solved")
        self.assertEqual(query.progress()["propagations"], work)  # the slices' work adds up
        self.assertGreaterEqual(work, solution.propagations)
        # Cancelled: wound down by the next advances, its best path approximate.
        cancelled = planner.query(state, goal)
        cancelled.advance(propagations=200)
        cancelled.cancel()
        while cancelled.advance(propagations=200) == "running":
            pass
        self.assertEqual(cancelled.progress()["end"], "cancelled")
        self.assertTrue(cancelled.finish().approximate)
        # Finished within a budget: None while it runs, then the result one finish gives.
        framed = planner.query(state, goal)
        self.assertIsNone(framed.finish(milliseconds=0))
        self.assertEqual(framed.progress()["propagations"], 0)
        with self.assertRaises(ValueError):
            framed.finish(milliseconds=-1)
        result = None
        while result is None:
            result = framed.finish(milliseconds=5)
        self.assertEqual(list(map(tuple, result.robot_poses())), list(map(tuple, solution.robot_poses())))
        # The same plan from the derived scene, and from the scene file it writes.
        derived = kpmp.Scene.derive(state, goal)
        again = kpmp.Planner(kpmp.Scene.from_string(derived.to_json()), planner="kpiece", mode="kappa", seed=4,
                             max_propagations=60000).solve()
        self.assertEqual(again.path_steps, solution.path_steps)
        self.assertEqual(list(map(tuple, again.robot_poses())), list(map(tuple, solution.robot_poses())))
        self.assertEqual(solution.step_count, solution.path_steps)
        self.assertEqual(solution.robot_body_count, 1)
        self.assertEqual(len(solution.step_torques(0)), 0)  # a disc has no motors but its push
        # The rest of the plan from its own middle state reaches the goal without departing.
        k = solution.path_steps // 2
        check = solution.check_from(k, solution.state(k))
        self.assertTrue(check.reaches_goal and check.valid)
        self.assertEqual(check.departs_at, -1)
        kicked = solution.state(k).set_object(0, (5.0, 1.2, 0.0))
        self.assertEqual(solution.check_from(k, kicked, tolerance=0.01).departs_at, k)

    def test_bad_state_names_the_field(self):
        scene = kpmp.Scene.load(str(ROOT / "scenes" / "holonomic-push.json"))
        state = scene.start_state().set_object(0, (5.0, 3.0, 0.0))  # inside barrier_middle
        with self.assertRaises(kpmp.SceneError) as caught:
            state.validate()
        self.assertIn("movable[0].pose", str(caught.exception))
        with self.assertRaises(kpmp.InvalidArgumentError):
            state.set_robot((float("nan"), 3.0))
        self.assertEqual(kpmp.status_name(-5), "KPMP_E_SCENE")

    def test_negative_counts_and_indices_raise(self):
        # ctypes would wrap -1 into a huge unsigned value: "no limit", or an index far out of range.
        scene = kpmp.Scene.load(str(ROOT / "scenes" / "holonomic-push.json"))
        state = scene.start_state()
        with self.assertRaises(ValueError) as caught:
            state.set_object(-1, (5.0, 3.0, 0.0))
        self.assertIn("0 or more, got -1", str(caught.exception))
        query = kpmp.Planner(scene, planner="kpiece", seed=1).query(state)
        with self.assertRaises(ValueError) as caught:
            query.advance(propagations=-1)
        self.assertIn("propagations", str(caught.exception))
        with self.assertRaises(ValueError):
            query.advance(milliseconds=-4.0)
        with self.assertRaises(ValueError) as caught:
            kpmp.Planner(scene, planner="kpiece", max_propagations=-5)
        self.assertIn("PlannerDef.max_propagations", str(caught.exception))

    def test_arm_by_its_joints(self):
        scene = kpmp.Scene.load(str(ROOT / "scenes" / "arm-push.json"))
        state = scene.start_state()
        angles, rates = state.joints()
        self.assertEqual(len(angles), 3)
        state.set_joints([a + 0.05 for a in angles], [0.0, 0.1, 0.0])
        self.assertAlmostEqual(float(state.joints()[1][1]), 0.1)
        with self.assertRaises(kpmp.InvalidArgumentError):
            state.set_robot((0.0, 0.5))
        derived = kpmp.Scene.derive(state)
        self.assertIn('"start_rate": 0.1', derived.to_json())


class PlaceTest(unittest.TestCase):
    def test_places_read_derived_planned_and_reported(self):
        plate = kpmp.Scene.load(str(ROOT / "scenes" / "place" / "crate-plate.json"))
        self.assertEqual(plate.places(), [kpmp.Place("crate", 7.5, 3.8, 0.25)])
        scene = kpmp.Scene.load(str(ROOT / "scenes" / "holonomic-push.json"))
        state = scene.start_state()
        derived = kpmp.Scene.derive_places(state, [kpmp.Place("blue_cube", 5.6, 2.0, 0.2)])
        solution = kpmp.Planner(derived, "kpiece", max_propagations=400000).solve(600.0)
        self.assertTrue(solution.solved)
        (outcome,) = solution.placed()
        self.assertTrue(outcome.in_place)
        self.assertLessEqual(outcome.error_m, 0.2)
        self.assertIsNone(outcome.heading_error)
        end = solution.object_poses(0)[-1]
        self.assertAlmostEqual(outcome.error_m, ((end[0] - 5.6) ** 2 + (end[1] - 2.0) ** 2) ** 0.5)
        with self.assertRaises(kpmp.SceneError) as caught:
            kpmp.Scene.derive_places(state, [kpmp.Place("blue_cube", 5.0, 2.6, 0.2)])
        self.assertIn("goal.place[0].position", str(caught.exception))


class ExecutorTest(unittest.TestCase):
    def test_the_closed_loop_executes_the_plan_in_an_ideal_world(self):
        scene = kpmp.Scene.load(str(ROOT / "scenes" / "holonomic-push.json"))
        planner = kpmp.Planner(scene, "kpiece", mode="kappa", seed=1, max_propagations=60000)
        self.assertEqual(kpmp.Executor.defaults()["check_every"], 1)
        self.assertGreater(kpmp.Executor.defaults()["track_frequency"], 0.0)
        with self.assertRaises(kpmp.InvalidArgumentError) as caught:
            planner.executor(track_frequency=-1.0)
        self.assertIn("track_frequency:", str(caught.exception))
        executor = planner.executor(budget_ms=0.0, budget_propagations=2000)
        world = scene.start_state()
        for _ in range(100000):
            c = executor.step(world)
            if c.phase not in ("planning", "executing"):
                break
            if c.phase == "executing":
                plan = executor.plan()
                self.assertEqual(c.force, (plan.steps()[c.plan_step].force))
                world = plan.state(c.plan_step + 1)
        self.assertEqual((c.phase, c.replans, c.back_offs), ("reached", 0, 0))
        # A start against wall_west (the disc's rim 4 mm off it): the loop backs off first.
        against = scene.start_state().set_robot((0.404, 3.0, 0.0))
        self.assertEqual(planner.executor(against, budget_ms=0.0, budget_propagations=2000).step(against).phase,
                         "backing-off")
        with self.assertRaises(ValueError) as caught:
            planner.executor(budget=3)
        self.assertIn("no setting 'budget'", str(caught.exception))
        with self.assertRaises(kpmp.InvalidArgumentError) as caught:
            planner.executor(aim=2.0)
        self.assertIn("aim:", str(caught.exception))


class NumberingTest(unittest.TestCase):
    def test_an_object_taken_out_keeps_every_index(self):
        scene = kpmp.Scene.load(str(ROOT / "scenes" / "holonomic-push.json"))
        state = scene.start_state().set_present(0, False)
        derived = kpmp.Scene.derive(state)
        self.assertEqual([(o.name, o.present) for o in derived.objects],
                         [("blue_cube", False), ("purple_cube", True)])
        solution = kpmp.Planner(derived, "kpiece", mode="plain", max_propagations=20000).solve(60.0)
        self.assertAlmostEqual(solution.object_poses(1)[0][1], 4.0)
        with self.assertRaises(kpmp.InvalidArgumentError) as caught:
            solution.object_poses(0)
        self.assertIn("object 0 ('blue_cube') is not in this solution's world", str(caught.exception))


class AbiTest(unittest.TestCase):
    def test_table_declares_exactly_the_exported_functions(self):
        exported = {line.strip() for line in (ROOT / "tests" / "exported-symbols.txt").read_text().splitlines()
                    if line.strip() and not line.startswith("#")}
        self.assertEqual(set(_native.FUNCTIONS), exported)

    def test_version(self):
        self.assertEqual(kpmp.version(), "0.6.0")


if __name__ == "__main__":
    unittest.main()
