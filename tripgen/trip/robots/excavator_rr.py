"""TriP's ``trip_robots.excavator_rr``: the two excavator models as module-level Robots, their
mappings derived from one triangle each (TriP's are not inverses of each other)."""
from ...robots.excavator import closure_excavator as _closure, geometric_excavator as _geometric

geometric_excavator = _geometric()
closure_excavator = _closure()

__all__ = ["closure_excavator", "geometric_excavator"]
