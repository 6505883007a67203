"""TriP's module layout over tripgen: TriP code ports by changing its import prefix.

    import trip_kinematics as trip            ->  import tripgen.trip as trip
    from trip_kinematics.Robot import Robot   ->  from tripgen.trip.Robot import Robot
    from trip_robots.triped import triped     ->  from tripgen.trip.robots.triped import triped

As in TriP, the package namespace holds every public name of its modules (``Robot`` is the
class; ``Utility`` and ``urdf_parser`` are the modules).  The semantics are tripgen's, which
follow TriP's manual; where tripgen deliberately differs (URDF frames named after links, URDF's
default axis, quaternions that must be unit, limits, honest solver results), the README's section
"Porting TriP code" says so.
"""
from . import KinematicGroup as _kinematic_group_module
from . import Robot as _robot_module
from . import Solver as _solver_module
from . import Transformation as _transformation_module
from . import Utility, urdf_parser
from .KinematicGroup import *   # noqa: F401,F403  (TriP's namespace)
from .Robot import *            # noqa: F401,F403
from .Solver import *           # noqa: F401,F403
from .Transformation import *   # noqa: F401,F403
from .Utility import *          # noqa: F401,F403

__all__ = sorted({*_kinematic_group_module.__all__, *_robot_module.__all__,
                  *_solver_module.__all__, *_transformation_module.__all__, *Utility.__all__,
                  "Utility", "urdf_parser"})
