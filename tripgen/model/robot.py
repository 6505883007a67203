"""Robot: a tree of KinematicGroups, and forward kinematics.

Building a Robot copies every Transformation and KinematicGroup it is given, so two robots built
from the same objects never share state and the caller's objects are never modified.  Plain
Transformations become trivial groups whose actuated coordinates are named ``NAME_KEY``.

Model order — the order of ``get_actuated_state()``, of the virtual coordinates and of generated
``q`` arrays — is depth-first over the tree of groups, roots and children in the order given.
"""
import copy
import difflib

import numpy as np

from ..errors import ModelError, ModelKeyError
from . import backend
from .group import KinematicGroup, OpenKinematicGroup
from .transformation import Transformation


class Robot:
    """The kinematic model of a robot.

    Args:
        kinematic_chain: KinematicGroups and Transformations that make up the robot.

    Raises:
        KeyError: "More than one robot actuator has the same name! Please give each actuator a
            unique name" for duplicate actuated names; duplicate transformation or group names.
        ValueError: a parent that is not part of the robot, or parents that form a cycle.
    """

    def __init__(self, kinematic_chain):
        if not isinstance(kinematic_chain, (list, tuple)) or not kinematic_chain:
            raise ModelError("Robot: kinematic_chain must be a non-empty list of "
                             "Transformations and KinematicGroups")
        for item in kinematic_chain:
            if not isinstance(item, (Transformation, KinematicGroup)):
                raise ModelError(f"Robot: {item!r} is neither a Transformation nor a "
                                 f"KinematicGroup")
        items = _copy_items(list(kinematic_chain))
        self._groups = self._collect_groups(items)
        self._build_tree()
        self._check_actuated_names()
        self._paths = {}
        self._kernels = None
        self._propagate_mimics()

    # --- construction ---------------------------------------------------------------------------
    def _collect_groups(self, items):
        groups, owner_of = [], {}
        for item in items:
            if isinstance(item, KinematicGroup):
                groups.append(item)
                for t in item.get_virtual_chain():
                    if id(t) in owner_of:
                        raise ModelError(f"Robot: transformation {t.get_name()!r} is in the "
                                         f"virtual chains of both {owner_of[id(t)].get_name()!r} "
                                         f"and {item.get_name()!r}")
                    owner_of[id(t)] = item
        for item in items:
            if isinstance(item, Transformation) and id(item) not in owner_of:
                group = OpenKinematicGroup(item.get_name(), [item])
                group.internal = item.internal      # an importer's internal frame stays internal
                group.children = item.children      # TriP: the group of a frame has its children
                owner_of[id(item)] = group
                groups.append(group)
        self._owner_of = owner_of
        return groups

    def _build_tree(self):
        frames, names = {}, {}
        for group in self._groups:
            for t in group.get_virtual_chain():
                if t.get_name() in frames:
                    raise ModelKeyError(f"Robot: there are several transformations named "
                                        f"{t.get_name()!r}; every joint needs a unique name")
                frames[t.get_name()] = (t, group)
        for group in self._groups:
            gname = group.get_name()
            last = group.get_virtual_chain()[-1].get_name()
            if gname in names:
                raise ModelKeyError(f"Robot: there are several groups named {gname!r}")
            if gname in frames and frames[gname][1] is not group:
                raise ModelKeyError(f"Robot: group {gname!r} has the name of a transformation "
                                    f"of group {frames[gname][1].get_name()!r}")
            names[gname] = last
        self._frames = frames
        self._aliases = names          # group name -> last frame of its chain
        group_ids = {id(g): g for g in self._groups}
        parent_frame = {}
        for group in self._groups:
            parent = group.parent
            if parent is None:
                parent_frame[id(group)] = None
            elif isinstance(parent, KinematicGroup):
                if id(parent) not in group_ids:
                    raise ModelError(f"Robot: the parent {parent.get_name()!r} of "
                                     f"{group.get_name()!r} is not part of the robot")
                parent_frame[id(group)] = parent.get_virtual_chain()[-1].get_name()
            else:
                if id(parent) not in self._owner_of:
                    raise ModelError(f"Robot: the parent {parent.get_name()!r} of "
                                     f"{group.get_name()!r} is not part of the robot")
                parent_frame[id(group)] = parent.get_name()
        children = {None: []}
        for group in self._groups:
            pf = parent_frame[id(group)]
            owner = None if pf is None else id(self._frames[pf][1])
            children.setdefault(owner, []).append(group)
        order, seen = [], set()
        stack = list(reversed(children[None]))   # depth-first, iteratively: trees may be deep
        while stack:
            group = stack.pop()
            seen.add(id(group))
            order.append(group)
            stack.extend(reversed(children.get(id(group), [])))
        unreached = [g.get_name() for g in self._groups if id(g) not in seen]
        if unreached:
            raise ModelError(f"Robot: the parents of {unreached} form a cycle; every chain must "
                             f"lead back to the base")
        self._groups = order
        self._parent_frame = {}
        for group in order:
            prev = parent_frame[id(group)]
            for t in group.get_virtual_chain():
                self._parent_frame[t.get_name()] = prev
                prev = t.get_name()
        for name, prev in self._parent_frame.items():
            if prev is not None:
                self._frames[prev][0].add_children(name)

    def _check_actuated_names(self):
        seen = {}
        for group in self._groups:
            for name in group.actuated_names:
                if name in seen:
                    raise ModelKeyError("More than one robot actuator has the same name! Please "
                                        f"give each actuator a unique name ({name!r} is in "
                                        f"{seen[name]!r} and {group.get_name()!r})")
                seen[name] = group.get_name()
        for group in self._groups:
            if group.followed() is not None and group.followed() not in seen:
                raise ModelError(f"Robot: mimic joint {group.get_name()!r} follows "
                                 f"{group.followed()!r}, which is not an actuated coordinate")
        self._actuated_owner = seen

    def _propagate_mimics(self):
        state = self.get_actuated_state()
        for group in self._groups:
            if group.followed() is not None:
                group.follow(state[group.followed()])

    # --- TriP's API -----------------------------------------------------------------------------
    def get_actuated_state(self):
        """``{name: value}`` over every actuated coordinate, in model order."""
        state = {}
        for group in self._groups:
            state.update(group.get_actuated_state())
        return state

    def get_virtual_state(self):
        """``{transformation: {key: value}}`` over every stateful transformation, model order."""
        state = {}
        for group in self._groups:
            state.update(group.get_virtual_state())
        return state

    def set_actuated_state(self, state):
        """Set some actuated coordinates; virtual states (and mimic joints) follow."""
        per_group = {}
        for name, value in _as_dict(state, "actuated state").items():
            if name not in self._actuated_owner:
                raise ModelKeyError(f"Robot: {name!r} is not an actuated coordinate; the "
                                    f"actuated coordinates are {list(self._actuated_owner)}")
            per_group.setdefault(self._actuated_owner[name], {})[name] = value
        groups = self.get_groups()
        for gname, sub in per_group.items():
            groups[gname].set_actuated_state(sub)
        self._propagate_mimics()

    def set_virtual_state(self, state):
        """Set some virtual coordinates ``{transformation: {key: value}}``; actuated follow."""
        per_group = {}
        for trafo, values in _as_dict(state, "virtual state").items():
            if trafo not in self._frames:
                raise ModelKeyError(f"Robot: {trafo!r} is not a transformation of the robot")
            group = self._frames[trafo][1]
            per_group.setdefault(group.get_name(), (group, {}))[1][trafo] = values
        for group, sub in per_group.values():
            group.set_virtual_state(sub)
        self._propagate_mimics()

    def get_endeffectors(self):
        """Every frame (transformation name) and every group name, in model order."""
        return self._endeffector_names(internal=True)

    def _endeffector_names(self, internal):
        """Frame and group names in model order, once each; an importer's internal ones only
        if ``internal``."""
        result, seen = [], set()
        for group in self._groups:
            names = [t.get_name() for t in group.get_virtual_chain() if internal or not t.internal]
            if internal or not group.internal:
                names.append(group.get_name())
            for name in names:
                if name not in seen:
                    seen.add(name)
                    result.append(name)
        return result

    def get_groups(self):
        """``{name: KinematicGroup}``; plain Transformations appear as trivial groups."""
        return {g.get_name(): g for g in self._groups}

    def get_symbolic_rep(self, endeffector):
        """4×4 casadi SX pose of ``endeffector`` in the base frame, a function of
        ``self.virtual_symbols`` (the virtual coordinates in ``virtual_keys`` order)."""
        return self.kernels.pose_of_virtual(endeffector)

    def pass_group_arg_a_to_v(self, argv_dict):
        for name, argv in argv_dict.items():
            self._group(name).pass_arg_a_to_v(argv)

    def pass_group_arg_v_to_a(self, argv_dict):
        for name, argv in argv_dict.items():
            self._group(name).pass_arg_v_to_a(argv)

    # --- beyond TriP ----------------------------------------------------------------------------
    @property
    def actuated_names(self):
        """The actuated coordinates in model order: the order of every ``q`` vector."""
        return list(self._actuated_owner)

    @property
    def virtual_keys(self):
        """``[(transformation, key), ...]``: the virtual coordinates in model order."""
        return [vk for g in self._groups for vk in g.virtual_keys]

    @property
    def actuated_limits(self):
        """``{name: (lower, upper)}``, ``±inf`` where unbounded."""
        limits = {}
        for group in self._groups:
            limits.update(group.actuated_limits)
        return limits

    @property
    def virtual_limits(self):
        """``{(transformation, key): (lower, upper)}``, ``±inf`` where unbounded."""
        return {(t, k): self._frames[t][0].limits[k] for t, k in self.virtual_keys}

    @property
    def frames(self):
        """Every frame name in model order."""
        return [t.get_name() for g in self._groups for t in g.get_virtual_chain()]

    @property
    def leaf_frames(self):
        """Frames no other frame is attached to (the default end effectors of generated C)."""
        parents = set(self._parent_frame.values())
        return [f for f in self.frames if f not in parents]

    def parent_frame(self, frame):
        """Name of the frame ``frame`` is attached to, or None for the base."""
        return self._parent_frame[self.resolve_endeffector(frame)]

    def resolve_endeffector(self, endeffector):
        """The frame an end-effector name denotes; raises KeyError naming the choices (the
        frames users name: an importer's internal frames are left out) and the closest one."""
        if isinstance(endeffector, str):
            if endeffector in self._frames:
                return endeffector
            if endeffector in self._aliases:
                return self._aliases[endeffector]
        choices = self.named_endeffectors
        close = difflib.get_close_matches(str(endeffector), choices, n=1, cutoff=0.5)
        hint = f"did you mean {close[0]!r}? " if close else ""
        raise ModelKeyError(f"Robot: {endeffector!r} is not an end effector; {hint}the end "
                            f"effectors are {choices}")

    @property
    def named_endeffectors(self):
        """The end effectors users name: every frame and group name but an importer's internal
        ones (a URDF robot's are its link names)."""
        return self._endeffector_names(internal=False)

    def chain_to(self, endeffector):
        """The Transformations from the base to ``endeffector``, in order."""
        frame = self.resolve_endeffector(endeffector)
        if frame not in self._paths:
            path = []
            while frame is not None:
                path.append(self._frames[frame][0])
                frame = self._parent_frame[frame]
            self._paths[self.resolve_endeffector(endeffector)] = path[::-1]
        return self._paths[self.resolve_endeffector(endeffector)]

    def group_of(self, transformation_name):
        return self._frames[transformation_name][1]

    @property
    def groups(self):
        """The groups in model order."""
        return list(self._groups)

    @property
    def kernels(self):
        """The symbolic layer's kernels of this robot: every casadi expression and Function
        built from it (:class:`tripgen.symbolic.kernels.Kernels`), built on first use."""
        if self._kernels is None:
            self._kernels = backend.layer().kernels(self)
        return self._kernels

    @property
    def virtual_symbols(self):
        """casadi SX column of the virtual coordinates, named ``transformation.key``."""
        return self.kernels.virtual_symbols

    def jacobian(self, endeffector, coordinates="actuated", kind="geometric", q=None):
        """Jacobian of ``endeffector`` at the current state (numpy float64).

        ``kind='geometric'``: 6×N, rows (vx, vy, vz, wx, wy, wz) in the base frame;
        ``kind='position'``: 3×N.  ``coordinates='actuated'`` (N = len(actuated_names)) or
        ``'virtual'`` (N = len(virtual_keys)).  With ``q`` (actuated coordinates: a vector in
        ``actuated_names`` order, or a dict of some of them): at that state instead, leaving the
        robot's own as it is -- the quick path for loops (``tripgen.symbolic.evaluate``).
        """
        if q is not None:
            if coordinates != "actuated" or kind not in ("geometric", "position"):
                raise ModelError(f"jacobian: with q, coordinates must be 'actuated' and kind "
                                 f"'geometric' or 'position', got {coordinates!r}, {kind!r}")
            jac = self.kernels.jacobian_at(endeffector, q)
            return jac[:3] if kind == "position" else jac
        return self.kernels.jacobian(endeffector, coordinates, kind)

    def actuated_owner(self):
        """``{actuated coordinate: name of the group it belongs to}``."""
        return dict(self._actuated_owner)

    def actuated_vector(self, state=None):
        """The actuated state as a numpy vector in model order."""
        state = self.get_actuated_state() if state is None else state
        return np.array([state[n] for n in self.actuated_names], dtype=float)

    def virtual_vector(self):
        state = self.get_virtual_state()
        return np.array([state[t][k] for t, k in self.virtual_keys], dtype=float)

    def _group(self, name):
        groups = self.get_groups()
        if name not in groups:
            raise ModelKeyError(f"Robot: no group named {name!r}; groups are {list(groups)}")
        return groups[name]

    def __repr__(self):
        return f"Robot(actuated={self.actuated_names})"


def forward_kinematics(robot, endeffector, q=None):
    """Pose of ``endeffector`` in the base frame at the robot's current state -- or, with ``q``
    (actuated coordinates: a vector in ``actuated_names`` order, or a dict of some of them), at
    that state, leaving the robot's own as it is (the quick path for loops: one compiled casadi
    call, ``q`` validated once; ``tripgen.symbolic.evaluate``).

    Returns a numpy (4, 4) float64 homogeneous matrix ``[[R, t], [0, 0, 0, 1]]``.
    """
    if not isinstance(robot, Robot):
        raise ModelError(f"forward_kinematics: expected a Robot, got {robot!r}")
    if q is not None:
        return robot.kernels.pose_at(endeffector, q)
    pose = np.eye(4)
    for trafo in robot.chain_to(endeffector):
        pose = pose @ trafo.get_transformation_matrix()
    return pose


def _copy_items(items):
    """Deep copies of ``items`` sharing one memo, copied parents first: copying a child first
    would copy its whole ancestry recursively, which overflows Python's stack on deep chains."""
    depth = {}

    def parent_of(obj):
        head = obj.get_virtual_chain()[0] if isinstance(obj, KinematicGroup) else obj
        return head.parent

    def depth_of(obj):
        path, on_path = [], set()
        while obj is not None and id(obj) not in depth and id(obj) not in on_path:
            path.append(obj)
            on_path.add(id(obj))
            obj = parent_of(obj)
        known = depth.get(id(obj), -1) if obj is not None else -1   # a cycle counts from -1
        for member in reversed(path):
            known += 1
            depth[id(member)] = known
        return depth[id(path[0])] if path else known

    memo = {}
    for item in sorted(items, key=depth_of):
        copy.deepcopy(item, memo)
    return [memo[id(item)] for item in items]


def _as_dict(state, what):
    if not isinstance(state, dict):
        raise ModelError(f"Robot: the {what} must be a dict, got {state!r}")
    return state
