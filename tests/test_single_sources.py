"""Facts that live in one place (issue 28): each test fails if a second copy appears or the one
source stops being what its users read."""
import json
import os
import re

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PACKAGE = os.path.join(ROOT, "tripgen")


def package_sources():
    for dirpath, _, names in os.walk(PACKAGE):
        for name in sorted(names):
            if name.endswith(".py"):
                path = os.path.join(dirpath, name)
                with open(path, encoding="utf-8") as handle:
                    yield os.path.relpath(path, ROOT), handle.read()


def test_the_model_file_suffixes_are_spelled_once():
    from tripgen.constants import MODEL_FILE_FORMATS
    from tripgen.readers.loading import READERS
    assert {reader for _, reader in MODEL_FILE_FORMATS} == set(READERS)
    spelled = [path for path, text in package_sources() if '".dh.yml"' in text]
    assert spelled == [os.path.join("tripgen", "constants.py")]


@pytest.mark.parametrize("suffix", [".urdf.xacro", ".xacro", ".urdf", ".xml", ".dh.json",
                                    ".dh.yaml", ".dh.yml"])
def test_every_model_suffix_has_its_reader(suffix, tmp_path):
    from tripgen.constants import MODEL_FILE_FORMATS
    from tripgen.errors import ModelError
    from tripgen.readers.loading import READERS, load_robot
    what = READERS[dict(MODEL_FILE_FORMATS)[suffix]][0]
    with pytest.raises(ModelError, match=re.escape(f"no such {what}")):
        load_robot(str(tmp_path / f"missing{suffix}"))


def test_the_version_is_spelled_once():
    import tomllib
    import tripgen
    with open(os.path.join(ROOT, "pyproject.toml"), "rb") as handle:
        project = tomllib.load(handle)["project"]
    assert "version" not in project and "version" in project["dynamic"]
    spelled = [path for path, text in package_sources()
               if re.search(r"^__version__ = ", text, re.M)]
    assert spelled == [os.path.join("tripgen", "__init__.py")]
    from importlib.metadata import version
    assert version("tripgen") == tripgen.__version__


def test_the_examples_are_listed_once():
    """generated/ holds exactly tripgen.robots.examples' folders, each built by a builder of
    tripgen.robots.EXAMPLES; the firmware tests build from that list."""
    from tripgen.robots import EXAMPLES as BUILDERS
    from tripgen.robots.examples import EXAMPLES, PREFIXES
    builders = {builder.__name__ for builder in BUILDERS.values()}
    for model, _, _, _ in EXAMPLES:
        module, _, attribute = model.partition(":")
        assert module == "tripgen.robots" and attribute in builders, model
    folders = {n for n in os.listdir(os.path.join(ROOT, "generated"))
               if os.path.isdir(os.path.join(ROOT, "generated", n))}
    assert folders == set(PREFIXES)
    # no second list of them: the firmware tests' folder -> prefix pairs came from PREFIXES
    pair = re.compile(r"""["']ur5_float["']\s*:\s*["']ur5f["']""")
    spelled = []
    for top in ("tripgen", "firmware_tests", "benchmarks"):
        for dirpath, _, names in os.walk(os.path.join(ROOT, top)):
            for name in names:
                if name.endswith(".py"):
                    with open(os.path.join(dirpath, name), encoding="utf-8") as handle:
                        if pair.search(handle.read()):
                            spelled.append(name)
    assert spelled == []


def test_the_model_hash_is_the_hash_of_what_is_generated(tmp_path):
    """The hash names the generated files (rendered without the model's name), so that a
    change of tripgen that writes the same C keeps it: recomputed from the files here, equal for
    two spellings of one model, and different for another limit."""
    from tripgen.codegen.api import generate_with_spec
    from tripgen.codegen.ir import HASH_PLACEHOLDER, output_hash
    from tripgen.readers.loading import load_robot
    from tripgen.robots import urdf_path
    spec, files = generate_with_spec(load_robot("tripgen.robots:ur5"), "arm", None, "double", "")
    blank = {path: text.replace(spec.model_hash, HASH_PLACEHOLDER)
             for path, text in files.items() if path != "tripgen.json"}
    assert spec.model_hash in files["arm.h"] and output_hash(blank) == spec.model_hash
    path = str(urdf_path("ur5"))
    again, _ = generate_with_spec(load_robot(path), "arm", None, "double", path, path)
    assert again.model_hash == spec.model_hash
    text = open(path, encoding="utf-8").read().replace('upper="6.283185307179586"',
                                                        'upper="6.2"', 1)
    assert text != open(path, encoding="utf-8").read()
    other = str(tmp_path / "ur5.urdf")
    with open(other, "w", encoding="utf-8") as handle:
        handle.write(text)
    changed, _ = generate_with_spec(load_robot(other), "arm", None, "double", other)
    assert changed.model_hash != spec.model_hash


def test_no_module_runtime_file_or_template_is_over_600_lines():
    # (the runtime was split by algorithm and the fuzz harness's template into includes, issue
    # 28: a file that grows past the bound is split too)
    long = []
    for root in (PACKAGE, os.path.join(ROOT, "templates")):
        for dirpath, _, names in os.walk(root):
            for name in names:
                if name.endswith((".py", ".c", ".h", ".j2")):
                    with open(os.path.join(dirpath, name), encoding="utf-8") as handle:
                        if sum(1 for _ in handle) > 600:
                            long.append(name)
    assert long == []


def _struct_fields(header):
    """``{type name: [field, ...]}`` of the structs tgrt.h defines."""
    text = re.sub(r"/\*.*?\*/", " ", header, flags=re.S)
    structs = {}
    for body, name in re.findall(r"typedef struct \{(.*?)\} (tgrt_\w+_t);", text, re.S):
        structs[name] = body
    for name, body in re.findall(r"struct (tgrt_\w+) \{(.*?)\};", text, re.S):
        structs[f"{name}_t"] = body
    fields = {}
    for name, body in structs.items():
        names = []
        for declaration in body.split(";"):
            declaration = " ".join(declaration.split())
            if not declaration:
                continue
            pointer = re.match(r".*?\(\s*\*\s*(\w+)\s*\)\s*\(", declaration)   # a function pointer
            if pointer:
                names.append(pointer.group(1))
                continue
            # "const int *index", "int nx, nf", "tgrt_real_t h[7][3]": the type, then names
            items = re.sub(r"\[[^\]]*\]", "", declaration).split(",")
            names.append(re.findall(r"\w+", items[0])[-1])
            names += [re.findall(r"\w+", item)[0] for item in items[1:]]
        fields[name] = names
    return fields


def test_the_descriptors_name_every_field_of_the_runtimes_structs():
    """The generated descriptors are designated initialisers (no field order to keep in step
    with tgrt.h by hand): each names every field of its struct, exactly once."""
    with open(os.path.join(ROOT, "templates", "runtime", "tgrt.h"), encoding="utf-8") as handle:
        fields = _struct_fields(handle.read())
    assert fields["tgrt_chain_t"][:3] == ["n", "nq", "index"]
    assert "solve_closures" in fields["tgrt_chain_t"] and "sign4" in fields["tgrt_closed_form_t"]
    seen = set()
    for folder in ("ur5", "triped_leg", "excavator_closure", "panda"):
        with open(os.path.join(ROOT, "generated", folder, "tripgen.json"), encoding="utf-8") as h:
            prefix = json.load(h)["name"]
        with open(os.path.join(ROOT, "generated", folder, f"{prefix}.c"), encoding="utf-8") as h:
            source = h.read()
        for kind, body in re.findall(rf"static const {prefix}_rt_(\w+_t) \w+(?:\[\d+\])? = "
                                     r"\{(.*?)\n\};", source, re.S):
            name = f"tgrt_{kind}"
            elements = re.split(r"\}\s*,\s*\{", body) if kind == "closure_use_t" else [body]
            for element in elements:
                designated = re.findall(r"(?<![\w.])\.(\w+) =", element)
                assert sorted(designated) == sorted(fields[name]), (folder, name)
            seen.add(name)
    assert seen == {"tgrt_closure_t", "tgrt_closure_use_t", "tgrt_chain_t",
                    "tgrt_ik_kernels_t", "tgrt_closed_form_t"}


def _imports(source):
    """Every module a source imports, relative imports resolved to their dotted tail."""
    import ast
    found = set()
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Import):
            found.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            base = "." * node.level + (node.module or "")
            found.add(base)
            found.update(f"{base}.{alias.name}" if node.module else base + alias.name
                         for alias in node.names)
    return found


def test_the_model_imports_neither_casadi_nor_the_symbolic_layer():
    offending = []
    for path, source in package_sources():
        if path.startswith(os.path.join("tripgen", "model") + os.sep):
            offending += [(path, name) for name in _imports(source)
                          if name.split(".")[0] == "casadi" or "symbolic" in name.split(".")]
    assert offending == []


def test_no_code_outside_the_group_classes_compares_a_group_kind():
    # a kind compared as a string (g.kind == "closure") or tested by class (isinstance(g,
    # MimicGroup)) outside model/group.py, which defines the kinds
    kinds = r"""\s*[(\[{]?\s*["'](open|mimic|mapped|closure)["']"""
    pattern = re.compile(r"\.kind\s*(==|!=|\bin\b|\bnot in\b)" + kinds +
                         r"|isinstance\([^)]*(MimicGroup|OpenKinematicGroup)")
    offending = []
    for path, source in package_sources():
        if path == os.path.join("tripgen", "model", "group.py"):
            continue
        offending += [f"{path}:{n}" for n, line in enumerate(source.splitlines(), 1)
                      if pattern.search(line)]
    for dirpath, _, names in os.walk(os.path.join(ROOT, "templates")):
        for name in names:
            if name.endswith(".pyc"):
                continue
            with open(os.path.join(dirpath, name), encoding="utf-8") as handle:
                offending += [f"{name}:{n}" for n, line in enumerate(handle, 1)
                              if re.search(r"\.kind\s*(==|!=)" + kinds, line)]
    assert offending == []


def test_no_code_changes_the_working_folder():
    assert [path for path, source in package_sources() if "chdir(" in source] == []


def test_templates_compare_no_type_name():
    # templates are layout: they test the IR's booleans (spec.single), never "float" by name
    offending = []
    for dirpath, _, names in os.walk(os.path.join(ROOT, "templates")):
        for name in names:
            if name.endswith(".j2"):
                with open(os.path.join(dirpath, name), encoding="utf-8") as handle:
                    offending += [f"{name}:{n}" for n, line in enumerate(handle, 1)
                                  if re.search(r"""(==|!=)\s*["'](float|double)["']""", line)]
    assert offending == []
