"""Mappings that run only on numbers: their values and derivatives for the Python side.

A group's ``actuated_to_virtual`` written with ``math``, table lookups or an inner solver (TriP's
TriPed mappings run IPOPT) cannot be traced on casadi symbols.  C generation needs the traced
form and says so (``NotTraceableError``); Python does not: the solvers and ``Robot.jacobian``
evaluate such a mapping where they need its value and take its derivative by central differences.
"""
import numpy as np

from ..errors import ModelError

# about the cube root of double epsilon, times max(1, |coordinate|): the step at which central
# differences' truncation (∝ h²) and rounding (∝ ε/h) errors balance
STEP = 6e-6


def virtual_at(group, values):
    """The group's virtual coordinates (``virtual_keys`` order) for its actuated ``values`` (a
    sequence in ``actuated_names`` order), from its own mapping; the group does not move.

    Raises ModelError where the mapping fails or is not finite there (outside its domain)."""
    state = {name: float(value) for name, value in zip(group.actuated_names, values)}
    try:
        return np.array(group.virtual_of(state), dtype=float)
    except ModelError:
        raise
    except (ArithmeticError, ValueError) as exc:   # user code outside its domain (math errors)
        raise ModelError(f"KinematicGroup {group.get_name()!r}: its actuated_to_virtual mapping "
                         f"failed at {state} ({type(exc).__name__}: {exc})") from exc


def derivative(group, values, centre=None):
    """``d virtual / d actuated`` of the group at ``values`` (nv × na), by central differences;
    a one-sided difference where the mapping fails on one side (at the edge of its domain).
    ``centre``: the virtual coordinates at ``values`` if already known."""
    values = np.asarray(values, dtype=float)
    centre = virtual_at(group, values) if centre is None else np.asarray(centre, dtype=float)
    out = np.zeros((centre.size, values.size))
    for j in range(values.size):
        h = STEP * max(1.0, abs(values[j]))
        sides = []
        for sign in (1.0, -1.0):
            moved = values.copy()
            moved[j] += sign * h
            try:
                sides.append(virtual_at(group, moved))
            except ModelError:
                sides.append(None)
        if sides[0] is not None and sides[1] is not None:
            out[:, j] = (sides[0] - sides[1]) / (2.0 * h)
        elif sides[0] is not None:
            out[:, j] = (sides[0] - centre) / h
        elif sides[1] is not None:
            out[:, j] = (centre - sides[1]) / h
        else:
            raise ModelError(f"KinematicGroup {group.get_name()!r}: its actuated_to_virtual "
                             f"mapping fails on both sides of {group.actuated_names[j]!r} = "
                             f"{values[j]!r}, so it has no derivative there")
    return out
