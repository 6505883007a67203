"""docs/c-api.md, the C API page of the guide, written from the table of entry points (the rows
every generated header declares), so that it cannot drift from the C: each kind of function with
its declaration as the shipped examples have it, what it does and the statuses it may return.

``python -m tripgen.codegen.api_doc docs/c-api.md`` writes it; ``--check`` exits 1 if stale.
"""
import argparse
import sys

from ..constants import STATUS_MEANINGS, Status
from .entry_points import KINDS, SCOPES, SUMMARIES

# the examples whose tables show every kind: an arm with closed forms, a 7R arm with a given
# joint, a closed chain with groups and tracking (model, --name)
EXAMPLES = [("tripgen.robots:ur5", "arm"), ("tripgen.robots:panda", "panda"),
            ("tripgen.robots:triped_leg", "leg")]
SCOPE_TITLES = {"robot": "The robot", "group": "Each closure or mapped group",
                "endeffector": "Each end effector"}


def _rows():
    """{kind: (example model, row)}: each kind's row in the first example that has it (for the
    robot's and groups' functions the closed chain first: its statuses include a closure's)."""
    from ..readers.loading import load_robot
    from .api import build_spec
    specs = [(model, build_spec(load_robot(model), name)[0]) for model, name in EXAMPLES]
    rows = {}
    for kind in KINDS:
        order = specs if SCOPES[kind] == "endeffector" else specs[::-1]
        for model, spec in order:
            row = next((r for r in spec.entry_points if r.kind == kind), None)
            if row is not None:
                rows[kind] = (model, row)
                break
    return rows


def render():
    rows = _rows()
    missing = [kind for kind in KINDS if kind not in rows]
    if missing:
        raise RuntimeError(f"no example has a function of kind {', '.join(missing)}")
    lines = ["# The C API", "",
             "Every public function of a generated folder is a row of its table of entry points "
             "(`tripgen.codegen.entry_points`; the folder's `tripgen.json` lists its rows). This "
             "page is written from that table (`python -m tripgen.codegen.api_doc "
             "docs/c-api.md`; a test keeps it current), with the declarations as the shipped "
             "examples have them: `arm` is the UR5 (`tripgen.robots:ur5`), `panda` the Panda "
             "(joint 7 given), `leg` a TriPed leg (a closed chain). In your folder the prefix "
             "is your `--name`, and `<ee>` each end effector's identifier. Which functions a "
             "folder has depends on the robot: `jacobian_compact`, `ik` and `ik_step` where a "
             "coordinate moves the end effector, `ik_all` and `ik_nearest` where its chain has "
             "a closed form (`tripgen info` says which), the group and `track_` functions with "
             "closure groups. The header of your folder says the rest: tolerances, branch "
             "orders, what each closed form solves.", "",
             "Statuses (`<P>_OK` is 0):", ""]
    for status in Status:
        lines.append(f"- `<P>_{status.name}` ({int(status)}): {STATUS_MEANINGS[status]}")
    lines += ["", "Every function reads all of its inputs before it writes an output (outputs may "
              "alias inputs); none allocates, prints or keeps state outside its arguments.", ""]
    for scope in ("robot", "group", "endeffector"):
        lines += [f"## {SCOPE_TITLES[scope]}", ""]
        for kind in (k for k in KINDS if SCOPES[k] == scope):
            model, row = rows[kind]
            statuses = ", ".join(f"`{s}`" for s in ("OK",) + row.statuses) \
                if row.returns == "int" else "none (void)"
            lines += [f"### `{kind}`", "", SUMMARIES[kind], "", "```c", row.declaration, "```",
                      "", f"Statuses: {statuses}. (From `{model}`.)", ""]
    lines += ["[The guide](README.md) · [tripgen](../README.md)"]
    return "\n".join(lines) + "\n"


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python -m tripgen.codegen.api_doc")
    parser.add_argument("path", help="docs/c-api.md")
    parser.add_argument("--check", action="store_true", help="exit 1 if the file is stale")
    args = parser.parse_args(argv)
    text = render()
    if args.check:
        try:
            with open(args.path, encoding="utf-8") as handle:
                current = handle.read()
        except OSError:
            current = None
        if current != text:
            print(f"{args.path} is stale: python -m tripgen.codegen.api_doc {args.path}",
                  file=sys.stderr)
            return 1
        return 0
    with open(args.path, "w", encoding="utf-8") as handle:
        handle.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
