"""ctypes mirror of the schedule's part of include/springgrid.h (`sg_schedule_*`, ffi/src/schedule.rs).

Kept apart from `_lib.py` so the schedule's layouts live beside its one module; `_lib.py`
merges `SCHEDULE_PROTOTYPES` into its table and re-exports the structs.
"""

from __future__ import annotations

from ctypes import POINTER, Structure, c_double, c_int, c_size_t, c_uint32, c_void_p


class sg_schedule_options(Structure):
    _fields_ = [
        ("length_bins", c_size_t),
        ("angle_bins", c_size_t),
    ]


class sg_schedule_summary(Structure):
    _fields_ = [
        ("member_count", c_size_t),
        ("length_min", c_double),
        ("length_mean", c_double),
        ("length_max", c_double),
        ("length_std", c_double),
        ("length_cv", c_double),
        ("length_bins", c_size_t),
        ("tolerance_count", c_size_t),
        ("node_count", c_size_t),
        ("valence_min", c_uint32),
        ("valence_max", c_uint32),
        ("angle_count", c_size_t),
        ("angle_min", c_double),
        ("angle_mean", c_double),
        ("angle_max", c_double),
        ("angle_bins", c_size_t),
        ("cell_count", c_size_t),
        ("area_total", c_double),
        ("area_min", c_double),
        ("area_mean", c_double),
        ("area_max", c_double),
        ("planarity_count", c_size_t),
        ("planarity_mean", c_double),
        ("planarity_max", c_double),
    ]


_H, _S = c_void_p, c_int
_PD, _PU, _PZ = POINTER(c_double), POINTER(c_uint32), POINTER(c_size_t)

SCHEDULE_PROTOTYPES = {
    "sg_schedule_options_default": (sg_schedule_options, []),
    "sg_schedule_new": (_S, [_H, POINTER(sg_schedule_options), _PD, c_size_t, POINTER(_H)]),
    "sg_schedule_get_summary": (_S, [_H, POINTER(sg_schedule_summary)]),
    "sg_schedule_members": (_S, [_H, _PU, c_size_t, _PZ]),
    "sg_schedule_member_lengths": (_S, [_H, _PD, c_size_t, _PZ]),
    "sg_schedule_length_histogram": (_S, [_H, _PZ, c_size_t, _PZ]),
    "sg_schedule_tolerances": (_S, [_H, _PD, c_size_t, _PZ]),
    "sg_schedule_distinct_lengths": (_S, [_H, _PZ, c_size_t, _PZ]),
    "sg_schedule_node_valence": (_S, [_H, _PU, c_size_t, _PZ]),
    "sg_schedule_node_min_angle": (_S, [_H, _PD, c_size_t, _PZ]),
    "sg_schedule_angle_histogram": (_S, [_H, _PZ, c_size_t, _PZ]),
    "sg_schedule_cell_area": (_S, [_H, _PD, c_size_t, _PZ]),
    "sg_schedule_cell_planarity": (_S, [_H, _PD, c_size_t, _PZ]),
    "sg_schedule_member_groups": (_S, [_H, c_size_t, _PU, c_size_t, _PZ]),
    "sg_schedule_free": (None, [_H]),
}
