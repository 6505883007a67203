"""The casadi boundary (tripgen.codegen.casadi_text): the C text casadi writes for a small kernel
is the text the rewrites were written against (a casadi release that writes another fails here,
naming the rewrites to re-check), each rewrite gives its known result, and each refuses a shape
it does not know instead of passing it on."""
import os

import casadi
import pytest

from tripgen.codegen import casadi_text

GOLDEN = os.path.join(os.path.dirname(os.path.abspath(__file__)), "data", "casadi")
REWRITES = {"raw": "generated_text (casadi's own text: floatify, runtime_trig and share_sincos "
                   "match its shape)",
            "shipped": "floatify, runtime_trig and share_sincos"}


def kernel():
    """A revolute joint's sine and cosine, a constant, and a second joint's pair split by an
    assignment: the shapes the rewrites meet in every robot's kernels."""
    q = casadi.SX.sym("q", 2)
    return casadi.Function("k", [q], [casadi.vertcat(0.5 * casadi.sin(q[0]), casadi.cos(q[0]),
                                                     casadi.sqrt(q[1]) * casadi.sin(q[1]),
                                                     1.25e-3 + casadi.cos(q[1]))])


def texts(real):
    raw = casadi_text.generated_text([kernel()], "t", real, "t_kernels")
    shipped = casadi_text.kernel_sources([kernel()], "t", real, "t_kernels")
    return {"raw": raw, "shipped": shipped}


@pytest.mark.parametrize("real", ["double", "float"])
@pytest.mark.parametrize("stage", ["raw", "shipped"])
def test_casadis_text_is_the_one_the_rewrites_know(real, stage):
    source, header = texts(real)[stage]
    for text, suffix in ((source, ".c"), (header, ".h")):
        path = os.path.join(GOLDEN, f"{stage}_{real}{suffix}")
        if os.environ.get("TRIPGEN_UPDATE_GOLDEN"):
            with open(path, "w", encoding="utf-8") as handle:
                handle.write(text)
        with open(path, encoding="utf-8") as handle:
            assert text == handle.read(), (
                f"casadi {casadi.__version__} writes other C than {path} holds: re-check "
                f"{REWRITES[stage]} (then TRIPGEN_UPDATE_GOLDEN=1 rewrites the files)")


def test_the_float_kernel_pairs_each_joints_sine_and_cosine():
    source, _ = texts("float")["shipped"]
    assert source.count("t_rt_sincos(") == 2
    assert "sinf(" not in source and "cosf(" not in source and "sqrtf(" in source
    assert "0.5f" in source or "5.0000000000000000e-01f" in source


def test_floatify_refuses_a_double_it_does_not_turn():
    with pytest.raises(casadi_text.CasadiTextChanged, match="floatify"):
        casadi_text.floatify("static double casadi_sq(double x) { return x*x; }")
    assert casadi_text.floatify('/* double */ r = "double"; a1=sin(a0);') == \
        '/* double */ r = "double"; a1=sinf(a0);'


def test_share_sincos_refuses_calls_of_another_shape():
    with pytest.raises(casadi_text.CasadiTextChanged, match="share_sincos"):
        casadi_text.share_sincos("static int casadi_f0(void) {\n  a1 = t_rt_sin(a0);\n}", "t")
    source = "static int casadi_f0(void) {\n  a1=t_rt_sin(a0);\n  a2=t_rt_cos(a0);\n}"
    assert casadi_text.share_sincos(source, "t").split("\n")[1:4] == [
        "  casadi_real tg_0;", "  t_rt_sincos(a0, &a1, &tg_0);", "  a2=tg_0;"]
