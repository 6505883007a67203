"""Facts that live in one place (issue 28): each test fails if a second copy appears or the one
source stops being what its users read."""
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
    from tripgen.loading import READERS
    assert {reader for _, reader in MODEL_FILE_FORMATS} == set(READERS)
    spelled = [path for path, text in package_sources() if '".dh.yml"' in text]
    assert spelled == [os.path.join("tripgen", "constants.py")]


@pytest.mark.parametrize("suffix", [".urdf.xacro", ".xacro", ".urdf", ".xml", ".dh.json",
                                    ".dh.yaml", ".dh.yml"])
def test_every_model_suffix_has_its_reader(suffix, tmp_path):
    from tripgen.constants import MODEL_FILE_FORMATS
    from tripgen.errors import ModelError
    from tripgen.loading import READERS, load_robot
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
    import sys
    from tripgen.robots import EXAMPLES as BUILDERS
    from tripgen.robots.examples import EXAMPLES, PREFIXES
    builders = {builder.__name__ for builder in BUILDERS.values()}
    for model, _, _, _ in EXAMPLES:
        module, _, attribute = model.partition(":")
        assert module == "tripgen.robots" and attribute in builders, model
    folders = {n for n in os.listdir(os.path.join(ROOT, "generated"))
               if os.path.isdir(os.path.join(ROOT, "generated", n))}
    assert folders == set(PREFIXES)
    sys.path.insert(0, os.path.join(ROOT, "firmware_tests"))
    try:
        import build
    finally:
        sys.path.pop(0)
    assert build.HOST_ROBOTS == PREFIXES
    for target in build.TARGETS.values():
        assert target["robots"].items() <= PREFIXES.items()


def test_the_model_hash_is_the_hash_of_what_is_generated(tmp_path):
    """The hash names the generated files (rendered without the model's name), so that a
    change of tripgen that writes the same C keeps it: recomputed from the files here, equal for
    two spellings of one model, and different for another limit."""
    from tripgen.codegen.api import generate_with_spec
    from tripgen.codegen.ir import HASH_PLACEHOLDER, output_hash
    from tripgen.loading import load_robot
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
