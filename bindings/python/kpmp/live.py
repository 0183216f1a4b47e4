"""A live world: states to read and edit, goals at run time, queries in slices, and the rest of a plan
checked from a measured state (include/kpmp/kpmp.h, "since 0.4"; docs/live-world.md)."""
import ctypes
import weakref
from dataclasses import dataclass
from typing import Optional, Sequence, Tuple

from ._native import Command, ExecutionCheck, ExecutorDef, GoalDef, PlaceDef, Pose, QueryInfo, Twist, _whole, lib


@dataclass
class Goal:
    """A goal for the robot's tool, as a scene file's "goal" states it (``object``: attached to that object)."""
    x: float
    y: float
    tolerance: float
    heading: Optional[float] = None
    heading_tolerance: float = 0.3
    object: Optional[str] = None

    def _c(self):
        g = GoalDef(struct_size=ctypes.sizeof(GoalDef), x=self.x, y=self.y, tolerance=self.tolerance,
                    has_heading=0 if self.heading is None else 1, heading=self.heading or 0.0,
                    heading_tolerance=self.heading_tolerance)
        self._name = self.object.encode() if self.object else None  # kept alive for the call
        g.object = self._name
        return g

    @classmethod
    def _from_c(cls, g):
        return cls(g.x, g.y, g.tolerance, g.heading if g.has_heading else None, g.heading_tolerance,
                   g.object.decode() if g.object else None)


@dataclass
class Place:
    """An object to put in its place, as a scene file's "goal.place" entry states it."""
    object: str
    x: float
    y: float
    tolerance: float
    heading: Optional[float] = None
    heading_tolerance: float = 0.3

    def _c(self):
        self._name = self.object.encode()  # kept alive for the call
        return PlaceDef(struct_size=ctypes.sizeof(PlaceDef), object=self._name, x=self.x, y=self.y,
                        tolerance=self.tolerance, has_heading=0 if self.heading is None else 1,
                        heading=self.heading or 0.0, heading_tolerance=self.heading_tolerance)

    @classmethod
    def _from_c(cls, p):
        return cls(p.object.decode(), p.x, p.y, p.tolerance, p.heading if p.has_heading else None,
                   p.heading_tolerance)


@dataclass(frozen=True)
class PlaceOutcome:
    """How an object to place ends up at a path's end: its index, distance from its place (m), heading error
    (rad, None when any heading will do), speed (m/s), and whether it rests in its place."""
    object: int
    error_m: float
    heading_error: Optional[float]
    speed_m_s: float
    in_place: bool


def _goal_ref(goal: Optional[Goal]):
    return ctypes.byref(goal._c()) if goal is not None else None


@dataclass(frozen=True)
class ObjectState:
    pose: Tuple[float, float, float]
    velocity: Tuple[float, float, float]
    present: bool


class State:
    """A moment of a scene's world: the robot's pose, velocity and joints, every object's pose, velocity and
    presence (objects indexed as in the scene file). Setters check numbers; ``validate`` and ``Scene.derive`` check
    the whole state as a scene file's start is checked, raising SceneError naming the field."""

    def __init__(self, handle, owner):
        self._handle = handle
        self._owner = owner  # the scene or solution it came from, kept alive
        self._finalizer = weakref.finalize(self, lib.kpmp_state_destroy, handle)

    def copy(self) -> "State":
        out = ctypes.c_void_p()
        lib.kpmp_state_copy(self._handle, ctypes.byref(out))
        return State(out, self._owner)

    @property
    def object_count(self) -> int:
        return lib.kpmp_state_object_count(self._handle)

    @property
    def joint_count(self) -> int:
        return lib.kpmp_state_joint_count(self._handle)

    def robot(self) -> Tuple[Tuple[float, float, float], Tuple[float, float, float]]:
        """(pose, velocity) of the tool: ((x, y, theta), (vx, vy, w))."""
        p, v = Pose(), Twist()
        lib.kpmp_state_robot(self._handle, ctypes.byref(p), ctypes.byref(v))
        return (p.x, p.y, p.theta), (v.vx, v.vy, v.w)

    def set_robot(self, pose: Sequence[float], velocity: Sequence[float] = (0.0, 0.0, 0.0)) -> "State":
        """Moves a disc or a car (an arm: set_joints). ``pose`` (x, y[, theta]), ``velocity`` (vx, vy[, w])."""
        lib.kpmp_state_set_robot(self._handle, ctypes.byref(_pose(pose)), ctypes.byref(_twist(velocity)))
        return self

    def joints(self):
        """(angles, rates): an arm's link angles, a car's steering angle; NumPy arrays when NumPy is installed."""
        n = self.joint_count
        q, dq, count = (ctypes.c_double * max(n, 1))(), (ctypes.c_double * max(n, 1))(), ctypes.c_size_t()
        lib.kpmp_state_joints(self._handle, q, dq, n, ctypes.byref(count))
        return _array(q[:n]), _array(dq[:n])

    def set_joints(self, angles: Sequence[float], rates: Optional[Sequence[float]] = None) -> "State":
        n = len(angles)
        q = (ctypes.c_double * max(n, 1))(*[float(a) for a in angles])
        dq = None
        if rates is not None:
            if len(rates) != n:
                raise ValueError("rates: one per joint")
            dq = (ctypes.c_double * max(n, 1))(*[float(r) for r in rates])
        lib.kpmp_state_set_joints(self._handle, q, dq, n)
        return self

    def object(self, index: int) -> ObjectState:
        p, v, present = Pose(), Twist(), ctypes.c_int()
        lib.kpmp_state_object(self._handle, index, ctypes.byref(p), ctypes.byref(v), ctypes.byref(present))
        return ObjectState((p.x, p.y, p.theta), (v.vx, v.vy, v.w), bool(present.value))

    def set_object(self, index: int, pose: Sequence[float], velocity: Sequence[float] = (0.0, 0.0, 0.0)) -> "State":
        """Places object ``index`` (and puts it in the world if it was out)."""
        lib.kpmp_state_set_object(self._handle, index, ctypes.byref(_pose(pose)), ctypes.byref(_twist(velocity)))
        return self

    def set_present(self, index: int, present: bool) -> "State":
        lib.kpmp_state_set_present(self._handle, index, 1 if present else 0)
        return self

    def validate(self, goal: Optional[Goal] = None) -> None:
        lib.kpmp_state_validate(self._handle, _goal_ref(goal))


class Query:
    """A query advanced in slices: ``advance`` returns "running", "solved" or "failed"."""
    _STATUS = {0: "running", 1: "solved", 2: "failed"}

    def __init__(self, handle, scene):
        self._handle = handle
        self.scene = scene
        self._finalizer = weakref.finalize(self, lib.kpmp_query_destroy, handle)

    def advance(self, propagations: int = 0, milliseconds: float = 0.0) -> str:
        _whole("advance: propagations (0: no limit)", propagations)
        if not milliseconds >= 0.0:
            raise ValueError(f"advance: milliseconds must be 0 (no limit) or more, got {milliseconds}")
        status = ctypes.c_int()
        lib.kpmp_query_advance(self._handle, propagations, milliseconds, ctypes.byref(status))
        return self._STATUS[status.value]

    def best(self):
        """The best path so far as a Solution (approximate while searching), without waiting: the
        newest one kpmp's worker built, and a request for a newer one (kpmp_query_best). Raises
        InvalidArgumentError before the first is built: ask again after the next advance."""
        from . import Solution
        out = ctypes.c_void_p()
        lib.kpmp_query_best(self._handle, ctypes.byref(out))
        return Solution(out, self.scene)

    def finish(self, milliseconds: Optional[float] = None):
        """The result (kpmp_query_finish): with no budget, the query is run to its end; with
        `milliseconds`, it is advanced for at most that long (0: a look only) and None is returned
        while it still runs, so a frame is never held past its budget (kpmp_query_finish_within)."""
        from . import Solution
        out = ctypes.c_void_p()
        if milliseconds is None:
            lib.kpmp_query_finish(self._handle, ctypes.byref(out))
            return Solution(out, self.scene)
        if not milliseconds >= 0.0:
            raise ValueError(f"finish: milliseconds must be 0 (a look only) or more, got {milliseconds}")
        status = ctypes.c_int()
        lib.kpmp_query_finish_within(self._handle, milliseconds, ctypes.byref(status), ctypes.byref(out))
        if not out:
            return None
        return Solution(out, self.scene)

    _END = {0: None, 1: "solved", 2: "time", 3: "work", 4: "states", 5: "cancelled"}

    def cancel(self) -> None:
        """Asks the query to stop: the following advances wind it down (kpmp_query_cancel)."""
        lib.kpmp_query_cancel(self._handle)

    def progress(self) -> dict:
        """{"propagations", "last_advance_propagations", "end"}: the work so far, the last advance's,
        and why the search ended (None while it runs; "solved", "time", "work", "states", "cancelled")."""
        info = QueryInfo(struct_size=ctypes.sizeof(QueryInfo))
        lib.kpmp_query_progress(self._handle, ctypes.byref(info))
        return {"propagations": info.propagations, "last_advance_propagations": info.last_advance_propagations,
                "end": self._END[info.end]}


@dataclass(frozen=True)
class ExecutorCommand:
    """What to apply for one Box2D step of the host's world (kpmp_command)."""
    phase: str                 # "planning", "executing", "waiting", "reached", "failed" or "backing-off"
    force: Tuple[float, float]  # the tool's force, N
    torques: Tuple[float, ...]  # car: per tyre, then steering; arm: per joint; disc: none
    plan_step: int
    replans: int
    plain_fallbacks: int
    back_offs: int             # ways out applied from a start no mode accepts


class Executor:
    """The kernel's closed loop (kpmp_executor): call ``step(measured)`` once per Box2D step of your
    world with the state you measured, and apply the command it returns."""
    _PHASES = {0: "planning", 1: "executing", 2: "waiting", 3: "reached", 4: "failed", 5: "backing-off"}

    def __init__(self, handle, scene):
        self._handle = handle
        self.scene = scene
        self._finalizer = weakref.finalize(self, lib.kpmp_executor_destroy, handle)

    @staticmethod
    def defaults() -> dict:
        d = ExecutorDef(struct_size=ctypes.sizeof(ExecutorDef))
        lib.kpmp_executor_def_init(ctypes.byref(d))
        return {name: getattr(d, name) for name, _ in ExecutorDef._fields_[1:]}

    def step(self, measured: "State") -> ExecutorCommand:
        c = Command(struct_size=ctypes.sizeof(Command))
        lib.kpmp_executor_step(self._handle, measured._handle, ctypes.byref(c))
        return ExecutorCommand(self._PHASES[c.phase], (c.force_x, c.force_y), tuple(c.torques[:c.torque_count]), c.plan_step,
                    c.replans, c.plain_fallbacks, c.back_offs)

    def plan(self):
        """The plan being executed (a Solution); raises InvalidArgumentError before the first."""
        from . import Solution
        out = ctypes.c_void_p()
        lib.kpmp_executor_plan(self._handle, ctypes.byref(out))
        return Solution(out, self.scene)

    def problem(self) -> str:
        """Why the last plan could not begin, or its check failed ("" if none did)."""
        return lib.kpmp_executor_problem(self._handle).decode()


def executor_def(settings: dict) -> ExecutorDef:
    """A kpmp_executor_def: the defaults, with `settings` (its field names) over them."""
    d = ExecutorDef(struct_size=ctypes.sizeof(ExecutorDef))
    lib.kpmp_executor_def_init(ctypes.byref(d))
    for key, value in settings.items():
        if key not in dict(ExecutorDef._fields_) or key == "struct_size":
            raise ValueError(f"executor: no setting {key!r} (settings: {', '.join(Executor.defaults())})")
        if key in ("budget_propagations", "check_every", "max_replans", "max_rest_steps"):
            _whole(f"executor: {key}", value)
        setattr(d, key, value)
    return d


@dataclass(frozen=True)
class Execution:
    """What the rest of a plan does from a measured state (kpmp_execution_check)."""
    reaches_goal: bool
    valid: bool
    first_invalid: int
    departs_at: int
    start_deviation: float
    max_deviation: float
    goal_distance: float
    steps: int


def check_from(solution_handle, step_index: int, measured: State, tolerance: float) -> Execution:
    c = ExecutionCheck(struct_size=ctypes.sizeof(ExecutionCheck))
    lib.kpmp_solution_check_from(solution_handle, step_index, measured._handle, tolerance, ctypes.byref(c))
    return Execution(bool(c.reaches_goal), bool(c.valid), c.first_invalid, c.departs_at, c.start_deviation,
                     c.max_deviation, c.goal_distance, c.steps)


def _pose(p: Sequence[float]) -> Pose:
    return Pose(float(p[0]), float(p[1]), float(p[2]) if len(p) > 2 else 0.0)


def _twist(v: Sequence[float]) -> Twist:
    return Twist(float(v[0]), float(v[1]), float(v[2]) if len(v) > 2 else 0.0)


def _array(values):
    try:
        import numpy
        return numpy.array(values, dtype=numpy.float64)
    except ImportError:
        return list(values)
