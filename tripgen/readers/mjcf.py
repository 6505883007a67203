"""MuJoCo models (MJCF): ``from_mjcf(path)`` returns the objects for ``Robot(...)``.

What is read, with MuJoCo's meaning:

* ``<worldbody>`` is the base frame ``world``; every ``<body>`` is a frame under its name (an
  unnamed one gets an internal name), every ``<site>`` a fixed frame under its name — both are
  end effectors (a site's ``fromto`` poses it between the ends, z pointing from "to" to
  "from", as MuJoCo does).  ``<frame>`` elements compose their pose into their children, joints
  included.  Several ``<worldbody>`` and ``<compiler>`` elements are merged.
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
* ``<default>`` classes (nested, ``class=`` and ``childclass=``) for joints and sites (an
  element's own orientation replaces its default's), and ``<include file>`` (looked up beside
  the including file, then beside the main file), spliced in place.

Geoms, lights, cameras, inertia and everything outside ``<worldbody>`` (actuators, sensors) do
not change kinematics and are ignored; elements that make bodies (``composite``, ``flexcomp``,
``replicate``, ``attach``) and unknown elements in a body are errors.
Errors are :class:`tripgen.errors.MJCFError` naming the file, line and element.
"""
import math
import os

import numpy as np

from ..errors import MJCFError, MJCFSyntaxError, ModelError
from ..frames import align_z_to, axis_rotation, rigid_inverse, transformation_values
from ..model.group import OpenKinematicGroup
from ..model.transformation import Transformation
from .urdf import NUMBER
from ..utility import quat_rotation_matrix
from .xmltree import parse_xml

ORIENTATIONS = ("quat", "axisangle", "euler", "xyaxes", "zaxis")
# elements of a body that do not change its kinematics
# (composite, flexcomp, replicate and attach make bodies: they are errors, not ignored)
IGNORED = frozenset({"geom", "inertial", "light", "camera", "plugin"})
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
    return parse_xml(text, shown, MJCFSyntaxError)


class _Includes:
    """Replace every ``<include file=…>`` by the children of that file's root, recursively (a
    path is looked up beside the including file, then beside the main file, as MuJoCo does)."""

    def __init__(self, folder):
        self.folder = folder

    def splice(self, root):
        stack = [(root, ())]
        while stack:
            element, active = stack.pop()
            children = []
            for child in element.children:
                if child.tag != "include":
                    children.append(child)
                    stack.append((child, active))
                    continue
                included, path = self.load(child, active)
                # the included file's children take the include's place; their own includes too
                pending = [(node, active + (path,)) for node in included.children]
                while pending:
                    node, chain = pending.pop(0)
                    if node.tag == "include":
                        inner, inner_path = self.load(node, chain)
                        pending[0:0] = [(n, chain + (inner_path,)) for n in inner.children]
                        continue
                    children.append(node)
                    stack.append((node, chain))
            element.children = children
        return root

    def load(self, child, active):
        name = child.attrib.get("file")
        if not name:
            raise MJCFError(child.path, child.line, "<include>", "has no file attribute")
        candidates = [os.path.join(os.path.dirname(os.path.abspath(child.path)), name),
                      os.path.join(self.folder, name)]
        path = next((os.path.normpath(c) for c in candidates if os.path.isfile(c)), None)
        where = f"<include file={name!r}>"
        if path is None:
            raise MJCFError(child.path, child.line, where, "no such file beside this file or "
                                                           "the main file")
        if path in active:
            raise MJCFError(child.path, child.line, where, "includes itself")
        included = _load(path, path)
        if included.tag != "mujoco":
            raise MJCFError(child.path, child.line, where, f"{path} is not an MJCF file (its "
                                                           f"root is <{included.tag}>)")
        return included, path


def _describe(element):
    name = element.attrib.get("name")
    return f"<{element.tag} name={name!r}>" if name is not None else f"<{element.tag}>"


class _Builder:
    def __init__(self, path, root):
        self.path, self.root = path, root
        compilers = root.findall("compiler")
        compiler = compilers[-1] if compilers else root
        attrib = {k: v for c in compilers for k, v in c.attrib.items()}
        angle = attrib.get("angle", "degree")
        if angle not in ("degree", "radian"):
            self.fail(compiler, f"angle={angle!r} is not 'degree' or 'radian'")
        self.angle = math.pi / 180.0 if angle == "degree" else 1.0
        self.eulerseq = attrib.get("eulerseq", "xyz")
        if len(self.eulerseq) != 3 or any(c not in "xyzXYZ" for c in self.eulerseq):
            self.fail(compiler, f"eulerseq={self.eulerseq!r} is not three of x, y, z, X, Y, Z")
        autolimits = attrib.get("autolimits", "true")
        if autolimits not in ("true", "false"):
            self.fail(compiler, f"autolimits={autolimits!r} is not true or false")
        self.autolimits = autolimits == "true"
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
        inherited = dict(self.defaults[name].get(element.tag, {}))
        if any(k in element.attrib for k in ORIENTATIONS + ("fromto",)):
            for key in ORIENTATIONS + ("fromto",):    # the element's own orientation wins
                inherited.pop(key, None)
        return {**inherited, **element.attrib}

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
            return np.asarray(quat_rotation_matrix(w, x, y, z), dtype=float)
        if key == "axisangle":
            values = self.numbers(element, attrib, key, 4)
            return axis_rotation(self.unit(element, key, values[:3]), values[3] * self.angle)
        if key == "euler":
            angles = [a * self.angle for a in self.numbers(element, attrib, key, 3)]
            rotation = np.eye(3)
            for axis, angle in zip(self.eulerseq, angles):
                turn = axis_rotation(np.eye(3)["xyz".index(axis.lower())], angle)
                rotation = rotation @ turn if axis.islower() else turn @ rotation
            return rotation
        if key == "xyaxes":
            values = self.numbers(element, attrib, key, 6)
            x = self.unit(element, key, values[:3])
            y = np.array(values[3:]) - x * float(np.dot(x, values[3:]))
            y = self.unit(element, key, y)
            return np.column_stack([x, y, np.cross(x, y)])
        z = self.unit(element, key, self.numbers(element, attrib, key, 3))
        return align_z_to(z)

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
        if name == "":
            self.fail(element, "has an empty name")
        return (self.fresh(default), True) if name is None else (name, False)

    def fresh(self, base):
        name, n = base, 2
        while name in self.taken:
            name, n = f"{base}_{n}", n + 1
        self.taken.add(name)
        return name

    def frame(self, name, pose, parent, element, internal=False, keep=True):
        t = Transformation(name, transformation_values(pose[:3, :3], pose[:3, 3]), parent=parent)
        t.source, t.internal = f"{element.path}:{element.line}: {_describe(element)}", internal
        if keep:
            self.objects.append(t)
        return t

    def build(self):
        worlds = self.root.findall("worldbody")
        if not worlds:
            raise MJCFError(self.path, self.root.line, "<mujoco>", "has no <worldbody>")
        base = Transformation("world", {})
        base.source = f"{worlds[0].path}:{worlds[0].line}: <worldbody>"
        self.objects.append(base)
        # depth first with an explicit stack (models may nest deeply); several <worldbody>
        # elements (a scene file and an included robot) are one world, as in MuJoCo
        stack = [(child, base, np.eye(4), "main", False) for world in reversed(worlds)
                 for child in reversed(world.children)]
        while stack:
            stack.extend(reversed(self.element(*stack.pop())))
        return self.objects

    def element(self, element, parent, offset, childclass, in_body):
        """Model one element below a body (or the world); returns the children still to visit
        as ``(element, parent frame, offset from it, childclass, in a body)``."""
        tag = element.tag
        if tag == "body":
            return self.body(element, parent, offset, childclass)
        if tag == "site":
            attrib = self.attributes(element, childclass)
            name, internal = self.name(element, "site")
            self.frame(name, offset @ self.site_pose(element, attrib), parent, element, internal)
            return []
        if tag == "frame":
            pose = offset @ self.pose(element, element.attrib)
            inner = element.attrib.get("childclass", childclass)
            # a body has read the joints of its frames already
            return [(c, parent, pose, inner, in_body) for c in element.children
                    if not (in_body and c.tag in ("joint", "freejoint"))]
        if tag in ("joint", "freejoint"):
            if tag == "freejoint" or element.attrib.get("type") == "free":
                self.fail(element, "a free joint floats the body: tripgen models mechanisms "
                                   "fixed to the world; remove it or fix the base")
            self.fail(element, "a joint belongs in a <body>")
        if tag in IGNORED:
            return []
        self.fail(element, f"<{tag}> is not an element tripgen reads in a body "
                           f"(bodies, joints, sites, frames; {', '.join(sorted(IGNORED))} are "
                           f"ignored)")

    def site_pose(self, element, attrib):
        if "fromto" not in attrib:
            return self.pose(element, attrib)
        ends = self.numbers(element, attrib, "fromto", 6)
        start, stop = np.array(ends[:3]), np.array(ends[3:])
        pose = np.eye(4)          # as MuJoCo: centred between the ends, z from "to" to "from"
        pose[:3, :3] = align_z_to(self.unit(element, "fromto", start - stop))
        pose[:3, 3] = 0.5 * (start + stop)
        return pose

    def body(self, element, parent, offset, childclass):
        childclass = element.attrib.get("childclass", childclass)
        name, internal = self.name(element, "body")
        pose = offset @ self.pose(element, element.attrib)
        # the body's joints, also those inside its <frame> elements (posed by them)
        joints, pending = [], [(c, np.eye(4), childclass) for c in element.children]
        while pending:
            child, frame_pose, joint_class = pending.pop(0)
            if child.tag in ("joint", "freejoint"):
                joints.append((child, frame_pose, joint_class))
            elif child.tag == "frame":
                inner = frame_pose @ self.pose(child, child.attrib)
                pending[0:0] = [(c, inner, child.attrib.get("childclass", joint_class))
                                for c in child.children if c.tag in ("joint", "freejoint",
                                                                     "frame")]
        if not joints:
            frame = self.frame(name, pose, parent, element, internal)
        else:
            frame = self.frame(self.fresh(f"{name}_pose"), pose, parent, element, True)
            for k, (joint, frame_pose, joint_class) in enumerate(joints):
                last = k == len(joints) - 1
                frame = self.joint(joint, self.attributes(joint, joint_class), frame,
                                   name if last else None, internal, frame_pose)
        return [(c, frame, np.eye(4), childclass, True) for c in element.children
                if c.tag not in ("joint", "freejoint")]

    def joint(self, element, attrib, parent, body_name, body_internal, frame_pose):
        kind = "free" if element.tag == "freejoint" else attrib.get("type", "hinge")
        if kind == "free":
            self.fail(element, "a free joint floats the body: tripgen models mechanisms fixed "
                               "to the world; remove it or fix the base")
        if kind == "ball":
            self.fail(element, "ball joints are not read yet; write the joint as three hinges")
        if kind not in ("hinge", "slide"):
            self.fail(element, f"type={kind!r} is not a MuJoCo joint type")
        name = element.attrib.get("name")
        if not name:
            self.fail(element, "has no name; tripgen names the actuated coordinate after it")
        if name in self.joint_names:
            self.fail(element, f"the joint name {name!r} is used twice")
        self.joint_names.add(name)
        axis = self.unit(element, "axis", self.numbers(element, attrib, "axis", 3, (0, 0, 1)))
        position = np.array(self.numbers(element, attrib, "pos", 3, (0, 0, 0)))
        axis = frame_pose[:3, :3] @ axis                     # a joint in a <frame>: its pose
        position = frame_pose[:3, :3] @ position + frame_pose[:3, 3]
        hinge = kind == "hinge"
        scale = self.angle if hinge else 1.0
        ref = self.numbers(element, attrib, "ref", 1, (0.0,))[0] * scale
        limited = attrib.get("limited", "auto")
        if limited not in ("true", "false", "auto"):
            self.fail(element, f"limited={limited!r} is not true, false or auto")
        bounds = (-math.inf, math.inf)
        if limited == "auto" and not self.autolimits and "range" in attrib:
            self.fail(element, "has a range but no limited attribute, which MuJoCo rejects "
                               "with autolimits='false'")
        if limited == "true" or (limited == "auto" and "range" in attrib):
            if "range" not in attrib:
                self.fail(element, "limited='true' needs a range")
            lower, upper = (v * scale for v in self.numbers(element, attrib, "range", 2))
            if lower > upper:
                self.fail(element, f"range={attrib['range']!r}: the lower end is above the upper")
            bounds = (lower, upper)
        # the motion about (or along) z after turning z onto the axis at the joint's position:
        # pre = Trans(pos)·A·(−ref), motion, post = Aᵀ·Trans(−pos)
        align = np.eye(4)
        align[:3, :3] = align_z_to(axis)
        at, back = np.eye(4), np.eye(4)
        at[:3, 3], back[:3, 3] = position, -position
        undo_ref = np.eye(4)
        if hinge:
            undo_ref[:3, :3] = axis_rotation(np.array([0.0, 0.0, 1.0]), -ref)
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
            post = self.frame(post_name, rigid_inverse(align) @ back, motion, element,
                              body_internal if body_name is not None else True, keep=False)
        except ModelError as exc:
            self.fail(element, str(exc))
        group = OpenKinematicGroup(self.fresh(f"{name}_joint"), [pre, motion, post],
                                   parent=parent, actuated_names={(motion.get_name(), key): name},
                                   actuated_limits={name: bounds})
        group.source, group.internal = pre.source, True
        self.objects.append(group)
        return post
