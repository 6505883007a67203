"""The ``tripgen`` command line.

Exit codes: 0 success, 2 usage error, 3 model error.  Errors are one line on stderr, never a
traceback.
"""
import argparse
import math
import sys

import numpy as np

from . import __version__
from .errors import TripgenError
from .loading import load_robot
from .model import forward_kinematics

EXIT_OK, EXIT_STALE, EXIT_USAGE, EXIT_MODEL = 0, 1, 2, 3


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        self.print_usage(sys.stderr)
        print(f"tripgen: error: {message}", file=sys.stderr)
        sys.exit(EXIT_USAGE)


def _bound(value):
    return "-inf" if value == -math.inf else "inf" if value == math.inf else f"{value:.6g}"


def describe(robot, title):
    """Human-readable summary: coordinates, limits, end effectors and their current poses."""
    lines = [f"{title}", f"  actuated coordinates ({len(robot.actuated_names)}), "
             f"virtual coordinates ({len(robot.virtual_keys)})"]
    state = robot.get_actuated_state()
    for name, (lower, upper) in robot.actuated_limits.items():
        lines.append(f"    {name:<28} = {state[name]: .6f}   limits [{_bound(lower)}, "
                     f"{_bound(upper)}]")
    lines.append(f"  end effectors (leaf frames): {', '.join(robot.leaf_frames)}")
    lines.append(f"  all frames: {len(robot.get_endeffectors())}")
    for ee in robot.leaf_frames:
        pose = np.round(forward_kinematics(robot, ee), 6) + 0.0   # + 0.0 turns -0.0 into 0.0
        lines.append(f"  pose of {ee} at this state (4x4, metres):")
        lines.extend("    " + " ".join(f"{x: .6f}" for x in row) for row in pose)
    return "\n".join(lines)


def _info(args):
    robot = load_robot(args.model)
    print(describe(robot, f"model {args.model}"))
    return EXIT_OK


def build_parser():
    parser = _Parser(prog="tripgen", description="Kinematics of rigid mechanisms as "
                                                 "dependency-free C.")
    parser.add_argument("--version", action="version", version=f"tripgen {__version__}")
    verbs = parser.add_subparsers(dest="verb", required=True, parser_class=_Parser)
    info = verbs.add_parser("info", help="print joints, limits, end effectors and sizes")
    info.add_argument("model", help="a .urdf file, path/to/file.py:attribute or "
                                    "package.module:attribute")
    info.set_defaults(run=_info)
    return parser


def main(argv=None):
    args = build_parser().parse_args(argv)
    try:
        return args.run(args)
    except TripgenError as exc:
        print(f"tripgen: error: {exc}", file=sys.stderr)
        return EXIT_MODEL


if __name__ == "__main__":
    sys.exit(main())
