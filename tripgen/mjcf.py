"""MuJoCo models (MJCF): ``from_mjcf(path)`` returns the objects for ``Robot(...)``.

What is read, with MuJoCo's meaning:

* ``<worldbody>`` is the base frame ``world``; every ``<body>`` is a frame under its name (an
  unnamed one gets an internal name), every ``<site>`` a fixed frame under its name — both are
  end effectors.  ``<frame>`` elements compose their pose into their children.
* Poses: ``pos`` and one of ``quat`` (w x y z, normalised), ``axisangle``, ``euler`` (by
  ``<compiler eulerseq>``: a lower-case axis turns with the frame, an upper-case one stays fixed),
  ``xyaxes`` (y orthogonalised) and ``zaxis`` (the shortest turn of z onto it).
* ``<compiler angle="degree|radian">`` (MuJoCo's default: degree) for euler, axisangle and hinge
  ``range``/``ref``.
* Joints: ``hinge`` (about ``axis`` through ``pos``) and ``slide`` (along ``axis``), several per
  body applied in order, ``ref`` (the joint value at the model pose), ``range`` with ``limited``
  (``auto``, the default, means limited where a range is given).  The actuated coordinates are
  the joint names.  ``free`` and ``ball`` joints (and ``<freejoint>``) are rejected: a floating
  base is not a mechanism tripgen models, and ball joints are not read yet — write them as three
  hinges.
* ``<default>`` classes (nested, ``class=`` and ``childclass=``) for joints and sites, and
  ``<include file>`` (relative to the main file's folder), spliced in place.

Everything else (geoms, actuators, sensors, inertia) does not change kinematics and is ignored.
Errors are :class:`tripgen.errors.MJCFError` naming the file, line and element.
"""
import math
import os

import numpy as np

from .errors import MJCFError, ModelError
from .model.group import OpenKinematicGroup
from .model.transformation import Transformation
from .urdf import NUMBER
from .utility import matrix_to_euler_xyz
from .xmltree import parse_xml

ORIENTATIONS = ("quat", "axisangle", "euler", "xyaxes", "zaxis")
DEFAULTED = ("joint", "site")


def from_mjcf(path):
    """Read a MuJoCo XML file into a list of Transformations and groups for ``Robot(...)``."""
    path = os.fspath(path)
    root = _load(path, path)
    if root.tag != "mujoco":
        raise MJCFError(path, root.line, f"<{root.tag}>", "the root element of an MJCF file must "
                                                          "be <mujoco>")
    root = _Includes(os.path.dirname(os.path.abspath(path))).splice(root)
    return _Builder(path, root).build()


def _load(path, shown):
    try:
        with open(path, "rb") as handle:
            text = handle.read()
    except OSError as exc:
        raise MJCFError(shown, None, "file", f"cannot be read: {exc.strerror}") from None
    return parse_xml(text, shown, MJCFError)


class _Includes:
    """Replace every ``<include file=…>`` by the children of that file's root, recursively."""

    def __init__(self, folder):
        self.folder, self.active = folder, []

    def splice(self, element):
        children = []
        for child in element.children:
            if child.tag != "include":
                children.append(self.splice(child))
                continue
            name = child.attrib.get("file")
            if not name:
                raise MJCFError(child.path, child.line, "<include>", "has no file attribute")
            path = os.path.normpath(os.path.join(self.folder, name))
            if path in self.active:
                raise MJCFError(child.path, child.line, f"<include file={name!r}>",
                                "includes itself")
            self.active.append(path)
            included = _load(path, path)
            children.extend(self.splice(c) for c in included.children)
            self.active.pop()
        element.children = children
        return element


def _describe(element):
    name = element.attrib.get("name")
    return f"<{element.tag} name={name!r}>" if name is not None else f"<{element.tag}>"


class _Builder:
    def __init__(self, path, root):
        self.path, self.root = path, root
        compiler = root.find("compiler")
        attrib = compiler.attrib if compiler is not None else {}
        angle = attrib.get("angle", "degree")
        if angle not in ("degree", "radian"):
            self.fail(compiler, f"angle={angle!r} is not 'degree' or 'radian'")
        self.angle = math.pi / 180.0 if angle == "degree" else 1.0
        self.eulerseq = attrib.get("eulerseq", "xyz")
        if len(self.eulerseq) != 3 or any(c not in "xyzXYZ" for c in self.eulerseq):
            self.fail(compiler, f"eulerseq={self.eulerseq!r} is not three of x, y, z, X, Y, Z")
        self.autolimits = attrib.get("autolimits", "true") == "true"
        self.defaults = {}
        for default in root.findall("default"):
            self.read_defaults(default, "main", {})
        self.objects, self.joint_names = [], set()
        self.taken = {"world"}       # frame names: every body's and site's, reserved first
        self.reserve(root)

    def reserve(self, element):
        stack = [element]
        while stack:
            current = stack.pop()
            for child in current.children:
                if child.tag in ("body", "site") and "name" in child.attrib:
                    if child.attrib["name"] in self.taken:
                        self.fail(child, f"the name {child.attrib['name']!r} names another body "
                                         f"or site; tripgen names frames by both, so they must "
                                         f"differ")
                    self.taken.add(child.attrib["name"])
                stack.append(child)

    def fail(self, element, message):
        raise MJCFError(element.path, element.line, _describe(element), message)

    # --- default classes ---------------------------------------------------------------------
    def read_defaults(self, element, name, inherited):
        name = element.attrib.get("class", name)
        own = {tag: dict(inherited.get(tag, {})) for tag in DEFAULTED}
        for child in element.children:
            if child.tag in DEFAULTED:
                own[child.tag].update(child.attrib)
        self.defaults[name] = own
        for child in element.findall("default"):
            if "class" not in child.attrib:
                self.fail(child, "a nested <default> needs a class attribute")
            self.read_defaults(child, child.attrib["class"], own)

    def attributes(self, element, childclass):
        """The element's attributes over those of its default class."""
        name = element.attrib.get("class", childclass)
        if name not in self.defaults:
            if name == "main":
                return dict(element.attrib)
            self.fail(element, f"class={name!r} is not a <default> class of this file")
        return {**self.defaults[name].get(element.tag, {}), **element.attrib}

    # --- numbers and poses -------------------------------------------------------------------
    def numbers(self, element, attrib, key, count, default=None):
        if key not in attrib:
            return None if default is None else list(default)
        parts = attrib[key].split()
        if len(parts) != count or not all(NUMBER.fullmatch(p) for p in parts):
            self.fail(element, f"{key}={attrib[key]!r} must be {count} numbers")
        values = [float(p) for p in parts]
        if not all(math.isfinite(v) for v in values):
            self.fail(element, f"{key}={attrib[key]!r} must be finite")
        return values

    def pose(self, element, attrib):
        """4×4 pose of ``element`` in its parent (pos and its one orientation)."""
        given = [k for k in ORIENTATIONS if k in attrib]
        if len(given) > 1:
            self.fail(element, f"has several orientations {given}; MuJoCo allows one")
        rotation = np.eye(3)
        if given:
            rotation = self.rotation(element, attrib, given[0])
        pose = np.eye(4)
        pose[:3, :3] = rotation
        pose[:3, 3] = self.numbers(element, attrib, "pos", 3, (0.0, 0.0, 0.0))
        return pose

    def rotation(self, element, attrib, key):
        if key == "quat":
            w, x, y, z = self.numbers(element, attrib, key, 4)
            norm = math.sqrt(w * w + x * x + y * y + z * z)
            if norm < 1e-12:
                self.fail(element, f"quat={attrib[key]!r} has no direction")
            w, x, y, z = w / norm, x / norm, y / norm, z / norm
            return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                             [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                             [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])
        if key == "axisangle":
            values = self.numbers(element, attrib, key, 4)
            return _axis_rotation(self.unit(element, key, values[:3]), values[3] * self.angle)
        if key == "euler":
            angles = [a * self.angle for a in self.numbers(element, attrib, key, 3)]
            rotation = np.eye(3)
            for axis, angle in zip(self.eulerseq, angles):
                turn = _axis_rotation(np.eye(3)["xyz".index(axis.lower())], angle)
                rotation = rotation @ turn if axis.islower() else turn @ rotation
            return rotation
        if key == "xyaxes":
            values = self.numbers(element, attrib, key, 6)
            x = self.unit(element, key, values[:3])
            y = np.array(values[3:]) - x * float(np.dot(x, values[3:]))
            y = self.unit(element, key, y)
            return np.column_stack([x, y, np.cross(x, y)])
        z = self.unit(element, key, self.numbers(element, attrib, key, 3))
        return _align_z_to(z)

    def unit(self, element, key, vector):
        vector = np.asarray(vector, dtype=float)
        norm = float(np.linalg.norm(vector))
        if norm < 1e-12:
            self.fail(element, f"{key} has a zero-length direction")
        return vector / norm

    # --- the tree ------------------------------------------------------------------------------
    def name(self, element, default):
        """A body's or site's frame name (reserved already) and whether it is internal."""
        name = element.attrib.get("name")
        return (self.fresh(default), True) if name is None else (name, False)

    def fresh(self, base):
        name, n = base, 2
        while name in self.taken:
            name, n = f"{base}_{n}", n + 1
        self.taken.add(name)
        return name

    def frame(self, name, pose, parent, element, internal=False, keep=True):
        rx, ry, rz = matrix_to_euler_xyz(pose[:3, :3])
        t = Transformation(name, {"tx": float(pose[0, 3]), "ty": float(pose[1, 3]),
                                  "tz": float(pose[2, 3]), "rx": float(rx), "ry": float(ry),
                                  "rz": float(rz)}, parent=parent)
        t.source, t.internal = f"{element.path}:{element.line}: {_describe(element)}", internal
        if keep:
            self.objects.append(t)
        return t

    def build(self):
        world = self.root.find("worldbody")
        if world is None:
            raise MJCFError(self.path, self.root.line, "<mujoco>", "has no <worldbody>")
        base = Transformation("world", {})
        base.source = f"{world.path}:{world.line}: <worldbody>"
        self.objects.append(base)
        self.children(world, base, np.eye(4), "main")
        return self.objects

    def children(self, element, parent, offset, childclass):
        """Bodies, sites and frames below ``element``, posed by ``offset`` from ``parent``."""
        for child in element.children:
            if child.tag == "body":
                self.body(child, parent, offset, childclass)
            elif child.tag == "site":
                attrib = self.attributes(child, childclass)
                name, internal = self.name(child, "site")
                self.frame(name, offset @ self.pose(child, attrib), parent, child, internal)
            elif child.tag == "frame":
                self.children(child, parent, offset @ self.pose(child, child.attrib),
                              child.attrib.get("childclass", childclass))
            elif child.tag in ("freejoint",) or (child.tag == "joint" and element.tag != "body"):
                self.fail(child, "a free joint floats the body: tripgen models mechanisms fixed "
                                 "to the world; remove it or fix the base")

    def body(self, element, parent, offset, childclass):
        childclass = element.attrib.get("childclass", childclass)
        name, internal = self.name(element, "body")
        pose = offset @ self.pose(element, element.attrib)
        joints = [c for c in element.children if c.tag in ("joint", "freejoint")]
        if not joints:
            frame = self.frame(name, pose, parent, element, internal)
        else:
            frame = self.frame(self.fresh(f"{name}_pose"), pose, parent, element, True)
            for k, joint in enumerate(joints):
                last = k == len(joints) - 1
                frame = self.joint(joint, self.attributes(joint, childclass), frame,
                                   name if last else None, internal)
        self.children(element, frame, np.eye(4), childclass)

    def joint(self, element, attrib, parent, body_name, body_internal):
        kind = "free" if element.tag == "freejoint" else attrib.get("type", "hinge")
        if kind == "free":
            self.fail(element, "a free joint floats the body: tripgen models mechanisms fixed "
                               "to the world; remove it or fix the base")
        if kind == "ball":
            self.fail(element, "ball joints are not read yet; write the joint as three hinges")
        if kind not in ("hinge", "slide"):
            self.fail(element, f"type={kind!r} is not a MuJoCo joint type")
        name = element.attrib.get("name")
        if name is None:
            self.fail(element, "has no name; tripgen names the actuated coordinate after it")
        if name in self.joint_names:
            self.fail(element, f"the joint name {name!r} is used twice")
        self.joint_names.add(name)
        axis = self.unit(element, "axis", self.numbers(element, attrib, "axis", 3, (0, 0, 1)))
        position = np.array(self.numbers(element, attrib, "pos", 3, (0, 0, 0)))
        hinge = kind == "hinge"
        scale = self.angle if hinge else 1.0
        ref = self.numbers(element, attrib, "ref", 1, (0.0,))[0] * scale
        limited = attrib.get("limited", "auto")
        if limited not in ("true", "false", "auto"):
            self.fail(element, f"limited={limited!r} is not true, false or auto")
        bounds = (-math.inf, math.inf)
        if limited == "true" or (limited == "auto" and self.autolimits and "range" in attrib):
            if "range" not in attrib:
                self.fail(element, "limited='true' needs a range")
            lower, upper = (v * scale for v in self.numbers(element, attrib, "range", 2))
            if lower > upper:
                self.fail(element, f"range={attrib['range']!r}: the lower end is above the upper")
            bounds = (lower, upper)
        # the motion about (or along) z after turning z onto the axis at the joint's position:
        # pre = Trans(pos)·A·(−ref), motion, post = Aᵀ·Trans(−pos)
        align = np.eye(4)
        align[:3, :3] = _align_z_to(axis)
        at, back = np.eye(4), np.eye(4)
        at[:3, 3], back[:3, 3] = position, -position
        undo_ref = np.eye(4)
        if hinge:
            undo_ref[:3, :3] = _axis_rotation(np.array([0.0, 0.0, 1.0]), -ref)
        else:
            undo_ref[2, 3] = -ref
        key = "rz" if hinge else "tz"
        try:
            pre = self.frame(self.fresh(f"{name}_origin"), at @ align @ undo_ref, parent,
                             element, True, keep=False)
            motion = Transformation(self.fresh(f"{name}_motion"), {key: 0.0}, [key], parent=pre,
                                    limits={key: bounds})
            motion.source, motion.internal = pre.source, True
            post_name = body_name if body_name is not None else self.fresh(f"{name}_end")
            post = self.frame(post_name, _inverse(align) @ back, motion, element,
                              body_internal if body_name is not None else True, keep=False)
        except ModelError as exc:
            self.fail(element, str(exc))
        group = OpenKinematicGroup(self.fresh(f"{name}_joint"), [pre, motion, post],
                                   parent=parent, actuated_names={(motion.get_name(), key): name},
                                   actuated_limits={name: bounds})
        group.source, group.internal = pre.source, True
        self.objects.append(group)
        return post


def _inverse(pose):
    out = np.eye(4)
    out[:3, :3] = pose[:3, :3].T
    out[:3, 3] = -pose[:3, :3].T @ pose[:3, 3]
    return out


def _axis_rotation(axis, angle):
    axis = np.asarray(axis, dtype=float)
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + math.sin(angle) * k + (1 - math.cos(angle)) * (k @ k)


def _align_z_to(axis):
    """The shortest rotation that turns z onto the unit ``axis`` (MuJoCo's zaxis rule)."""
    z = np.array([0.0, 0.0, 1.0])
    c = float(axis @ z)
    if c > 1 - 1e-15:
        return np.eye(3)
    if c < -1 + 1e-15:
        return np.diag([1.0, -1.0, -1.0])
    v = np.cross(z, axis)
    return _axis_rotation(v / np.linalg.norm(v), math.atan2(np.linalg.norm(v), c))
