"""SimpleInvKinSolver: TriP's solver — one IPOPT solve of the pose error — made honest.

Unlike TriP it bounds the coordinates by their limits, supports orientation and 4×4 targets,
couples closure equations as equality constraints (so ``solve_actuated`` on a closed chain lands
on the target instead of solving the virtual chain and projecting), keeps quaternion joints unit by
a constraint, wraps unbounded angles, and reports whether it reached the target.  Where a solve
ends outside the tolerances it is finished by Newton steps, and where that does not land either,
IPOPT starts again from the Newton solver's restart seeds (``max_restarts``).
Where a group's mapping runs only on numbers (it cannot be traced on casadi symbols, so it cannot
enter the NLP), ``solve_actuated`` is TriP's sequential solve -- the virtual chain, then the
mapping -- finished by Newton steps in actuated coordinates (``solver`` ``"ipopt+newton"``).
"""
import casadi
import numpy as np

from .base import Solver
from .newton import NewtonSolver


class SimpleInvKinSolver(Solver):
    """IPOPT on ``Σ (w_i Δp_i)² + ½ Σ_j w_{3+j}² ‖(R_target − R) e_j‖²`` within the limits.

    Options: ``max_iterations`` (IPOPT iterations per attempt, 300), ``max_restarts`` (attempts
    after the first, from deterministic Halton points of the limits box as the Newton solver's,
    10; 0: one attempt, as TriP's, still finished by Newton steps), ``tolerance_position``
    (1e-9 m), ``tolerance_orientation`` (1e-9 rad). An attempt outside the tolerances is finished by at most
    ``tripgen.constants.FINISH_ITERATIONS`` Newton steps (``solver`` then reads
    ``"ipopt+newton"``).
    """

    name = "ipopt"
    restarts = True
    default_options = {"max_iterations": 300, "max_restarts": 10, "tolerance_position": 1e-9,
                       "tolerance_orientation": 1e-9}

    def solve(self, target, seed=None, coordinates="actuated"):
        if coordinates == "actuated" and self.functions("actuated").numeric_groups:
            # a mapping that runs only on numbers cannot enter the NLP: IPOPT solves the virtual
            # chain, the mappings take it to actuated coordinates, Newton steps finish it
            return self._solve_through_virtual(target, seed)
        return super().solve(target, seed, coordinates)

    def _nlp(self, functions):
        key = ("nlp", functions.coordinates)
        if key not in self._functions:
            q, vc = functions.q, functions.vc
            target, weights = casadi.SX.sym("target", 4, 4), casadi.SX.sym("weights", 6)
            pose = functions.pose_expression
            dp = target[0:3, 3] - pose[0:3, 3]
            objective = casadi.sumsqr(weights[0:3] * dp)
            for j in range(3):
                diff = target[0:3, j] - pose[0:3, j]
                objective += 0.5 * weights[3 + j] ** 2 * casadi.dot(diff, diff)
            constraints = []
            for g, sl in functions.closure_groups:
                v, a = g.closure.system.symbols
                q_of = casadi.vertcat(*[q[functions.names.index(n)] for n in g.actuated_names])
                constraints.append(casadi.substitute(g.closure.system.expression, casadi.vertcat(v, a),
                                                     casadi.vertcat(vc[sl], q_of)))
            for quad in functions.quaternions:
                constraints.append(casadi.sumsqr(casadi.vertcat(*[q[i] for i in quad])) - 1.0)
            g = casadi.vertcat(*constraints) if constraints else casadi.SX(0, 1)
            opts = {"ipopt.print_level": 0, "print_time": 0, "ipopt.sb": "yes",
                    "ipopt.max_iter": int(self.options["max_iterations"]), "ipopt.tol": 1e-16,
                    "ipopt.acceptable_tol": 1e-14}
            solver = casadi.nlpsol("simple_ik", "ipopt",
                                   {"x": casadi.vertcat(q, vc), "f": objective, "g": g,
                                    "p": casadi.vertcat(casadi.vec(target), weights)}, opts)
            self._functions[key] = (solver, g.numel())
        return self._functions[key]

    def _solve(self, functions, target, weights, seed):
        solver, n_constraints = self._nlp(functions)
        n = len(functions.names)
        q0 = NewtonSolver._project(functions, np.clip(seed, functions.lower, functions.upper))
        vc0 = functions.solve_closures(q0, functions.initial_vc())
        if vc0 is None:
            vc0 = functions.initial_vc()
        inf = np.full(vc0.size, np.inf)
        solution = solver(x0=np.concatenate([q0, vc0]),
                          p=np.concatenate([target.ravel(order="F"), weights]),
                          lbx=np.concatenate([functions.lower, -inf]),
                          ubx=np.concatenate([functions.upper, inf]),
                          lbg=np.zeros(n_constraints), ubg=np.zeros(n_constraints))
        x = np.array(solution["x"], dtype=float).ravel()
        iterations = int(solver.stats().get("iter_count", 0))
        q = NewtonSolver._project(functions, np.clip(x[:n], functions.lower, functions.upper))
        # IPOPT may close the chain in another assembly mode; the mechanism's own configuration at
        # q is the one reached from its current state, and that is what the result must describe
        vc = functions.solve_closures(q, functions.initial_vc(), functions.initial_q()) \
            if functions.closure_groups else x[n:]
        if vc is None:   # IPOPT stopped where the mechanism cannot close: fall back to the seed
            return self.make_result(functions, q0, vc0, target, weights, iterations, 0,
                                    "not_converged", bool(functions.quaternions))
        return self.make_result(functions, q, vc, target, weights, iterations, 0, "done",
                                bool(functions.quaternions))
