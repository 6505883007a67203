"""KinematicGroup: a closed chain abstracted as a serial virtual chain plus two mappings.

The virtual state is ``{transformation_name: {key: value}}`` over the stateful transformations of
the virtual chain; the actuated state is ``{name: value}``.  Mappings have TriP's signature
``f(state, tips=None)``.  The arguments given with ``act_to_virt_args`` / ``pass_arg_a_to_v``
(and the reverse) are passed as TriP passes them: a list or tuple as ``f(state, *args)``, so
``[tip]`` arrives as ``tip``; any other object as ``f(state, args)``.  (TriP silently ignored the
constructor's arguments; tripgen passes them on too.)
"""
import math
import numbers
import warnings

import numpy as np

from ..errors import ModelError, ModelKeyError, ModelRuntimeError
from .closure import ClosureEquation
from .limits import check_limits, check_number
from .transformation import Transformation


class ModelWarning(UserWarning):
    """Something in a model is suspicious but TriP accepted it, so tripgen does too."""


def call_mapping(mapping, state, args):
    """``mapping(state)``, or with the group's arguments as TriP passes them: a list or tuple
    unpacked, ``mapping(state, *args)``, anything else as one argument."""
    if args is None:
        return mapping(state)
    if isinstance(args, (list, tuple)):
        return mapping(state, *args)
    return mapping(state, args)


def order_chain(chain, owner):
    """Sort a list of Transformations into one unbranched serial chain linked by ``parent``."""
    if not isinstance(chain, (list, tuple)) or not chain:
        raise ModelError(f"{owner}: virtual_chain must be a non-empty list of Transformations")
    for item in chain:
        if not isinstance(item, Transformation):
            raise ModelError(f"{owner}: virtual_chain may hold only Transformation objects, "
                             f"got {item!r}")
    names = [t.get_name() for t in chain]
    if len(set(names)) != len(names):
        dup = sorted({n for n in names if names.count(n) > 1})
        raise ModelError(f"{owner}: virtual_chain has several transformations named {dup}")
    members = {id(t) for t in chain}
    heads = [t for t in chain if t.parent is None or id(t.parent) not in members]
    if len(heads) != 1:
        raise ModelError(f"{owner}: virtual_chain must be one serial chain; "
                         f"{[t.get_name() for t in heads]} all start it (link them with parent=)")
    children = {}
    for t in chain:
        if t is not heads[0]:
            children.setdefault(id(t.parent), []).append(t)
    ordered = [heads[0]]
    while True:
        nxt = children.get(id(ordered[-1]), [])
        if len(nxt) > 1:
            raise ModelError(f"{owner}: virtual_chain branches after {ordered[-1].get_name()!r} "
                             f"into {[t.get_name() for t in nxt]}; a virtual chain must not branch")
        if not nxt:
            break
        ordered.append(nxt[0])
    if len(ordered) != len(chain):
        raise ModelError(f"{owner}: virtual_chain is not connected by parent= links")
    return ordered


def to_float(value, what):
    """A mapping result as a float: numpy scalars and one-element arrays are accepted."""
    if isinstance(value, np.ndarray) and value.size == 1:
        value = value.item()
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise ModelRuntimeError(f"{what} is not a number: {value!r}")
    return float(value)


class KinematicGroup:
    """A group of transformations whose virtual state follows from an actuated state.

    Args:
        name: unique name; the group's name is also an end effector (the end of its chain).
        virtual_chain: Transformations forming one serial chain.
        actuated_state: ``{name: initial value}``; omit (with both mappings) for a trivial group.
        actuated_to_virtual, virtual_to_actuated: the mappings.
        act_to_virt_args, virt_to_act_args: passed to the mappings as ``tips``.
        parent: the Transformation or KinematicGroup the chain is attached to.
        actuated_limits: optional ``{actuated name: (lower, upper)}``.
        closure: a :class:`ClosureEquation`; both mappings are then derived from it.

    Raises:
        ValueError: the manual's errors for missing state or mappings (messages as in TriP).
        RuntimeError: "actuated_to_virtual does not fit virtual state" (and the reverse) when a
            mapping returns the wrong keys.
    """

    kind = "mapped"

    source = None      # set by importers (see Transformation.source)
    internal = False   # a group an importer made for a joint: users name its frames instead

    def __init__(self, name, virtual_chain, actuated_state=None, actuated_to_virtual=None,
                 virtual_to_actuated=None, act_to_virt_args=None, virt_to_act_args=None,
                 parent=None, actuated_limits=None, closure=None):
        if not isinstance(name, str) or not name:
            raise ModelError(f"KinematicGroup name must be a non-empty string, got {name!r}")
        self._name = name
        owner = f"KinematicGroup {name!r}"
        self._chain = order_chain(virtual_chain, owner)
        head = self._chain[0]
        if parent is not None and head.parent is not None and head.parent is not parent:
            raise ModelError(f"{owner}: parent {parent.get_name()!r} differs from the parent "
                             f"{head.parent.get_name()!r} of its first transformation")
        if parent is not None and not hasattr(parent, "get_name"):
            raise ModelError(f"{owner}: parent must be a Transformation or KinematicGroup")
        self.parent = parent if parent is not None else head.parent
        self.children = []
        self._virtual_keys = [(t.get_name(), k) for t in self._chain for k in t.state_variables]
        self._a2v_args, self._v2a_args = act_to_virt_args, virt_to_act_args
        self._closure = None
        if closure is not None:
            if not isinstance(closure, ClosureEquation):
                raise ModelError(f"{owner}: closure must be a ClosureEquation")
            if actuated_to_virtual is not None or virtual_to_actuated is not None:
                raise ModelError(f"{owner}: give either a closure equation or mappings, not both")
            if not actuated_state:
                raise ModelError(f"{owner}: a closure equation needs an actuated_state")
            self.kind = "closure"
        self._init_mappings(owner, actuated_state, actuated_to_virtual, virtual_to_actuated,
                            closure)
        self._actuated_limits = check_limits(actuated_limits, list(self._actuated_state), owner)
        if self._closure is not None:
            virtual_limits = [self._trafo(t).limits[k] for t, k in self._virtual_keys]
            actuated_limits = [self._actuated_limits[n] for n in self._actuated_state]
            self._closure.set_bounds(tuple(zip(*virtual_limits)), tuple(zip(*actuated_limits)))
        if parent is not None and hasattr(parent, "add_children"):
            parent.add_children(name)   # as in TriP: built with a parent, it is that one's child

    # --- construction ---------------------------------------------------------------------------
    def _init_mappings(self, owner, actuated_state, a2v, v2a, closure):
        has_mapping = a2v is not None or v2a is not None
        if closure is None and not actuated_state and has_mapping:
            raise ModelError("Error: Actuated state is missing. You provided a mapping to actuate "
                             f"the group but no state to be actuated. ({owner})")
        if closure is None and actuated_state and (a2v is None) != (v2a is None):
            raise ModelError("Error: Only one mapping provided. You need mappings for both ways. "
                             f"Consider to pass a trivial mapping. ({owner})")
        if closure is None and actuated_state and not has_mapping:
            raise ModelError("Error: Mappings missing. You provided an actuated state but no "
                             "mappings. If you want a trivial mapping you don't need to pass an "
                             f"actuated state. Trip will generate one for you. ({owner})")
        if not actuated_state and not has_mapping and closure is None:
            self._init_trivial(None)
            return
        if not isinstance(actuated_state, dict):
            raise ModelError(f"{owner}: actuated_state must be a dict {{name: value}}")
        self._actuated_state = {str(k): check_number(v, f"{owner}: actuated state {k!r}")
                                for k, v in actuated_state.items()}
        if closure is not None:
            initial = ([self._trafo(t).get_state()[k] for t, k in self._virtual_keys],
                       list(self._actuated_state.values()))
            self._closure = closure.bind(owner, self._virtual_keys, list(self._actuated_state),
                                         initial)
        else:
            self._a2v, self._v2a = a2v, v2a
        # TriP checks both mappings once at construction; a mapping that cannot be evaluated at
        # the initial state (the manual's excavator at a = 0) is only warned about, as TriP did.
        virtual = self._call_a2v(self._actuated_state, initial=True)
        if virtual is not None:
            self._write_virtual(virtual)
            self._call_v2a(self.get_virtual_state(), initial=True)

    def _init_trivial(self, names):
        """Identity mappings; actuated names ``NAME_KEY`` unless ``names`` renames them."""
        self.kind = "open"
        names = names or {}
        self._actuated_names = {vk: names.get(vk, f"{vk[0]}_{vk[1]}") for vk in self._virtual_keys}
        self._actuated_state = {self._actuated_names[vk]: self._trafo(vk[0]).get_state()[vk[1]]
                                for vk in self._virtual_keys}
        self._a2v = self._v2a = None

    # --- mapping calls --------------------------------------------------------------------------
    def _trafo(self, name):
        for t in self._chain:
            if t.get_name() == name:
                return t
        raise KeyError(name)

    def _call_a2v(self, actuated, initial=False):
        owner = f"KinematicGroup {self._name!r}"
        if self.kind == "open":
            return {vk: actuated[self._actuated_names[vk]] for vk in self._virtual_keys}
        if self._closure is not None:
            warm = [self._trafo(t).get_state()[k] for t, k in self._virtual_keys]
            x = self._closure.solve_virtual([actuated[n] for n in self._actuated_state], warm,
                                            None if initial else
                                            list(self._actuated_state.values()))
            return dict(zip(self._virtual_keys, (float(v) for v in x)))
        result = call_mapping(self._a2v, dict(actuated), self._a2v_args)
        flat = self._check_fit(result, "actuated_to_virtual does not fit virtual state", owner)
        return self._finite(flat, "actuated_to_virtual", actuated, initial)

    def _call_v2a(self, virtual, initial=False):
        owner = f"KinematicGroup {self._name!r}"
        if self.kind == "open":
            return {self._actuated_names[(t, k)]: v for t, ks in virtual.items() for k, v in ks.items()}
        if self._closure is not None:
            vec = [virtual[t][k] for t, k in self._virtual_keys]
            previous = self.get_virtual_state()
            x = self._closure.solve_actuated(vec, list(self._actuated_state.values()),
                                             None if initial else
                                             [previous[t][k] for t, k in self._virtual_keys])
            return dict(zip(self._actuated_state, (float(v) for v in x)))
        result = call_mapping(self._v2a, _copy_virtual(virtual), self._v2a_args)
        if not isinstance(result, dict) or set(result) != set(self._actuated_state):
            raise ModelRuntimeError(f"virtual_to_actuated does not fit actuated state ({owner}: "
                                    f"expected keys {sorted(self._actuated_state)}, got "
                                    f"{sorted(result) if isinstance(result, dict) else result!r})")
        flat = {k: to_float(v, f"{owner}: virtual_to_actuated value of {k!r}")
                for k, v in result.items()}
        return self._finite(flat, "virtual_to_actuated", virtual, initial)

    def _check_fit(self, result, message, owner):
        expected = set(self._virtual_keys)
        got = set()
        if isinstance(result, dict):
            for t, ks in result.items():
                if not isinstance(ks, dict):
                    got = None
                    break
                got |= {(t, k) for k in ks}
        if got != expected:
            raise ModelRuntimeError(f"{message} ({owner}: expected {_describe(expected)}, got "
                                    f"{_describe(got) if got is not None else repr(result)})")
        return {(t, k): to_float(v, f"{owner}: actuated_to_virtual value of {t}.{k}")
                for t, ks in result.items() for k, v in ks.items()}

    def _finite(self, flat, which, source, initial):
        bad = [k for k, v in flat.items() if not math.isfinite(v)]
        if not bad:
            return flat
        message = (f"KinematicGroup {self._name!r}: {which} returned non-finite values for "
                   f"{bad} at {source}")
        if initial:
            warnings.warn(message + "; the initial state is kept", ModelWarning, stacklevel=5)
            return None
        raise ModelRuntimeError(message)

    def _write_virtual(self, flat):
        per_trafo = {}
        for (t, k), v in flat.items():
            per_trafo.setdefault(t, {})[k] = v
        for t, state in per_trafo.items():
            self._trafo(t).set_state(state)

    # --- TriP's API -----------------------------------------------------------------------------
    def followed(self):
        """The actuated coordinate this group follows (a mimic joint's master), or None."""
        return None

    def get_name(self):
        return self._name

    def get_actuated_state(self):
        return dict(self._actuated_state)

    def get_virtual_state(self):
        state = {}
        for t in self._chain:
            if t.state_variables:
                state[t.get_name()] = t.get_state()
        return state

    def get_virtual_chain(self):
        return list(self._chain)

    def get_transformation_matrix(self):
        """4×4 matrix from the start of the virtual chain to its end (numpy float64)."""
        m = np.eye(4)
        for t in self._chain:
            m = m @ t.get_transformation_matrix()
        return m

    def add_children(self, child):
        if child not in self.children:
            self.children.append(child)

    def pass_arg_a_to_v(self, argv):
        self._a2v_args = argv

    def pass_arg_v_to_a(self, argv):
        self._v2a_args = argv

    @staticmethod
    def object_list_to_key_lists(object_lst):
        """The keys of a state dict; for a virtual state ``{name: [keys]}``."""
        return {k: list(v) if isinstance(v, dict) else v for k, v in object_lst.items()} \
            if any(isinstance(v, dict) for v in object_lst.values()) else list(object_lst)

    def set_actuated_state(self, state):
        """Set some actuated coordinates; the virtual state follows through the mapping."""
        self._require_state()
        new = dict(self._actuated_state)
        for key, value in state.items():
            if key not in new:
                raise ModelKeyError(f"KinematicGroup {self._name!r}: {key!r} is not an actuated "
                                    f"coordinate (actuated: {list(new)})")
            new[key] = check_number(value, f"KinematicGroup {self._name!r}: actuated {key!r}")
        virtual = self._call_a2v(new)
        self._write_virtual(virtual)
        self._actuated_state = new

    def set_virtual_state(self, state):
        """Set some virtual coordinates; the actuated state follows through the mapping."""
        self._require_state()
        current = self.get_virtual_state()
        for trafo, values in state.items():
            if trafo not in current or not isinstance(values, dict):
                raise ModelKeyError(f"KinematicGroup {self._name!r}: {trafo!r} is not a stateful "
                                    f"transformation of its virtual chain ({list(current)})")
            for key, value in values.items():
                if key not in current[trafo]:
                    raise ModelKeyError(f"KinematicGroup {self._name!r}: {key!r} is not a state "
                                        f"variable of {trafo!r}")
                current[trafo][key] = check_number(value, f"KinematicGroup {self._name!r}: "
                                                          f"virtual {trafo}.{key}")
        actuated = self._call_v2a(current)
        self._write_virtual({(t, k): v for t, ks in current.items() for k, v in ks.items()})
        self._actuated_state = actuated

    def _require_state(self):
        if not self._virtual_keys:
            raise ModelRuntimeError(f"KinematicGroup {self._name!r}: all Transformation objects "
                                    f"of its virtual chain are static; it has no state to set")

    # --- beyond TriP ----------------------------------------------------------------------------
    @property
    def name(self):
        return self._name

    @property
    def virtual_keys(self):
        """``[(transformation name, key), ...]`` of the virtual coordinates, in chain order."""
        return list(self._virtual_keys)

    @property
    def actuated_names(self):
        return list(self._actuated_state)

    @property
    def actuated_limits(self):
        return dict(self._actuated_limits)

    def virtual_of(self, actuated):
        """The virtual coordinates (``virtual_keys`` order) that the group's mapping gives for the
        actuated values ``{name: value}`` (the others at their current values); the group's
        state does not change.  Raises ModelRuntimeError where the mapping is not finite."""
        self._require_state()
        full = dict(self._actuated_state)
        full.update(actuated)
        flat = self._call_a2v(full)
        return [flat[vk] for vk in self._virtual_keys]

    @property
    def closure(self):
        return self._closure

    @property
    def mappings(self):
        """``(actuated_to_virtual, virtual_to_actuated)`` as given by the user (None if derived)."""
        return (None, None) if self.kind in ("open", "closure") else (self._a2v, self._v2a)

    @property
    def mapping_arguments(self):
        """``(actuated_to_virtual args, virtual_to_actuated args)``: the extra arguments each user
        mapping is called with (``pass_arg_a_to_v`` / ``pass_arg_v_to_a``)."""
        return self._a2v_args, self._v2a_args

    @property
    def actuated_of_virtual_key(self):
        """For trivial groups: ``{(transformation, key): actuated name}``."""
        return dict(self._actuated_names) if self.kind == "open" else {}

    def __repr__(self):
        return f"{type(self).__name__}({self._name!r}, actuated={self.actuated_names})"


class OpenKinematicGroup(KinematicGroup):
    """A group whose every virtual coordinate is actuated, with identity mappings.

    Actuated names are ``NAME_KEY`` (``extend_joint_ry``) unless ``actuated_names`` maps
    ``(transformation name, key)`` to another name (the URDF importer uses the joint name).
    """

    def __init__(self, name, virtual_chain, parent=None, actuated_names=None, actuated_limits=None):
        KinematicGroup.__init__(self, name, virtual_chain, parent=parent)
        self._init_trivial(actuated_names)
        if actuated_limits is None:
            actuated_limits = {self._actuated_names[(t.get_name(), k)]: lim
                               for t in self._chain for k, lim in t.limits.items()}
        self._actuated_limits = check_limits(actuated_limits, list(self._actuated_state),
                                             f"OpenKinematicGroup {name!r}")


class MimicGroup(KinematicGroup):
    """A joint that follows another actuated coordinate: ``value = multiplier · master + offset``.

    It has no actuated coordinate of its own; its one virtual coordinate is driven by the Robot.
    """

    kind = "mimic"

    def __init__(self, name, virtual_chain, master, multiplier=1.0, offset=0.0, parent=None):
        KinematicGroup.__init__(self, name, virtual_chain, parent=parent)
        owner = f"MimicGroup {name!r}"
        if len(self._virtual_keys) != 1:
            raise ModelError(f"{owner}: a mimic joint has exactly one state variable, got "
                             f"{self._virtual_keys}")
        self.kind = "mimic"
        self._actuated_state, self._actuated_names = {}, {}
        self._actuated_limits = {}
        self.master = str(master)
        self.multiplier = check_number(multiplier, f"{owner}: multiplier")
        self.offset = check_number(offset, f"{owner}: offset")

    def followed(self):
        return self.master

    def follow(self, master_value):
        trafo, key = self._virtual_keys[0]
        self._trafo(trafo).set_state({key: self.multiplier * master_value + self.offset})

    def set_actuated_state(self, state):
        if state:
            raise ModelKeyError(f"MimicGroup {self._name!r} has no actuated coordinates; set "
                                f"its master {self.master!r} instead")

    def set_virtual_state(self, state):
        raise ModelKeyError(f"MimicGroup {self._name!r} follows {self.master!r}; set that "
                            f"actuated coordinate instead")


def _copy_virtual(virtual):
    return {t: dict(ks) for t, ks in virtual.items()}


def _describe(keys):
    return sorted(f"{t}.{k}" for t, k in keys)
