"""``tripgen.load``: the generated C of a folder as a Python object, numpy in and numpy out.

    arm = tripgen.load("gen/arm")          # built through cffi once, then from the cache
    pose = arm.fk("tool0", q)              # 4x4, q in the order of arm.actuated_names
    poses = arm.fk_batch("tool0", qs)      # (N, 4, 4): one Python call, N C calls

Every call is the generated C function of the same name (``<p>_fk_<ee>`` ...); an error status
raises :class:`tripgen.errors.GeneratedCError` naming the function and the status, except where
a status is an answer (IK that does not converge: ``IKResult.converged`` is False). Results are
float64 arrays also for float robots (their values are the C's floats). The build cache:
:func:`tripgen.validate.build.cache_root`.
"""
import os

import numpy as np

from ..constants import CLOSED_FORM, FULL_POSE_COORDINATES, STATUS_MEANINGS, Status
from ..errors import GeneratedCError, ModelKeyError, TripgenError
from .build import (ValidationError, batch_name, build_folder, c_names, call_name, entry_table,
                    read_manifest)
from .results import BatchIKResult, CompiledIKResult

OPTION_NAMES = ("max_iterations", "max_restarts", "tolerance_position", "tolerance_orientation",
                "weights", "damping", "stall_iterations", "stall_ratio", "max_halvings")
IK_ANSWERS = (Status.OK, Status.ERR_NOT_CONVERGED, Status.ERR_NO_CLOSURE)
# an ik_all single call returns status * COUNTS + count (templates/cffi/PREFIX_calls.c.j2)
COUNTS = 65536
F64 = np.dtype(np.float64)
ndarray, _empty = np.ndarray, np.empty


def _at_state(robot, kind, calls):
    """``robot``'s call of the single call of ``<p>_<kind>_<ee>`` at one state ``q``: a new
    array. ``calls``: ``{end effector: (call, C name, shape)}``. (A closure over what each call
    needs, bound to the instance: a validation loop or a controller's Python prototype calls
    these most, and each is then one frame of as few steps as numpy and cffi allow.)"""
    from_buffer, double, q_shape = robot.ffi.from_buffer, robot._double, robot._q_shape

    def at_state(endeffector, q):
        try:
            call, name, shape = calls[endeffector]
        except (KeyError, TypeError):   # not an end effector: ident says so
            call, name, shape = calls[robot.ident(endeffector)]
        if q.__class__ is not ndarray or q.dtype is not F64 or q.shape != q_shape:
            q = robot._doubles(q, q_shape, "q", name)
        try:
            q_in = from_buffer(double, q)
        except ValueError:    # (a strided view)
            q_in = from_buffer(double, np.ascontiguousarray(q))
        out = _empty(shape)
        status = call(q_in, from_buffer(double, out))
        if status:
            robot._check(status, name)
        return out
    at_state.__name__ = at_state.__qualname__ = kind
    at_state.__doc__ = getattr(CompiledRobot, kind).__doc__
    return at_state


def load(directory, cache_dir=None):
    """The generated C of ``directory`` (a folder ``tripgen generate`` wrote) as a
    :class:`CompiledRobot`. It is compiled with the host's C compiler through cffi into
    ``cache_dir`` (default: $TRIPGEN_CACHE_DIR, else ~/.cache/tripgen), keyed by the folder's
    content: loading it again costs no compile; a changed folder is built anew. The folder's C
    is compiled and run as it is: load only folders you trust (``tripgen validate DIR`` refuses
    one that is not what tripgen generates from its model)."""
    return CompiledRobot(directory, cache_dir)


class CompiledRobot:
    """The generated C of one folder, loaded. Attributes: ``name`` (the C prefix), ``real``,
    ``nq``, ``nv``, ``actuated_names``, ``virtual_names``, ``lower``/``upper`` (the limits,
    ±inf where unbounded), ``endeffectors`` (model names, as the C functions' ``<ee>`` by
    :meth:`ident`), ``groups`` (mapped and closure groups with their own mappings), and ``ffi``
    and ``lib``: the cffi module itself, for functions this class does not wrap (tracking)."""

    def __init__(self, directory, cache_dir=None):
        manifest = read_manifest(directory)
        module = build_folder(directory, cache_dir)
        self.directory = directory
        self.ffi, self.lib = module.ffi, module.lib
        self.name = p = manifest["name"]
        self.real = manifest["real"]
        declared = ffi_real(self.ffi, p)
        if declared != self.real:
            raise ValidationError(f"{os.path.join(directory, 'tripgen.json')}: says real "
                                  f"{self.real!r}, but {p}.h declares {p}_real_t as "
                                  f"{declared!r}; regenerate the folder")
        self._dtype = np.float32 if self.real == "float" else np.float64
        self._cdecl = f"{self.real}[]"
        lib, ffi = self.lib, self.ffi
        self.nq = getattr(lib, f"{p.upper()}_NQ")
        self.nv = getattr(lib, f"{p.upper()}_NV")
        self.actuated_names = tuple(ffi.string(s).decode() for s in
                                    getattr(lib, f"{p}_actuated_names"))
        self.virtual_names = tuple(ffi.string(s).decode() for s in
                                   getattr(lib, f"{p}_virtual_names"))
        self.lower = np.array(list(getattr(lib, f"{p}_actuated_lower")), dtype=float)
        self.upper = np.array(list(getattr(lib, f"{p}_actuated_upper")), dtype=float)
        names = c_names(manifest)
        self.endeffectors = tuple(names["endeffectors"])
        self.groups = tuple(names.get("groups", {}))
        self._idents = {**{i: i for i in names["endeffectors"].values()},
                        **names["endeffectors"]}
        self._group_idents = {**{i: i for i in names.get("groups", {}).values()},
                              **names.get("groups", {})}
        # the table of entry points: (kind, owner's identifier; "" for the robot) -> C name
        owners = {**names["endeffectors"], **names.get("groups", {})}
        self._entry_names = {(row["kind"], owners.get(row["owner"], "")): row["name"]
                             for row in entry_table(manifest)}
        self._functions = {}
        self._q_shape = (self.nq,)
        self._double = ffi.typeof("double[]")
        self.ik_all_max = getattr(lib, f"{p.upper()}_IK_ALL_MAX", CLOSED_FORM["max_solutions"])
        # the calls made most: closures over the single calls in numpy's layout
        # (build.call_name) by end effector, its name and its identifier, and over the compiled
        # module's from_buffer (a fresh cffi.FFI()'s takes 1.7 times as long)
        every = {**{n: n for n in self.endeffectors}, **{i: i for i in self._idents.values()}}
        self.fk, self.jacobian = (
            _at_state(self, kind, {key: (*self._single(kind, key), shape) for key in every})
            for kind, shape in (("fk", (4, 4)), ("jacobian", (6, self.nq))))
        self._zero_seed = np.clip(np.zeros(self.nq), self.lower, self.upper)
        self._closed, self._ik_calls, self._null = {}, {}, ffi.NULL

    def __repr__(self):
        return (f"<CompiledRobot {self.name} ({self.real}) from {self.directory}: "
                f"{self.nq} coordinates, end effectors {', '.join(self.endeffectors)}>")

    # ---- names ---------------------------------------------------------------------------

    def ident(self, endeffector):
        """The C identifier of an end effector (its model name or the identifier itself)."""
        try:
            return self._idents[endeffector]
        except (KeyError, TypeError):
            raise ModelKeyError(f"{self.name}: no end effector {endeffector!r}; it has "
                                f"{', '.join(self.endeffectors)}") from None

    def _function(self, kind, endeffector):
        key = (kind, self.ident(endeffector))
        function = self._functions.get(key)
        if function is None:
            if key not in self._entry_names:
                fixed = (kind in ("ik", "ik_step", "track_ik") and
                         ("fk", key[1]) in self._entry_names and
                         ("jacobian_compact", key[1]) not in self._entry_names)
                raise ModelKeyError(f"{self.name}: end effector {endeffector!r} has no {kind} "
                                    f"function" + (": no coordinate moves it (its pose is fixed; "
                                                   "FK and Jacobian only)" if fixed else ""))
            function = getattr(self.lib, self._entry_names[key])
            self._functions[key] = function
        return function

    def _robot_function(self, kind, group=""):
        """A function of the robot (or of a group's identifier) from the table."""
        return getattr(self.lib, self._entry_names[(kind, group)])

    def coordinates(self, endeffector):
        """The indices into q of the coordinates that move ``endeffector``
        (``<p>_coordinates_<ee>``)."""
        ident = self.ident(endeffector)
        count = getattr(self.lib, f"{self.name.upper()}_NQ_{ident.upper()}")
        return tuple(getattr(self.lib, f"{self.name}_coordinates_{ident}")) if count else ()

    # ---- conversions -----------------------------------------------------------------------

    def _array(self, values, what, function, dtype=None):
        try:
            return np.asarray(values, dtype=dtype or self._dtype)
        except (TypeError, ValueError):
            raise TripgenError(f"{function}: {what} must be numbers, got {values!r}") from None

    def _vector(self, values, size, what, function):
        array = self._array(values, what, function)
        if array.shape != (size,):
            raise TripgenError(f"{function}: {what} must hold {size} values, got shape "
                               f"{array.shape}")
        return array if array.flags.c_contiguous else np.ascontiguousarray(array)

    def _rows(self, values, size, what, function):
        array = self._array(values, what, function)
        if array.ndim != 2 or array.shape[1] != size:
            raise TripgenError(f"{function}: {what} must be an (N, {size}) array, got shape "
                               f"{array.shape}")
        return np.ascontiguousarray(array)

    def _targets(self, targets, function):
        array = self._array(targets, "targets", function, float)
        if array.ndim != 3 or array.shape[1:] != (4, 4):
            raise TripgenError(f"{function}: targets must be an (N, 4, 4) array, got shape "
                               f"{array.shape}")
        # the C reads each 4x4 column-major
        return np.ascontiguousarray(array.transpose(0, 2, 1), dtype=self._dtype)

    def _buffer(self, array):
        return self.ffi.from_buffer(self._cdecl, array)

    def _out(self, array):
        return array if self._dtype is np.float64 else array.astype(np.float64)

    def _check(self, status, function):
        if status != Status.OK:
            status = Status(status)
            raise GeneratedCError(f"{function}: {status.name} ({STATUS_MEANINGS[status]})",
                                  status)

    # ---- forward kinematics and Jacobians ---------------------------------------------------

    def _single(self, kind, endeffector):
        """``(single call, C name)`` of a function of ``endeffector`` (ModelKeyError naming what
        is missing)."""
        name = self._function(kind, endeffector).__name__
        return getattr(self.lib, call_name(self.name, name)), name

    def _doubles(self, values, shape, what, function):
        """``values`` as a C-ordered float64 array of ``shape``, or an error naming them."""
        try:
            array = np.ascontiguousarray(values, dtype=np.float64)
        except (TypeError, ValueError):
            raise TripgenError(f"{function}: {what} must be numbers, got {_shown(values)}") \
                from None
        if array.shape != shape:
            raise TripgenError(f"{function}: {what} must hold {shape[0]} values, got shape "
                               f"{array.shape}" if len(shape) == 1 else
                               f"{function}: {what} must be a 4x4 pose, got shape "
                               f"{array.shape}")
        return array

    # (each instance calls its own closures of these: _at_state)
    def fk(self, endeffector, q):
        """``<p>_fk_<ee>``: the 4x4 pose of ``endeffector`` at ``q`` (NQ actuated coordinates)."""
        return self.fk(endeffector, q)

    def jacobian(self, endeffector, q):
        """``<p>_jacobian_<ee>``: 6 x NQ, rows (vx, vy, vz, wx, wy, wz) in the base frame."""
        return self.jacobian(endeffector, q)

    def jacobian_compact(self, endeffector, q):
        """``<p>_jacobian_compact_<ee>``: 6 x n, the columns of :meth:`coordinates` only."""
        n = len(self.coordinates(endeffector))
        if n == 0:
            return np.zeros((6, 0))
        function = self._function("jacobian_compact", endeffector)
        q = self._vector(q, self.nq, "q", function.__name__)
        jac = np.empty(6 * n, dtype=self._dtype)
        self._check(function(self._buffer(q), self._buffer(jac)), function.__name__)
        return self._out(jac.reshape(6, n, order="F"))

    def check_limits(self, q):
        """True if ``q`` is within the limits (``<p>_check_limits``)."""
        function = self._robot_function("check_limits")
        status = function(self._buffer(self._vector(q, self.nq, "q", function.__name__)))
        if status == Status.ERR_LIMITS:
            return False
        self._check(status, function.__name__)
        return True

    # ---- batches ------------------------------------------------------------------------------

    def _batch(self, kind, endeffector, rows, width, shape, statuses):
        name = batch_name(self.name, (self._function(kind, endeffector) if endeffector
                                      is not None else self._robot_function(kind)).__name__)
        function = getattr(self.lib, name)
        size = self.nq if kind != "virtual_to_actuated" else self.nv
        rows = self._rows(rows, size, "the states", name)
        n = rows.shape[0]
        out = np.empty(n * width, dtype=self._dtype)
        status = np.empty(n, dtype=np.intc)
        function(n, self._buffer(rows), self._buffer(out),
                 self.ffi.from_buffer("int[]", status))
        out = self._out(out.reshape((n,) + shape[::-1]).transpose(
            (0,) + tuple(range(len(shape), 0, -1))))
        out[status != Status.OK] = np.nan
        return (out, status) if statuses else out

    def fk_batch(self, endeffector, q, statuses=False):
        """FK of each row of ``q`` (N x NQ): (N, 4, 4); rows whose call failed are NaN (with
        ``statuses=True`` also each call's status, an (N,) int array)."""
        return self._batch("fk", endeffector, q, 16, (4, 4), statuses)

    def jacobian_batch(self, endeffector, q, statuses=False):
        """The Jacobian of each row of ``q``: (N, 6, NQ); failed rows NaN (see fk_batch)."""
        return self._batch("jacobian", endeffector, q, 6 * self.nq, (6, self.nq), statuses)

    def actuated_to_virtual_batch(self, q, statuses=False):
        """v of each row of ``q``: (N, NV), from the generation state; failed rows NaN."""
        return self._batch("actuated_to_virtual", None, q, self.nv, (self.nv,), statuses)

    def virtual_to_actuated_batch(self, v, statuses=False):
        """q of each row of ``v``: (N, NQ), from the generation state; failed rows NaN."""
        return self._batch("virtual_to_actuated", None, v, self.nq, (self.nq,), statuses)

    # ---- mappings -------------------------------------------------------------------------------

    def _map(self, function, values, size_in, warm, size_out):
        name = function.__name__
        values = self._vector(values, size_in, "the input", name)
        warm = self.ffi.NULL if warm is None else self._buffer(
            self._vector(warm, size_out, "the warm start", name))
        out = np.empty(size_out, dtype=self._dtype)
        self._check(function(self._buffer(values), warm, self._buffer(out)), name)
        return self._out(out)

    def actuated_to_virtual(self, q, v_warm=None):
        """``<p>_actuated_to_virtual``: v (NV, in the order of ``virtual_names``) at ``q``."""
        return self._map(self._robot_function("actuated_to_virtual"), q, self.nq, v_warm,
                         self.nv)

    def virtual_to_actuated(self, v, q_warm=None):
        """``<p>_virtual_to_actuated``: q at the virtual state ``v``."""
        return self._map(self._robot_function("virtual_to_actuated"), v, self.nv, q_warm,
                         self.nq)

    def _group(self, group):
        """A group's C identifier and its sizes (actuated, virtual coordinates)."""
        try:
            g = self._group_idents[group]
        except (KeyError, TypeError):
            raise ModelKeyError(f"{self.name}: no group {group!r} with its own mappings; it has "
                                f"{', '.join(self.groups) or 'none'}") from None
        na, nv = (getattr(self.lib, f"{self.name.upper()}_{g.upper()}_{k}") for k in ("NA", "NV"))
        return g, na, nv

    def group_actuated_to_virtual(self, group, a, v_warm=None):
        """``<p>_<group>_actuated_to_virtual``: the group's virtual coordinates at its actuated
        ones ``a``."""
        g, na, nv = self._group(group)
        return self._map(self._robot_function("group_actuated_to_virtual", g), a, na, v_warm,
                         nv)

    def group_virtual_to_actuated(self, group, v, a_warm=None):
        """``<p>_<group>_virtual_to_actuated``: the group's actuated coordinates at ``v``."""
        g, na, nv = self._group(group)
        return self._map(self._robot_function("group_virtual_to_actuated", g), v, nv, a_warm,
                         na)

    # ---- inverse kinematics ---------------------------------------------------------------------

    def ik_options(self, endeffector=None):
        """The options an IK call uses without any given (``<p>_ik_options_default``; position
        only for an end effector that fewer than 6 coordinates move), as a dict."""
        options = self.ffi.new(f"{self.name}_ik_options_t *")
        self._robot_function("ik_options_default")(options)
        values = {name: getattr(options, name) for name in OPTION_NAMES}
        values["weights"] = [float(w) for w in options.weights]
        if endeffector is not None and \
                len(self.coordinates(endeffector)) < FULL_POSE_COORDINATES:
            values["weights"][3:] = [0.0, 0.0, 0.0]
        return values

    def _options(self, endeffector, overrides):
        if not overrides:
            return self.ffi.NULL
        unknown = sorted(set(overrides) - set(OPTION_NAMES))
        if unknown:
            raise TripgenError(f"{self.name}: unknown IK option {', '.join(unknown)}; the options "
                               f"are {', '.join(OPTION_NAMES)}")
        values = {**self.ik_options(endeffector), **overrides}
        options = self.ffi.new(f"{self.name}_ik_options_t *")
        for name in OPTION_NAMES:
            if name == "weights":
                weights = self._array(values[name], "weights", self.name, float)
                if weights.shape != (6,):
                    raise TripgenError(f"{self.name}: weights must hold 6 values (vx vy vz wx "
                                       f"wy wz), got shape {weights.shape}")
                options.weights = list(weights)
                continue
            try:
                setattr(options, name, values[name])
            except (TypeError, OverflowError):
                kind = "an int" if isinstance(getattr(options, name), int) else "a number"
                raise TripgenError(f"{self.name}: IK option {name} must be {kind} the C's "
                                   f"type holds, got {values[name]!r}") from None
        return options

    def _seed(self, seed, function):
        if seed is None:   # zero, clamped into the limits (as the C clamps any seed)
            return np.ascontiguousarray(np.clip(np.zeros(self.nq), self.lower, self.upper),
                                        dtype=self._dtype)
        return self._vector(seed, self.nq, "seed", function)

    def _target(self, target, function):
        """A 4x4 pose as the single calls read it (float64, row-major), or an error naming it."""
        try:
            target = np.ascontiguousarray(target, dtype=np.float64)
        except (TypeError, ValueError):
            raise TripgenError(f"{function}: target must be a 4x4 pose of numbers, got "
                               f"{_shown(target)}") from None
        if target.shape != (4, 4):
            raise TripgenError(f"{function}: target must be a 4x4 pose, got shape "
                               f"{target.shape}")
        return target

    def _c_target(self, target, function):
        """A 4x4 pose as the C reads it (column-major, in its real type)."""
        return np.ascontiguousarray(self._target(target, function).T, dtype=self._dtype)

    def ik(self, endeffector, target, seed=None, **options):
        """``<p>_ik_<ee>``: q with ``endeffector`` at the 4x4 ``target`` from ``seed`` (default
        0, clamped into the limits); ``options`` by name (see :meth:`ik_options`). Returns an
        :class:`IKResult` whose ``vector`` is the robot's whole q (its pose, virtual state,
        limits and message are made when first read); not converging is an answer
        (``converged`` False, the best state found), bad input raises GeneratedCError."""
        try:
            call, name = self._ik_calls[endeffector]
        except (KeyError, TypeError):
            call, name = self._ik_calls[endeffector] = self._single("ik", endeffector)
        if target.__class__ is not ndarray or target.dtype is not F64 or target.shape != (4, 4) \
                or not target.flags.c_contiguous:
            target = self._target(target, name)
        seed = self._zero_seed if seed is None else self._doubles(seed, self._q_shape, "seed",
                                                                   name)
        q, info = _empty(self.nq), _empty(4)
        from_buffer, double = self.ffi.from_buffer, self._double
        status = call(from_buffer(double, target), from_buffer(double, seed),
                      self._options(endeffector, options) if options else self._null,
                      from_buffer(double, q), from_buffer(double, info))
        if status and status not in IK_ANSWERS:
            self._check(status, name)
        return CompiledIKResult.from_c(self, endeffector, status, q, info, name)

    # ---- closed-form IK ----------------------------------------------------------------------

    def has_closed_form(self, endeffector):
        """Whether ``endeffector`` has the closed-form ``<p>_ik_all_<ee>`` (a 6R family)."""
        return ("ik_all", self.ident(endeffector)) in self._entry_names

    def _closed_form(self, kind, endeffector):
        if not self.has_closed_form(endeffector):
            raise ModelKeyError(f"{self.name}: end effector {endeffector!r} has no closed-form "
                                f"IK (its header says why)")
        return self._function(kind, endeffector)

    def closed_form_given(self, endeffector):
        """The position in q of the joint ``<p>_ik_all_given_<ee>`` takes as given (a 7R arm), or
        None."""
        self._closed_form("ik_all", endeffector)
        macro = f"{self.name.upper()}_IK_ALL_GIVEN_{self.ident(endeffector).upper()}"
        return int(getattr(self.lib, macro)) if hasattr(self.lib, macro) else None

    def _check_given(self, name, held, value, what):
        """A 7R arm's given joint within its limits, or an error naming it (the C's
        ERR_LIMITS, said with the joint, the value and the limits)."""
        if not self.lower[held] <= value <= self.upper[held]:
            raise TripgenError(f"{name}: {what} {self.actuated_names[held]} = {value} (the joint "
                               f"given) is outside its limits [{self.lower[held]}, "
                               f"{self.upper[held]}]")

    def _closed_calls(self, endeffector):
        """``(ik_all call, its name, ik_all_given call or None, its name, the given joint's
        position or None, ik_nearest call, its name)`` of an end effector, made once."""
        entry = self._closed.get(endeffector)
        if entry is None:
            self._closed_form("ik_all", endeffector)
            held = self.closed_form_given(endeffector)
            given = self._single("ik_all_given", endeffector) if held is not None else \
                (None, None)
            entry = (*self._single("ik_all", endeffector), *given, held,
                     *self._single("ik_nearest", endeffector))
            self._closed[endeffector] = entry
        return entry

    def ik_all(self, endeffector, target, max_solutions=CLOSED_FORM["max_solutions"], closest=False,
               given=None):
        """``<p>_ik_all_<ee>``: every closed-form solution within the limits, a (count, NQ)
        array in the C's order (count 0 where none reaches the target). A 7R arm
        (:meth:`closed_form_given` names its given joint): ``given`` its angle
        (``<p>_ik_all_given_<ee>``), else the generation state's. With ``closest``, (solutions,
        closest pose's q or None): where none reaches, the least-squares closest one the C
        gives."""
        try:
            call, name, given_call, given_name, held, _, _ = self._closed[endeffector]
        except (KeyError, TypeError):
            call, name, given_call, given_name, held, _, _ = self._closed_calls(endeffector)
        if given is not None:
            if held is None:
                raise TripgenError(f"{name}: this arm takes no given joint (a 6R arm: every "
                                   f"solution is of all its joints)")
            call, name = given_call, given_name
            value = float(self._doubles([given], (1,), "given", name)[0])
            self._check_given(name, held, value, "given")
        if max_solutions.__class__ is not int or max_solutions < 0:
            if not isinstance(max_solutions, (int, np.integer)) or max_solutions < 0:
                raise TripgenError(f"{name}: max_solutions must be a whole number >= 0, got "
                                   f"{max_solutions!r}")
            max_solutions = int(max_solutions)
        # (the C writes at most <P>_IK_ALL_MAX: more rows would be allocated for nothing)
        if max_solutions > self.ik_all_max:
            max_solutions = self.ik_all_max
        if target.__class__ is not ndarray or target.dtype is not F64 or target.shape != (4, 4):
            target = self._target(target, name)
        from_buffer, double = self.ffi.from_buffer, self._double
        try:
            target_in = from_buffer(double, target)
        except ValueError:    # (a strided view)
            target_in = from_buffer(double, np.ascontiguousarray(target))
        solutions = _empty((max_solutions or 1, self.nq))
        if given is None:
            code = call(target_in, from_buffer(double, solutions), max_solutions)
        else:
            code = call(target_in, value, from_buffer(double, solutions), max_solutions)
        count = code
        if code >= COUNTS:
            status, count = divmod(code, COUNTS)
            if status != Status.ERR_UNREACHABLE:
                self._check(status, name)
            if closest:
                least = solutions[0] if max_solutions > 0 and \
                    np.all(np.isfinite(solutions[0])) else None
                return solutions[:count], least
        return (solutions[:count], None) if closest else solutions[:count]

    def ik_nearest(self, endeffector, target, q_near):
        """``<p>_ik_nearest_<ee>``: (q, reached): the closed-form solution nearest to
        ``q_near`` (a 7R arm: with its given joint at q_near's); where none reaches, (the
        least-squares closest pose or q_near, False)."""
        try:
            entry = self._closed[endeffector]
        except (KeyError, TypeError):
            entry = self._closed_calls(endeffector)
        held, call, name = entry[4:]
        if target.__class__ is not ndarray or target.dtype is not F64 or target.shape != (4, 4):
            target = self._target(target, name)
        if q_near.__class__ is not ndarray or q_near.dtype is not F64 or \
                q_near.shape != self._q_shape:
            q_near = self._doubles(q_near, self._q_shape, "q_near", name)
        if held is not None:
            self._check_given(name, held, q_near[held], "q_near's")
        q = _empty(self.nq)
        from_buffer, double = self.ffi.from_buffer, self._double
        try:
            inputs = from_buffer(double, target), from_buffer(double, q_near)
        except ValueError:    # (a strided view)
            inputs = (from_buffer(double, np.ascontiguousarray(target)),
                      from_buffer(double, np.ascontiguousarray(q_near)))
        status = call(*inputs, from_buffer(double, q))
        if status and status != Status.ERR_UNREACHABLE:
            self._check(status, name)
        return q, status == Status.OK

    def ik_step(self, endeffector, q, target, **options):
        """``<p>_ik_step_<ee>``: one damped Newton step from ``q``; returns (q_next, residuals
        (position error, orientation error, |weighted error|) at ``q``)."""
        function = self._function("ik_step", endeffector)
        name = function.__name__
        q = self._vector(q, self.nq, "q", name)
        q_next = np.empty(self.nq, dtype=self._dtype)
        residuals = np.empty(3, dtype=self._dtype)
        self._check(function(self._buffer(q), self._buffer(self._c_target(target, name)),
                             self._options(endeffector, options), self._buffer(q_next),
                             self._buffer(residuals)), name)
        return self._out(q_next), self._out(residuals)

    def ik_batch(self, endeffector, targets, seeds=None, **options):
        """IK of each target (N, 4, 4), from the row of ``seeds`` (N, NQ) or one seed for all
        (NQ,) (default 0, clamped); a :class:`BatchIKResult`. Bad input (a target that is not
        rigid, options out of range) raises, naming the first row at fault."""
        name = batch_name(self.name, self._function("ik", endeffector).__name__)
        function = getattr(self.lib, name)
        targets = self._targets(targets, name)
        n = targets.shape[0]
        if seeds is None or np.ndim(seeds) == 1:
            seeds, stride = self._seed(seeds, name), 0
        else:
            seeds, stride = self._rows(seeds, self.nq, "seeds", name), self.nq
            if seeds.shape[0] != n:
                raise TripgenError(f"{name}: {seeds.shape[0]} seeds for {n} targets")
        q = np.empty(n * self.nq, dtype=self._dtype)
        status, iterations, restarts = (np.empty(n, dtype=np.intc) for _ in range(3))
        errors = [np.empty(n, dtype=self._dtype) for _ in range(2)]
        ints = lambda a: self.ffi.from_buffer("int[]", a)   # noqa: E731
        function(n, self._buffer(targets), self._buffer(seeds), stride,
                 self._options(endeffector, options), self._buffer(q), ints(status),
                 ints(iterations), ints(restarts), self._buffer(errors[0]),
                 self._buffer(errors[1]))
        bad = np.flatnonzero(~np.isin(status, [int(s) for s in IK_ANSWERS]))
        if bad.size:
            first = Status(int(status[bad[0]]))
            raise GeneratedCError(f"{name}: target {int(bad[0])}: {first.name} "
                                  f"({STATUS_MEANINGS[first]})", first)
        return BatchIKResult(q=self._out(q.reshape(n, self.nq)), status=status,
                             converged=status == Status.OK, iterations=iterations,
                             restarts=restarts, position_error=self._out(errors[0]),
                             orientation_error=self._out(errors[1]))


def ffi_real(ffi, prefix):
    """The C type a folder's header declares ``<prefix>_real_t`` as ("float", "double", ...)."""
    try:
        return ffi.getctype(f"{prefix}_real_t")
    except Exception:    # (cffi raises its own error kinds for an unknown type)
        return "?"


def _shown(value):
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."
