"""What each kind of kinematic group contributes to the generated code, one class per kind.

An open group's and a mimic group's coordinates are the chain's own (no C of their own); a
mapped group has two traced mappings; a closure group solves its closure equation in C.  Code
that builds kernels or the IR asks a group's kind (``kind_of``) instead of comparing its name:
adding a kind is one class here (and its model class).
"""
from dataclasses import dataclass
from typing import Tuple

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
    generated = False      # the group has its own C mappings (group_*_to_* entry points)

    def kernel_functions(self, kernels, group, kernel_name):
        raise NotImplementedError(f"a {self.label} group has no kernels of its own")

    def closure(self, group, real):
        """The closure solve's numbers (ClosureNumbers), or None: no closure to solve."""
        return None


class OpenKind(GroupKind):
    label = "open"


class MimicKind(GroupKind):
    label = "mimic"


class MappedKind(GroupKind):
    """Mappings between actuated and virtual coordinates, traced into two kernels."""
    label = "mapped"
    generated = True

    def kernel_functions(self, kernels, group, kernel_name):
        return kernels.mapping_functions(group, kernel_name)


class ClosureKind(MappedKind):
    """A closure equation g(a, v) = 0, solved in C by the runtime's damped Gauss-Newton."""
    label = "closure"

    def kernel_functions(self, kernels, group, kernel_name):
        return kernels.closure_functions(group, kernel_name)

    def closure(self, group, real):
        equation = group.closure
        tolerance = equation.tolerance
        return ClosureNumbers(
            tolerance=max(tolerance, FLOAT_CLOSURE_TOLERANCE) if real == "float" else tolerance,
            max_iterations=equation.max_iterations,
            mode_v=equation.signature_size("virtual"), mode_a=equation.signature_size("actuated"),
            equations=equation.expression.numel(),
            fallback_a=tuple(float(v) for v in equation.initial["actuated"]),
            fallback_v=tuple(float(v) for v in equation.initial["virtual"]),
            slopes=len(group.virtual_keys) * len(group.actuated_names))


KINDS = {kind.label: kind for kind in (OpenKind(), MimicKind(), MappedKind(), ClosureKind())}


def kind_of(group):
    """The GroupKind of a model group (the one place that reads the model's kind)."""
    return KINDS[group.kind]
