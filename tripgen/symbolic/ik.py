"""The inverse-kinematics problem of one end effector as casadi Functions.

The kernels built here -- forward kinematics and the geometric Jacobian -- are what the Python
reference solver (``tripgen.solvers.newton``) evaluates and what the C generator emits, so Python
and C see the same numbers; the pose error of a target and the step's small linear algebra on them
run in ``tripgen.solvers.dls`` and, the same, in the C runtime.

Coordinates ``q`` are the actuated coordinates that move the end effector (or, for
``coordinates='virtual'``, the virtual ones).  Groups defined by a closure equation contribute
extra inputs ``vc``: their virtual coordinates, which the caller keeps solved
(``g(vc, q) = 0``); the Jacobian then follows the implicit-function theorem,
``d vc / d q = -(∂g/∂vc)⁻¹ ∂g/∂q``.  So do groups whose mapping runs only on numbers (it cannot be
traced on casadi symbols): their ``vc`` is the mapping's value at ``q`` and ``d vc / d q`` its
central difference (``tripgen.symbolic.numeric_mapping``); C cannot be generated for them.

The step itself is described in ``tripgen.solvers.dls``.
"""
import math

import casadi
import numpy as np

from ..errors import ModelError, NotTraceableError
from . import kinematics, numeric_mapping
from .group_kinds import kind_of


def project(q, wrapped, quaternions):
    """Wrap unbounded angles into [−π, π) and normalise quaternion joints (SX)."""
    out = [q[i] for i in range(q.numel())]
    for i in wrapped:
        out[i] = q[i] - 2 * math.pi * casadi.floor((q[i] + math.pi) / (2 * math.pi))
    for quad in quaternions:
        norm = casadi.sqrt(sum(q[i] ** 2 for i in quad))
        for j, i in enumerate(quad):
            out[i] = casadi.if_else(norm > 1e-12, q[i] / casadi.fmax(norm, 1e-12),
                                    1.0 if j == 0 else 0.0)
    return casadi.vertcat(*out) if out else casadi.SX(0, 1)


def groups_on_chain(robot, endeffector):
    """The groups whose coordinates move ``endeffector``, in the robot's order."""
    owners = []
    for trafo in robot.chain_to(robot.resolve_endeffector(endeffector)):
        group = robot.group_of(trafo.get_name())
        if group not in owners:
            owners.append(group)
    return [g for g in robot.groups if g in owners]


def actuated_coordinates(robot, groups):
    """The actuated coordinates of ``groups`` (a mimic's master included), in model order."""
    names = set()
    for g in groups:
        names.update(kind_of(g).inputs(g))
    return [n for n in robot.actuated_names if n in names]


class IKFunctions:
    """Everything the IK of one end effector needs, as casadi Functions and plain data.

    Attributes:
        names: the solved coordinates, in model order.
        lower, upper: their limits (numpy, ±inf where unbounded).
        wrapped: indices of unbounded revolute coordinates (kept in (−π, π]).
        quaternions: index quadruples ``(qw, qx, qy, qz)`` of quaternion joints.
        closure_groups: ``[(group, slice of vc)]`` for closure-equation groups on the chain.
        numeric_groups: the same for groups whose mapping cannot be traced (evaluated on
            numbers); ``untraceable`` holds the first one's NotTraceableError.
        vc_groups: both, in the order of ``vc`` -- the groups ``solve_closures`` keeps solved.
        fk(q, vc) -> 4×4 pose;  jacobian(q, vc) -> 6×n;
        kinematics(q, vc) -> (jacobian, pose);
        project(q) -> q with unbounded angles wrapped and quaternions normalised.
    """

    def __init__(self, robot, endeffector, coordinates="actuated"):
        if coordinates not in ("actuated", "virtual"):
            raise ModelError(f"IK: coordinates must be 'actuated' or 'virtual', got "
                             f"{coordinates!r}")
        self.robot, self.coordinates = robot, coordinates
        self.endeffector = robot.resolve_endeffector(endeffector)
        groups = self.groups = self._groups_on_chain()
        # a mapping or closure on the chain: a NaN pose means the mechanism cannot take q
        self.mapped = any(kind_of(g).maps for g in groups)
        # an explicit mapping may be NaN anywhere (outside its domain); a closure's solution is
        # finite, so its pose is a product of rotations and only a translation can overflow
        self.explicit_mappings = any(kind_of(g).explicit for g in groups)
        if coordinates == "virtual":
            self._build_virtual(groups)
        else:
            self._build_actuated(groups)
        self._build_functions()

    # --- which coordinates move the end effector ----------------------------------------------
    def _groups_on_chain(self):
        return groups_on_chain(self.robot, self.endeffector)

    def _build_virtual(self, groups):
        keys = [vk for g in groups if kind_of(g).virtual_ik for vk in g.virtual_keys]
        self.names = [f"{t}.{k}" for t, k in keys]
        self.q = kinematics.symbols(self.names)
        index = {vk: i for i, vk in enumerate(keys)}
        limits = self.robot.virtual_limits
        self.lower = np.array([limits[vk][0] for vk in keys])
        self.upper = np.array([limits[vk][1] for vk in keys])
        values = []
        for vk in self.robot.virtual_keys:
            group = self.robot.group_of(vk[0])
            if vk in index:
                values.append(self.q[index[vk]])
            elif not kind_of(group).virtual_ik and group in groups:
                raise ModelError(f"IK in virtual coordinates: mimic joint {group.get_name()!r} "
                                 f"is on the chain; solve in actuated coordinates instead")
            else:
                values.append(casadi.SX(0.0))
        self.vc = casadi.SX(0, 1)
        self.closure_groups, self.numeric_groups, self.vc_groups = [], [], []
        self.untraceable = None
        self.virtual = casadi.vertcat(*values)
        self._angle_keys(keys)

    def _build_actuated(self, groups):
        robot = self.robot
        self.names = actuated_coordinates(robot, groups)
        self.q = kinematics.symbols(self.names)
        limits = robot.actuated_limits
        self.lower = np.array([limits[n][0] for n in self.names])
        self.upper = np.array([limits[n][1] for n in self.names])
        a_of = {n: self.q[i] for i, n in enumerate(self.names)}
        values, vc_names = {}, []
        self.closure_groups, self.numeric_groups, self.vc_groups = [], [], []
        self.untraceable = None
        for g in robot.groups:
            if g not in groups:
                for vk in g.virtual_keys:
                    values[vk] = casadi.SX(0.0)
                continue
            expressions, kind = None, kind_of(g)
            if not kind.solved:
                try:
                    expressions = kind.virtual_of_actuated(g, a_of)
                except NotTraceableError as exc:
                    if not kind.numeric:
                        raise
                    self.untraceable = self.untraceable or exc
            if expressions is None:   # solved (closure) or evaluated (numeric mapping) at q
                start = len(vc_names)
                vc_names += [f"{t}.{k}" for t, k in g.virtual_keys]
                entry = (g, slice(start, len(vc_names)))
                (self.closure_groups if kind.solved else self.numeric_groups).append(entry)
                self.vc_groups.append(entry)
                continue
            for vk, expr in zip(g.virtual_keys, expressions):
                values[vk] = expr
        self.vc = kinematics.symbols(vc_names)
        for g, sl in self.vc_groups:
            for i, vk in enumerate(g.virtual_keys):
                values[vk] = self.vc[sl.start + i]
        self.virtual = casadi.vertcat(*[values[vk] for vk in robot.virtual_keys])
        open_keys = {}
        for g in groups:
            open_keys.update(kind_of(g).identity_keys(g))
        self._angle_keys([open_keys.get(n) for n in self.names])

    def _angle_keys(self, keys):
        self.wrapped, self.quaternions = [], []
        for i, vk in enumerate(keys):
            if vk is not None and vk[1] in ("rx", "ry", "rz") and \
                    math.isinf(self.lower[i]) and math.isinf(self.upper[i]):
                self.wrapped.append(i)
            if vk is not None and vk[1] == "qw":
                quad = [i]
                for key in ("qx", "qy", "qz"):
                    quad += [j for j, other in enumerate(keys) if other == (vk[0], key)]
                if len(quad) == 4:
                    self.quaternions.append(tuple(quad))

    # --- the Functions -------------------------------------------------------------------------
    def _build_functions(self):
        q, vc = self.q, self.vc
        pose, jac_virtual = kinematics.pose_and_jacobian(self.robot, self.endeffector,
                                                         self.virtual)
        # the chain rule through the groups: d virtual / d q is sparse (open coordinates are
        # entries of q, mimics multiples of them), so this costs what the mappings cost
        jac = casadi.mtimes(jac_virtual, casadi.jacobian(self.virtual, q))
        if self.closure_groups:
            jac = jac + casadi.mtimes(casadi.mtimes(
                jac_virtual, casadi.jacobian(self.virtual, self._vc_of(self.closure_groups))),
                self._closure_derivative())
        self.pose_expression, self.jacobian_expression = pose, jac
        self.fk = casadi.Function("fk", [q, vc], [pose])
        self.virtual_of = casadi.Function("virtual", [q, vc], [self.virtual])
        # what one Newton step needs: the Jacobian with the pose; the pose error of a target and
        # the step's small linear algebra run on them in tripgen.solvers.dls and in the C runtime
        if self.numeric_groups:
            # the columns through numerically evaluated mappings: J_v · ∂v/∂vc · (d vc / d q)
            through = casadi.mtimes(jac_virtual, casadi.jacobian(
                self.virtual, self._vc_of(self.numeric_groups)))
            self._parts = casadi.Function("kinematics_parts", [q, vc], [jac, through, pose])
            self.kinematics = self._numeric_kinematics
            self.jacobian = lambda q, vc: self._numeric_kinematics(q, vc)[0]
        else:
            self.jacobian = casadi.Function("jacobian", [q, vc], [jac])
            self.kinematics = casadi.Function("kinematics", [q, vc], [jac, pose])
        self.project = casadi.Function("project", [q], [project(q, self.wrapped,
                                                                self.quaternions)])
        self.closure_functions = [(g, sl, [self.names.index(n) for n in g.actuated_names])
                                  for g, sl in self.closure_groups]
        self.numeric_functions = [(g, sl, [self.names.index(n) for n in g.actuated_names])
                                  for g, sl in self.numeric_groups]

    def _vc_of(self, entries):
        return casadi.vertcat(*[self.vc[i] for _, sl in entries for i in range(sl.start, sl.stop)])

    def _numeric_kinematics(self, q, vc):
        """(Jacobian, pose) where numerically evaluated mappings move the end effector."""
        jac, through, pose = (np.array(v, dtype=float) for v in self._parts(q, vc))
        q, vc = np.asarray(q, dtype=float).ravel(), np.asarray(vc, dtype=float).ravel()
        rows = []
        for g, sl, a_index in self.numeric_functions:
            block = np.zeros((sl.stop - sl.start, len(self.names)))
            try:
                block[:, a_index] = numeric_mapping.derivative(g, q[a_index], centre=vc[sl])
            except ModelError:      # no derivative there: the step sees NaN and ends
                block[:] = math.nan
            rows.append(block)
        return jac + through @ np.vstack(rows), pose

    def _closure_derivative(self):
        """d vc / d q (SX), block by block, by the implicit-function theorem."""
        rows = []
        for g, sl in self.closure_groups:
            v, a = g.closure.system.symbols
            q_of = casadi.vertcat(*[self.q[self.names.index(n)] for n in g.actuated_names])
            g_expr = casadi.substitute(g.closure.system.expression, casadi.vertcat(v, a),
                                       casadi.vertcat(self.vc[sl], q_of))
            g_v = casadi.jacobian(g_expr, self.vc[sl])
            g_q = casadi.jacobian(g_expr, self.q)
            if g_v.shape[0] != g_v.shape[1]:
                raise ModelError(f"KinematicGroup {g.get_name()!r}: its closure equation has "
                                 f"{g_v.shape[0]} equations for {g_v.shape[1]} virtual "
                                 f"coordinates; IK in actuated coordinates needs as many "
                                 f"equations as virtual coordinates")
            rows.append(-casadi.solve(g_v, g_q))
        return casadi.vertcat(*rows)

    # --- numeric helpers ------------------------------------------------------------------------
    def solve_closures(self, q, vc_warm, q_warm=None):
        """The closure groups' virtual coordinates for ``q``, warm-started from ``vc_warm`` (their
        values at ``q_warm``, if known), in the same assembly mode, and the numeric mappings'
        values at ``q``; None where a closure has no such solution or a mapping fails (the
        mechanism cannot take ``q`` from there)."""
        vc = np.array(vc_warm, dtype=float)
        for g, sl, a_index in self.closure_functions:
            try:
                vc[sl] = g.closure.solve_virtual(
                    [q[i] for i in a_index], vc[sl],
                    None if q_warm is None else [q_warm[i] for i in a_index])
            except ModelError:
                return None
        for g, sl, a_index in self.numeric_functions:
            try:
                vc[sl] = numeric_mapping.virtual_at(g, [q[i] for i in a_index])
            except ModelError:
                return None
        return vc

    def initial_q(self):
        """The solved coordinates' current values in the robot."""
        if self.coordinates == "virtual":
            state = self.robot.get_virtual_state()
            return np.array([state[t][k] for t, k in (n.rsplit(".", 1) for n in self.names)])
        state = self.robot.get_actuated_state()
        return np.array([state[n] for n in self.names], dtype=float)

    def initial_vc(self):
        """The current virtual coordinates in the robot of the groups in ``vc``."""
        values = []
        state = self.robot.get_virtual_state()
        for g, _ in self.vc_groups:
            values += [state[t][k] for t, k in g.virtual_keys]
        return np.array(values, dtype=float)
