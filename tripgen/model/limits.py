"""Validation of optional lower/upper bounds on state variables and actuated coordinates."""
import math
import numbers

from ..errors import ModelError

UNBOUNDED = (-math.inf, math.inf)


def check_number(value, what):
    """Return ``value`` as a finite float, or raise a ModelError naming ``what``."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise ModelError(f"{what} must be a real number, got {value!r}")
    value = float(value)
    if not math.isfinite(value):
        raise ModelError(f"{what} must be finite, got {value!r}")
    return value


def check_limits(limits, allowed_keys, owner):
    """Validate ``{key: (lower, upper)}``; missing keys are unbounded, ``None`` means unbounded.

    Returns a new dict over every allowed key with float bounds (``±inf`` where unbounded).
    """
    result = {key: UNBOUNDED for key in allowed_keys}
    if limits is None:
        return result
    if not isinstance(limits, dict):
        raise ModelError(f"{owner}: limits must be a dict {{name: (lower, upper)}}, got {limits!r}")
    for key, bounds in limits.items():
        if key not in result:
            raise ModelError(f"{owner}: limit given for {key!r}, which is not one of "
                             f"its coordinates {list(allowed_keys)}")
        if bounds is None:
            continue
        try:
            lower, upper = bounds
        except (TypeError, ValueError):
            raise ModelError(f"{owner}: limit of {key!r} must be a pair (lower, upper), "
                             f"got {bounds!r}") from None
        lower = -math.inf if lower is None else _bound(lower, f"{owner}: lower limit of {key!r}")
        upper = math.inf if upper is None else _bound(upper, f"{owner}: upper limit of {key!r}")
        if lower > upper:
            raise ModelError(f"{owner}: lower limit of {key!r} ({lower}) is above its upper "
                             f"limit ({upper})")
        if lower == math.inf or upper == -math.inf:
            raise ModelError(f"{owner}: limits of {key!r} ({lower}, {upper}) leave it no value "
                             f"(a lower limit of +inf or an upper limit of -inf)")
        result[key] = (lower, upper)
    return result


def _bound(value, what):
    if isinstance(value, bool) or not isinstance(value, numbers.Real) or math.isnan(value):
        raise ModelError(f"{what} must be a number, got {value!r}")
    return float(value)
