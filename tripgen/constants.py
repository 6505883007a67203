"""Numbers the Python reference and the generated C share: one place for each.

The generated C receives them through the IR; the Python solvers and model read them here.
"""
from enum import IntEnum

# MODEL arguments that are data files, by suffix (longest first: a name loses the first that
# matches), and the reader of each (tripgen.readers.loading)
MODEL_FILE_FORMATS = ((".urdf.xacro", "urdf"), (".xacro", "urdf"), (".urdf", "urdf"),
                      (".xml", "mjcf"), (".dh.json", "dh"), (".dh.yaml", "dh"), (".dh.yml", "dh"))
MODEL_FILE_SUFFIXES = tuple(suffix for suffix, _ in MODEL_FILE_FORMATS)

# defaults of the damped Newton IK (NewtonSolver and <p>_ik_options_default), per real type
IK_DEFAULTS = {
    "double": {"max_iterations": 100, "max_restarts": 20, "tolerance_position": 1e-9,
               "tolerance_orientation": 1e-9, "damping": 1e-9, "stall_iterations": 10,
               "stall_ratio": 0.01, "max_halvings": 8},
    "float": {"max_iterations": 100, "max_restarts": 20, "tolerance_position": 2e-5,
              "tolerance_orientation": 2e-5, "damping": 1e-5, "stall_iterations": 10,
              "stall_ratio": 0.01, "max_halvings": 8},
}

# an end effector moved by at least this many coordinates is solved for its full pose by default
# (NewtonSolver with orientation None, the generated C with options NULL); fewer: position only
FULL_POSE_COORDINATES = 6

# SimpleInvKinSolver and CCDSolver finish an attempt that ends outside the tolerances with at most
# this many Newton steps (NewtonSolver's step, no restarts) from where it ended
FINISH_ITERATIONS = 30

# a target pose is rigid when |RᵀR − I| and |det R − 1| are at most this (each entry), and its
# last row is 0 0 0 1 to the same tolerance; float targets carry about 1e-6 of rounding
RIGID_TOLERANCE = {"double": 1e-6, "float": 1e-4}

# IK weights and the damping floor above this are option errors: |W·e|² must not overflow
MAX_WEIGHT = 1e6

# the closure solve's damped Gauss-Newton (ClosureEquation and the C runtime's tgrt_closure.c):
# damping starts at "start", shrinks by "down" (not below "min") after a step that lowers |g|,
# grows by "up" (not above "max") after one that does not; "polish" more steps once |g| is
# within the tolerance; a failed solve follows the change in 2, 4 ... up to "max_pieces" steps.
# The C's tracked solve (tgrt_track_solve, no Python counterpart: it must give the untracked
# answer) takes at most "track_steps" iterations from its prediction, and keeps their answer only
# where the prediction was right to "track_accuracy" of the move it predicted, forward from the
# anchor and back from the answer; else the solve is the untracked one
CLOSURE_SOLVE = {"damping_start": 1e-9, "damping_down": 0.1, "damping_min": 1e-12,
                 "damping_up": 100.0, "damping_max": 1e12, "polish": 2, "max_pieces": 8,
                 "track_steps": 4, "track_accuracy": 0.1}

# a closure solution this far outside a limit (relative to 1 + |limit|) is clamped onto it;
# farther out it is no solution
LIMIT_SLACK = {"double": 1e-9, "float": 1e-5}

# the finite range of each C real type: model values outside it cannot be emitted
REAL_MAX = {"double": 1.7976931348623157e308, "float": 3.4028234663852886e38}
REAL_MIN_NORMAL = {"double": 2.2250738585072014e-308, "float": 1.1754943508222875e-38}

# restart seeds sample the limits box; a bound beyond this (e.g. ±1e16 for "unbounded") samples
# like no bound, [-π, π]
SAMPLING_BOUND = 1e3


# closed-form IK (the runtime's tgrt_subproblems.c and tgrt_closed*.c, and tripgen.closed_form):
# a subproblem's residual below "exact" (relative to the arm's size) solves it; each branch
# solution is checked to reach the target to "tolerance" (m and rad; tighter than the numeric IK's
# in double, where the subproblems land near 1e-14) and, where it misses, polished by at most
# "polish" Newton steps (a branch near a singularity) or dropped; a 6R arm's decoupled cases have
# at most "max_solutions" (<P>_IK_ALL_MAX).
# A subproblem whose angle moves its vector by at most "free" (relative to the arm's size; half the
# tolerance) leaves that angle free -- a singular branch (a straight wrist, a wrist centre on axis
# 1): any value reaches the target, and the solvers choose one, q_near's for ik_nearest, else 0,
# where the joints after it reach and fit their limits (a straight wrist's two aligned joints).
# Two angles of a subproblem whose middle misses it by at most "tangent" (relative to the terms it
# is rounded from, not to the arm: an elbow's squared lengths are a tenth of it) are its tangent's
# one angle (a stretched or folded elbow: rounding, not
# the target, decides their spread there). An angle at most "limit_slack" outside a limit
# (relative to 1 + |limit|; near a tangent an angle is good to the square root of the precision)
# is clamped onto it, and its solution checked and polished by the FK kernels: a state at its
# limit is inside. A branch that misses by at most "rescue_miss" (m and rad,
# relative to 1 + |target position|; the square root of "exact": a tangent's angle is good to the
# square root of the precision, and a subproblem after it near its own edge misses by as much) is
# polished by at most "rescue" steps and kept where it lands; where it does not and its placement
# clamped an angle onto a limit, by at most "rescue" more from the branch again with a damping
# floor of at most "rescue_damping" (nearly
# Gauss-Newton steps, so that it moves along a weakly determined direction -- a near-singular
# shoulder's q1, with a joint clamped on its limit -- as far as the target asks, not a damped
# fraction of it per step; the first, damped try takes a stretched elbow's radial miss, which
# such a step cannot in float).
CLOSED_FORM = {"exact": {"double": 1e-9, "float": 1e-4}, "free": {"double": 5e-13, "float": 1e-5},
               "tangent": {"double": 4e-16, "float": 2.4e-7},
               "limit_slack": {"double": 1e-6, "float": 1e-2}, "polish": 2, "max_solutions": 8,
               "tolerance": {"double": 1e-12, "float": 2e-5},
               # what the C's own check of a solution is held to: below "tolerance" by its
               # float FK's rounding (about 1e-6 rad), so that an answer it accepts is within
               # "tolerance" by the exact FK too
               "check": {"double": 1e-12, "float": 1.8e-5},
               "rescue": 6, "rescue_miss": {"double": 3e-5, "float": 1e-2},
               "rescue_damping": {"double": 1e-12, "float": 1e-8}}


class Status(IntEnum):
    """The status codes every generated C function returns (``<P>_OK``, ``<P>_ERR_*``)."""
    OK = 0
    ERR_NULL = 1
    ERR_NONFINITE = 2
    ERR_NOT_CONVERGED = 3
    ERR_LIMITS = 4
    ERR_NO_CLOSURE = 5
    ERR_OPTIONS = 6
    ERR_NOT_RIGID = 7
    ERR_UNREACHABLE = 8


STATUS_MEANINGS = {
    Status.OK: "success",
    Status.ERR_NULL: "a required pointer is NULL",
    Status.ERR_NONFINITE: "NaN or infinity in an input, or a result that overflows",
    Status.ERR_NOT_CONVERGED: "IK: best state found is in q_out",
    Status.ERR_LIMITS: "a state is outside the limits",
    Status.ERR_NO_CLOSURE: "a closed chain cannot close",
    Status.ERR_OPTIONS: "an IK option is out of range",
    Status.ERR_NOT_RIGID: "an IK target is not a rigid transform",
    Status.ERR_UNREACHABLE: "closed-form IK: no solution within the limits reaches the target",
}


# the pose error's log map (tgrt_dls.c and solvers/dls.py): below this sine of the angle its factor
# angle / sin is 1, and the square of its axis' pivot is at least this
LOG_FLOOR = 1e-12

# the numeric IK's damping (tgrt_ik.c and solvers/newton.py): lambda = scale * e^T e / 2 + damping,
# scale from "start", times "down" after a step that lowers the weighted error and times "up"
# after one that does not (which is not taken), within [min, max]; on a chain with closures it
# starts at and never falls below "closed" (Sugihara's damping: a longer step costs the closures'
# solve more than it saves in steps -- 6x the instructions per TriPed leg solve at 0.1)
DAMPING_SCALE = {"start": 0.3, "down": 0.5, "up": 4.0, "min": 0.1, "max": 1e12, "closed": 1.0}

# the closure solve's constants that are counts (the rest are reals)
CLOSURE_COUNTS = ("polish", "max_pieces", "track_steps")


def runtime_constants(real):
    """The algorithm's constants the C runtime is built with, as <p>_rt_config.h defines them
    (<P>_RT_<name>), in its order: ``(name, value, form)`` with form "real" (a literal of the
    real type), "count" (an int) or "header" (the header's macro <P>_<value>). One table: the
    Python solvers read the same dicts above."""
    closed = CLOSED_FORM
    return (("LIMIT_SLACK", LIMIT_SLACK[real], "real"), ("SAMPLING_BOUND", SAMPLING_BOUND, "real"),
            ("LOG_FLOOR", LOG_FLOOR, "real"),
            ("DAMPING_SCALE_START", DAMPING_SCALE["start"], "real"),
            ("DAMPING_SCALE_DOWN", DAMPING_SCALE["down"], "real"),
            ("DAMPING_SCALE_UP", DAMPING_SCALE["up"], "real"),
            ("DAMPING_SCALE_MIN", DAMPING_SCALE["min"], "real"),
            ("DAMPING_SCALE_MAX", DAMPING_SCALE["max"], "real"),
            ("DAMPING_SCALE_CLOSED", DAMPING_SCALE["closed"], "real"),
            ("CLOSED_EXACT", closed["exact"][real], "real"),
            ("CLOSED_FREE", closed["free"][real], "real"),
            ("CLOSED_TANGENT", closed["tangent"][real], "real"),
            ("CLOSED_SLACK", closed["limit_slack"][real], "real"),
            ("CLOSED_POLISH", closed["polish"], "count"),
            ("CLOSED_RESCUE", closed["rescue"], "count"),
            ("CLOSED_RESCUE_MISS", closed["rescue_miss"][real], "real"),
            ("CLOSED_RESCUE_DAMPING", closed["rescue_damping"][real], "real"),
            ("CLOSED_TOLERANCE", closed["tolerance"][real], "real"),
            ("CLOSED_CHECK", closed["check"][real], "real"),
            ("CLOSED_MAX", "IK_ALL_MAX", "header")) + tuple(
        (f"CLOSURE_{name.upper()}", value, "count" if name in CLOSURE_COUNTS else "real")
        for name, value in CLOSURE_SOLVE.items())
