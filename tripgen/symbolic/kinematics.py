"""Symbolic forward kinematics and Jacobians of a Robot, in virtual or actuated coordinates.

Everything here is a pure function of the robot's structure (never of its current state), so the
results are kept with the robot's kernels (``symbolic.kernels``).  Consecutive static transformations are multiplied numerically
first, so the expressions hold arithmetic only where a coordinate enters.
"""
import warnings

import casadi
import numpy as np

from ..errors import ModelError, NotTraceableError
from ..model.group import call_mapping


def cached(robot, key, build):
    """``build()`` once per robot and key, kept with the robot's kernels."""
    return robot.kernels.cached(key, build)


def symbols(names):
    return casadi.vertcat(*[casadi.SX.sym(n) for n in names]) if names else casadi.SX(0, 1)


def pose_of_virtual(robot, endeffector, v):
    """4×4 SX pose of ``endeffector`` as a function of the virtual-coordinate column ``v``."""
    index = {vk: i for i, vk in enumerate(robot.virtual_keys)}
    pose, static = None, np.eye(4)
    for trafo in robot.chain_to(endeffector):
        if not trafo.state_variables:
            static = static @ trafo.get_transformation_matrix()
            continue
        m = trafo.matrix_with({k: v[index[(trafo.get_name(), k)]] for k in trafo.state_variables})
        left = casadi.SX(static) if pose is None else casadi.mtimes(pose, casadi.SX(static))
        pose, static = casadi.mtimes(left, m), np.eye(4)
    if pose is None:
        return casadi.SX(static)
    return casadi.mtimes(pose, casadi.SX(static))


def virtual_of_actuated(robot, a):
    """SX column of the virtual coordinates as functions of the actuated column ``a``.

    Raises NotTraceableError for a group whose mappings do not run on casadi symbols, and for
    closure-equation groups (which have no explicit form; their derivatives come from the
    implicit function theorem in :func:`actuated_derivative`).
    """
    a_of = {name: a[i] for i, name in enumerate(robot.actuated_names)}
    values = []
    for group in robot.groups:
        values.extend(group_virtual_of_actuated(group, a_of))
    return casadi.vertcat(*values) if values else casadi.SX(0, 1)


def group_virtual_of_actuated(group, a_of):
    """List of SX virtual coordinates of one group (``virtual_keys`` order): its kind's."""
    from .group_kinds import kind_of
    return kind_of(group).virtual_of_actuated(group, a_of)


def traced_mapping(group):
    """The group's actuated_to_virtual mapping as a casadi Function, checked against its numeric
    result at the current state (``math`` functions silently turn casadi symbols into NaN)."""
    name = group.get_name()
    a = symbols([f"{name}.{n}" for n in group.actuated_names])
    a2v = group.mappings[0]
    state = {n: a[i] for i, n in enumerate(group.actuated_names)}
    hint = ("Write it with casadi or numpy ufuncs that accept casadi values (np.sqrt, np.arccos, "
            "...) instead of math, or declare the group with a ClosureEquation")
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            result = call_mapping(a2v, state, group.mapping_arguments[0])
            values = casadi.vertcat(*[casadi.SX(result[t][k]) for t, k in group.virtual_keys])
    except Exception as exc:  # user code that only works on floats
        raise NotTraceableError(
            f"KinematicGroup {name!r}: its actuated_to_virtual mapping cannot be evaluated on "
            f"casadi symbols ({type(exc).__name__}: {_first_line(exc)}). {hint}") from exc
    function = casadi.Function("a2v", [a], [values])
    actuated = group.get_actuated_state()
    virtual = group.get_virtual_state()
    traced = np.array(function([actuated[n] for n in group.actuated_names]), dtype=float).ravel()
    numeric = np.array([virtual[t][k] for t, k in group.virtual_keys])
    if not np.allclose(traced, numeric, rtol=1e-9, atol=1e-9):
        raise NotTraceableError(
            f"KinematicGroup {name!r}: its actuated_to_virtual mapping gives {traced.tolist()} on "
            f"casadi symbols but {numeric.tolist()} on numbers at the current state, so it cannot "
            f"be evaluated on casadi symbols. {hint}")
    return function


def _first_line(exc):
    """An exception's first line (casadi's list every overload of the call that failed)."""
    text = str(exc).strip()
    return text.splitlines()[0] if text else ""


def _column(matrix, i):
    return [matrix[r, i] for r in range(3)]


def _rotate(rotation, axis):
    """``rotation · axis`` for a 3×3 SX/numpy rotation and a 3-list axis, skipping zero entries
    (a joint about a frame's own axis costs nothing here)."""
    out = []
    for r in range(3):
        terms = [rotation[r, k] * axis[k] for k in range(3)
                 if not (isinstance(axis[k], float) and axis[k] == 0.0)]
        out.append(sum(terms[1:], terms[0]) if terms else 0.0)
    return out


def _cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def _number_or_sx(value):
    """A constant SX as a float (so that zero entries of an axis are skipped), else the SX."""
    value = casadi.SX(value)
    return float(value) if value.is_constant() else value


def _local_motions(trafo, values):
    """``{key: (linear, angular)}``: how each state variable of ``trafo`` moves the frame, as
    3-lists in the coordinates of the frame before it; angular motions turn about the point
    ``t`` (the transformation's translation).  Euler angles ``R = Rx·Ry·Rz`` turn about
    ``e_x``, ``Rx·e_y`` and ``Rx·Ry·e_z``; a quaternion's keys by the axial vector of
    ``(dR/dk)·Rᵀ``."""
    from ..model.transformation import EULER_KEYS, QUATERNION_KEYS, TRANSLATION_KEYS
    params = {**trafo.constants, **values}
    motions = {}
    zero = [0.0, 0.0, 0.0]
    for i, key in enumerate(TRANSLATION_KEYS):
        if key in values:
            motions[key] = ([1.0 if j == i else 0.0 for j in range(3)], zero)
    if any(k in values for k in EULER_KEYS):
        rx, ry = params.get("rx", 0.0), params.get("ry", 0.0)
        sx, cx = casadi.sin(rx), casadi.cos(rx)
        sy, cy = casadi.sin(ry), casadi.cos(ry)
        axes = {"rx": [1.0, 0.0, 0.0], "ry": [0.0, cx, sx], "rz": [sy, -sx * cy, cx * cy]}
        for key in EULER_KEYS:
            if key in values:
                motions[key] = (zero, [_number_or_sx(a) for a in axes[key]])
    if any(k in values for k in QUATERNION_KEYS):
        m = trafo.matrix_with(values)
        rotation = m[0:3, 0:3]
        for key in QUATERNION_KEYS:
            if key in values:
                symbol = values[key]
                d_rot = casadi.reshape(casadi.jacobian(casadi.vec(rotation), symbol), 3, 3)
                s = casadi.mtimes(d_rot, rotation.T)
                motions[key] = (zero, [0.5 * (s[2, 1] - s[1, 2]), 0.5 * (s[0, 2] - s[2, 0]),
                                       0.5 * (s[1, 0] - s[0, 1])])
    return motions


def pose_and_jacobian(robot, endeffector, v):
    """4×4 SX pose of ``endeffector`` and its 6×len(v) geometric Jacobian w.r.t. the virtual
    coordinates ``v`` (``virtual_keys`` order; entries may be expressions): rows linear velocity,
    then angular velocity, both in the base frame.

    Built in the geometric form, from the chain's own subexpressions: a coordinate that turns a
    frame about the (base-frame) axis ``a`` through the point ``o`` gives the column
    ``(a × (p − o), a)``, one that slides it along ``a`` gives ``(a, 0)`` — so the Jacobian costs a
    cross product per joint on top of the forward kinematics, not the derivative of the pose.
    """
    frame = robot.resolve_endeffector(endeffector)
    index = {vk: i for i, vk in enumerate(robot.virtual_keys)}
    pose, static = None, np.eye(4)
    motions = []     # (column, linear or None, axis, origin) in the base frame
    for trafo in robot.chain_to(frame):
        if not trafo.state_variables:
            static = static @ trafo.get_transformation_matrix()
            continue
        values = {k: v[index[(trafo.get_name(), k)]] for k in trafo.state_variables}
        before = casadi.SX(static) if pose is None else casadi.mtimes(pose, casadi.SX(static))
        m = trafo.matrix_with(values)
        rotation = before[0:3, 0:3]
        # the point the rotations of this transformation turn about: before · t
        origin = casadi.mtimes(before, m[:, 3])[0:3]
        for key, (linear, angular) in _local_motions(trafo, values).items():
            column = index[(trafo.get_name(), key)]
            motions.append((column, _rotate(rotation, linear), _rotate(rotation, angular),
                            [origin[r] for r in range(3)]))
        pose, static = casadi.mtimes(before, m), np.eye(4)
    pose = casadi.SX(static) if pose is None else casadi.mtimes(pose, casadi.SX(static))
    position = [pose[r, 3] for r in range(3)]
    jac = casadi.SX(6, v.numel())
    for column, linear, angular, origin in motions:
        if any(not (isinstance(a, float) and a == 0.0) for a in angular):
            lever = [position[r] - origin[r] for r in range(3)]
            turn = _cross(angular, lever)
            linear = [linear[r] + turn[r] for r in range(3)]
        for r in range(3):
            jac[r, column] = jac[r, column] + linear[r]
            jac[3 + r, column] = jac[3 + r, column] + angular[r]
    return pose, jac


def moving_frame(robot, endeffector):
    """``(trafo, fixed)``: the last transformation on the chain to ``endeffector`` that has state
    (None where none has) and the constant 4×4 transform from its frame to the end effector --
    end effectors on one moving frame share its kinematics up to their fixed transforms (URDF
    leaves such as cameras, tool points and soles on one link)."""
    last, fixed = None, np.eye(4)
    for trafo in robot.chain_to(robot.resolve_endeffector(endeffector)):
        if trafo.state_variables:
            last, fixed = trafo, np.eye(4)
        else:
            fixed = fixed @ trafo.get_transformation_matrix()
    return last, fixed


def geometric_jacobian(pose, x):
    """6×N SX Jacobian of a 4×4 pose w.r.t. ``x`` by differentiating the pose (the slow, general
    form, kept as the independent check of :func:`pose_and_jacobian`): rows linear velocity,
    then angular velocity, both in the base frame; the angular part is the axial vector of
    ``(dR/dx_k) Rᵀ``."""
    position = pose[0:3, 3]
    rotation = pose[0:3, 0:3]
    linear = casadi.jacobian(position, x)
    columns = []
    for k in range(x.numel()):
        d_rot = casadi.reshape(casadi.jacobian(casadi.vec(rotation), x[k]), 3, 3)
        s = casadi.mtimes(d_rot, rotation.T)
        columns.append(casadi.vertcat(0.5 * (s[2, 1] - s[1, 2]), 0.5 * (s[0, 2] - s[2, 0]),
                                      0.5 * (s[1, 0] - s[0, 1])))
    angular = casadi.horzcat(*columns) if columns else casadi.SX(3, 0)
    return casadi.vertcat(linear, angular)


def virtual_functions(robot, endeffector):
    """casadi Functions ``pose(v)`` and ``jacobian(v)`` (6×NV geometric) of one end effector."""
    frame = robot.resolve_endeffector(endeffector)

    def build():
        v = robot.virtual_symbols
        pose, jac = pose_and_jacobian(robot, frame, v)
        return (casadi.Function("pose", [v], [pose]), casadi.Function("jacobian", [v], [jac]))

    return cached(robot, ("virtual", frame), build)


def actuated_derivative(robot, moving=None):
    """d(virtual)/d(actuated) at the current state, NV×NQ (numpy).  ``moving``: a boolean per
    virtual coordinate; a mapping that runs only on numbers is differentiated only where one of
    its coordinates moves the frame asked for (each difference costs two mapping calls)."""
    from .group_kinds import kind_of
    names = robot.actuated_names
    column = {n: i for i, n in enumerate(names)}
    state = robot.get_actuated_state()
    blocks, start = [], 0
    for group in robot.groups:
        block = np.zeros((len(group.virtual_keys), len(names)))
        rows = slice(start, start + len(group.virtual_keys))
        start = rows.stop
        kind_of(group).derivative(robot, group, state, block, column,
                                  moving is None or bool(np.any(moving[rows])))
        blocks.append(block)
    return np.vstack(blocks) if blocks else np.zeros((0, len(names)))


def mapping_jacobian(group):
    """d virtual / d actuated of a mapped group as a casadi Function; None if the mapping cannot
    be traced (its derivative is then taken numerically)."""
    a = symbols([f"{group.get_name()}.{n}" for n in group.actuated_names])
    try:
        traced = traced_mapping(group)
    except NotTraceableError:
        return None
    return casadi.Function("dmap", [a], [casadi.jacobian(traced(a), a)])


def numeric_jacobian(robot, endeffector, coordinates, kind):
    if coordinates not in ("actuated", "virtual"):
        raise ModelError(f"jacobian: coordinates must be 'actuated' or 'virtual', got "
                         f"{coordinates!r}")
    if kind not in ("geometric", "position"):
        raise ModelError(f"jacobian: kind must be 'geometric' or 'position', got {kind!r}")
    _, jac_fn = virtual_functions(robot, endeffector)
    jac = np.array(jac_fn(robot.virtual_vector()), dtype=float)
    if coordinates == "actuated":
        jac = jac @ actuated_derivative(robot, np.any(jac != 0.0, axis=0))
    return jac[:3] if kind == "position" else jac


def pose_of_actuated(robot, endeffector, a):
    """4×4 SX pose as a function of the actuated column ``a`` (explicitly traceable groups)."""
    frame = robot.resolve_endeffector(endeffector)
    v = virtual_of_actuated(robot, a)
    pose = pose_of_virtual(robot, frame, robot.virtual_symbols)
    return casadi.substitute(pose, robot.virtual_symbols, v)
