"""Pictures: `tripgen plot` and `validate --plot`, rendered to files and checked."""
import os
import re

import numpy as np
import pytest

from tripgen import Robot, Transformation
from tripgen.cli import main
from tripgen.plot import PlotError, save_tree, tree
from tripgen.robots import EXAMPLES

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PNG = b"\x89PNG\r\n\x1a\n"


def drawn(path):
    """The picture's pixels: a real PNG, not one colour."""
    from matplotlib.image import imread
    with open(path, "rb") as handle:
        assert handle.read(8) == PNG
    pixels = imread(path)
    assert pixels.shape[0] > 300 and pixels.shape[1] > 300
    assert pixels[..., :3].std() > 0.05
    return pixels


def test_plot_draws_the_tree_at_a_state(tmp_path, capsys):
    out = tmp_path / "ur5.png"
    code = main(["plot", os.path.join(ROOT, "tripgen", "robots", "ur5.urdf"),
                 "--state", "shoulder_lift_joint=-1.2", "elbow_joint=1.0", "-o", str(out)])
    assert code == 0
    assert "6 links, 6 joint axes, 2 frames drawn" in capsys.readouterr().out
    drawn(out)
    # the state moves what is drawn, not only the title
    robot = EXAMPLES["ur5"]()
    segments = lambda: [np.array(line.get_data_3d()) for line in tree(robot, "t")[0].axes[0].lines  # noqa: E731
                        if line.get_color() == "0.35"]
    at_zero = segments()
    robot.set_actuated_state({"shoulder_lift_joint": -1.2, "elbow_joint": 1.0})
    at_state = segments()
    assert len(at_zero) == len(at_state) == 6
    assert np.array_equal(at_zero[0], at_state[0]) and not np.allclose(at_zero[-1], at_state[-1])
    with pytest.raises(PlotError, match="must end in .png"):
        save_tree(robot, str(tmp_path / "noext"))


def test_joint_axes_are_drawn_where_the_joints_turn():
    base = Transformation("shoulder", {"tz": 0.5, "rz": 0.0}, state_variables=["rz"])
    arm = Transformation("upper", {"tx": 0.4, "ry": 0.0}, state_variables=["ry"], parent=base)
    slide = Transformation("slide", {"tx": 0.0, "tz": 0.3}, state_variables=["tx"], parent=arm)
    robot = Robot([base, arm, slide])
    robot.set_actuated_state({"shoulder_rz": np.pi / 2})
    figure, what = tree(robot)
    assert what == {"segments": 3, "joint_axes": 3, "triads": 2}
    lines = [np.array(line.get_data_3d()).T for line in figure.axes[0].lines
             if line.get_color() == "tab:purple"]
    directions = [(ends[1] - ends[0]) / np.linalg.norm(ends[1] - ends[0]) for ends in lines]
    midpoints = [ends.mean(axis=0) for ends in lines]
    # rz through (0, 0, 0.5); ry of 'upper' (turned a quarter about z): the world x axis,
    # through (0, 0.4, 0.5); the slide along upper's x, turned: world y
    np.testing.assert_allclose(directions[0], [0, 0, 1], atol=1e-12)
    np.testing.assert_allclose(midpoints[0], [0, 0, 0.5], atol=1e-12)
    np.testing.assert_allclose(np.abs(directions[1]), [1, 0, 0], atol=1e-12)
    np.testing.assert_allclose(midpoints[1], [0, 0.4, 0.5], atol=1e-12)
    np.testing.assert_allclose(np.abs(directions[2]), [0, 1, 0], atol=1e-12)


def test_plot_refuses_a_bad_state(tmp_path, capsys):
    model = os.path.join(ROOT, "tripgen", "robots", "ur5.urdf")
    assert main(["plot", model, "--state", "elbow=1", "-o", str(tmp_path / "a.png")]) == 2
    assert "'elbow' is not an actuated coordinate" in capsys.readouterr().err
    assert main(["plot", model, "--state", "elbow_joint=up", "-o", str(tmp_path / "a.png")]) == 2
    assert "'up' is not a number" in capsys.readouterr().err
    assert main(["plot", model, "-o", str(tmp_path / "missing" / "a.png")]) == 2
    assert "cannot write the picture" in capsys.readouterr().err
    assert not os.listdir(tmp_path)


def test_validate_plot_writes_the_histograms(tmp_path, capsys):
    pictures = tmp_path / "pictures"
    code = main(["validate", os.path.join(ROOT, "generated", "ur5"), "--samples", "30",
                 "--ik-samples", "15", "--plot", str(pictures)])
    out = capsys.readouterr().out
    assert code == 0, out
    # --samples and --ik-samples set the cases (FK: 30 random states and 6 degenerate ones)
    assert re.search(r"^ur5_ik_tool0 +15 ", out, re.M) and re.search(r"^ur5_fk_tool0 +36 ", out,
                                                                       re.M)
    assert sorted(os.listdir(pictures)) == ["errors.png", "ik_iterations.png"]
    for name in ("errors.png", "ik_iterations.png"):
        drawn(pictures / name)


def test_frames_at_one_point_share_one_label():
    """A published UR description's tool0 and flange sit at one point, and its 'base' leaf at
    the base: one label each place ("tool0, flange"), not two drawn over each other."""
    import tripgen
    robot = tripgen.Robot(tripgen.from_urdf(os.path.join(ROOT, "tests", "data", "arms",
                                                         "ur5_base_frame.urdf")))
    figure, _ = tree(robot, "t")
    texts = sorted(t.get_text().strip() for t in figure.axes[0].texts)
    assert texts == ["base", "tool0, flange"]
