"""The casadi Functions that become C kernels, for a set of end effectors of one robot.

All FK and Jacobian kernels take the full actuated vector ``q`` (the union of the end effectors'
coordinates, model order); each end effector's IK kernels (step, residual, project) work on its own
coordinates, which the generated IK loop gathers from and scatters back into ``q``.
"""
import casadi

from ..errors import ModelError
from .ik import IKFunctions
from .kinematics import geometric_jacobian, symbols


class KernelSet:
    """Per end effector: its IKFunctions, its coordinate indices into ``q`` and its kernels."""

    def __init__(self, robot, endeffectors):
        self.robot = robot
        self.problems = {}
        for ee in endeffectors:
            problem = IKFunctions(robot, ee, "actuated")
            if problem.closure_groups:
                groups = [g.get_name() for g, _ in problem.closure_groups]
                raise ModelError(f"end effector {ee!r}: groups {groups} are defined by closure "
                                 f"equations; generating C for them is not supported yet")
            self.problems[ee] = problem
        moving = set()
        for problem in self.problems.values():
            moving.update(problem.names)
        self.names = [n for n in robot.actuated_names if n in moving]
        self.q = symbols(self.names)

    def indices(self, ee):
        return [self.names.index(n) for n in self.problems[ee].names]

    def functions(self, ee, kernel_name):
        """``{kind: casadi.Function}`` for one end effector, named ``kernel_name(kind)``."""
        problem = self.problems[ee]
        local = casadi.vertcat(*[self.q[i] for i in self.indices(ee)]) if problem.names \
            else casadi.SX(0, 1)
        pose = casadi.substitute(problem.pose_expression, problem.q, local)
        jac = geometric_jacobian(pose, self.q)
        vc = problem.vc
        target, weights = casadi.SX.sym("target", 4, 4), casadi.SX.sym("weights", 6)
        n = len(problem.names)
        lower, upper, damping = casadi.SX.sym("lower", n), casadi.SX.sym("upper", n), \
            casadi.SX.sym("damping")
        q_e = problem.q
        q_new, residuals = problem.step(q_e, vc, target, weights, lower, upper, damping)
        result = {
            "fk": casadi.Function(kernel_name("fk"), [self.q], [pose]),
            "jacobian": casadi.Function(kernel_name("jacobian"), [self.q], [jac]),
            "step": casadi.Function(kernel_name("step"),
                                    [q_e, casadi.vec(target), weights, lower, upper, damping],
                                    [q_new, residuals]),
            "residual": casadi.Function(kernel_name("residual"),
                                        [q_e, casadi.vec(target), weights],
                                        [problem.residual(q_e, vc, target, weights)]),
        }
        if problem.wrapped or problem.quaternions:
            result["project"] = casadi.Function(kernel_name("project"), [q_e],
                                                [problem.project(q_e)])
        return result
