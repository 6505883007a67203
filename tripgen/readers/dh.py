"""Denavit–Hartenberg tables: ``from_dh(table)`` returns the objects for ``Robot(...)``.

Conventions (``convention=``):

* ``"standard"`` (distal): ``A_i = Rz(θ_i) · Tz(d_i) · Tx(a_i) · Rx(α_i)``; frame ``i`` is at the
  end of row ``i``.
* ``"modified"`` (proximal, Craig): ``A_i = Rx(α_{i-1}) · Tx(a_{i-1}) · Rz(θ_i) · Tz(d_i)``; row
  ``i`` holds ``alpha`` and ``a`` of the link before its joint, as Craig's tables do.

A row is a dict: ``a``, ``alpha``, ``d`` (required), ``theta`` (default 0), ``type``
(``"revolute"``, the default, ``"prismatic"`` or ``"fixed"``), ``offset`` (default 0: a revolute
row's ``θ = q + offset``, a prismatic row's ``d = q + offset``, where ``q`` is the joint
coordinate; the other of ``theta``/``d`` is the row's constant), ``lower``/``upper`` (limits of
``q``; missing means unbounded), ``name`` (the actuated coordinate, default ``joint<i>``) and
``link`` (the frame after the row, default ``link<i>``); joint and frame names are separate
namespaces.  The base frame is ``base``; an optional ``tool`` transform ``{"xyz": [x, y, z],
"rpy": [r, p, y]}`` (URDF's rpy) adds a frame ``tool`` after the last row, and ``base`` one before
the first (``base_offset`` frame, then the rows).  ``angle_unit`` is ``"rad"`` (default) or
``"deg"`` for ``alpha``, ``theta``, revolute offsets and limits and the ``rpy`` of ``tool`` and
``base``.

The file format the CLI reads (a MODEL ending in ``.dh.json``, ``.dh.yaml`` or ``.dh.yml``; YAML
needs PyYAML) is the same as a mapping::

    {"convention": "standard", "angle_unit": "rad",
     "joints": [{"name": "shoulder", "a": 0, "alpha": 1.5708, "d": 0.089, "lower": -3, "upper": 3},
                ...],
     "tool": {"xyz": [0, 0, 0.1], "rpy": [0, 0, 0]}}

Errors are :class:`tripgen.errors.DHError` naming the file (if any), the row and its key.
"""
import json
import math
import numbers
import os

from ..errors import DHError, ModelError
from ..frames import rpy_matrix, transformation_values
from ..model.group import OpenKinematicGroup
from ..model.transformation import Transformation

CONVENTIONS = ("standard", "modified")
KINDS = ("revolute", "prismatic", "fixed")
ROW_KEYS = {"a", "alpha", "d", "theta", "type", "offset", "lower", "upper", "name", "link"}
TABLE_KEYS = {"convention", "joints", "tool", "base", "angle_unit"}


def from_dh(table, convention=None, angle_unit=None, tool=None, base=None):
    """The Transformations and groups of a DH table, for ``Robot(...)``.

    ``table`` is a list of rows, a mapping with ``joints`` (and the other keys of the file
    format), or the path of a ``.dh.json`` / ``.dh.yaml`` file.  Keyword arguments override the
    table's own settings.
    """
    where = "DH table"
    if isinstance(table, (str, os.PathLike)):
        where = os.fspath(table)
        table = _read(where)
    if isinstance(table, dict):
        unknown = sorted(set(table) - TABLE_KEYS)
        if unknown:
            raise DHError(where, None, f"unknown keys {unknown}; a table has {sorted(TABLE_KEYS)}")
        settings, rows = table, table.get("joints")
    else:
        settings, rows = {}, table
    if not isinstance(rows, (list, tuple)) or not rows:
        raise DHError(where, None, "'joints' must be a non-empty list of rows")
    convention = convention or settings.get("convention", "standard")
    if convention not in CONVENTIONS:
        raise DHError(where, None, f"convention {convention!r} is not one of {CONVENTIONS}")
    unit = angle_unit or settings.get("angle_unit", "rad")
    if unit not in ("rad", "deg"):
        raise DHError(where, None, f"angle_unit {unit!r} is not 'rad' or 'deg'")
    scale = math.pi / 180.0 if unit == "deg" else 1.0
    return _Builder(where, convention, scale).build(
        rows, settings.get("base") if base is None else base,
        settings.get("tool") if tool is None else tool)


def _read(path):
    try:
        with open(path, encoding="utf-8") as handle:
            text = handle.read()
    except OSError as exc:
        raise DHError(path, None, f"cannot be read: {exc.strerror}") from None
    except UnicodeDecodeError as exc:
        raise DHError(path, None, f"is not UTF-8 text (byte {exc.start}: "
                                  f"{exc.object[exc.start:exc.start + 1]!r})") from None
    if path.lower().endswith((".yaml", ".yml")):
        try:
            import yaml
        except ImportError:
            raise DHError(path, None, "YAML tables need PyYAML (pip install pyyaml); or write the "
                                      "table as .dh.json") from None
        try:
            return yaml.safe_load(text)
        except yaml.YAMLError as exc:
            raise DHError(path, None, f"malformed YAML: {exc}".replace("\n", " ")) from None
    try:
        return json.loads(text)
    except ValueError as exc:
        raise DHError(path, None, f"malformed JSON: {exc}") from None


class _Builder:
    def __init__(self, where, convention, scale):
        self.where, self.convention, self.scale = where, convention, scale
        self.taken = {"base"}         # frame names: the user's, reserved before internal ones
        self.joints = set()           # actuated coordinate names (their own namespace)

    def fail(self, row, message):
        raise DHError(self.where, row, message)

    def number(self, row, values, key, default=None, angle=False):
        if key not in values:
            if default is None:
                self.fail(row, f"has no {key!r}")
            return default
        value = values[key]
        if isinstance(value, bool) or not isinstance(value, numbers.Real) or \
                not math.isfinite(value):
            self.fail(row, f"{key}={value!r} must be a finite number")
        return float(value) * (self.scale if angle else 1.0)

    def name(self, row, values, key, default, names):
        """A user's name for a frame (``names`` is ``self.taken``) or a joint (``self.joints``)."""
        name = values.get(key, default)
        if not isinstance(name, str) or not name:
            self.fail(row, f"{key}={name!r} must be a non-empty string")
        if name in names:
            self.fail(row, f"{key}={name!r} is already the name of another "
                           f"{'frame' if names is self.taken else 'joint'}")
        names.add(name)
        return name

    def internal(self, base):
        name, n = base, 2
        while name in self.taken:
            name, n = f"{base}_{n}", n + 1
        self.taken.add(name)
        return name

    def build(self, rows, base, tool):
        if base is not None:
            self.taken.add("base_offset")
        if tool is not None:
            self.taken.add("tool")
        links, joints = [], []
        for i, values in enumerate(rows):      # every user name first: internal ones avoid them
            if not isinstance(values, dict):
                self.fail(i, f"must be a mapping of {sorted(ROW_KEYS)}, got {values!r}")
            unknown = sorted(set(values) - ROW_KEYS)
            if unknown:
                self.fail(i, f"unknown keys {unknown}; a row has {sorted(ROW_KEYS)}")
            links.append(self.name(i, values, "link", f"link{i + 1}", self.taken))
            joints.append(self.name(i, values, "name", f"joint{i + 1}", self.joints))
        root = Transformation("base", {})
        root.source = f"{self.where}: base"
        objects, parent = [root], root
        if base is not None:
            parent = self.frame("base_offset", base, parent, "base")
            objects.append(parent)
        for i, values in enumerate(rows):
            try:
                group = self.row(i, values, parent, joints[i], links[i])
            except DHError:
                raise
            except ModelError as exc:
                self.fail(i, str(exc))
            objects.append(group)
            parent = group.get_virtual_chain()[-1]
        if tool is not None:
            objects.append(self.frame("tool", tool, parent, "tool"))
        return objects

    def frame(self, name, transform, parent, what):
        if not isinstance(transform, dict) or set(transform) - {"xyz", "rpy"}:
            raise DHError(self.where, None, f"{what} must be {{'xyz': [x, y, z], 'rpy': [r, p, y]}}")
        xyz = self.triple(transform, "xyz", what)
        rpy = [a * self.scale for a in self.triple(transform, "rpy", what)]
        frame = Transformation(name, transformation_values(rpy_matrix(*rpy), xyz), parent=parent)
        frame.source = f"{self.where}: {what}"
        return frame

    def triple(self, transform, key, what):
        value = transform.get(key, [0.0, 0.0, 0.0])
        if not isinstance(value, (list, tuple)) or len(value) != 3 or not all(
                isinstance(v, numbers.Real) and not isinstance(v, bool) and math.isfinite(v)
                for v in value):
            raise DHError(self.where, None, f"{what} {key}={value!r} must be three finite numbers")
        return [float(v) for v in value]

    def row(self, i, values, parent, joint, link):
        kind = values.get("type", "revolute")
        if kind not in KINDS:
            self.fail(i, f"type={kind!r} is not one of {KINDS}")
        revolute = kind == "revolute"
        a = self.number(i, values, "a")
        alpha = self.number(i, values, "alpha", angle=True)
        d = self.number(i, values, "d", default=0.0 if kind == "prismatic" else None)
        theta = self.number(i, values, "theta", default=0.0, angle=True)
        offset = self.number(i, values, "offset", default=0.0, angle=revolute)
        if kind == "fixed" and offset:
            self.fail(i, "a fixed row has no coordinate to offset; put it into theta or d")
        lower = self.number(i, values, "lower", default=-math.inf, angle=revolute)
        upper = self.number(i, values, "upper", default=math.inf, angle=revolute)
        if lower > upper:
            self.fail(i, f"lower={values['lower']!r} is greater than upper={values['upper']!r}")
        source = f"{self.where}: joints[{i}] (name {joint!r})"
        # the joint's constant rotation or translation along z, then its motion
        fixed_z = {"rz": theta + (offset if revolute else 0.0),
                   "tz": d + (0.0 if revolute else offset)}
        key = "rz" if revolute else "tz"
        chain = []
        if self.convention == "modified":
            chain.append(Transformation(self.internal(f"{joint}_link"), {"tx": a, "rx": alpha},
                                        parent=parent))
        if kind == "fixed":
            values_z = dict(fixed_z)
            chain.append(Transformation(self.internal(f"{joint}_joint"), values_z,
                                        parent=chain[-1] if chain else parent))
        else:
            chain.append(Transformation(self.internal(f"{joint}_offset"), fixed_z,
                                        parent=chain[-1] if chain else parent))
            chain.append(Transformation(self.internal(f"{joint}_motion"), {key: 0.0}, [key],
                                        parent=chain[-1], limits={key: (lower, upper)}))
        if self.convention == "standard":
            chain.append(Transformation(link, {"tx": a, "rx": alpha}, parent=chain[-1]))
        else:
            chain.append(Transformation(link, {}, parent=chain[-1]))
        for t in chain:
            t.source, t.internal = source, t.get_name() != link
        if kind == "fixed":
            group = OpenKinematicGroup(self.internal(f"{joint}_row"), chain, parent=parent)
        else:
            motion = chain[-2]
            group = OpenKinematicGroup(self.internal(f"{joint}_row"), chain, parent=parent,
                                       actuated_names={(motion.get_name(), key): joint},
                                       actuated_limits={joint: (lower, upper)})
        group.source, group.internal = source, True
        return group
