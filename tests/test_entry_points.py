"""The table of entry points is the one list of a folder's public functions: the header declares
exactly its rows, the fuzzing harness and the budget call every row, every kind has a name, a
fuzz scenario and a budget call, and no two model names give one C name."""
import json
import os
import re
import subprocess

import pytest

from tripgen.codegen import entry_points
from tripgen.codegen.api import build_spec, generate
from tripgen.codegen.naming import FUNCTION_NAMES, NamingClash, check_unique
from tripgen.readers.loading import load_robot
from tripgen.robots import examples, urdf_path
from tripgen.validate import vectors

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
GENERATED = os.path.join(ROOT, "generated")
DECLARED = re.compile(r"^(?:int|void) (\w+)\(", re.M)


def folders():
    return [folder for _, _, _, folder in examples.EXAMPLES]


@pytest.mark.parametrize("folder", folders())
def test_header_declares_exactly_the_table(folder):
    directory = os.path.join(GENERATED, folder)
    with open(os.path.join(directory, "tripgen.json")) as handle:
        manifest = json.load(handle)
    with open(os.path.join(directory, f"{manifest['name']}.h")) as handle:
        declared = DECLARED.findall(handle.read())
    table = [row["name"] for row in manifest["entry_points"]]
    assert declared == table
    assert len(set(table)) == len(table)


def test_every_kind_has_a_name_a_fuzz_scenario_and_a_budget_call():
    kinds = set(entry_points.KINDS)
    assert set(FUNCTION_NAMES) == kinds
    assert set(vectors.FUZZ_SCENARIOS) == kinds
    assert set(vectors.BUDGET_CALLS) == kinds
    assert set(entry_points.SCOPES) == kinds


@pytest.mark.parametrize("model", ["tripgen.robots:ur5", "tripgen.robots:panda",
                                   "tripgen.robots:triped", "tripgen.robots:geometric_excavator"])
def test_fuzz_and_budget_call_every_row(model):
    spec, _ = build_spec(load_robot(model), "r")
    drawn = set(vectors.fuzz_scenarios(spec))
    rows = {row.name for row in spec.entry_points}
    # each row's scenario is drawn (robot-wide tracking: by the end effectors' tracking)
    for row in spec.entry_points:
        pattern, _ = vectors.FUZZ_SCENARIOS[row.kind]
        if pattern is not None and not (row.kind == "ik_all" and spec.has("ik_all_given",
                                                                         row.owner)):
            assert pattern.format(i=row.ident) in drawn, row.name
    assert {f"r_{call['name']}" for call in vectors.budget_calls(spec)} == rows
    kinds = {row.kind for row in spec.entry_points}
    if spec.closure_groups:
        assert {"track_init", "track_fk"} <= kinds
    if any(ee.closed_form for ee in spec.endeffectors):
        assert {"ik_all", "ik_nearest"} <= kinds


def clash_names():
    """Every end-effector name that would make one kind's C name of that end effector another
    kind's of ``tool0`` (``{p}_ik_{i}`` of ``all_tool0`` is ``{p}_ik_all_{i}`` of ``tool0``),
    from the C names of all kinds."""
    infix = {kind: pattern[len("{p}_"):-len("{i}")] for kind, pattern in FUNCTION_NAMES.items()
             if pattern.endswith("_{i}")}
    names = set()
    for short in infix.values():
        for long in infix.values():
            if long != short and long.startswith(short):
                names.add(long[len(short):] + "tool0")
    return sorted(names)



# the kinds' clashes, a file-scope object's (the IK kernels' table) and names that merely look
# like function names
CLASHING = tuple(clash_names()) + ("kernels_tool0", "ik_tool0", "jacobian_compact_tool0",
                                   "track_fk_tool0")


def clashing_arm(tmp_path):
    """The UR5 with fixed frames whose names end in another frame's function names."""
    with open(urdf_path("ur5")) as handle:
        text = handle.read()
    extra = "".join(f'<link name="{n}"/><joint name="{n}_fixed" type="fixed"><parent '
                    f'link="tool0"/><child link="{n}"/><origin xyz="0 0 {0.01 * (i + 1)}"/>'
                    f'</joint>' for i, n in enumerate(CLASHING))
    path = tmp_path / "clash.urdf"
    path.write_text(text.replace("</robot>", extra + "</robot>"))
    return load_robot(str(path))


def test_names_ending_in_another_frames_functions_compile(tmp_path):
    """Every generated kind of ``tool0`` beside frames named like its functions: the header and
    source compile and every name is distinct."""
    robot = clashing_arm(tmp_path)
    files = generate(robot, "arm", ["tool0", *CLASHING])
    for name, text in files.items():
        (tmp_path / name).write_text(text)
    manifest = json.loads(files["tripgen.json"])
    names = [row["name"] for row in manifest["entry_points"]]
    assert len(set(names)) == len(names)
    kinds = {row["kind"] for row in manifest["entry_points"] if row["owner"] == "tool0"}
    assert {"fk", "jacobian", "jacobian_compact", "ik", "ik_step", "ik_all",
            "ik_nearest"} <= kinds
    idents = manifest["c_names"]["endeffectors"]
    assert idents["all_tool0"] == "ee_all_tool0" and idents["nearest_tool0"] == \
        "ee_nearest_tool0"
    subprocess.run(["gcc", "-std=c99", "-Wall", "-Werror", "-fsyntax-only", "arm.c"],
                   cwd=tmp_path, check=True, capture_output=True)


def test_a_clash_the_rules_cannot_resolve_names_both_owners():
    row = entry_points.EntryPoint("fk", "a", "x", "p_fk_x", "int", (), ())
    other = entry_points.EntryPoint("ik", "b", "y", "p_fk_x", "int", (), ())
    with pytest.raises(NamingClash, match=r"p_fk_x would be both fk of endeffector 'a' and "
                                          r"ik of endeffector 'b'"):
        check_unique("p", [row, other], {}, {})
    # a group constant and an end effector's function
    clash = entry_points.EntryPoint("fk", "frame", "q_index_g", "p_q_index_g", "int", (), ())
    with pytest.raises(NamingClash, match="constant of group 'g'"):
        check_unique("p", [clash], {}, {"g": "g"})


def test_every_kind_s_clashing_names_are_resolved():
    from tripgen.codegen.naming import Names
    names = clash_names()
    assert {"all_tool0", "nearest_tool0", "given_tool0", "step_tool0", "compact_tool0",
            "all_given_tool0"} <= set(names)
    idents = Names("p", ["tool0", *names]).endeffectors
    every = [FUNCTION_NAMES[kind].format(p="p", i=ident) for kind in FUNCTION_NAMES
             if FUNCTION_NAMES[kind].endswith("_{i}") for ident in idents.values()]
    assert len(set(every)) == len(every)
    rows = [entry_points.EntryPoint(kind, owner, ident, FUNCTION_NAMES[kind].format(
        p="p", i=ident), "int", (), ()) for kind in FUNCTION_NAMES
        if FUNCTION_NAMES[kind].endswith("_{i}") for owner, ident in idents.items()]
    check_unique("p", rows, idents, {})
