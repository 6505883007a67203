"""TriP's ``trip_robots.triped``: the three-legged TriPed as a module-level Robot, its closures
solved as tripgen's Cardan rule (see tripgen.robots.triped)."""
from ...robots.triped import leg_model, triped as _build

triped = _build()

__all__ = ["leg_model", "triped"]
