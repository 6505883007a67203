"""A closure equation's system: its residual traced on casadi symbols, and the kernels the
solves evaluate (the Python model's here, the C's generated from the same Functions)."""
import warnings

import casadi
import numpy as np

from ..errors import ModelError
from ..linalg import norm_2


class ClosureSystem:
    """``g(virtual, actuated)`` of one bound :class:`tripgen.model.ClosureEquation`.

    ``symbols`` is ``(v, a)``, ``expression`` the SX column ``g``; ``kernels[unknown]`` is, per
    unknown side, ``(x, fixed) -> g, dg/dx (dense, column-major), the assembly-mode signature
    (empty where the mode is not defined), dg/dfixed`` (the last only when solving for the
    virtual side: the C's tracking solves predict the next solution with it).
    """

    def __init__(self, equation, residual):
        owner, initial = equation.owner, equation.initial
        v = casadi.SX.sym("v", len(equation.virtual_keys))
        a = casadi.SX.sym("a", len(equation.actuated_names))
        virtual = {}
        for i, (trafo, key) in enumerate(equation.virtual_keys):
            virtual.setdefault(trafo, {})[key] = v[i]
        actuated = {name: a[i] for i, name in enumerate(equation.actuated_names)}
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", FutureWarning)
                g = casadi.vertcat(*[casadi.SX(e) for e in _as_list(residual(virtual, actuated))])
        except Exception as exc:  # user code: report what failed, not where inside casadi
            raise ModelError(f"{owner}: the closure residual cannot be evaluated on casadi "
                             f"symbols ({type(exc).__name__}: {exc}); write it with casadi or "
                             f"tripgen.utility functions") from exc
        if g.numel() == 0:
            raise ModelError(f"{owner}: the closure residual returned no equations")
        # math.sin and friends silently turn casadi symbols into NaN
        x0, f0 = initial["virtual"], initial["actuated"]
        at_start = np.array(casadi.Function("g0", [v, a], [g])(x0, f0), dtype=float)
        if not np.all(np.isfinite(at_start)):
            raise ModelError(f"{owner}: the closure residual is NaN on casadi symbols at the "
                             f"initial state; write it with casadi or tripgen.utility functions "
                             f"(math functions turn casadi symbols into NaN)")
        self.symbols, self.expression = (v, a), g
        self.kernels = {}
        for unknown, x, fixed, xs, fs in (("virtual", v, a, x0, f0), ("actuated", a, v, f0, x0)):
            mode = _assembly_mode(g, x, fixed, xs, fs)
            self.kernels[unknown] = casadi.Function(
                f"system_{unknown}", [x, fixed],
                [g, casadi.densify(casadi.jacobian(g, x)),
                 casadi.SX(0, 1) if mode is None else mode,
                 casadi.densify(casadi.jacobian(g, fixed)) if unknown == "virtual"
                 else casadi.SX(0, 1)], {"cse": True})
        self._derivatives = casadi.Function("closure_d", [v, a], [casadi.jacobian(g, v),
                                                                 casadi.jacobian(g, a)])

    @property
    def equations(self):
        return self.expression.numel()

    def signature_size(self, unknown):
        """Entries of the assembly-mode signature when solving for ``unknown`` (0: none)."""
        return self.kernels[unknown].size1_out(2)

    def evaluate(self, unknown, x, fixed):
        """``(|g|, g, ∂g/∂x column-major, signature)`` at ``(x, fixed)``, as lists."""
        g, jac, signature, _ = self.kernels[unknown](x, fixed)
        g = [float(v) for v in np.array(g, dtype=float).ravel()]
        return (norm_2(g), g, [float(v) for v in np.array(jac, dtype=float).ravel(order="F")],
                np.array(signature, dtype=float).ravel())

    def derivatives(self, virtual, actuated):
        """``(∂g/∂virtual, ∂g/∂actuated)`` at a state, numpy."""
        g_v, g_a = self._derivatives(virtual, actuated)
        return np.array(g_v, dtype=float), np.array(g_a, dtype=float)


def _assembly_mode(g, x, fixed, x0, f0):
    """SX whose signs identify the assembly mode when solving ``g = 0`` for ``x``.

    Square systems: ``det(∂g/∂x)``, whose sign changes only through a singularity.  More equations
    than unknowns: for each unknown, the entry of ``∂g/∂x`` of largest magnitude at the initial
    state (each unknown's own branch, e.g. each lever of a two-rod linkage).  Fewer: None.
    """
    jac = casadi.jacobian(g, x)
    rows, cols = jac.shape
    if rows == cols:
        return casadi.det(jac)
    if rows < cols:
        return None
    at_start = np.array(casadi.Function("j0", [x, fixed], [jac])(x0, f0), dtype=float)
    return casadi.vertcat(*[jac[int(np.argmax(np.abs(at_start[:, j]))), j] for j in range(cols)])


def _as_list(value):
    if isinstance(value, (casadi.SX, casadi.MX, casadi.DM)):
        return [value[i] for i in range(value.numel())]
    if isinstance(value, np.ndarray):
        return list(value.ravel())
    return list(value)
