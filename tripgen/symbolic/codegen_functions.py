"""The casadi Functions that become C kernels, for a set of end effectors of one robot.

* per end effector, on its own coordinates (which the C runtime gathers from the robot's ``q``)
  and, where its chain holds closure-equation groups, the virtual coordinates ``vc`` of those
  groups (which the runtime solves first): ``fk``, ``jacobian`` (geometric, 6×n, with the
  pose), ``project`` and, on a closed chain, ``fk_closing`` (the pose with the closure groups'
  residuals and signatures at ``(q, vc)``: the tracked FK's kernel);
* per closure group and direction: ``system`` of its Gauss–Newton solve (the residual, its
  Jacobian in the unknowns, the assembly-mode signature and, solving for the virtual side, its
  Jacobian in the actuated side for the tracking slope: the same Function the Python model
  iterates);
* per mapped group: its traced mappings ``a2v`` and ``v2a``;
* for the robot: ``virtual`` (all virtual coordinates from ``q`` and the closure groups' ``vc``)
  and ``actuated`` (``q`` from the virtual coordinates, closure groups' entries left 0).
"""
import warnings

import casadi

from ..errors import NotTraceableError
from ..model.group import call_mapping
from .ik import IKFunctions
from .group_kinds import kind_of
from .kinematics import _first_line, group_virtual_of_actuated, symbols


class KernelSet:
    """Per end effector: its IKFunctions and coordinate indices; the generated groups."""

    def __init__(self, robot, endeffectors):
        self.robot = robot
        self.problems = {ee: IKFunctions(robot, ee, "actuated") for ee in endeffectors}
        for problem in self.problems.values():
            if problem.untraceable is not None:
                raise NotTraceableError(
                    f"{problem.untraceable}. Only C generation needs a trace: the Python "
                    f"solvers and Robot.jacobian evaluate such a mapping on numbers.")
        moving = set()
        for problem in self.problems.values():
            moving.update(problem.names)
        self.names = [n for n in robot.actuated_names if n in moving]
        self.q = symbols(self.names)
        groups = set()
        for problem in self.problems.values():
            groups.update(id(g) for g in problem.groups)
        # the group of every coordinate in q, also where only a mimic of it moves an end effector
        # (its virtual coordinates are what virtual_to_actuated reads it back from)
        groups.update(id(g) for g in robot.groups if moving.intersection(g.actuated_names))
        self.groups = [g for g in robot.groups if id(g) in groups]
        self.closure_groups = [g for g in self.groups if kind_of(g).solved]
        self.virtual_keys = [vk for g in self.groups for vk in g.virtual_keys]

    def indices(self, ee):
        return [self.names.index(n) for n in self.problems[ee].names]

    def closure_layout(self, ee):
        """``[(group, vc start, [indices of its actuated coordinates in the ee's q])]``."""
        return [(g, sl.start, a_index) for g, sl, a_index in self.problems[ee].closure_functions]

    def functions(self, ee, kernel_name):
        """``{kind: casadi.Function}`` for one end effector, named ``kernel_name(kind)``, all on
        its own coordinates (the C runtime gathers them from q and scatters the Jacobian's
        columns back): ``fk``, ``jacobian`` (6×n geometric, and the pose, which a Newton
        step needs with it) and, where a coordinate wraps or a quaternion is normalised,
        ``project``.  The pose error of a target is computed by the C runtime."""
        problem = self.problems[ee]
        q_e, vc = problem.q, problem.vc
        local_in = [q_e, vc] if problem.closure_groups else [q_e]
        result = {
            "fk": _function(kernel_name("fk"), local_in, [problem.pose_expression]),
            "jacobian": _function(kernel_name("jacobian"), local_in,
                                  [problem.jacobian_expression, problem.pose_expression]),
        }
        if problem.closure_groups:
            result["fk_closing"] = _function(kernel_name("fk_closing"), local_in,
                                             [problem.pose_expression, *self._closing(problem)])
        if problem.wrapped or problem.quaternions:
            result["project"] = casadi.Function(kernel_name("project"), [q_e],
                                                [problem.project(q_e)])
        return result

    @staticmethod
    def _closing(problem):
        """The residuals and assembly-mode signatures of a closed chain's closure groups at
        ``(q, vc)``, one group after the other: ``fk_closing`` returns them after the pose.  A
        tracked FK evaluates it at the predicted closure state and so checks there that the
        chain closes, sharing the trigonometry of the angles both read (else the runtime
        solves and calls it again)."""
        residuals, signatures = [], []
        for g, sl, a_index in problem.closure_functions:
            system = g.closure.system.kernels["virtual"]
            residual, _, signature, _ = system.call(
                [problem.vc[sl], casadi.vertcat(*[problem.q[i] for i in a_index])])
            residuals.append(residual)
            signatures.append(signature)
        return [casadi.vertcat(*residuals), casadi.vertcat(*signatures)]

    def closure_functions(self, group, kernel_name):
        """The Gauss–Newton kernel of one closure group in each direction: ``(x, fixed)`` → the
        residual, its Jacobian in x, the assembly-mode signature and its Jacobian in fixed
        (empty when solving for the actuated side, which is never tracked)."""
        return {f"system_{short}": _renamed(group.closure.system.kernels[direction],
                                            kernel_name(f"clsystem_{short}"))
                for direction, short in (("virtual", "v"), ("actuated", "a"))}

    def mapping_functions(self, group, kernel_name):
        """The traced mappings of one mapped group: ``a2v`` and ``v2a``."""
        a = symbols([f"{group.get_name()}.{n}" for n in group.actuated_names])
        a2v = casadi.vertcat(*group_virtual_of_actuated(
            group, {n: a[i] for i, n in enumerate(group.actuated_names)}))
        v = symbols([f"{t}.{k}" for t, k in group.virtual_keys])
        state = {}
        for i, (t, k) in enumerate(group.virtual_keys):
            state.setdefault(t, {})[k] = v[i]
        v2a_mapping = group.mappings[1]
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                result = call_mapping(v2a_mapping, state, group.mapping_arguments[1])
                v2a = casadi.vertcat(*[casadi.SX(result[n]) for n in group.actuated_names])
        except Exception as exc:
            raise NotTraceableError(
                f"KinematicGroup {group.get_name()!r}: its virtual_to_actuated mapping cannot be "
                f"evaluated on casadi symbols ({type(exc).__name__}: {_first_line(exc)}); write it "
                f"with numpy ufuncs or casadi functions, or declare the group with a "
                f"ClosureEquation") from exc
        return {"a2v": casadi.Function(kernel_name("a2v"), [a], [a2v]),
                "v2a": casadi.Function(kernel_name("v2a"), [v], [v2a])}

    def robot_functions(self, kernel_name):
        """``virtual(q, vc)`` → all generated virtual coordinates; ``actuated(v)`` → ``q``
        (open, mimic-free and mapped groups; closure groups' entries 0)."""
        a_of = {n: self.q[i] for i, n in enumerate(self.names)}
        vc_names = [f"{t}.{k}" for g in self.closure_groups for t, k in g.virtual_keys]
        vc = symbols(vc_names)
        values, offset = [], 0
        for g in self.groups:
            if kind_of(g).solved:
                values += [vc[offset + i] for i in range(len(g.virtual_keys))]
                offset += len(g.virtual_keys)
            else:
                values += group_virtual_of_actuated(g, a_of)
        v = symbols([f"{t}.{k}" for t, k in self.virtual_keys])
        v_of = {vk: v[i] for i, vk in enumerate(self.virtual_keys)}
        q_values = {n: casadi.SX(0.0) for n in self.names}
        for g in self.groups:
            q_values.update(kind_of(g).actuated_of_virtual(self, g, v_of))
        return {"virtual": casadi.Function(kernel_name("virtual"), [self.q, vc],
                                           [casadi.vertcat(*values)]),
                "actuated": casadi.Function(kernel_name("actuated"), [v],
                                            [casadi.vertcat(*[q_values[n] for n in self.names])])}


def _function(name, inputs, outputs):
    """A kernel with common subexpressions shared across its outputs (one sin/cos per joint
    for the pose and the Jacobian alike)."""
    return casadi.Function(name, inputs, outputs, {"cse": True})


def _renamed(function, name):
    """The model's Function under its C name, its common subexpressions shared."""
    inputs = function.sx_in()
    return casadi.Function(name, inputs, function.call(inputs), {"cse": True})


__all__ = ["KernelSet"]
