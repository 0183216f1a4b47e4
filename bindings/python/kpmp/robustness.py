"""Robustness: a plan's forces and torques played in worlds drawn from a scene's uncertainty
(include/kpmp/kpmp.h, "since 0.6"; docs/metrics.md, "Robustness")."""
import ctypes
import json
from dataclasses import dataclass
from typing import Any, Dict, Optional, Union

from ._native import RobustnessDef, lib

Uncertainty = Optional[Union[str, Dict[str, Any]]]


@dataclass(frozen=True)
class Robustness:
    """How a plan fared in drawn worlds (kpmp_robustness)."""
    samples: int
    succeeded: int
    reached_goal: int
    broke_rule: int
    unsettled: int
    success_share: float
    success_interval: tuple  # (low, high), 95 % (Wilson score)
    nominal_succeeds: bool
    uncertain: bool
    goal_distance_median: float
    goal_distance_max: float
    place_error_max: float
    seconds: float


def text(uncertainty: Uncertainty) -> Optional[bytes]:
    """Spreads as the C ABI takes them: JSON text, or NULL for the scene's own."""
    if uncertainty is None:
        return None
    return (uncertainty if isinstance(uncertainty, str) else json.dumps(uncertainty)).encode()


def solution_robustness(solution_handle, samples: int, seed: int, uncertainty: Uncertainty) -> Robustness:
    r = RobustnessDef(struct_size=ctypes.sizeof(RobustnessDef))
    lib.kpmp_solution_robustness(solution_handle, text(uncertainty), samples, seed, ctypes.byref(r))
    return Robustness(r.samples, r.succeeded, r.reached_goal, r.broke_rule, r.unsettled, r.success_share,
                      (r.success_low, r.success_high), bool(r.nominal_succeeds), bool(r.uncertain),
                      r.goal_distance_median, r.goal_distance_max, r.place_error_max, r.seconds)


def result_robustness(scene_handle, result: Any, samples: int, seed: int, uncertainty: Uncertainty,
                      take_string) -> Dict[str, Any]:
    document = (result if isinstance(result, str) else json.dumps(result)).encode()
    out = ctypes.c_void_p()
    lib.kpmp_robustness_json(scene_handle, document, len(document), text(uncertainty), samples, seed,
                             ctypes.byref(out))
    return json.loads(take_string(out))
