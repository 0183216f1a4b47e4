"""Python binding of libkpmp, the kappa-PMP planning kernel, over its C ABI.

    import kpmp
    scene = kpmp.Scene.load("scenes/holonomic-push.json")
    planner = kpmp.Planner(scene, planner="kpiece", mode="kappa", seed=1)
    solution = planner.solve(time_limit=30)
    print(solution.exact, solution.power, solution.replay_ok)

Standard library only (NumPy, when installed, makes poses arrays). Handles are released by weakref.finalize; a child
keeps its parent alive (a planner its scene), so any destruction order is safe.
"""
import ctypes
import json
import weakref
from typing import Any, Callable, Dict, List, Optional

try:  # optional: poses as arrays
    import numpy as _np
except ImportError:
    _np = None
from dataclasses import dataclass

from ._native import GoalDef, ObjectInfo, PlaceDef, PlaceOutcome as _PlaceOutcome, PlannerDef, Metrics, Pose, StepInfo, \
    PROGRESS_FN, lib
from .live import Execution, Executor, ExecutorCommand, Goal, ObjectState, Place, PlaceOutcome, Query, State, check_from as _check_from, \
    executor_def as _executor_def
from .robustness import Robustness, Uncertainty, result_robustness as _result_robustness, \
    solution_robustness as _solution_robustness, text as _uncertainty_text
from .errors import (KpmpError, InvalidArgumentError, StructSizeError, KpmpIOError, ParseError, SceneError,
                     OntologyError, KpmpIndexError, PlannerError, KpmpMemoryError, InternalError)

__all__ = ["Scene", "Planner", "Solution", "ObjectClass", "Step", "State", "Goal", "Place", "PlaceOutcome", "Query",
           "Executor", "ExecutorCommand",
           "Execution", "Robustness",
           "ObjectState", "version", "version_number", "abi_version", "status_name", "KpmpError", "InvalidArgumentError",
           "StructSizeError", "KpmpIOError", "ParseError", "SceneError", "OntologyError", "KpmpIndexError",
           "PlannerError", "KpmpMemoryError", "InternalError"]

# Enum names come from the library, the one place that names them.
_MODES = {lib.kpmp_mode_name(v).decode(): v for v in (0, 1, 2, 3, 4)}
_MODE_NAMES = {v: k for k, v in _MODES.items()}
_LOCATIONS = {v: lib.kpmp_location_name(v).decode() for v in (0, 1, 2, 3)}
_SHORTCUT_COSTS = {lib.kpmp_shortcut_cost_name(v).decode(): v for v in (0, 1, 2)}
_CLASSES = {v: lib.kpmp_object_class_name(v).decode() for v in (0, 1, 2, 3)}


def version() -> str:
    """The library's version string, e.g. "0.1.0"."""
    return lib.kpmp_version_string().decode()


def status_name(status: int) -> str:
    """The constant's name of a kpmp_status ("KPMP_E_SCENE")."""
    return lib.kpmp_status_name(status).decode()


def version_number() -> int:
    """MAJOR*1000000 + MINOR*1000 + PATCH."""
    return lib.kpmp_version_number()


def abi_version() -> int:
    return lib.kpmp_abi_version()


def _take_string(ptr):
    """Copies a library-owned char* and frees it."""
    try:
        return ctypes.string_at(ptr.value).decode("utf-8")
    finally:
        lib.kpmp_string_free(ptr)


@dataclass(frozen=True)
class ObjectClass:
    name: str
    object_class: str
    mass: float
    ground_friction: float
    push_force: float
    region_count: int
    start: tuple
    present: bool = True  # in the scene's world; False: a derived scene's state took it out (it keeps its index)


class Scene:
    """An immutable, validated scene with its manipulation knowledge."""

    def __init__(self, handle):
        self._handle = handle
        self._finalizer = weakref.finalize(self, lib.kpmp_scene_destroy, handle)

    @classmethod
    def load(cls, path: str) -> "Scene":
        out = ctypes.c_void_p()
        lib.kpmp_scene_load_file(ctypes.byref(out), str(path).encode())
        return cls(out)

    @classmethod
    def from_string(cls, text: str, base_dir: Optional[str] = None) -> "Scene":
        data = text.encode() if isinstance(text, str) else bytes(text)
        out = ctypes.c_void_p()
        lib.kpmp_scene_load_string(ctypes.byref(out), data, len(data),
                                   str(base_dir).encode() if base_dir is not None else None)
        return cls(out)

    @property
    def name(self) -> str:
        return lib.kpmp_scene_name(self._handle).decode()

    @property
    def objects(self) -> List["ObjectClass"]:
        out = []
        for i in range(lib.kpmp_scene_object_count(self._handle)):
            info = ObjectInfo(struct_size=ctypes.sizeof(ObjectInfo))
            lib.kpmp_scene_object(self._handle, i, ctypes.byref(info))
            out.append(ObjectClass(info.name.decode(), _CLASSES.get(info.object_class, "?"), info.mass,
                                   info.ground_friction, info.push_force, info.region_count,
                                   (info.start.x, info.start.y, info.start.theta), bool(info.present)))
        return out

    def geometry(self) -> Dict[str, Any]:
        """The scene's geometry as a dict: workspace, outlines and start poses of every body, goal."""
        out = ctypes.c_void_p()
        lib.kpmp_scene_geometry_json(self._handle, ctypes.byref(out))
        return json.loads(_take_string(out))

    def knowledge(self) -> Dict[str, Any]:
        """The manipulation knowledge as a dict (classification, mRegions, robot properties, kappa at start)."""
        out = ctypes.c_void_p()
        lib.kpmp_scene_knowledge_json(self._handle, ctypes.byref(out))
        return json.loads(_take_string(out))

    def replay(self, result: Any) -> Dict[str, Any]:
        """Checks a plan in this scene: a result's controls (a dict or the JSON text of
        ``Solution.to_dict(include_path=True)`` or ``kpmp plan --json --trace``) re-simulated in full
        worlds; the report as a dict (``reaches_goal``, ``invalid_steps``, ``max_deviation_m``,
        ``departs_at_step``, ``per_step``, ...; docs/metrics.md)."""
        text = (result if isinstance(result, str) else json.dumps(result)).encode()
        out = ctypes.c_void_p()
        lib.kpmp_replay_json(self._handle, text, len(text), ctypes.byref(out))
        return json.loads(_take_string(out))

    def robustness(self, result: Any, samples: int = 100, seed: int = 1,
                   uncertainty: Uncertainty = None) -> Dict[str, Any]:
        """How robust a plan is here: a result's forces and torques (as ``replay`` takes it) played in
        ``samples`` worlds drawn with ``seed`` from this scene's uncertainty, or from ``uncertainty`` (a dict
        or JSON text ``{"objects": {...}, "robot": {...}}`` laid on it); the report as a dict
        (``success_share``, ``success_interval_95``, ``goal_distance``, ``worlds``, ...; docs/metrics.md)."""
        return _result_robustness(self._handle, result, samples, seed, uncertainty, _take_string)

    def goal(self) -> Goal:
        g = GoalDef(struct_size=ctypes.sizeof(GoalDef))
        lib.kpmp_scene_goal(self._handle, ctypes.byref(g))
        return Goal._from_c(g)

    def places(self) -> List[Place]:
        """The objects this scene's goal places (goal.place), in its order."""
        out = []
        for k in range(lib.kpmp_scene_place_count(self._handle)):
            p = PlaceDef(struct_size=ctypes.sizeof(PlaceDef))
            lib.kpmp_scene_place(self._handle, k, ctypes.byref(p))
            out.append(Place._from_c(p))
        return out

    def start_state(self) -> State:
        """The start as a State to edit (docs/live-world.md)."""
        out = ctypes.c_void_p()
        lib.kpmp_state_from_scene(self._handle, ctypes.byref(out))
        return State(out, self)

    @staticmethod
    def derive(state: State, goal: Optional[Goal] = None) -> "Scene":
        """The scene ``state`` belongs to with ``state`` as its start and ``goal`` (None: its scene's), checked and
        reasoned about as a scene file with them would be, without file I/O."""
        out = ctypes.c_void_p()
        lib.kpmp_scene_derive(ctypes.byref(out), state._handle, ctypes.byref(goal._c()) if goal else None)
        return Scene(out)

    @staticmethod
    def derive_places(state: State, places: List[Place], goal: Optional[Goal] = None) -> "Scene":
        """As derive, with objects to place (beside ``goal`` for the tool, or alone when it is None)."""
        array = (PlaceDef * max(1, len(places)))(*[p._c() for p in places])
        out = ctypes.c_void_p()
        lib.kpmp_scene_derive_places(ctypes.byref(out), state._handle, ctypes.byref(goal._c()) if goal else None,
                                     array, len(places))
        return Scene(out)

    def to_json(self) -> str:
        """The scene file this scene is (a derived one's with its start and goal)."""
        out = ctypes.c_void_p()
        lib.kpmp_scene_json(self._handle, ctypes.byref(out))
        return _take_string(out)


@dataclass(frozen=True)
class Step:
    force: tuple
    duration: float
    range: tuple
    location: str
    contact_object: int  # the object the tool touches at the step's start (every mode), -1 if none
    power: float


def planners() -> List[Dict[str, Any]]:
    """Every planner with its parameters (key, type, min, max, default, doc), as the library's table says."""
    out = ctypes.c_void_p()
    lib.kpmp_planners_json(ctypes.byref(out))
    return json.loads(_take_string(out))["planners"]


class Planner:
    """A planner over a scene. One thread at a time; cancel() from any thread."""

    def __init__(self, scene: Scene, planner: Optional[str] = None, mode: str = "scene", seed: int = 0,
                 time_limit: float = 0.0, min_control_steps: int = 0, max_control_steps: int = 0,
                 goal_bias: float = -1.0, progress: Optional[Callable[[float, int, int], bool]] = None,
                 progress_interval: float = 0.5, max_tree_states: int = 0, grid_cells: int = 0,
                 selection_radius: float = -1.0, pruning_radius: float = -1.0, max_propagations: int = 0,
                 params: Optional[Dict[str, float]] = None, threads: int = 1, shortcut_budget: int = 0,
                 shortcut_cost: str = "duration", uncertainty: Uncertainty = None):
        chosen = ctypes.c_int()
        lib.kpmp_mode_from_name(mode.encode(), ctypes.byref(chosen))  # raises, listing the modes
        if shortcut_cost not in _SHORTCUT_COSTS:
            raise InvalidArgumentError(f"shortcut_cost: {shortcut_cost!r} is not one of {', '.join(_SHORTCUT_COSTS)}")
        d = PlannerDef()
        lib.kpmp_planner_def_init(ctypes.byref(d), ctypes.sizeof(d))
        d.shortcut_cost = _SHORTCUT_COSTS[shortcut_cost]
        self._name = planner.encode() if planner else None  # kept alive for the C side
        d.planner = self._name
        d.mode = chosen.value
        d.seed = seed
        d.time_limit_s = time_limit
        d.min_control_steps = min_control_steps
        d.max_control_steps = max_control_steps
        d.goal_bias = goal_bias
        d.max_tree_states = max_tree_states
        d.max_propagations = max_propagations  # the work budget: the same result on any machine
        d.threads = threads  # searches racing on the query; Solution.seed tells the winner
        d.shortcut_budget = shortcut_budget  # re-simulated steps for shortcutting; 0: default; < 0: off
        d.grid_cells = grid_cells
        d.selection_radius = selection_radius
        d.pruning_radius = pruning_radius
        self._progress = None
        if progress is not None:
            # progress(elapsed_s, propagations, tree_states) -> truthy to stop
            self._progress = PROGRESS_FN(lambda _user, elapsed, n, states: 1 if progress(elapsed, n, states) else 0)
            d.progress = self._progress
            d.progress_interval_s = progress_interval
        self._def = d
        self.scene = scene  # keeps the scene alive as long as the planner
        self._params = dict(params or {})  # any planner parameter by key: see kpmp.planners()
        self._uncertainty = uncertainty  # spreads for robust planning's drawn worlds (docs/robustness.md)
        out = ctypes.c_void_p()
        lib.kpmp_planner_create(ctypes.byref(out), scene._handle, ctypes.byref(d))
        self._handle = out
        self._finalizer = weakref.finalize(self, lib.kpmp_planner_destroy, out)
        self._apply_params()

    def _apply_params(self):
        for key, value in self._params.items():
            lib.kpmp_planner_set_param(self._handle, key.encode(), float(value))
        if self._uncertainty is not None:
            lib.kpmp_planner_set_uncertainty(self._handle, _uncertainty_text(self._uncertainty))

    def set_uncertainty(self, uncertainty: Uncertainty) -> None:
        """Spreads laid on the scene's for robust planning's drawn worlds (a dict or JSON text
        ``{"objects": {...}, "robot": {...}}``; None: the scene's own); raises SceneError naming a bad one."""
        lib.kpmp_planner_set_uncertainty(self._handle, _uncertainty_text(uncertainty))
        self._uncertainty = uncertainty

    def set_param(self, key: str, value: float) -> None:
        """Sets one planner parameter (a key of kpmp.planners()); raises InvalidArgumentError naming it."""
        lib.kpmp_planner_set_param(self._handle, key.encode(), float(value))
        self._params[key] = value

    def solve(self, time_limit: Optional[float] = None) -> "Solution":
        """Plans and returns a Solution (check .exact). `time_limit` overrides the planner's."""
        if time_limit is not None:
            self._recreate(time_limit)
        out = ctypes.c_void_p()
        lib.kpmp_planner_solve(self._handle, ctypes.byref(out))
        return Solution(out, self.scene)

    def query(self, state: Optional[State] = None, goal: Optional[Goal] = None) -> Query:
        """A query in slices with this planner's settings, from ``state`` (None: the scene's start) to ``goal``."""
        out = ctypes.c_void_p()
        lib.kpmp_query_begin(ctypes.byref(out), self._handle, state._handle if state else None,
                             ctypes.byref(goal._c()) if goal else None)
        return Query(out, self.scene)

    def executor(self, state: Optional[State] = None, goal: Optional[Goal] = None, **settings) -> Executor:
        """The kernel's closed loop with this planner's settings, from ``state`` (None: the scene's start)
        to ``goal``; ``settings`` are kpmp_executor_def's fields (Executor.defaults() lists them)."""
        d = _executor_def(settings)
        out = ctypes.c_void_p()
        lib.kpmp_executor_create(ctypes.byref(out), self._handle, state._handle if state else None,
                                 ctypes.byref(goal._c()) if goal else None, ctypes.byref(d))
        return Executor(out, self.scene)

    def cancel(self) -> None:
        """Asks a running solve() to stop soon; safe from any thread."""
        lib.kpmp_planner_cancel(self._handle)

    def _recreate(self, time_limit):
        self._def.time_limit_s = time_limit
        out = ctypes.c_void_p()
        lib.kpmp_planner_create(ctypes.byref(out), self.scene._handle, ctypes.byref(self._def))
        self._finalizer()
        self._handle = out
        self._finalizer = weakref.finalize(self, lib.kpmp_planner_destroy, out)
        self._apply_params()


_FLAGS = {"solved", "exact", "approximate", "replay_ok"}


class Solution:
    """A planning result: metrics, the replayed path per step, and the controls."""

    def __init__(self, handle, scene):
        self._handle = handle
        self.scene = scene
        self._finalizer = weakref.finalize(self, lib.kpmp_solution_destroy, handle)
        m = Metrics(struct_size=ctypes.sizeof(Metrics))
        lib.kpmp_solution_metrics(handle, ctypes.byref(m))
        # One vocabulary (docs/metrics.md, "Result fields"): every kpmp_metrics field by its C name,
        # the flags as bools.
        for name, _ in Metrics._fields_[1:]:
            value = getattr(m, name)
            setattr(self, name, bool(value) if name in _FLAGS else value)
        self.planner = lib.kpmp_solution_planner(handle).decode()
        self.mode = _MODE_NAMES.get(lib.kpmp_solution_mode(handle), "?")
        self.seed = lib.kpmp_solution_seed(handle)

    def _poses(self, fetch):
        n = self.path_steps + 1
        buffer = (Pose * n)()
        for i in range(n):
            fetch(i, ctypes.byref(buffer[i]))
        if _np is not None:  # one copy of the whole buffer
            return _np.frombuffer(buffer, dtype=_np.float64).reshape(n, 3).copy()
        return [(p.x, p.y, p.theta) for p in buffer]

    def robot_poses(self):
        """(x, y, theta) of the robot at each of the path_steps + 1 states: an (n, 3) NumPy
        array when NumPy is installed, else a list of tuples."""
        return self._poses(lambda i, out: lib.kpmp_solution_robot_pose(self._handle, i, out))

    def object_poses(self, index: int):
        """(x, y, theta) of movable object `index` at each state (NumPy array or list, as robot_poses)."""
        return self._poses(lambda i, out: lib.kpmp_solution_object_pose(self._handle, i, index, out))

    def robot_body_poses(self, body: int):
        """(x, y, theta) of robot body ``body`` at each state (the car's tyres, the arm's links; NumPy or list)."""
        return self._poses(lambda i, out: lib.kpmp_solution_robot_body_pose(self._handle, i, body, out))

    @property
    def step_count(self) -> int:
        """Propagation steps of the path (one state more)."""
        return lib.kpmp_solution_step_count(self._handle)

    @property
    def robot_body_count(self) -> int:
        return lib.kpmp_solution_robot_body_count(self._handle)

    def step_torques(self, index: int):
        """The torques of step ``index``: a car's per tyre then its steering, an arm's per joint."""
        count = ctypes.c_size_t()
        lib.kpmp_solution_step_torques(self._handle, index, None, 0, ctypes.byref(count))
        values = (ctypes.c_double * max(count.value, 1))()
        lib.kpmp_solution_step_torques(self._handle, index, values, count.value, ctypes.byref(count))
        return values[:count.value] if _np is None else _np.array(values[:count.value])

    def placed(self) -> List[PlaceOutcome]:
        """How each object to place ends up at the path's end (goal.place's order)."""
        out = []
        for k in range(lib.kpmp_solution_place_count(self._handle)):
            o = _PlaceOutcome(struct_size=ctypes.sizeof(_PlaceOutcome))
            lib.kpmp_solution_place_outcome(self._handle, k, ctypes.byref(o))
            out.append(PlaceOutcome(o.object, o.error_m, None if o.heading_error != o.heading_error else o.heading_error,
                                    o.speed_m_s, bool(o.in_place)))
        return out

    def state(self, index: int) -> State:
        """State ``index`` of the path as a State (to edit, plan from, or check the rest of the plan from)."""
        out = ctypes.c_void_p()
        lib.kpmp_state_from_solution(self._handle, index, ctypes.byref(out))
        return State(out, self)

    def check_from(self, step_index: int, measured: State, tolerance: float = 0.0) -> Execution:
        """The rest of the plan from ``step_index`` re-simulated from ``measured``: does it reach the goal, where
        does it depart (docs/live-world.md)."""
        return _check_from(self._handle, step_index, measured, tolerance)

    def robustness(self, samples: int = 100, seed: int = 1, uncertainty: Uncertainty = None) -> Robustness:
        """The plan's forces and torques played in ``samples`` worlds drawn with ``seed`` from its scene's
        uncertainty (or ``uncertainty`` laid on it): the share that reach the goal breaking no rule."""
        return _solution_robustness(self._handle, samples, seed, uncertainty)

    def steps(self) -> List[Step]:
        """Per propagation step: force, duration, control range, location class, contact, power."""
        out = []
        for i in range(self.path_steps):
            s = StepInfo(struct_size=ctypes.sizeof(StepInfo))
            lib.kpmp_solution_step(self._handle, i, ctypes.byref(s))
            out.append(Step((s.force_x, s.force_y), s.duration_s, (s.range_min, s.range_max),
                            _LOCATIONS.get(s.location, "?"), s.contact_object, s.power))
        return out

    def to_dict(self, include_path: bool = False) -> Dict[str, Any]:
        out = ctypes.c_void_p()
        lib.kpmp_solution_json(self._handle, 1 if include_path else 0, ctypes.byref(out))  # KPMP_JSON_PATH
        return json.loads(_take_string(out))
