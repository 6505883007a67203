"""What each kind of kinematic group contributes to the generated code, one class per kind.

An open group's and a mimic group's coordinates are the chain's own (no C of their own); a
mapped group has two traced mappings; a closure group solves its closure equation in C.  Code
that builds kernels or the IR asks a group's kind (``kind_of``) instead of comparing its name:
adding a kind is one class here (and its model class).
"""
from dataclasses import dataclass
from typing import Tuple

import numpy as np

from ..errors import ModelError, NotTraceableError
from . import kinematics, numeric_mapping

# float closure solves are held to at least this residual (float rounding of |g|)
FLOAT_CLOSURE_TOLERANCE = 1e-6


@dataclass(frozen=True)
class ClosureNumbers:
    """A closure group's solve, as the C runtime's descriptor holds it (per real type)."""
    tolerance: float               # |g| at a solution
    max_iterations: int            # Gauss-Newton bound per solve
    mode_v: int                    # size of the assembly-mode signature, solving for v (0: none)
    mode_a: int                    # ... and for a
    equations: int                 # residuals of the closure equation
    fallback_a: Tuple[float, ...]  # the state the group was built in
    fallback_v: Tuple[float, ...]
    slopes: int                    # entries of its d v / d a (tracking predictions)


class GroupKind:
    """A group without C of its own (open, mimic): its coordinates are the chain's."""
    label = ""
    identity = False       # each virtual coordinate is an actuated one (a serial chain's joints)
    generated = False      # the group has its own C mappings (group_*_to_* entry points)
    maps = False           # its virtual coordinates are a mapping of its actuated ones (a NaN
    #                        pose: the mechanism cannot take q)
    explicit = False       # ... given as an explicit function, which may be NaN anywhere
    solved = False         # ... solved at q by the closure solve (the chain's vc)
    numeric = False        # ... evaluated at q on numbers where it cannot be traced

    virtual_ik = True      # its virtual coordinates are free coordinates of a virtual IK

    def identity_keys(self, group):
        """``{actuated name: virtual key}`` where a virtual coordinate is an actuated one."""
        return {}

    def inputs(self, group):
        """The actuated coordinates its virtual ones depend on."""
        return list(group.actuated_names)

    def constants(self, group):
        """``{what: value}`` of the numbers of its own that reach the C."""
        return {}

    def actuated_of_virtual(self, kernels, group, v_of):
        """``{actuated name: SX}`` of the group's actuated coordinates from the virtual symbols
        ``v_of`` ({virtual key: SX}) where the generated virtual_to_actuated maps them (a
        closure group's are solved by the runtime instead; a mimic's are its master's)."""
        return {}

    def virtual_of_actuated(self, group, a_of):
        """The group's virtual coordinates (``virtual_keys`` order) as SX expressions of the
        actuated symbols ``a_of`` ({name: SX})."""
        raise NotImplementedError

    def derivative(self, robot, group, state, block, column, moving):
        """Fill ``block`` (the group's virtual coordinates x the robot's actuated ones, zeros) with
        d virtual / d actuated at the current state (``state``: the robot's actuated state);
        ``column``: {actuated name: its column};
        ``moving``: whether any of the group's virtual coordinates moves the frame asked for."""
        raise NotImplementedError

    def kernel_functions(self, kernels, group, kernel_name):
        raise NotImplementedError(f"a {self.label} group has no kernels of its own")

    def closure(self, group, real):
        """The closure solve's numbers (ClosureNumbers), or None: no closure to solve."""
        return None


class OpenKind(GroupKind):
    """Each virtual coordinate is an actuated one."""
    label = "open"
    identity = True

    def identity_keys(self, group):
        return {name: vk for vk, name in group.actuated_of_virtual_key.items()}

    def actuated_of_virtual(self, kernels, group, v_of):
        return {name: v_of[vk] for vk, name in group.actuated_of_virtual_key.items()}

    def virtual_of_actuated(self, group, a_of):
        names = group.actuated_of_virtual_key
        return [a_of[names[vk]] for vk in group.virtual_keys]

    def derivative(self, robot, group, state, block, column, moving):
        names = group.actuated_of_virtual_key
        for i, vk in enumerate(group.virtual_keys):
            block[i, column[names[vk]]] = 1.0


class MimicKind(GroupKind):
    """One virtual coordinate, a multiple of its master's plus an offset."""
    label = "mimic"
    virtual_ik = False     # (its coordinate follows its master's)

    def inputs(self, group):
        return list(group.actuated_names) + [group.master]

    def constants(self, group):
        return {"multiplier": group.multiplier, "offset": group.offset}

    def virtual_of_actuated(self, group, a_of):
        return [group.multiplier * a_of[group.master] + group.offset]

    def derivative(self, robot, group, state, block, column, moving):
        block[0, column[group.master]] = group.multiplier


class MappedKind(GroupKind):
    """Mappings between actuated and virtual coordinates, traced into two kernels."""
    label = "mapped"
    generated = maps = explicit = numeric = True

    def kernel_functions(self, kernels, group, kernel_name):
        return kernels.mapping_functions(group, kernel_name)

    def actuated_of_virtual(self, kernels, group, v_of):
        v2a = kernels.mapping_functions(group, lambda kind: kind)["v2a"]
        q = v2a(kinematics.casadi.vertcat(*[v_of[vk] for vk in group.virtual_keys]))
        return {name: q[i] for i, name in enumerate(group.actuated_names)}

    def virtual_of_actuated(self, group, a_of):
        traced = kinematics.traced_mapping(group)
        a = kinematics.casadi.vertcat(*[a_of[n] for n in group.actuated_names])
        return list(kinematics.casadi.vertsplit(traced(a)))

    def derivative(self, robot, group, state, block, column, moving):
        function = kinematics.cached(robot, ("mapping_jacobian", group.get_name()),
                                     lambda: kinematics.mapping_jacobian(group))
        values = [state[n] for n in group.actuated_names]
        if function is not None:
            d = np.array(function(values), dtype=float)
        elif moving:   # a mapping that runs on numbers only: by differences
            vstate = group.get_virtual_state()
            d = numeric_mapping.derivative(
                group, values, centre=[vstate[t][k] for t, k in group.virtual_keys])
        else:          # it does not move the frame asked for: its block does not matter
            return
        for j, n in enumerate(group.actuated_names):
            block[:, column[n]] = d[:, j]


class ClosureKind(MappedKind):
    """A closure equation g(a, v) = 0, solved in C by the runtime's damped Gauss-Newton."""
    label = "closure"
    explicit = numeric = False
    solved = True

    def kernel_functions(self, kernels, group, kernel_name):
        return kernels.closure_functions(group, kernel_name)

    def actuated_of_virtual(self, kernels, group, v_of):
        return {}

    def virtual_of_actuated(self, group, a_of):
        raise NotTraceableError(f"KinematicGroup {group.get_name()!r} is defined by a closure "
                                f"equation and has no explicit actuated-to-virtual expression")

    def derivative(self, robot, group, state, block, column, moving):
        vstate = group.get_virtual_state()
        d = group.closure.virtual_derivative([vstate[t][k] for t, k in group.virtual_keys],
                                             [state[n] for n in group.actuated_names])
        for j, n in enumerate(group.actuated_names):
            block[:, column[n]] = d[:, j]

    def closure(self, group, real):
        equation = group.closure
        tolerance = equation.tolerance
        return ClosureNumbers(
            tolerance=max(tolerance, FLOAT_CLOSURE_TOLERANCE) if real == "float" else tolerance,
            max_iterations=equation.max_iterations,
            mode_v=equation.signature_size("virtual"), mode_a=equation.signature_size("actuated"),
            equations=equation.system.equations,
            fallback_a=tuple(float(v) for v in equation.initial["actuated"]),
            fallback_v=tuple(float(v) for v in equation.initial["virtual"]),
            slopes=len(group.virtual_keys) * len(group.actuated_names))


KINDS = {kind.label: kind for kind in (OpenKind(), MimicKind(), MappedKind(), ClosureKind())}


def kind_of(group):
    """The GroupKind of a model group (the one place that reads the model's kind)."""
    try:
        return KINDS[group.kind]
    except (AttributeError, KeyError):
        raise ModelError(f"group {group.get_name()!r}: tripgen knows groups of the kinds "
                         f"{sorted(KINDS)}, not {getattr(group, 'kind', None)!r}") from None
