"""URDF import: the only module that knows XML.

``from_urdf(path)`` returns a list of model objects for ``Robot(...)``:

* the root link is a static identity Transformation named after it;
* a fixed joint is a static Transformation named after its child link;
* a revolute, continuous or prismatic joint is an OpenKinematicGroup whose one actuated
  coordinate carries the joint's name.  Its chain is an internal frame for the joint's
  ``<origin>`` and then the child link's frame.  For an axis other than +x, +y or +z the chain
  rotates the axis onto z: the origin frame (origin·A), an internal motion frame (the motion about
  or along z) and the child link ``Aᵀ``, where ``A`` maps z onto the axis;
* a ``<mimic>`` joint is a MimicGroup following its master joint (mimics of mimics are composed).

Links and joints are separate namespaces in URDF (a joint may share its link's name), so only
links name frames.  Groups and internal frames get names no link has (``<joint>``, else
``<joint>_joint``; ``<joint>_origin``, ``<joint>_motion``; a number appended while a name is
taken), are marked ``internal`` and carry a ``source`` naming the file, line and element, which
every later error uses instead of the internal name.

Every link is a frame under its own name.  Actuated coordinates come in the kinematic tree's
depth-first order, children in file order.  URDF's ``rpy`` is ``Rz(yaw)·Ry(pitch)·Rx(roll)``; it
is converted to the Transformation convention ``Rx·Ry·Rz``.  ``<limit>`` gives the bounds of
revolute and prismatic joints (a missing ``lower`` or ``upper`` is unbounded rather than URDF's
default 0, which would freeze the joint); continuous joints are unbounded.

Errors are :class:`tripgen.errors.URDFError` naming the file, line, element and name.
"""
import contextlib
import io
import math
import os
import re

import numpy as np

from ..errors import ModelError, URDFError, URDFSyntaxError
from . import xacro_guard
from ..frames import align_z_to, rpy_matrix, transformation_values
from ..model.group import MimicGroup, OpenKinematicGroup
from ..model.transformation import Transformation
from .xmltree import parse_xml

MOVABLE = ("revolute", "continuous", "prismatic")
# a number as XML Schema's xs:double writes it (what URDF means): no '_' digit separators, no
# hexadecimal, no 'nan' — Python's float() accepts all of those
NUMBER = re.compile(r"[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?|[+-]?(inf|INF|infinity)\Z")
UNSUPPORTED = ("floating", "planar")


def _parse_xml(text, path):
    return parse_xml(text, path, URDFSyntaxError)


class _Reader:
    def __init__(self, path):
        self.path = path

    def fail(self, element, message):
        raise URDFError(self.path, element.line, self.describe(element), message)

    @staticmethod
    def describe(element):
        name = element.attrib.get("name")
        return f"<{element.tag} name={name!r}>" if name is not None else f"<{element.tag}>"

    def name(self, element):
        name = element.attrib.get("name")
        if not name:
            self.fail(element, "has no name attribute")
        return name

    def vector(self, element, attribute, default, owner):
        if element is None or attribute not in element.attrib:
            return list(default)
        text = element.attrib[attribute]
        parts = text.split()
        if len(parts) != 3:
            raise URDFError(self.path, element.line, f"{self.describe(owner)} <{element.tag}>",
                            f"{attribute}={text!r} must be three numbers")
        if not all(NUMBER.fullmatch(p) for p in parts):
            raise URDFError(self.path, element.line, f"{self.describe(owner)} <{element.tag}>",
                            f"{attribute}={text!r} is not numeric")
        values = [float(p) for p in parts]
        if not all(math.isfinite(v) for v in values):
            raise URDFError(self.path, element.line, f"{self.describe(owner)} <{element.tag}>",
                            f"{attribute}={text!r} must be finite")
        return values

    def number(self, element, attribute, owner, default=None):
        if attribute not in element.attrib:
            return default
        text = element.attrib[attribute].strip()
        if not NUMBER.fullmatch(text):
            raise URDFError(self.path, element.line, f"{self.describe(owner)} <{element.tag}>",
                            f"{attribute}={element.attrib[attribute]!r} is not a number")
        return float(text)


def from_urdf(path, args=None):
    """Read a URDF file into a list of Transformations and groups for ``Robot(...)``.

    A ``.xacro`` file (``robot.urdf.xacro``) is expanded first with the ``xacro`` package (the
    optional extra ``tripgen[xacro]``), ``args`` giving its ``xacro:arg`` values as
    ``{name: value}``; errors then name the file and the element, without a line (the expanded
    text's lines are not the file's).

    Raises URDFError (a ValueError) naming the file, line, element and name for malformed XML,
    missing or duplicate links and joints, several roots, cycles, floating or planar joints,
    non-numeric or wrong-length attributes, a zero axis and ``lower > upper``.
    """
    path = os.fspath(path)
    if path.lower().endswith(".xacro"):
        text, label = expand_xacro(path, args or {}), path
    else:
        if args:
            raise URDFError(path, None, "file", f"arguments {sorted(args)} are for .xacro files; "
                                                f"this is plain URDF")
        try:
            with open(path, "rb") as handle:
                text = handle.read()
        except OSError as exc:
            raise URDFError(path, None, "file", f"cannot be read: {exc.strerror}") from None
        label = path
    root = _parse_xml(text, label)
    if path.lower().endswith(".xacro"):
        _forget_lines(root)     # lines of the expanded text, which the user never sees
    return _Builder(label, root).build()


def _forget_lines(root):
    stack = [root]
    while stack:
        element = stack.pop()
        element.line = None
        stack.extend(element.children)


def expand_xacro(path, args):
    """The URDF text of the xacro file ``path`` with ``xacro:arg`` values ``args``. Expanding
    runs the file's expressions (kept from Python's internals:
    :mod:`tripgen.readers.xacro_guard`)."""
    try:
        import xacro
    except ImportError:
        raise URDFError(path, None, "file", "xacro models need the xacro package: pip install "
                                            "'tripgen[xacro]' (or pip install xacro)") from None
    if not os.path.isfile(path):
        raise URDFError(path, None, "file", "cannot be read: No such file or directory")
    chatter = io.StringIO()     # xacro writes its warnings to stderr; errors raise
    try:
        with contextlib.redirect_stderr(chatter), contextlib.redirect_stdout(chatter), \
                xacro_guard.guarded(xacro):
            document = xacro.process_file(path, mappings={str(k): str(v)
                                                          for k, v in args.items()})
    except Exception as exc:    # XacroException, XML errors, a missing include: the file's fault
        message = " ".join(str(exc).split()) or type(exc).__name__
        raise URDFError(path, None, "xacro", message) from None
    return document.toprettyxml(indent="  ").encode("utf-8")


class _Builder(_Reader):
    def __init__(self, path, root):
        super().__init__(path)
        if root.tag != "robot":
            self.fail(root, "the root element of a URDF file must be <robot>")
        self.root = root
        self.links = {}
        for link in root.findall("link"):
            name = self.name(link)
            if name in self.links:
                self.fail(link, f"duplicate link name (first defined on line "
                                f"{self.links[name].line})")
            self.links[name] = link
        if not self.links:
            self.fail(root, "has no <link>")
        self.joints, self.child_joint, self.children = {}, {}, {}
        for joint in root.findall("joint"):
            self._read_joint(joint)
        self.taken = set(self.links)     # names of frames and groups so far: every link's first

    def fresh(self, *candidates):
        """The first candidate name no link, frame or group has yet (numbered if all are)."""
        for name in candidates:
            if name not in self.taken:
                break
        else:
            base, n = candidates[-1], 2
            while f"{base}_{n}" in self.taken:
                n += 1
            name = f"{base}_{n}"
        self.taken.add(name)
        return name

    def where(self, element, suffix=""):
        return f"{self.at(element)}: {self.describe(element)}{suffix}"

    def at(self, element):
        return f"{self.path}:{element.line}" if element.line else self.path
    def _read_joint(self, joint):
        name = self.name(joint)
        if name in self.joints:
            self.fail(joint, f"duplicate joint name (first defined on line "
                             f"{self.joints[name].line})")
        kind = joint.attrib.get("type")
        if kind in UNSUPPORTED:
            self.fail(joint, f"type {kind!r} is not supported (tripgen models revolute, "
                             f"continuous, prismatic and fixed joints)")
        if kind not in MOVABLE + ("fixed",):
            self.fail(joint, f"unknown joint type {kind!r}")
        ends = {}
        for end in ("parent", "child"):
            element = joint.find(end)
            if element is None or not element.attrib.get("link"):
                self.fail(joint, f"has no <{end} link=...>")
            link = element.attrib["link"]
            if link not in self.links:
                self.fail(joint, f"{end} link {link!r} does not exist")
            ends[end] = link
        if ends["parent"] == ends["child"]:
            self.fail(joint, f"joins link {ends['parent']!r} to itself")
        if ends["child"] in self.child_joint:
            other = self.child_joint[ends["child"]]
            self.fail(joint, f"link {ends['child']!r} is already the child of joint "
                             f"{other.attrib['name']!r} (line {other.line}); a URDF is a tree")
        self.joints[name] = joint
        self.child_joint[ends["child"]] = joint
        self.children.setdefault(ends["parent"], []).append((joint, ends["child"]))

    def cycle_through(self, link):
        """The joints of the cycle that following parents from ``link`` runs into."""
        seen, order = {}, []
        while link not in seen:
            seen[link] = len(order)
            joint = self.child_joint[link]
            order.append(joint)
            link = joint.find("parent").attrib["link"]
        cycle = order[seen[link]:]
        return cycle, ", ".join(self.describe(j) for j in cycle)

    def build(self):
        roots = [n for n in self.links if n not in self.child_joint]
        if len(roots) != 1:
            if not roots:
                cycle, names = self.cycle_through(next(iter(self.links)))
                self.fail(cycle[0], f"the joints {names} form a cycle: a URDF robot has one "
                                    f"root link and is a tree")
            self.fail(self.root, f"has several root links {roots}; a URDF robot is one tree")
        objects = [Transformation(roots[0], {})]
        objects[0].source = self.where(self.links[roots[0]])
        frame_of = {roots[0]: objects[0]}
        order = []
        stack = [roots[0]]
        while stack:
            link = stack.pop()
            order.append(link)
            for joint, child in reversed(self.children.get(link, [])):
                stack.append(child)
        reached = set(order)
        unreached = [n for n in self.links if n not in reached]
        if unreached:
            cycle, names = self.cycle_through(unreached[0])
            self.fail(cycle[0], f"the joints {names} form a cycle not connected to the root link "
                                f"{roots[0]!r}")
        for link in order[1:]:
            joint = self.child_joint[link]
            try:
                objects.append(self._joint_object(joint, link, frame_of))
            except URDFError:
                raise
            except ModelError as exc:   # the model's own check, in the joint's words
                raise URDFError(self.path, joint.line, self.describe(joint), str(exc)) from None
        return objects

    def _joint_object(self, joint, child, frame_of):
        name = joint.attrib["name"]
        kind = joint.attrib["type"]
        parent = frame_of[joint.find("parent").attrib["link"]]
        origin = joint.find("origin")
        xyz = self.vector(origin, "xyz", (0, 0, 0), joint)
        rpy = self.vector(origin, "rpy", (0, 0, 0), joint)
        rotation = rpy_matrix(*rpy)
        origin_source = f"{self.at(origin or joint)}: {self.describe(joint)} <origin>"
        if kind == "fixed":
            frame_of[child] = Transformation(child, transformation_values(rotation, xyz), parent=parent)
            frame_of[child].source = origin_source
            return frame_of[child]
        axis_element = joint.find("axis")
        axis = np.array(self.vector(axis_element, "xyz", (1, 0, 0), joint), dtype=float)
        norm = np.linalg.norm(axis)
        if norm < 1e-12:
            raise URDFError(self.path, axis_element.line, f"{self.describe(joint)} <axis>",
                            f"xyz={axis_element.attrib['xyz']!r} has zero length")
        axis = axis / norm
        lower, upper = self._limits(joint, kind)
        chain = self._motion_chain(name, child, kind, axis, rotation, xyz, parent, (lower, upper))
        chain[0].source = origin_source
        for t in chain[1:]:
            t.source = self.where(joint)
        frame_of[child] = chain[-1]
        group_name = self.fresh(name, f"{name}_joint")
        mimic = joint.find("mimic")
        if mimic is not None:
            master, multiplier, offset = self._resolve_mimic(joint)
            group = MimicGroup(group_name, chain, master, multiplier, offset, parent=parent)
        else:
            motion = next(t for t in chain if t.state_variables)
            group = OpenKinematicGroup(group_name, chain, parent=parent,
                                       actuated_names={(motion.get_name(),
                                                        motion.state_variables[0]): name},
                                       actuated_limits={name: (lower, upper)})
        group.source, group.internal = self.where(joint), True
        return group

    def _motion_chain(self, name, child, kind, axis, rotation, xyz, parent, limits):
        prefix = "t" if kind == "prismatic" else "r"
        basis = [i for i in range(3) if axis[i] == 1.0]
        if basis:
            key = prefix + "xyz"[basis[0]]
            origin = Transformation(self.fresh(f"{name}_origin"), transformation_values(rotation, xyz),
                                    parent=parent)
            motion = Transformation(child, {key: 0.0}, [key], parent=origin,
                                    limits={key: limits})
            origin.internal = True
            return [origin, motion]
        align = align_z_to(axis)
        key = prefix + "z"
        origin = Transformation(self.fresh(f"{name}_origin"), transformation_values(rotation @ align, xyz),
                                parent=parent)
        motion = Transformation(self.fresh(f"{name}_motion"), {key: 0.0}, [key], parent=origin,
                                limits={key: limits})
        back = Transformation(child, transformation_values(align.T, (0.0, 0.0, 0.0)), parent=motion)
        origin.internal = motion.internal = True
        return [origin, motion, back]

    def _limits(self, joint, kind):
        if kind == "continuous":
            return -math.inf, math.inf
        limit = joint.find("limit")
        if limit is None:
            return -math.inf, math.inf
        lower = self.number(limit, "lower", joint, -math.inf)
        upper = self.number(limit, "upper", joint, math.inf)
        if lower == math.inf or upper == -math.inf:
            raise URDFError(self.path, limit.line, f"{self.describe(joint)} <limit>",
                            f"lower={lower} / upper={upper}: a lower limit of +inf or an upper "
                            f"limit of -inf leaves the joint no value")
        if lower > upper:
            raise URDFError(self.path, limit.line, f"{self.describe(joint)} <limit>",
                            f"lower={lower} is greater than upper={upper}")
        return lower, upper

    def _resolve_mimic(self, joint):
        multiplier, offset, seen = 1.0, 0.0, [joint.attrib["name"]]
        current = joint
        while True:
            mimic = current.find("mimic")
            if mimic is None:
                return current.attrib["name"], multiplier, offset
            master = mimic.attrib.get("joint")
            if not master or master not in self.joints:
                raise URDFError(self.path, mimic.line, f"{self.describe(current)} <mimic>",
                                f"joint={master!r} is not a joint of this file")
            if master in seen:
                raise URDFError(self.path, mimic.line, f"{self.describe(current)} <mimic>",
                                f"mimic joints {seen} follow each other in a cycle")
            if self.joints[master].attrib.get("type") not in MOVABLE:
                raise URDFError(self.path, mimic.line, f"{self.describe(current)} <mimic>",
                                f"follows {master!r}, which is not a movable joint")
            m = self.number(mimic, "multiplier", current, 1.0)
            o = self.number(mimic, "offset", current, 0.0)
            if not (math.isfinite(m) and math.isfinite(o)):
                raise URDFError(self.path, mimic.line, f"{self.describe(current)} <mimic>",
                                "multiplier and offset must be finite")
            # value = m_cur * master + o_cur, master = m_next * next + o_next, composed
            offset = multiplier * o + offset
            multiplier = multiplier * m
            seen.append(master)
            current = self.joints[master]
