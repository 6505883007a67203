"""The example robots whose generated C is committed under ``generated/``.

``python -m tripgen.robots.examples generated`` regenerates them; ``--check`` exits 1 if any is
stale.  The model is named by ``package.module:attribute`` so the recorded manifests do not depend
on where the repository lives.
"""
import argparse
import os
import sys

# (model, --name, --real, output folder under the root)
EXAMPLES = [
    ("tripgen.robots:ur5", "ur5", "double", "ur5"),
    ("tripgen.robots:ur5", "ur5f", "float", "ur5_float"),
    ("tripgen.robots:panda", "panda", "double", "panda"),
    ("tripgen.robots:panda", "pandaf", "float", "panda_float"),
    ("tripgen.robots:geometric_excavator", "excavator", "double", "excavator"),
    ("tripgen.robots:closure_excavator", "excavator_closure", "double", "excavator_closure"),
    ("tripgen.robots:triped_leg", "leg", "double", "triped_leg"),
    ("tripgen.robots:triped_leg", "legf", "float", "triped_leg_float"),
    ("tripgen.robots:triped", "triped", "double", "triped"),
]


# output folder -> C prefix (what the firmware tests and the budget build from generated/)
PREFIXES = {folder: name for _, name, _, folder in EXAMPLES}


def render_all():
    """``{folder: {file: text}}`` for every example."""
    from ..codegen.api import generate
    from ..readers.loading import load_robot
    return {folder: generate(load_robot(model), name, None, real, model)
            for model, name, real, folder in EXAMPLES}


def main(argv=None):
    from ..codegen.write import stale_files, write_files
    parser = argparse.ArgumentParser(prog="python -m tripgen.robots.examples")
    parser.add_argument("root", help="the generated/ folder")
    parser.add_argument("--check", action="store_true", help="exit 1 if any example is stale")
    args = parser.parse_args(argv)
    stale = []
    for folder, files in render_all().items():
        out = os.path.join(args.root, folder)
        if args.check:
            stale += [os.path.join(folder, f) for f in stale_files(files, out)]
        else:
            changed = write_files(files, out)
            print(f"{out}: {len(changed)} of {len(files)} files written")
    if stale:
        print("stale generated files (run make generate):\n  " + "\n  ".join(stale))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
