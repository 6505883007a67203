"""Transformation matrices against hand-computed values, both conventions, and its errors."""
import math

import casadi
import numpy as np
import pytest

from tripgen import ModelError, Transformation, TripgenError
from tripgen.utility import Rotation, matrix_to_euler_xyz

from conftest import rot_x, rot_y, rot_z


def test_translation_only_and_missing_keys_are_zero():
    t = Transformation("t", {"tx": 1.5, "tz": -2})
    np.testing.assert_array_equal(t.get_transformation_matrix(),
                                  [[1, 0, 0, 1.5], [0, 1, 0, 0], [0, 0, 1, -2], [0, 0, 0, 1]])


@pytest.mark.parametrize("key,expected", [
    ("rx", [[1, 0, 0], [0, 0, -1], [0, 1, 0]]),
    ("ry", [[0, 0, 1], [0, 1, 0], [-1, 0, 0]]),
    ("rz", [[0, -1, 0], [1, 0, 0], [0, 0, 1]]),
])
def test_quarter_turn_about_each_axis(key, expected):
    m = Transformation("t", {key: math.pi / 2}).get_transformation_matrix()
    np.testing.assert_allclose(m[:3, :3], expected, atol=1e-15)


def test_euler_order_is_rx_ry_rz():
    # the value TriP 1.0.4 gives: R[0, 2] = sin(ry)
    m = Transformation("t", {"rx": 0.3, "ry": -0.5, "rz": 0.7, "tx": 1, "ty": 2, "tz": 3}) \
        .get_transformation_matrix()
    assert m[0, 2] == pytest.approx(-0.479425538604203, abs=1e-15)
    np.testing.assert_allclose(m[:3, :3], rot_x(0.3) @ rot_y(-0.5) @ rot_z(0.7), atol=1e-15)
    np.testing.assert_array_equal(m[:3, 3], [1, 2, 3])
    np.testing.assert_array_equal(m[3], [0, 0, 0, 1])


def test_quaternion_matrix_hand_computed():
    h = math.sqrt(0.5)
    m = Transformation("q", {"qw": h, "qx": 0, "qy": 0, "qz": h, "ty": 4}).get_transformation_matrix()
    np.testing.assert_allclose(m, [[0, -1, 0, 0], [1, 0, 0, 4], [0, 0, 1, 0], [0, 0, 0, 1]],
                               atol=1e-15)
    # 120 degrees about (1,1,1)/sqrt(3) cycles the axes x -> y -> z
    m = Transformation("q", {"qw": 0.5, "qx": 0.5, "qy": 0.5, "qz": 0.5}).get_transformation_matrix()
    np.testing.assert_allclose(m[:3, :3], [[0, 0, 1], [1, 0, 0], [0, 1, 0]], atol=1e-15)


def test_stateful_transformation_set_and_get_state():
    t = Transformation("j", {"rz": 0.0, "tx": 1.0}, state_variables=["rz"])
    assert t.get_state() == {"rz": 0.0}
    t.set_state({"rz": math.pi / 2})
    np.testing.assert_allclose(t.get_transformation_matrix(),
                               [[0, -1, 0, 1], [1, 0, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]], atol=1e-15)
    state = t.get_state()
    state["rz"] = 5.0           # a copy: the transformation is not changed through it
    assert t.get_state() == {"rz": math.pi / 2}


def test_quaternion_state_variables_and_normalisation_rule():
    t = Transformation("ball", {"qw": 1, "qx": 0, "qy": 0, "qz": 0},
                       state_variables=["qw", "qx", "qy", "qz"])
    t.set_state({"qw": math.cos(0.2), "qx": math.sin(0.2)})
    np.testing.assert_allclose(t.get_transformation_matrix()[:3, :3], rot_x(0.4), atol=1e-15)
    with pytest.raises(ModelError, match="'ball'.*norm"):
        t.set_state({"qw": 0.5, "qx": 0.5, "qy": 0, "qz": 0})
    with pytest.raises(ModelError, match="norm"):
        Transformation("q", {"qw": 0.5, "qx": 0.5})


def test_symbolic_and_numeric_matrices_agree(rng):
    for values, states in [({"tx": 0.1, "rx": 0, "ry": 0, "rz": 0, "tz": 0}, ["rx", "ry", "rz", "tz"]),
                           ({"qw": 1, "qx": 0, "qy": 0, "qz": 0, "ty": 2}, ["qw", "qx", "qy", "qz"])]:
        t = Transformation("t", values, states)
        sym = casadi.SX.sym("s", len(states))
        f = casadi.Function("f", [sym], [t.matrix_with({k: sym[i] for i, k in enumerate(states)})])
        for _ in range(20):
            x = rng.normal(size=len(states))
            if states[0] == "qw":
                x /= np.linalg.norm(x)
            t.set_state(dict(zip(states, x)))
            np.testing.assert_allclose(np.array(f(x)), t.get_transformation_matrix(), atol=1e-14)


def test_euler_round_trip_through_matrix(rng):
    for _ in range(50):
        angles = rng.uniform(-math.pi, math.pi, 3) * [1, 0.49, 1]
        r = rot_x(angles[0]) @ rot_y(angles[1]) @ rot_z(angles[2])
        back = matrix_to_euler_xyz(r)
        np.testing.assert_allclose(rot_x(back[0]) @ rot_y(back[1]) @ rot_z(back[2]), r, atol=1e-14)
    q = Rotation.from_euler("XYZ", [0.3, -0.5, 0.7]).as_matrix()
    np.testing.assert_allclose(q, rot_x(0.3) @ rot_y(-0.5) @ rot_z(0.7), atol=1e-14)
    q = Rotation.from_euler("xyz", [0.3, -0.5, 0.7]).as_matrix()
    np.testing.assert_allclose(q, rot_z(0.7) @ rot_y(-0.5) @ rot_x(0.3), atol=1e-14)


@pytest.mark.parametrize("kwargs,message", [
    (dict(name="t", values={"tw": 1}), "Invalid key 'tw'"),
    (dict(name="t", values={"rx": 0, "qw": 1}), "State can't have euler angles and quaternions!"),
    (dict(name="t", values={"rx": 0}, state_variables=["ry"]), "'ry' is not a key"),
    (dict(name="t", values={"rx": "a"}), "value of 'rx' must be a real number"),
    (dict(name="t", values={"rx": float("nan")}), "value of 'rx' must be finite"),
    (dict(name="", values={}), "non-empty string"),
    (dict(name="t", values={"qw": 1, "qx": 0, "qy": 0, "qz": 0}, state_variables=["qw"]),
     "all of qw, qx, qy, qz"),
    (dict(name="t", values={"rz": 0}, state_variables=["rz"], limits={"rz": (1, -1)}),
     "lower limit of 'rz' \\(1.0\\) is above"),
    (dict(name="t", values={"rz": 0}, state_variables=["rz"], limits={"rx": (0, 1)}),
     "not one of its coordinates"),
])
def test_construction_errors(kwargs, message):
    with pytest.raises(TripgenError, match=message):
        Transformation(**kwargs)
    with pytest.raises(ValueError):  # every tripgen error is a ValueError, as TriP raised
        Transformation(**kwargs)


def test_set_state_errors():
    t = Transformation("j", {"rz": 0}, ["rz"])
    with pytest.raises(KeyError, match="'rx' is not a state variable"):
        t.set_state({"rx": 1})
    with pytest.raises(ModelError, match="must be finite"):
        t.set_state({"rz": float("inf")})
    assert t.get_state() == {"rz": 0.0}


def test_limits_default_unbounded():
    t = Transformation("j", {"rz": 0, "tx": 0}, ["rz", "tx"], limits={"rz": (-1, 2)})
    assert t.limits == {"rz": (-1.0, 2.0), "tx": (-math.inf, math.inf)}
