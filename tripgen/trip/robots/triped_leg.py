"""TriP's ``trip_robots.triped_leg``: one TriPed leg as a module-level Robot and the leg's
geometry helpers."""
from ...robots.triped import (intersection_left, intersection_right, sphere_centers,
                              triped_leg as _build)

triped_leg = _build()

__all__ = ["intersection_left", "intersection_right", "sphere_centers", "triped_leg"]
