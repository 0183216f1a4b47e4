"""Loading libkpmp and declaring its C functions, once each, in one table."""
import ctypes
import ctypes.util
import os
import subprocess
from pathlib import Path

from .errors import raise_for_status

ABI_VERSION = 1

# C's unsigned types: ctypes turns a negative Python int into a huge one without a word (a
# count of -1 becomes "no limit", an index of -1 becomes 18446744073709551615), so every
# argument and struct field of these types is checked before the library sees it.
_UNSIGNED = (ctypes.c_size_t, ctypes.c_uint32, ctypes.c_uint64, ctypes.c_uint)


def _whole(what, value):
    """`value` as a non-negative whole number, or a ValueError naming `what`."""
    if isinstance(value, bool) or not isinstance(value, int):
        raise TypeError(f"{what} must be a whole number, got {value!r}")
    if value < 0:
        raise ValueError(f"{what} must be 0 or more, got {value}")
    return value


class Struct(ctypes.Structure):
    """A public struct's mirror whose unsigned fields refuse negative values, naming the field."""

    def __setattr__(self, name, value):
        for field, kind in type(self)._fields_:
            if field == name and kind in _UNSIGNED:
                _whole(f"{type(self).__name__}.{name}", value)
        super().__setattr__(name, value)


# Mirrors of the public structs (include/kpmp/kpmp.h); sizes are checked by the library.
class Pose(ctypes.Structure):
    _fields_ = [("x", ctypes.c_double), ("y", ctypes.c_double), ("theta", ctypes.c_double)]


class ObjectInfo(Struct):
    _fields_ = [("struct_size", ctypes.c_size_t), ("name", ctypes.c_char_p), ("object_class", ctypes.c_int),
                ("mass", ctypes.c_double), ("ground_friction", ctypes.c_double), ("push_force", ctypes.c_double),
                ("region_count", ctypes.c_size_t), ("start", Pose), ("present", ctypes.c_int)]


class Twist(Struct):
    _fields_ = [("vx", ctypes.c_double), ("vy", ctypes.c_double), ("w", ctypes.c_double)]


class GoalDef(Struct):
    _fields_ = [("struct_size", ctypes.c_size_t), ("x", ctypes.c_double), ("y", ctypes.c_double),
                ("tolerance", ctypes.c_double), ("has_heading", ctypes.c_int), ("heading", ctypes.c_double),
                ("heading_tolerance", ctypes.c_double), ("object", ctypes.c_char_p)]


class PlaceDef(Struct):
    _fields_ = [("struct_size", ctypes.c_size_t), ("object", ctypes.c_char_p), ("x", ctypes.c_double),
                ("y", ctypes.c_double), ("tolerance", ctypes.c_double), ("has_heading", ctypes.c_int),
                ("heading", ctypes.c_double), ("heading_tolerance", ctypes.c_double)]


class PlaceOutcome(Struct):
    _fields_ = [("struct_size", ctypes.c_size_t), ("object", ctypes.c_size_t), ("error_m", ctypes.c_double),
                ("heading_error", ctypes.c_double), ("speed_m_s", ctypes.c_double), ("in_place", ctypes.c_int)]


class ExecutionCheck(Struct):
    _fields_ = [("struct_size", ctypes.c_size_t), ("reaches_goal", ctypes.c_int), ("valid", ctypes.c_int),
                ("first_invalid", ctypes.c_longlong), ("departs_at", ctypes.c_longlong),
                ("start_deviation", ctypes.c_double), ("max_deviation", ctypes.c_double),
                ("goal_distance", ctypes.c_double), ("steps", ctypes.c_size_t)]


class RobustnessDef(Struct):
    _fields_ = [("struct_size", ctypes.c_size_t), ("samples", ctypes.c_size_t), ("succeeded", ctypes.c_size_t),
                ("reached_goal", ctypes.c_size_t), ("broke_rule", ctypes.c_size_t), ("unsettled", ctypes.c_size_t),
                ("success_share", ctypes.c_double), ("success_low", ctypes.c_double),
                ("success_high", ctypes.c_double), ("nominal_succeeds", ctypes.c_int), ("uncertain", ctypes.c_int),
                ("goal_distance_median", ctypes.c_double), ("goal_distance_max", ctypes.c_double),
                ("place_error_max", ctypes.c_double), ("seconds", ctypes.c_double)]


PROGRESS_FN = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.c_void_p, ctypes.c_double, ctypes.c_size_t, ctypes.c_size_t)


class ExecutorDef(Struct):
    _fields_ = [("struct_size", ctypes.c_size_t), ("budget_ms", ctypes.c_double),
                ("budget_propagations", ctypes.c_size_t), ("check_every", ctypes.c_uint),
                ("max_replans", ctypes.c_uint), ("tolerance", ctypes.c_double), ("aim", ctypes.c_double),
                ("rest_speed", ctypes.c_double), ("max_rest_steps", ctypes.c_uint), ("open_loop", ctypes.c_int),
                ("track_frequency", ctypes.c_double)]


class Command(Struct):
    _fields_ = [("struct_size", ctypes.c_size_t), ("phase", ctypes.c_int), ("force_x", ctypes.c_double),
                ("force_y", ctypes.c_double), ("torque_count", ctypes.c_size_t), ("torques", ctypes.c_double * 8),
                ("plan_step", ctypes.c_size_t), ("replans", ctypes.c_size_t), ("plain_fallbacks", ctypes.c_size_t),
                ("back_offs", ctypes.c_size_t)]


class QueryInfo(Struct):
    _fields_ = [("struct_size", ctypes.c_size_t), ("propagations", ctypes.c_size_t),
                ("last_advance_propagations", ctypes.c_size_t), ("end", ctypes.c_int)]


class PlannerDef(Struct):
    _fields_ = [("struct_size", ctypes.c_size_t), ("planner", ctypes.c_char_p), ("mode", ctypes.c_int),
                ("seed", ctypes.c_uint32), ("time_limit_s", ctypes.c_double),
                ("min_control_steps", ctypes.c_int), ("max_control_steps", ctypes.c_int),
                ("goal_bias", ctypes.c_double), ("progress", PROGRESS_FN), ("progress_user", ctypes.c_void_p),
                ("progress_interval_s", ctypes.c_double), ("max_tree_states", ctypes.c_size_t),
                ("grid_cells", ctypes.c_int), ("selection_radius", ctypes.c_double),
                ("pruning_radius", ctypes.c_double), ("max_propagations", ctypes.c_size_t),
                ("shortcut_budget", ctypes.c_longlong), ("threads", ctypes.c_uint),
                ("reserved_0_2_padding", ctypes.c_uint), ("shortcut_cost", ctypes.c_int)]


class Metrics(Struct):
    _fields_ = [("struct_size", ctypes.c_size_t), ("solved", ctypes.c_int), ("exact", ctypes.c_int),
                ("goal_distance", ctypes.c_double), ("planning_time_s", ctypes.c_double),
                ("power", ctypes.c_double), ("energy_j", ctypes.c_double), ("path_duration_s", ctypes.c_double),
                ("path_steps", ctypes.c_size_t), ("replay_ok", ctypes.c_int), ("replay_max_error", ctypes.c_double),
                ("tree_states", ctypes.c_size_t), ("propagations", ctypes.c_size_t),
                ("propagations_move", ctypes.c_size_t), ("propagations_interaction", ctypes.c_size_t),
                ("propagations_contact", ctypes.c_size_t), ("approximate", ctypes.c_int),
                ("power_before", ctypes.c_double), ("path_duration_before_s", ctypes.c_double),
                ("path_steps_before", ctypes.c_size_t), ("shortcut_time_s", ctypes.c_double),
                ("shortcut_edits", ctypes.c_size_t), ("mean_power_w", ctypes.c_double),
                ("peak_step_power_w", ctypes.c_double), ("object_travel_m", ctypes.c_double),
                ("peak_object_speed_m_s", ctypes.c_double), ("contact_time_s", ctypes.c_double),
                ("energy_before_j", ctypes.c_double), ("mean_power_before_w", ctypes.c_double),
                ("peak_step_power_before_w", ctypes.c_double), ("object_travel_before_m", ctypes.c_double),
                ("peak_object_speed_before_m_s", ctypes.c_double), ("contact_time_before_s", ctypes.c_double),
                ("objects_to_place", ctypes.c_size_t), ("objects_placed", ctypes.c_size_t),
                ("place_error_max_m", ctypes.c_double), ("tree_bytes", ctypes.c_size_t)]


class StepInfo(Struct):
    _fields_ = [("struct_size", ctypes.c_size_t), ("force_x", ctypes.c_double), ("force_y", ctypes.c_double),
                ("duration_s", ctypes.c_double), ("range_min", ctypes.c_double), ("range_max", ctypes.c_double),
                ("location", ctypes.c_int), ("contact_object", ctypes.c_int), ("power", ctypes.c_double)]


_p = ctypes.c_void_p
_pp = ctypes.POINTER(ctypes.c_void_p)
_status = ctypes.c_int
_str = ctypes.c_char_p
_out_str = ctypes.POINTER(ctypes.c_void_p)  # char ** (kept as a pointer, freed with kpmp_string_free)

# name: (argument types, result type, checked): `checked` functions return a
# kpmp_status that is turned into an exception carrying the library's message.
FUNCTIONS = {
    "kpmp_version_number": ([], ctypes.c_int, False),
    "kpmp_version_string": ([], _str, False),
    "kpmp_abi_version": ([], ctypes.c_int, False),
    "kpmp_last_error": ([], _str, False),
    "kpmp_status_name": ([ctypes.c_int], _str, False),
    "kpmp_object_class_name": ([ctypes.c_int], _str, False),
    "kpmp_location_name": ([ctypes.c_int], _str, False),
    "kpmp_mode_name": ([ctypes.c_int], _str, False),
    "kpmp_mode_from_name": ([_str, ctypes.POINTER(ctypes.c_int)], _status, True),
    "kpmp_shortcut_cost_name": ([ctypes.c_int], _str, False),
    "kpmp_string_free": ([_p], None, False),
    "kpmp_scene_load_file": ([_pp, _str], _status, True),
    "kpmp_scene_load_string": ([_pp, _str, ctypes.c_size_t, _str], _status, True),
    "kpmp_scene_destroy": ([_p], None, False),
    "kpmp_scene_name": ([_p], _str, False),
    "kpmp_scene_object_count": ([_p], ctypes.c_size_t, False),
    "kpmp_scene_object": ([_p, ctypes.c_size_t, ctypes.POINTER(ObjectInfo)], _status, True),
    "kpmp_scene_knowledge_json": ([_p, _out_str], _status, True),
    "kpmp_scene_geometry_json": ([_p, _out_str], _status, True),
    "kpmp_replay_json": ([_p, _str, ctypes.c_size_t, _out_str], _status, True),
    "kpmp_planner_def_init": ([ctypes.POINTER(PlannerDef), ctypes.c_size_t], _status, True),
    "kpmp_planner_def_default": ([ctypes.POINTER(PlannerDef)], None, False),
    "kpmp_planner_create": ([_pp, _p, ctypes.POINTER(PlannerDef)], _status, True),
    "kpmp_planner_solve": ([_p, _pp], _status, True),
    "kpmp_planner_set_param": ([_p, _str, ctypes.c_double], _status, True),
    "kpmp_planners_json": ([_out_str], _status, True),
    "kpmp_planner_cancel": ([_p], None, False),
    "kpmp_planner_destroy": ([_p], None, False),
    "kpmp_solution_metrics": ([_p, ctypes.POINTER(Metrics)], _status, True),
    "kpmp_solution_planner": ([_p], _str, False),
    "kpmp_solution_mode": ([_p], ctypes.c_int, False),
    "kpmp_solution_seed": ([_p], ctypes.c_uint32, False),
    "kpmp_solution_step_count": ([_p], ctypes.c_size_t, False),
    "kpmp_solution_robot_pose": ([_p, ctypes.c_size_t, ctypes.POINTER(Pose)], _status, True),
    "kpmp_solution_object_pose": ([_p, ctypes.c_size_t, ctypes.c_size_t, ctypes.POINTER(Pose)], _status, True),
    "kpmp_solution_step": ([_p, ctypes.c_size_t, ctypes.POINTER(StepInfo)], _status, True),
    "kpmp_solution_robot_body_count": ([_p], ctypes.c_size_t, False),
    "kpmp_solution_robot_body_pose": ([_p, ctypes.c_size_t, ctypes.c_size_t, ctypes.POINTER(Pose)], _status, True),
    "kpmp_solution_step_torques": ([_p, ctypes.c_size_t, ctypes.POINTER(ctypes.c_double), ctypes.c_size_t,
                                    ctypes.POINTER(ctypes.c_size_t)], _status, True),
    "kpmp_solution_json": ([_p, ctypes.c_int, _out_str], _status, True),
    "kpmp_solution_destroy": ([_p], None, False),
    "kpmp_state_from_scene": ([_p, _pp], _status, True),
    "kpmp_state_from_solution": ([_p, ctypes.c_size_t, _pp], _status, True),
    "kpmp_state_copy": ([_p, _pp], _status, True),
    "kpmp_state_destroy": ([_p], None, False),
    "kpmp_state_object_count": ([_p], ctypes.c_size_t, False),
    "kpmp_state_joint_count": ([_p], ctypes.c_size_t, False),
    "kpmp_state_robot": ([_p, ctypes.POINTER(Pose), ctypes.POINTER(Twist)], _status, True),
    "kpmp_state_set_robot": ([_p, ctypes.POINTER(Pose), ctypes.POINTER(Twist)], _status, True),
    "kpmp_state_joints": ([_p, ctypes.POINTER(ctypes.c_double), ctypes.POINTER(ctypes.c_double), ctypes.c_size_t,
                           ctypes.POINTER(ctypes.c_size_t)], _status, True),
    "kpmp_state_set_joints": ([_p, ctypes.POINTER(ctypes.c_double), ctypes.POINTER(ctypes.c_double),
                               ctypes.c_size_t], _status, True),
    "kpmp_state_object": ([_p, ctypes.c_size_t, ctypes.POINTER(Pose), ctypes.POINTER(Twist),
                           ctypes.POINTER(ctypes.c_int)], _status, True),
    "kpmp_state_set_object": ([_p, ctypes.c_size_t, ctypes.POINTER(Pose), ctypes.POINTER(Twist)], _status, True),
    "kpmp_state_set_present": ([_p, ctypes.c_size_t, ctypes.c_int], _status, True),
    "kpmp_state_validate": ([_p, ctypes.POINTER(GoalDef)], _status, True),
    "kpmp_scene_goal": ([_p, ctypes.POINTER(GoalDef)], _status, True),
    "kpmp_scene_derive": ([_pp, _p, ctypes.POINTER(GoalDef)], _status, True),
    "kpmp_scene_json": ([_p, _out_str], _status, True),
    "kpmp_scene_place_count": ([_p], ctypes.c_size_t, False),
    "kpmp_scene_place": ([_p, ctypes.c_size_t, ctypes.POINTER(PlaceDef)], _status, True),
    "kpmp_scene_derive_places": ([_pp, _p, ctypes.POINTER(GoalDef), ctypes.POINTER(PlaceDef), ctypes.c_size_t],
                                 _status, True),
    "kpmp_solution_place_count": ([_p], ctypes.c_size_t, False),
    "kpmp_solution_place_outcome": ([_p, ctypes.c_size_t, ctypes.POINTER(PlaceOutcome)], _status, True),
    "kpmp_query_begin": ([_pp, _p, _p, ctypes.POINTER(GoalDef)], _status, True),
    "kpmp_query_advance": ([_p, ctypes.c_size_t, ctypes.c_double, ctypes.POINTER(ctypes.c_int)], _status, True),
    "kpmp_query_best": ([_p, _pp], _status, True),
    "kpmp_query_finish": ([_p, _pp], _status, True),
    "kpmp_query_finish_within": ([_p, ctypes.c_double, ctypes.POINTER(ctypes.c_int), _pp], _status, True),
    "kpmp_query_destroy": ([_p], None, False),
    "kpmp_query_cancel": ([_p], _status, True),
    "kpmp_query_progress": ([_p, ctypes.POINTER(QueryInfo)], _status, True),
    "kpmp_executor_def_init": ([ctypes.POINTER(ExecutorDef)], None, False),
    "kpmp_executor_create": ([_pp, _p, _p, ctypes.POINTER(GoalDef), ctypes.POINTER(ExecutorDef)], _status, True),
    "kpmp_executor_step": ([_p, _p, ctypes.POINTER(Command)], _status, True),
    "kpmp_executor_plan": ([_p, _pp], _status, True),
    "kpmp_executor_problem": ([_p], _str, False),
    "kpmp_executor_destroy": ([_p], None, False),
    "kpmp_solution_check_from": ([_p, ctypes.c_size_t, _p, ctypes.c_double, ctypes.POINTER(ExecutionCheck)],
                                 _status, True),
    "kpmp_planner_set_uncertainty": ([_p, _str], _status, True),
    "kpmp_solution_robustness": ([_p, _str, ctypes.c_size_t, ctypes.c_uint32, ctypes.POINTER(RobustnessDef)],
                                 _status, True),
    "kpmp_robustness_json": ([_p, _str, ctypes.c_size_t, _str, ctypes.c_size_t, ctypes.c_uint32, _out_str],
                             _status, True),
}


def _candidates():
    """Where libkpmp may be, in order, each with what it is (for the error that lists them)."""
    env = os.environ.get("KPMP_LIBRARY")
    if env:
        yield env, "KPMP_LIBRARY"
        return
    here = Path(__file__).resolve().parent
    yield str(here / "libkpmp.so"), "beside the package"
    try:  # written by the build backend: the library pkg-config or CMAKE_PREFIX_PATH named at install time
        from ._install import LIBRARY, NAMED_BY
    except ImportError:
        LIBRARY = NAMED_BY = None
    if LIBRARY:
        if not Path(LIBRARY).exists():
            raise OSError(f"libkpmp is no longer where {NAMED_BY} named it when the package was installed: {LIBRARY} "
                          "(the prefix moved or was removed); set KPMP_LIBRARY to the library's path, or reinstall "
                          "the package with PKG_CONFIG_PATH=<prefix>/lib/pkgconfig or CMAKE_PREFIX_PATH=<prefix>")
        yield LIBRARY, f"the CMake install {NAMED_BY} named when the package was installed"
        return
    if (here.parents[2] / "CMakeLists.txt").exists():  # a source checkout: its build/
        yield str(here.parents[2] / "build" / "capi" / "libkpmp.so"), "this source checkout's build/"
    try:
        libdir = subprocess.run(["pkg-config", "--variable=libdir", "kpmp"], capture_output=True, text=True,
                                timeout=10).stdout.strip()
        if libdir:
            yield str(Path(libdir) / "libkpmp.so"), "pkg-config"
    except (OSError, subprocess.SubprocessError):
        pass
    found = ctypes.util.find_library("kpmp")
    yield (found or "libkpmp.so"), "the system's search (ld.so.cache, LD_LIBRARY_PATH)"


def _load():
    errors = []
    for path, where in _candidates():
        try:
            lib = ctypes.CDLL(path)
            break
        except OSError as e:
            errors.append(f"{where}: {path}: {e}")
    else:
        raise OSError("libkpmp not found (set KPMP_LIBRARY to its path); tried:\n  " + "\n  ".join(errors))

    lib.kpmp_abi_version.restype = ctypes.c_int
    if lib.kpmp_abi_version() != ABI_VERSION:
        raise OSError(f"libkpmp at {lib._name} has ABI {lib.kpmp_abi_version()}, this binding needs {ABI_VERSION}")

    for name, (argtypes, restype, checked) in FUNCTIONS.items():
        fn = getattr(lib, name)
        fn.argtypes = argtypes
        fn.restype = restype
        if checked:
            fn.errcheck = _check
        unsigned = [i for i, kind in enumerate(argtypes) if kind in _UNSIGNED]
        if unsigned:
            setattr(lib, name, _refusing_negatives(name, fn, unsigned))
    return lib


def _refusing_negatives(name, fn, positions):
    """`fn`, with its unsigned arguments (at `positions`) checked first."""
    def call(*args):
        for i in positions:
            if i < len(args):
                _whole(f"{name}: argument {i + 1}", args[i])
        return fn(*args)
    call.__name__ = name
    return call


def _check(status, func, args):
    if status != 0:
        raise_for_status(status, lib.kpmp_last_error().decode("utf-8", "replace"))
    return status


lib = _load()
