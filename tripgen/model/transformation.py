"""Transformation: one homogeneous transform between two frames, static or with state variables.

Conventions (both with translation ``t = (tx, ty, tz)``, missing keys 0, rotation applied first):

* Euler keys ``rx, ry, rz``: ``R = Rx(rx) · Ry(ry) · Rz(rz)``::

      [[ cy·cz,            -cy·sz,             sy    ],
       [ cx·sz + sx·sy·cz,  cx·cz - sx·sy·sz,  -sx·cy ],
       [ sx·sz - cx·sy·cz,  sx·cz + cx·sy·sz,   cx·cy ]]

  (TriP's manual prints the matrix of Rz·Ry·Rx; TriP's code and robots use Rx·Ry·Rz, as here.)
* Quaternion keys ``qw, qx, qy, qz`` (scalar first): the standard unit-quaternion matrix.
  tripgen requires unit quaternions: a value whose norm differs from 1 by more than
  ``QUATERNION_TOLERANCE`` is rejected, and the matrix is built from ``q / |q|`` so it is always a
  rotation.  Quaternion state variables come as all four or none.

The matrix is ``[[R, t], [0, 0, 0, 1]]``.
"""
import math


from ..errors import ModelError, ModelKeyError
from . import backend
from .limits import check_limits, check_number

EULER_KEYS = ("rx", "ry", "rz")
QUATERNION_KEYS = ("qw", "qx", "qy", "qz")
TRANSLATION_KEYS = ("tx", "ty", "tz")
VALID_KEYS = TRANSLATION_KEYS + EULER_KEYS + QUATERNION_KEYS
QUATERNION_TOLERANCE = 1e-6


def euler_rotation(rx, ry, rz):
    """3×3 rotation ``Rx(rx)·Ry(ry)·Rz(rz)`` as nested lists (floats or casadi symbols)."""
    sx, cx = backend.sin(rx), backend.cos(rx)
    sy, cy = backend.sin(ry), backend.cos(ry)
    sz, cz = backend.sin(rz), backend.cos(rz)
    return [[cy * cz, -cy * sz, sy],
            [cx * sz + sx * sy * cz, cx * cz - sx * sy * sz, -sx * cy],
            [sx * sz - cx * sy * cz, sx * cz + cx * sy * sz, cx * cy]]


def quaternion_rotation(qw, qx, qy, qz):
    """3×3 rotation of the quaternion ``q / |q|`` (scalar first) as nested lists."""
    n2 = qw * qw + qx * qx + qy * qy + qz * qz
    s = 2.0 / n2
    return [[1 - s * (qy * qy + qz * qz), s * (qx * qy - qz * qw), s * (qx * qz + qy * qw)],
            [s * (qx * qy + qz * qw), 1 - s * (qx * qx + qz * qz), s * (qy * qz - qx * qw)],
            [s * (qx * qz - qy * qw), s * (qy * qz + qx * qw), 1 - s * (qx * qx + qy * qy)]]


def homogeneous(rotation, translation):
    """4×4 ``[[R, t], [0, 0, 0, 1]]`` from nested-list rotation and a translation triple."""
    rows = [list(rotation[i]) + [translation[i]] for i in range(3)]
    return backend.matrix(rows + [[0.0, 0.0, 0.0, 1.0]])


def matrix_of(params, convention):
    """The 4×4 matrix of a full parameter dict (every key of its convention present)."""
    translation = [params.get(k, 0.0) for k in TRANSLATION_KEYS]
    if convention == "quaternion":
        rotation = quaternion_rotation(*(params[k] for k in QUATERNION_KEYS))
    else:
        rotation = euler_rotation(*(params.get(k, 0.0) for k in EULER_KEYS))
    return homogeneous(rotation, translation)


class Transformation:
    """A transform between two frames; its name is also the name of the frame it leads to.

    Args:
        name: unique name of the transformation and of the frame it leads to.
        values: the parameters (``tx ty tz`` with ``rx ry rz`` or ``qw qx qy qz``); missing are 0.
        state_variables: the keys of ``values`` that are joint coordinates.  Defaults to none.
        parent: the Transformation or KinematicGroup this one follows; None means the base frame.
        limits: optional ``{key: (lower, upper)}`` bounds on state variables (radians, metres).

    Raises:
        ValueError: "Invalid key." for an unknown key; "State can't have euler angles and
            quaternions!" when both conventions are mixed; a state variable not in ``values``.
    """

    # Where the object came from, e.g. "arm.urdf:12: <joint name='j1'> <origin>": set by importers,
    # used by error messages in place of the internal name.  An internal frame is part of a joint
    # (its origin, its motion), not a frame a user names as an end effector.
    source = None
    internal = False

    def __init__(self, name, values, state_variables=None, parent=None, limits=None):
        if not isinstance(name, str) or not name:
            raise ModelError(f"Transformation name must be a non-empty string, got {name!r}")
        self._name = name
        if not isinstance(values, dict):
            raise ModelError(f"Transformation {name!r}: values must be a dict, got {values!r}")
        self._convention = self.get_convention(values, owner=f"Transformation {name!r}")
        state_variables = list(state_variables or [])
        for key in state_variables:
            if key not in values:
                raise ModelError(f"Transformation {name!r}: state variable {key!r} is not a key "
                                 f"of its values {sorted(values)}")
        if len(set(state_variables)) != len(state_variables):
            raise ModelError(f"Transformation {name!r}: state variables {state_variables} "
                             f"contain duplicates")
        quaternion_states = [k for k in state_variables if k in QUATERNION_KEYS]
        if quaternion_states and len(quaternion_states) != 4:
            raise ModelError(f"Transformation {name!r}: quaternion state variables must be all of "
                             f"qw, qx, qy, qz or none, got {quaternion_states}")
        self._state_variables = state_variables
        params = {k: check_number(v, f"Transformation {name!r}: value of {k!r}")
                  for k, v in values.items()}
        if self._convention == "quaternion":
            for k in QUATERNION_KEYS:
                params.setdefault(k, 0.0)
        self._constants = {k: v for k, v in params.items() if k not in state_variables}
        self._state = {k: params[k] for k in state_variables}
        self._check_quaternion(params)
        self._limits = check_limits(limits, state_variables, f"Transformation {name!r}")
        if parent is not None and not hasattr(parent, "get_name"):
            raise ModelError(f"Transformation {name!r}: parent must be a Transformation or "
                             f"KinematicGroup, got {parent!r}")
        self.parent = parent
        self.children = []
        self._matrix = None
        if parent is not None and hasattr(parent, "add_children"):
            parent.add_children(name)   # as in TriP: the parent lists its children by name

    # --- TriP's API ---------------------------------------------------------------------------
    @staticmethod
    def get_convention(state, owner="Transformation"):
        """'euler' or 'quaternion' for a parameter dict; raises ValueError as TriP documents."""
        for key in state:
            if key not in VALID_KEYS:
                raise ModelError(f"{owner}: Invalid key {key!r}; valid keys are "
                                 f"{', '.join(VALID_KEYS)}")
        has_euler = any(k in state for k in EULER_KEYS)
        has_quaternion = any(k in state for k in QUATERNION_KEYS)
        if has_euler and has_quaternion:
            raise ModelError(f"{owner}: State can't have euler angles and quaternions!")
        return "quaternion" if has_quaternion else "euler"

    def get_name(self):
        return self._name

    def get_state(self):
        """A copy of the state variables' values, ``{key: value}``."""
        return dict(self._state)

    def set_state(self, state):
        """Set some or all state variables; raises KeyError for a key that is not one."""
        new = dict(self._state)
        for key, value in state.items():
            if key not in self._state:
                raise ModelKeyError(f"Transformation {self._name!r}: {key!r} is not a state "
                                    f"variable (state variables: {self._state_variables})")
            new[key] = check_number(value, f"Transformation {self._name!r}: state {key!r}")
        self._check_quaternion({**self._constants, **new})
        self._state = new
        self._matrix = None

    def get_transformation_matrix(self):
        """The 4×4 homogeneous matrix (numpy float64) of the current state."""
        if self._matrix is None:
            self._matrix = matrix_of({**self._constants, **self._state}, self._convention)
        return self._matrix

    def add_children(self, child):
        """Record the name of a Transformation or KinematicGroup that follows this one."""
        if child not in self.children:
            self.children.append(child)

    # --- beyond TriP --------------------------------------------------------------------------
    @property
    def name(self):
        return self._name

    def describe(self):
        """How errors name this Transformation: its source if an importer set one."""
        return self.source or f"Transformation {self._name!r}"

    @property
    def state_variables(self):
        return list(self._state_variables)

    @property
    def convention(self):
        return self._convention

    @property
    def limits(self):
        """``{key: (lower, upper)}`` for every state variable, ``±inf`` where unbounded."""
        return dict(self._limits)

    @property
    def constants(self):
        return dict(self._constants)

    def matrix_with(self, state):
        """The 4×4 matrix with the state variables taken from ``state`` (floats or casadi SX)."""
        return matrix_of({**self._constants, **state}, self._convention)

    def _check_quaternion(self, params):
        if self._convention != "quaternion":
            return
        norm = math.sqrt(sum(params[k] ** 2 for k in QUATERNION_KEYS))
        if abs(norm - 1.0) > QUATERNION_TOLERANCE:
            raise ModelError(
                f"Transformation {self._name!r}: quaternion (qw, qx, qy, qz) = "
                f"{tuple(params[k] for k in QUATERNION_KEYS)} has norm {norm:.9g}; tripgen "
                f"requires unit quaternions (norm within {QUATERNION_TOLERANCE} of 1)")

    def __repr__(self):
        # also for an object whose construction failed half way (tracebacks show it)
        return (f"Transformation({getattr(self, '_name', '?')!r}, "
                f"state_variables={getattr(self, '_state_variables', '?')})")


def array_find(arr, obj):
    """Index of ``obj`` in ``arr``, or -1 if it is not there (TriP's helper)."""
    try:
        return list(arr).index(obj)
    except ValueError:
        return -1
