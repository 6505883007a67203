"""The validation report: one row per check, each with the function it covers."""
import textwrap
from dataclasses import dataclass, field
from typing import List

# an IK check fails below this share of converged targets (sampled within the limits, zero seed)
MIN_IK_RATE = 0.95
# a float IK answer is claimed within this multiple of its tolerances (float rounding of the check)
FLOAT_IK_SLACK = 10.0
MAX_CONDITION_SCALE = 100.0   # how far a closure's ill-conditioning may widen the FK tolerance


@dataclass
class Check:
    function: str
    cases: int
    max_error: float
    tolerance: float
    passed: bool
    note: str = ""
    errors: List[float] = field(default_factory=list)       # per case (for the histograms)
    iterations: List[int] = field(default_factory=list)     # IK: Newton steps per target
    entry: str = ""        # the C function of the table of entry points it covers


@dataclass
class Report:
    directory: str
    real: str
    checks: List[Check] = field(default_factory=list)
    min_ik_rate: float = MIN_IK_RATE

    @property
    def passed(self):
        return all(c.passed for c in self.checks)

    def pass_rule(self):
        """What each row must meet to pass, in words."""
        reference = ("the same iterations and state (1e-9 rad) as the Python reference"
                     if self.real == "double" else
                     f"every claimed answer within {FLOAT_IK_SLACK:g}x the tolerances")
        return (f"pass rule: FK, Jacobians and mappings: max error <= tolerance (absolute up "
                f"to 1, relative beyond; FK and Jacobians near a closure singularity scaled by "
                f"its conditioning, at most x{MAX_CONDITION_SCALE:g}) and every status as "
                f"specified; IK: at least {100 * self.min_ik_rate:g}% of sampled targets "
                f"converged from a zero seed, no false claims (a converged status outside the "
                f"tolerances or a state outside the limits), {reference}; closed-form IK: "
                f"every solution reaches its target in the model's FK within the header's "
                f"tolerance and the limits, the state each target was made from (uniform, each "
                f"joint at its limits and at singular angles) among the solutions wherever the "
                f"arm is not singular there, ik_nearest no farther than the nearest of ik_all; "
                f"tracked calls: the untracked function's answer at the same q; bad input: "
                f"every status as specified")

    def table(self):
        width = max([len("function")] + [len(c.function) for c in self.checks])
        lines = [f"validation of {self.directory} ({self.real})",
                 f"{'function':<{width}} {'cases':>6} {'max error':>11} {'tolerance':>10}  "
                 f"result", "-" * (width + 38)]
        for c in self.checks:
            lines.append(f"{c.function:<{width}} {c.cases:>6} {c.max_error:>11.3g} "
                         f"{c.tolerance:>10.3g}  {'ok' if c.passed else 'FAIL'}"
                         f"{'  ' + c.note if c.note else ''}")
        lines.append(f"{sum(c.passed for c in self.checks)} passed, "
                     f"{sum(not c.passed for c in self.checks)} failed")
        lines.append(textwrap.fill(self.pass_rule(), width=max(width + 38, 100)))
        return "\n".join(lines)
