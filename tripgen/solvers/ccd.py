"""CCDSolver: cyclic coordinate descent, one joint at a time, each in closed form.

TriP's "CCD" was fixed-step gradient descent.  Here each sweep visits the virtual chain's joints
from the tip to the base and sets each to its exact optimum with the others fixed:

* a revolute coordinate (``rx``, ``ry``, ``rz``) about its world axis ``k`` through the joint's
  origin ``o`` maximises ``A cos δ + B sin δ`` with, for the position, ``u = p_target − o``,
  ``v = p − o``: ``A = u·v − (k·u)(k·v)``, ``B = k·(v × u)``, and the same terms over the
  end-effector axes ``r_j`` and target axes ``d_j`` for the orientation; so ``δ = atan2(B, A)``,
  clamped to the limits (the objective is unimodal on the circle, so the nearer bound is the
  constrained optimum);
* a prismatic coordinate moves by ``k·(p_target − p)``;
* a quaternion (ball) joint turns by the rotation that best aligns the same vectors (Kabsch).

``solve_actuated`` on a chain with mapped or closure groups runs CCD on the virtual chain, maps the
result to actuated coordinates and refines it with the Newton solver in actuated coordinates, so
it lands on the target rather than near it; the result's ``solver`` says ``"ccd+newton"``
(``Solver._solve_through_virtual``).

Each attempt that ends outside the tolerances is finished by Newton steps from where it ended
(CCD creeps near a solution it cannot quite reach), and where that does not land either the next
attempt starts from the Newton solver's next restart seed.

Options: ``max_iterations`` (sweeps per attempt, 200), ``max_restarts`` (attempts after the first,
from deterministic Halton points of the limits box, 5), ``precision`` (an attempt has stalled when a
sweep changes the coordinates by less than this in total, 1e-12, or ``stall_sweeps`` sweeps in a row
do not cut the error by 1 %, 20), ``stepsize`` (fraction of each closed-form step, 1.0),
``orientation_weight`` (m², scales the orientation terms against the position terms, 1.0),
``tolerance_position`` (1e-9 m), ``tolerance_orientation`` (1e-9 rad).
"""
import math

import numpy as np

from ..frames import axis_rotation, euler_axis
from ..utility import Rotation
from ..symbolic.group_kinds import kind_of
from .base import Solver
from .newton import NewtonSolver


class CCDSolver(Solver):
    """Cyclic coordinate descent with closed-form joint updates and limits."""

    name = "ccd"
    restarts = True
    default_options = {"max_iterations": 200, "max_restarts": 5, "precision": 1e-12,
                       "stall_sweeps": 20, "stepsize": 1.0,
                       "orientation_weight": 1.0, "tolerance_position": 1e-9,
                       "tolerance_orientation": 1e-9}

    def solve(self, target, seed=None, coordinates="actuated"):
        if coordinates == "virtual" or all(kind_of(g).identity
                                           for g in self.functions("actuated").groups):
            return super().solve(target, seed, coordinates)
        return self._solve_through_virtual(target, seed)

    def _virtual_solve(self, functions, target, weights, seed):
        return self._ccd(functions, target, weights, seed)

    def _solve(self, functions, target, weights, seed):
        if functions.coordinates == "actuated":
            # only open groups: actuated and virtual coordinates coincide
            virtual = self.functions("virtual")
            order = [virtual.names.index(_virtual_name(functions, n)) for n in functions.names]
            vseed = np.zeros(len(virtual.names))
            vseed[order] = seed
            q, sweeps = self._ccd(virtual, target, weights, vseed)
            return self.make_result(functions, q[order], functions.initial_vc(), target, weights,
                                    sweeps, 0, "done", bool(virtual.quaternions))
        q, sweeps = self._ccd(functions, target, weights, seed)
        return self.make_result(functions, q, functions.initial_vc(), target, weights, sweeps,
                                0, "done", bool(functions.quaternions))

    # --- the sweeps -----------------------------------------------------------------------------
    def _ccd(self, functions, target, weights, seed):
        """One attempt: sweeps from the seed until the tolerances, or until it stalls (stuck at
        a limit, or converging too slowly). Returns the best state found and the sweeps."""
        opts = self.options
        chain = self.robot.chain_to(self.endeffector)
        index = {name: i for i, name in enumerate(functions.names)}
        w_position = 1.0 if np.any(weights[:3] > 0) else 0.0
        w_orientation = opts["orientation_weight"] * float(np.mean(weights[3:]))
        tol_p, tol_o = self.tolerances()
        joints = [(i, t) for i, t in enumerate(chain) if t.state_variables]
        best, sweeps = (math.inf, None), 0
        q = NewtonSolver._project(functions, np.clip(seed, functions.lower, functions.upper))
        stall_best, stall_count = math.inf, 0
        for _ in range(int(opts["max_iterations"])):
            sweeps += 1
            change = 0.0
            # joints nearer the base do not move the frames before the ones already updated,
            # so one forward pass gives every parent frame; the end effector follows each
            # update by the same rigid motion
            parents = self._prefixes(chain, q, index)
            pose = parents[-1]
            for position, trafo in reversed(joints):
                for key in trafo.state_variables:
                    if key in ("qx", "qy", "qz"):
                        continue
                    moved, pose = self._update(parents[position], trafo, key, q, index,
                                               functions, pose, target, w_position,
                                               w_orientation)
                    change += moved
            q = NewtonSolver._project(functions, q)
            pose = self._prefixes(chain, q, index)[-1]
            p_err = np.linalg.norm(target[:3, 3] - pose[:3, 3]) if w_position else 0.0
            o_err = np.linalg.norm(Rotation.from_matrix(target[:3, :3] @ pose[:3, :3].T)
                                   .as_rotvec()) if w_orientation else 0.0
            score = p_err + o_err
            if score < best[0]:
                best = (score, q.copy())
            if p_err <= tol_p and o_err <= tol_o:
                return q, sweeps
            if change < opts["precision"]:
                break
            # CCD creeps near a solution it cannot reach: give up after stall_sweeps sweeps
            # that do not cut the error by 1 %
            if score < 0.99 * stall_best:
                stall_best, stall_count = score, 0
            else:
                stall_count += 1
                if stall_count >= opts["stall_sweeps"]:
                    break
        return (best[1] if best[1] is not None else q), sweeps

    @staticmethod
    def _values(trafo, q, index):
        return {k: q[index[f"{trafo.get_name()}.{k}"]] for k in trafo.state_variables
                if f"{trafo.get_name()}.{k}" in index}

    def _prefixes(self, chain, q, index):
        """Pose of the frame before each chain element, then the end effector's pose."""
        poses = [np.eye(4)]
        for trafo in chain:
            poses.append(poses[-1] @ (trafo.matrix_with(self._values(trafo, q, index))
                                      if trafo.state_variables
                                      else trafo.get_transformation_matrix()))
        return poses

    def _update(self, parent, trafo, key, q, index, functions, pose, target, wp, wo):
        """Set one coordinate to its closed-form optimum; returns (|change|, new end pose)."""
        name = f"{trafo.get_name()}.{key}"
        i = index[name]
        values = self._values(trafo, q, index)
        constants = trafo.constants
        translation = np.array([constants.get(k, values.get(k, 0.0)) for k in ("tx", "ty", "tz")])
        origin = parent[:3, :3] @ translation + parent[:3, 3]
        step = self.options["stepsize"]
        old = q[i]
        if key == "qw":
            return self._update_ball(trafo, q, index, parent, origin, pose, target, wp, wo)
        if key in ("tx", "ty", "tz"):
            axis = parent[:3, :3][:, "xyz".index(key[1])]
            delta = step * float(axis @ (target[:3, 3] - pose[:3, 3])) if wp else 0.0
        else:
            axis = euler_axis({**trafo.constants, **values}, key, parent[:3, :3])
            a = b = 0.0
            if wp:
                u, v = target[:3, 3] - origin, pose[:3, 3] - origin
                a += wp * (u @ v - (axis @ u) * (axis @ v))
                b += wp * axis @ np.cross(v, u)
            for j in range(3):
                if wo:
                    r, d = pose[:3, j], target[:3, j]
                    a += wo * (d @ r - (axis @ d) * (axis @ r))
                    b += wo * axis @ np.cross(r, d)
            delta = step * math.atan2(b, a) if (a or b) else 0.0
        q[i] = min(max(old + delta, functions.lower[i]), functions.upper[i])
        moved = q[i] - old
        motion = np.eye(4)
        if key in ("tx", "ty", "tz"):
            motion[:3, 3] = moved * axis
        else:
            turn = axis_rotation(axis, moved)
            motion[:3, :3], motion[:3, 3] = turn, origin - turn @ origin
        return abs(moved), motion @ pose

    def _update_ball(self, trafo, q, index, parent, origin, pose, target, wp, wo):
        pairs = []
        if wp:
            pairs.append((wp, pose[:3, 3] - origin, target[:3, 3] - origin))
        for j in range(3):
            if wo:
                pairs.append((wo, pose[:3, j], target[:3, j]))
        h = sum(w * np.outer(a, b) for w, a, b in pairs)
        u, _, vt = np.linalg.svd(h)
        d = np.sign(np.linalg.det(vt.T @ u.T)) or 1.0
        turn = vt.T @ np.diag([1.0, 1.0, d]) @ u.T
        keys = [f"{trafo.get_name()}.{k}" for k in ("qw", "qx", "qy", "qz")]
        current = Rotation.from_quat([q[index[k]] for k in keys]).as_matrix()
        base = parent[:3, :3]
        new = Rotation.from_matrix(base.T @ turn @ base @ current).as_quat()
        if float(np.dot(new, [q[index[k]] for k in keys])) < 0.0:
            new = -new   # the same rotation: keep the sign, so the change measures the turn
        change = 0.0
        for k, value in zip(keys, new):
            change += abs(q[index[k]] - value)
            q[index[k]] = value
        motion = np.eye(4)
        motion[:3, :3], motion[:3, 3] = turn, origin - turn @ origin
        return change, motion @ pose


def _virtual_name(functions, actuated_name):
    for g in functions.groups:
        for (trafo, key), name in g.actuated_of_virtual_key.items():
            if name == actuated_name:
                return f"{trafo}.{key}"
    raise KeyError(actuated_name)
