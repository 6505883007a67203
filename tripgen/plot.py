"""Pictures: a robot's kinematic tree with its frames and joint axes, and a validation's error
and iteration histograms. matplotlib (``pip install 'tripgen[plot]'``), drawn without pyplot
(no global state, no display): the file's extension picks the format (.png, .svg, .pdf).
"""
import math
import os

import numpy as np

from .errors import TripgenError
from .frames import euler_axis
from .model import forward_kinematics

AXIS_COLOURS = ("tab:red", "tab:green", "tab:blue")   # x, y, z of a frame


class PlotError(TripgenError):
    """A picture cannot be drawn: matplotlib is missing, or the file cannot be written."""


FORMATS = (".png", ".svg", ".pdf")


def check_matplotlib():
    """Raise :class:`PlotError` where matplotlib is missing (before any work is done)."""
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        raise PlotError("pictures need matplotlib: pip install 'tripgen[plot]'") from None


def check_output(path):
    """Raise :class:`PlotError` unless ``path`` names a picture format (its extension)."""
    if not str(path).lower().endswith(FORMATS):
        raise PlotError(f"{path}: the picture's name must end in {', '.join(FORMATS)}")
    check_matplotlib()


def _figure(size):
    check_matplotlib()
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure
    figure = Figure(figsize=size, layout="constrained")
    FigureCanvasAgg(figure)
    return figure


def _save(figure, path):
    try:
        figure.savefig(path, dpi=120)
    except (OSError, ValueError) as exc:
        raise PlotError(f"{path}: cannot write the picture ({exc})") from None


def tree(robot, title=""):
    """The figure of ``robot`` at its current state: a segment from each frame to its parent,
    each joint's axis through its origin (rotations solid, translations dashed), a small x/y/z
    triad on the base and every leaf frame. Returns (figure, what): ``what`` counts the
    segments, joint axes and triads drawn."""
    figure = _figure((7.0, 6.0))
    axes = figure.add_subplot(projection="3d")
    poses = {f: forward_kinematics(robot, f) for f in robot.frames}
    origins = [np.zeros(3)] + [p[:3, 3] for p in poses.values()]
    span = float(np.max(np.ptp(np.array(origins), axis=0))) or 1.0
    arrow = 0.08 * span
    segments = joints = triads = 0
    for frame, pose in poses.items():
        parent = robot.parent_frame(frame)
        start = poses[parent][:3, 3] if parent is not None else np.zeros(3)
        if np.linalg.norm(pose[:3, 3] - start) > 1e-12:
            axes.plot(*zip(start, pose[:3, 3]), color="0.35", linewidth=2.0)
            segments += 1
        trafo = robot.chain_to(frame)[-1]
        if not trafo.state_variables:
            continue
        parent_pose = poses[parent] if parent is not None else np.eye(4)
        values = {**trafo.constants, **trafo.get_state()}
        origin = parent_pose[:3, :3] @ np.array([values.get(k, 0.0) for k in ("tx", "ty", "tz")]) \
            + parent_pose[:3, 3]
        for key in trafo.state_variables:
            if key in ("rx", "ry", "rz"):
                direction, style = euler_axis(values, key, parent_pose[:3, :3]), "-"
            elif key in ("tx", "ty", "tz"):
                direction, style = parent_pose[:3, :3][:, "xyz".index(key[1])], "--"
            else:
                continue   # quaternion (ball) joints have no single axis
            ends = (origin - arrow * direction, origin + arrow * direction)
            axes.plot(*zip(*ends), color="tab:purple", linestyle=style, linewidth=2.5)
            joints += 1
    leaves = set(robot.leaf_frames)
    labels = []   # [position, names]: frames at one point share one label (tool0, flange)
    for name, pose in [("base", np.eye(4))] + [(f, p) for f, p in poses.items() if f in leaves]:
        for column, colour in enumerate(AXIS_COLOURS):
            tip = pose[:3, 3] + 0.6 * arrow * pose[:3, column]
            axes.plot(*zip(pose[:3, 3], tip), color=colour, linewidth=1.2)
        triads += 1
        here = next((label for label in labels
                     if np.linalg.norm(label[0] - pose[:3, 3]) <= 1e-3 * span), None)
        if here is None:
            labels.append([pose[:3, 3], [name]])
        elif name not in here[1]:
            here[1].append(name)
    for position, names in labels:
        axes.text(*position, " " + ", ".join(names), fontsize=7)
    centre = (np.min(origins, axis=0) + np.max(origins, axis=0)) / 2.0
    for set_limits, c in zip((axes.set_xlim, axes.set_ylim, axes.set_zlim), centre):
        set_limits(c - 0.6 * span, c + 0.6 * span)
    axes.set_box_aspect((1.0, 1.0, 1.0))
    axes.set_xlabel("x (m)")
    axes.set_ylabel("y (m)")
    axes.set_zlabel("z (m)")
    axes.set_title(title or "kinematic tree", fontsize=9)
    return figure, {"segments": segments, "joint_axes": joints, "triads": triads}


def save_tree(robot, path, title=""):
    """Draw :func:`tree` into ``path`` (.png, .svg or .pdf); returns what it drew."""
    check_output(path)
    figure, what = tree(robot, title)
    _save(figure, path)
    return what


def validation(report, directory):
    """Histograms of a validation :class:`Report` into ``directory``: ``errors.png`` (log10 of
    each sample's C-vs-Python error, per function) and ``ik_iterations.png`` (Newton steps per
    IK target, per end effector). Returns the paths written."""
    try:
        os.makedirs(directory, exist_ok=True)
    except OSError as exc:
        raise PlotError(f"{directory}: cannot create it ({exc.strerror})") from None
    written = []
    checks = [c for c in report.checks if c.errors]
    if checks:
        figure = _figure((8.0, max(3.0, 2.2 * len(checks))))
        for number, check in enumerate(checks, 1):
            axes = figure.add_subplot(len(checks), 1, number)
            floor = 1e-17   # exact agreement drawn at the floor
            values = np.log10(np.maximum(np.abs(np.array(check.errors, dtype=float)), floor))
            axes.hist(values[np.isfinite(values)], bins=30, color="tab:blue")
            if check.tolerance > 0 and math.isfinite(check.tolerance):
                axes.axvline(math.log10(check.tolerance), color="tab:red", linestyle="--",
                             label="tolerance")
                axes.legend(fontsize=7)
            axes.set_title(f"{check.function}: {check.cases} cases", fontsize=8)
            axes.set_xlabel("log10 error (1e-17: exact)", fontsize=7)
        path = os.path.join(directory, "errors.png")
        _save(figure, path)
        written.append(path)
    ik = [c for c in report.checks if c.iterations]
    if ik:
        figure = _figure((8.0, max(3.0, 2.4 * len(ik))))
        for number, check in enumerate(ik, 1):
            axes = figure.add_subplot(len(ik), 1, number)
            axes.hist(check.iterations, bins=min(40, max(check.iterations) + 1),
                      color="tab:green")
            axes.set_title(f"{check.function}: Newton steps per target ({check.note})",
                           fontsize=8)
            axes.set_xlabel("iterations", fontsize=7)
        path = os.path.join(directory, "ik_iterations.png")
        _save(figure, path)
        written.append(path)
    return written
