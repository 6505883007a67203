"""How the generated C grows with the robot, beside a direct casadi geometric form, a plain damped
least-squares loop and Pinocchio's C++, side by side in one run.

    python benchmarks/scale_c.py [--sizes 6 12 24 48] [--out benchmarks/SCALE.md] [--no-pinocchio]
    python benchmarks/scale_c.py --smoke     # chains of 2 and 3 joints, the TriPed leg (CI)

Chains: random serial chains of n revolute joints (numpy seed 2026 + n), each joint's axis one of
+-x, +-y, +-z of its own frame, its origin a random offset and a random rpy rotation, limits +-2.9
rad, and a fixed tool frame 0.1 m out; plus the shipped robots (``generated/``: ur5, panda and the
TriPed leg, a closed chain).

Per chain:

* generated lines (every file tripgen writes for one end effector), ``-Os`` text (host gcc, and
  ``arm-none-eabi-gcc -mcpu=cortex-m4`` where installed, summed over the folder's objects),
  ``gcc -O2`` compile time of the folder and generation time (one run, noisy: wall time);
* instructions per call under valgrind's callgrind (exact; ``-O2``, averaged over 64 states):
  FK, Jacobian, one IK step (full pose and position only) and a position-only IK solve from a
  seed 0.3 rad off the answer -- against the same chain written directly in casadi (FK, and the
  Jacobian as ``z_i x (p - o_i)``, generated with casadi's own code generator) and a plain
  damped least-squares loop on that direct kernel (position rows only, the same damping law
  ``lambda = |e|^2/2 + 1e-9``, no limits, no stall test, no restarts, the same tolerance);
* ns per FK and Jacobian call of the generated C and of Pinocchio's C++ (``pin`` from PyPI,
  ``forwardKinematics`` + ``updateFramePlacement`` and ``computeFrameJacobian`` in
  ``LOCAL_WORLD_ALIGNED``), each the median of 5 interleaved batches.  Pinocchio's model is built
  in C++ from the same joint parameters (RX/RY/RZ joints for positive axes, RevoluteUnaligned for
  negative ones) and checked against tripgen's FK to 1e-9 before timing.

Growth is the log-log slope between the smallest and the largest size (1.0 is linear).  Nothing
is asserted; figures are printed and written to ``--out``.
"""
import argparse
import glob
import math
import os
import platform
import re
import shutil
import subprocess
import sys
import tempfile
import time

import numpy as np

import casadi
import tripgen
from tripgen import Robot, forward_kinematics, from_urdf
from tripgen.codegen.api import generate
from tripgen.codegen.write import write_files
from tripgen.errors import ClosureError

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ik_python import source_version  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SHIPPED = [("ur5", "ur5", "tool0"), ("panda", "panda", "panda_hand_tcp"),
           ("triped_leg", "leg", "A_LL_Joint_FCS")]
STATES = 64
# the optimisation levels of the size and speed builds; the smoke run compiles everything at -O0
# (its figures mean nothing; it runs the whole path in a few seconds)
OPT = {"size": "-Os", "speed": "-O2"}
AXES = [(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1)]


# --- the chains -------------------------------------------------------------------------------
def chain_parameters(n):
    rng = np.random.default_rng(2026 + n)
    joints = []
    for _ in range(n):
        joints.append({"xyz": rng.uniform(-0.15, 0.15, 3) + np.array([0.0, 0.0, 0.08]),
                       "rpy": rng.uniform(-math.pi, math.pi, 3),
                       "axis": AXES[int(rng.integers(len(AXES)))]})
    return joints


def chain_urdf(joints, path):
    parts = ['<robot name="chain"><link name="base"/>']
    parent = "base"
    for i, j in enumerate(joints, 1):
        xyz = " ".join(repr(float(v)) for v in j["xyz"])
        rpy = " ".join(repr(float(v)) for v in j["rpy"])
        axis = " ".join(str(v) for v in j["axis"])
        parts.append(f'<link name="l{i}"/><joint name="j{i}" type="revolute">'
                     f'<parent link="{parent}"/><child link="l{i}"/>'
                     f'<origin xyz="{xyz}" rpy="{rpy}"/><axis xyz="{axis}"/>'
                     f'<limit lower="-2.9" upper="2.9" effort="1" velocity="1"/></joint>')
        parent = f"l{i}"
    parts.append(f'<link name="tool"/><joint name="tool_joint" type="fixed"><parent link="{parent}"/>'
                 f'<child link="tool"/><origin xyz="0 0 0.1"/></joint></robot>')
    with open(path, "w") as handle:
        handle.write("".join(parts))


def humanoid_urdf(path):
    """A 32-joint humanoid with 16 leaves, shaped like published ones: 2 waist, 2 neck, 7 per
    arm and a thumb joint, 6 per leg; leaf frames for cameras, IMUs, a lidar, finger tips, soles
    and toes.  Odd axes and offsets come from a fixed random stream."""
    rng = np.random.default_rng(32)
    parts, joints = ['<robot name="humanoid"><link name="pelvis"/>'], [0]

    def joint(name, parent, axis="0 0 1", kind="revolute", xyz=None):
        xyz = xyz if xyz is not None else " ".join(f"{v:.4f}" for v in rng.uniform(-0.1, 0.1, 3))
        rpy = " ".join(f"{v:.4f}" for v in rng.uniform(-0.3, 0.3, 3))
        limit = '<limit lower="-2" upper="2" effort="1" velocity="1"/>' if kind == "revolute" else ""
        parts.append(f'<link name="{name}_link"/><joint name="{name}" type="{kind}">'
                     f'<parent link="{parent}"/><child link="{name}_link"/>'
                     f'<origin xyz="{xyz}" rpy="{rpy}"/><axis xyz="{axis}"/>{limit}</joint>')
        joints[0] += kind == "revolute"
        return f"{name}_link"

    def chain(parent, names, axes):
        for name, axis in zip(names, axes):
            parent = joint(name, parent, axis)
        return parent

    def leaf(name, parent):
        joint(name, parent, kind="fixed")

    torso = chain("pelvis", ["waist_yaw", "waist_pitch"], ["0 0 1", "0 1 0"])
    head = chain(torso, ["neck_yaw", "neck_pitch"], ["0 0 1", "0 -1 0"])
    for name in ("camera_left", "camera_right", "head_imu"):
        leaf(name, head)
    for side in ("left", "right"):
        hand = chain(torso, [f"{side}_shoulder_pitch", f"{side}_shoulder_roll",
                             f"{side}_shoulder_yaw", f"{side}_elbow", f"{side}_wrist_yaw",
                             f"{side}_wrist_pitch", f"{side}_wrist_roll"],
                     ["0 1 0", "1 0 0", "0 0 1", "0 1 0", "0 0 -1", "0 1 0", "1 0 0"])
        leaf(f"{side}_tcp", hand)
        leaf(f"{side}_index_tip", hand)
        leaf(f"{side}_thumb_tip", joint(f"{side}_thumb", hand, "0.6 0.8 0"))
        foot = chain("pelvis", [f"{side}_hip_yaw", f"{side}_hip_roll", f"{side}_hip_pitch",
                                f"{side}_knee", f"{side}_ankle_pitch", f"{side}_ankle_roll"],
                     ["0 0 1", "1 0 0", "0 1 0", "0 1 0", "0 1 0", "-1 0 0"])
        leaf(f"{side}_sole", foot)
        leaf(f"{side}_toe", foot)
    for name in ("pelvis_imu", "lidar", "chest_camera"):
        leaf(name, torso if name != "pelvis_imu" else "pelvis")
    parts.append("</robot>")
    with open(path, "w") as handle:
        handle.write("".join(parts))
    return joints[0]


def measure_humanoid(work, arm, real):
    urdf = os.path.join(work, "humanoid.urdf")
    revolute = humanoid_urdf(urdf)
    start = time.perf_counter()
    robot = Robot(from_urdf(urdf))
    files = generate(robot, "hum", real=real)
    seconds = time.perf_counter() - start
    folder = os.path.join(work, f"hum_{real}")
    write_files(files, folder)
    leaves = len(robot.leaf_frames)
    row = {"name": f"humanoid ({revolute} joints, {leaves} leaves), {real}", "generate s": seconds,
           "lines": lines_of(folder), "text": text_bytes(folder, work, "gcc", []),
           "compile s": compile_seconds(folder, work)}
    if arm:
        row["m4 text"] = text_bytes(folder, work, "arm-none-eabi-gcc",
                                    ["-mcpu=cortex-m4", "-mthumb", "-mfloat-abi=hard",
                                     "-mfpu=fpv4-sp-d16", "-ffunction-sections"])
    return row


def rpy_matrix(r, p, y):
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), \
        math.sin(y)
    return np.array([[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                     [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                     [-sp, cp * sr, cp * cr]])


def direct_functions(joints):
    """The chain in casadi, written directly: FK, and the Jacobian as z_i x (p - o_i)."""
    q = casadi.SX.sym("q", len(joints))
    rotation, position = casadi.SX.eye(3), casadi.SX.zeros(3, 1)
    axes, origins = [], []
    for i, j in enumerate(joints):
        position = position + casadi.mtimes(rotation, casadi.DM(j["xyz"]))
        rotation = casadi.mtimes(rotation, casadi.DM(rpy_matrix(*j["rpy"])))
        k = int(np.argmax(np.abs(j["axis"])))
        sign = float(j["axis"][k])
        c, s = casadi.cos(q[i]), sign * casadi.sin(q[i])
        turn = [[c, -s, 0], [s, c, 0], [0, 0, 1]] if k == 2 else \
            [[1, 0, 0], [0, c, -s], [0, s, c]] if k == 0 else [[c, 0, s], [0, 1, 0], [-s, 0, c]]
        axes.append(sign * rotation[:, k])
        origins.append(position)
        rotation = casadi.mtimes(rotation, casadi.vertcat(*[casadi.horzcat(*row) for row in turn]))
    position = position + casadi.mtimes(rotation, casadi.DM([0, 0, 0.1]))
    pose = casadi.vertcat(casadi.horzcat(rotation, position), casadi.DM([[0, 0, 0, 1]]))
    columns = [casadi.vertcat(casadi.cross(a, position - o), a) for a, o in zip(axes, origins)]
    jac = casadi.horzcat(*columns)
    return [casadi.Function("d_fk", [q], [pose]), casadi.Function("d_jac", [q], [jac]),
            casadi.Function("d_fkjac", [q], [position, jac], {"cse": True})]


def write_direct(functions, directory):
    generator = casadi.CodeGenerator("direct.c", {"with_header": True, "casadi_int": "int"})
    for f in functions:
        generator.add(f)
    cwd = os.getcwd()
    try:
        os.chdir(directory)
        generator.generate()
    finally:
        os.chdir(cwd)


# --- the harness -------------------------------------------------------------------------------
HARNESS = r"""
#define _POSIX_C_SOURCE 199309L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include "{p}.h"
#ifdef WITH_DIRECT
#include "direct.h"
#endif
#define S {states}
static {p}_real_t qs[S][{P}_NQ], targets[S][16], seeds[S][{P}_NQ];
static volatile double sink;
#define NOINLINE __attribute__((noinline))

NOINLINE void run_fk(int k) {{ {p}_real_t pose[16]; int i;
  for (i = 0; i < k; ++i) {{ {p}_fk_{ee}(qs[i % S], pose); sink += pose[12]; }} }}
NOINLINE void run_jacobian(int k) {{ {p}_real_t jac[6 * {P}_NQ]; int i;
  for (i = 0; i < k; ++i) {{ {p}_jacobian_{ee}(qs[i % S], jac); sink += jac[0]; }} }}
NOINLINE void run_step(int k) {{ {p}_real_t next[{P}_NQ], res[3]; {p}_ik_options_t o; int i;
  {p}_ik_options_default(&o);
  for (i = 0; i < k; ++i) {{ {p}_ik_step_{ee}(seeds[i % S], targets[i % S], &o, next, res); sink += next[0]; }} }}
NOINLINE void run_step_position(int k) {{ {p}_real_t next[{P}_NQ], res[3]; {p}_ik_options_t o; int i;
  {p}_ik_options_default(&o); o.weights[3] = o.weights[4] = o.weights[5] = 0;
  for (i = 0; i < k; ++i) {{ {p}_ik_step_{ee}(seeds[i % S], targets[i % S], &o, next, res); sink += next[0]; }} }}
static int ik_ok = 0;
NOINLINE void run_ik_position(int k) {{ {p}_real_t q[{P}_NQ]; {p}_ik_options_t o; {p}_ik_result_t r; int i;
  {p}_ik_options_default(&o); o.weights[3] = o.weights[4] = o.weights[5] = 0;
  for (i = 0; i < k; ++i) {{ ik_ok += {p}_ik_{ee}(targets[i % S], seeds[i % S], &o, q, &r) == 0; sink += q[0]; }} }}
#ifdef {P}_NUM_CLOSURES
#if {P}_NUM_CLOSURES > 0
NOINLINE void run_track_fk(int k) {{ {p}_real_t pose[16]; {p}_track_t t; int i;
  {p}_track_init(&t, qs[0]);
  for (i = 0; i < k; ++i) {{ {p}_track_fk_{ee}(&t, qs[i % S], pose); sink += pose[12]; }} }}
#endif
#endif
#ifdef WITH_DIRECT
static void call(int (*f)(const double**, double**, int*, double*, int), const double *in,
                 double *out0, double *out1) {{
  const double *arg[1]; double *res[2]; int iw[64]; double w[4096];
  arg[0] = in; res[0] = out0; res[1] = out1; f(arg, res, iw, w, 0); }}
NOINLINE void run_direct_fk(int k) {{ double pose[16]; int i;
  for (i = 0; i < k; ++i) {{ call(d_fk, qs[i % S], pose, 0); sink += pose[12]; }} }}
NOINLINE void run_direct_jacobian(int k) {{ double jac[6 * {P}_NQ]; int i;
  for (i = 0; i < k; ++i) {{ call(d_jac, qs[i % S], jac, 0); sink += jac[0]; }} }}
/* a plain damped least-squares iteration on the position rows: dq = J^T (J J^T + l I)^-1 e */
static double dls_iteration(double *q, const double *target) {{
  double p[3], jac[6 * {P}_NQ], e[3], a[9], y[3], l, d0, l10, l20, d1, l21, d2; int i, r, c;
  call(d_fkjac, q, p, jac);
  for (r = 0; r < 3; ++r) e[r] = target[12 + r] - p[r];
  l = 0.5 * (e[0] * e[0] + e[1] * e[1] + e[2] * e[2]) + 1e-9;
  for (r = 0; r < 3; ++r) for (c = 0; c <= r; ++c) {{ double s = 0;
    for (i = 0; i < {P}_NQ; ++i) s += jac[6 * i + r] * jac[6 * i + c];
    a[3 * r + c] = s + (r == c ? l : 0); }}
  d0 = sqrt(a[0]); l10 = a[3] / d0; l20 = a[6] / d0; d1 = sqrt(a[4] - l10 * l10);
  l21 = (a[7] - l20 * l10) / d1; d2 = sqrt(a[8] - l20 * l20 - l21 * l21);
  y[0] = e[0] / d0; y[1] = (e[1] - l10 * y[0]) / d1; y[2] = (e[2] - l20 * y[0] - l21 * y[1]) / d2;
  y[2] /= d2; y[1] = (y[1] - l21 * y[2]) / d1; y[0] = (y[0] - l10 * y[1] - l20 * y[2]) / d0;
  for (i = 0; i < {P}_NQ; ++i) q[i] += jac[6 * i] * y[0] + jac[6 * i + 1] * y[1] + jac[6 * i + 2] * y[2];
  return sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]); }}
NOINLINE void run_dls_iteration(int k) {{ double q[{P}_NQ]; int i, j;
  for (i = 0; i < k; ++i) {{ for (j = 0; j < {P}_NQ; ++j) q[j] = seeds[i % S][j];
    sink += dls_iteration(q, targets[i % S]); }} }}
static int dls_ok = 0;
NOINLINE void run_dls_solve(int k) {{ double q[{P}_NQ]; int i, j, it;
  for (i = 0; i < k; ++i) {{ for (j = 0; j < {P}_NQ; ++j) q[j] = seeds[i % S][j];
    for (it = 0; it < 100; ++it) if (dls_iteration(q, targets[i % S]) <= 1e-9) {{ ++dls_ok; break; }}
    sink += q[0]; }} }}
#endif

static double now(void) {{ struct timespec t; clock_gettime(CLOCK_MONOTONIC, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec; }}

int main(int argc, char **argv) {{
  FILE *f = fopen(argv[2], "rb"); int i, k = atoi(argv[3]);
  double buffer[{P}_NQ > 16 ? {P}_NQ : 16];
  for (i = 0; i < S; ++i) {{ int j;
    if (fread(buffer, sizeof(double), {P}_NQ, f) != {P}_NQ) return 2;
    for (j = 0; j < {P}_NQ; ++j) qs[i][j] = ({p}_real_t)buffer[j];
    if (fread(buffer, sizeof(double), 16, f) != 16) return 2;
    for (j = 0; j < 16; ++j) targets[i][j] = ({p}_real_t)buffer[j];
    if (fread(buffer, sizeof(double), {P}_NQ, f) != {P}_NQ) return 2;
    for (j = 0; j < {P}_NQ; ++j) seeds[i][j] = ({p}_real_t)buffer[j]; }}
  fclose(f);
  if (argv[1][0] == 'c') {{   /* count: every function once, k calls, for callgrind */
    run_fk(k); run_jacobian(k); run_step(k); run_step_position(k); run_ik_position(k);
#ifdef {P}_NUM_CLOSURES
#if {P}_NUM_CLOSURES > 0
    run_track_fk(k);
#endif
#endif
#ifdef WITH_DIRECT
    run_direct_fk(k); run_direct_jacobian(k); run_dls_iteration(k); run_dls_solve(k);
    printf("dls_ok %d\n", dls_ok);
#endif
    printf("ik_ok %d\n", ik_ok);
  }} else {{   /* time: ns per FK and Jacobian call */
    double t0 = now(); run_fk(k); double t1 = now(); run_jacobian(k); double t2 = now();
    printf("%.3f %.3f\n", 1e9 * (t1 - t0) / k, 1e9 * (t2 - t1) / k);
  }}
  return 0;
}}
"""

PIN_HARNESS_HEAD = r"""
#include <pinocchio/multibody.hpp>
#include <pinocchio/algorithm/kinematics.hpp>
#include <pinocchio/algorithm/frames.hpp>
#include <pinocchio/algorithm/jacobian.hpp>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
using namespace pinocchio;
static volatile double sink;
static void bench(Model &model, FrameIndex frame, const double *states, int count, int k) {
  Data data(model);
  std::vector<Eigen::VectorXd> qs;
  for (int i = 0; i < count; ++i) qs.push_back(Eigen::Map<const Eigen::VectorXd>(states + i * model.nq, model.nq));
  Eigen::MatrixXd J(6, model.nv); J.setZero();
  forwardKinematics(model, data, qs[1]); updateFramePlacement(model, data, frame);
  const SE3 &m = data.oMf[frame];
  std::printf("check %.17g %.17g %.17g\n", m.translation()[0], m.translation()[1], m.translation()[2]);
  auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < k; ++i) { forwardKinematics(model, data, qs[i % count]);
    updateFramePlacement(model, data, frame); sink += data.oMf[frame].translation()[0]; }
  auto t1 = std::chrono::steady_clock::now();
  for (int i = 0; i < k; ++i) { computeFrameJacobian(model, data, qs[i % count], frame,
    LOCAL_WORLD_ALIGNED, J); sink += J(0, 0); }
  auto t2 = std::chrono::steady_clock::now();
  std::printf("%.3f %.3f\n", std::chrono::duration<double, std::nano>(t1 - t0).count() / k,
              std::chrono::duration<double, std::nano>(t2 - t1).count() / k);
}
"""


def pin_model_code(n, joints):
    lines = [f"static void chain_{n}(const double *states, int count, int k) {{",
             "  Model model; JointIndex parent = 0; Eigen::Matrix3d r;"]
    for i, j in enumerate(joints):
        rot = rpy_matrix(*j["rpy"])
        values = ", ".join(repr(float(v)) for v in rot.ravel())
        xyz = ", ".join(repr(float(v)) for v in j["xyz"])
        k = int(np.argmax(np.abs(j["axis"])))
        if j["axis"][k] > 0:
            joint = ["JointModelRX()", "JointModelRY()", "JointModelRZ()"][k]
        else:
            axis = ", ".join(str(float(v)) for v in j["axis"])
            joint = f"JointModelRevoluteUnaligned(Eigen::Vector3d({axis}))"
        lines.append(f"  r << {values};")
        lines.append(f"  parent = model.addJoint(parent, {joint}, SE3(r, Eigen::Vector3d({xyz})), "
                     f"\"j{i}\");")
    lines.append("  FrameIndex f = model.addFrame(Frame(\"tool\", parent, 0, SE3(Eigen::Matrix3d::"
                 "Identity(), Eigen::Vector3d(0, 0, 0.1)), OP_FRAME));")
    lines.append("  bench(model, f, states, count, k);\n}")
    return "\n".join(lines)


# --- measuring -----------------------------------------------------------------------------------
def run(command, **kwargs):
    result = subprocess.run(command, capture_output=True, text=True, **kwargs)
    if result.returncode:
        raise SystemExit(f"{' '.join(command[:3])} ... failed:\n{result.stderr[-3000:]}")
    return result


def sources_of(folder):
    return sorted(glob.glob(os.path.join(folder, "*.c")))


def lines_of(folder):
    total = 0
    for name in os.listdir(folder):
        if name.endswith((".c", ".h")):
            with open(os.path.join(folder, name), encoding="utf-8") as handle:
                total += sum(1 for _ in handle)
    return total


def text_bytes(folder, work, compiler, flags):
    total = 0
    for i, source in enumerate(sources_of(folder)):
        obj = os.path.join(work, f"size_{os.path.basename(compiler)}_{i}.o")
        run([compiler, "-std=c99", OPT["size"], *flags, "-I", folder, "-c", source, "-o", obj])
        size = compiler.replace("gcc", "size")
        total += int(run([size, obj]).stdout.splitlines()[1].split()[0])
    return total


def compile_seconds(folder, work):
    start = time.perf_counter()
    for i, source in enumerate(sources_of(folder)):
        run(["gcc", "-std=c99", OPT["speed"], "-I", folder, "-c", source,
             "-o", os.path.join(work, f"o2_{i}.o")])
    return time.perf_counter() - start


def build_harness(folder, prefix, ident, work, direct=None):
    source = os.path.join(work, f"{prefix}_bench.c")
    with open(source, "w") as handle:
        handle.write(HARNESS.format(p=prefix, P=prefix.upper(), ee=ident, states=STATES))
    exe = os.path.join(work, f"{prefix}_bench")
    extra = ["-DWITH_DIRECT", "-I", direct, os.path.join(direct, "direct.c")] if direct else []
    run(["gcc", "-std=c99", OPT["speed"], "-g", "-I", folder, source, *sources_of(folder), *extra,
         "-lm", "-o", exe])
    return exe


def callgrind_counts(exe, data, work, k=STATES):
    out = os.path.join(work, os.path.basename(exe) + ".callgrind")
    run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}", exe, "count", data,
         str(k)])
    text = run(["callgrind_annotate", "--inclusive=yes", "--threshold=100", out]).stdout
    counts = {}
    for line in text.splitlines():
        match = re.match(r"\s*([\d,]+)\s+(?:\([^)]*\)\s+)?\S*:(run_\w+)\b", line)
        if match:
            counts[match.group(2)[4:]] = int(match.group(1).replace(",", "")) / k
    printed = run([exe, "count", data, str(k)]).stdout
    counts.update({key: int(value) for key, value in re.findall(r"(\w+_ok) (\d+)", printed)})
    return counts


def write_states(robot, endeffector, names, path, rng):
    """STATES rows of (q, FK(q) as the target, q + 0.3 rad noise clamped as the seed), each
    state and seed one the mechanism can take: a closed chain's limits hold states its rods
    cannot reach (the TriPed's), which are drawn again."""
    limits = robot.actuated_limits
    lower = np.array([max(limits[n][0], -math.pi) for n in names])
    upper = np.array([min(limits[n][1], math.pi) for n in names])
    rows, draws = [], 0
    while len(rows) < STATES:
        draws += 1
        if draws > 100 * STATES:
            raise SystemExit(f"scale_c: fewer than {STATES} of {draws} states within the limits "
                             f"of {endeffector}'s robot can be taken")
        q = rng.uniform(lower, upper)
        seed = np.clip(q + rng.uniform(-0.3, 0.3, q.size), lower, upper)
        try:
            robot.set_actuated_state(dict(zip(names, seed)))
            robot.set_actuated_state(dict(zip(names, q)))
        except ClosureError:
            continue
        target = np.array(forward_kinematics(robot, endeffector), dtype=float)
        rows.append(np.concatenate([q, target.ravel(order="F"), seed]))
    np.array(rows).tofile(path)


def slope(xs, ys):
    return math.log(ys[-1] / ys[0]) / math.log(xs[-1] / xs[0])


def measure_chain(n, work, arm):
    joints = chain_parameters(n)
    folder = os.path.join(work, f"c{n}")
    os.makedirs(folder, exist_ok=True)
    urdf = os.path.join(work, f"chain{n}.urdf")
    chain_urdf(joints, urdf)
    start = time.perf_counter()
    robot = Robot(from_urdf(urdf))
    files = generate(robot, f"c{n}", ["tool"])
    seconds = time.perf_counter() - start
    write_files(files, folder)
    direct = os.path.join(work, f"d{n}")
    os.makedirs(direct, exist_ok=True)
    functions = direct_functions(joints)
    write_direct(functions, direct)
    names = list(robot.actuated_names)
    data = os.path.join(work, f"c{n}.bin")
    write_states(robot, "tool", names, data, np.random.default_rng(n))
    exe = build_harness(folder, f"c{n}", "tool", work, direct)
    row = {"name": f"chain {n}", "n": n, "generate s": seconds, "lines": lines_of(folder),
           "text": text_bytes(folder, work, "gcc", []),
           "compile s": compile_seconds(folder, work), "exe": exe, "data": data,
           "joints": joints, "urdf": urdf}
    if arm:
        row["m4 text"] = text_bytes(folder, work, "arm-none-eabi-gcc",
                                    ["-mcpu=cortex-m4", "-mthumb", "-mfloat-abi=hard",
                                     "-mfpu=fpv4-sp-d16", "-ffunction-sections"])
    row.update(callgrind_counts(exe, data, work))
    robot.set_actuated_state(dict(zip(names, np.fromfile(data).reshape(STATES, -1)[1][:n])))
    pose = np.array(forward_kinematics(robot, "tool"), dtype=float)
    q1 = np.fromfile(data).reshape(STATES, -1)[1][:n]
    if np.max(np.abs(np.array(functions[0](q1)) - pose)) > 1e-9:
        raise SystemExit(f"chain {n}: the direct casadi FK differs from tripgen's")
    row["check"] = pose[:3, 3]
    return row


def measure_shipped(folder_name, prefix, ee, work, arm):
    from tripgen.readers.loading import load_robot
    from tripgen.robots.examples import EXAMPLES
    folder = os.path.join(ROOT, "generated", folder_name)
    model = next(m for m, name, _, f in EXAMPLES if f == folder_name)
    robot = load_robot(model)
    from tripgen.codegen.naming import c_identifier
    header = open(os.path.join(folder, f"{prefix}.h")).read()
    names = re.findall(r"^#define \w+_NQ (\d+)", header, re.M)
    spec_names = list(robot.actuated_names)[:int(names[0])]
    data = os.path.join(work, f"{prefix}.bin")
    write_states(robot, ee, spec_names, data, np.random.default_rng(7))
    exe = build_harness(folder, prefix, c_identifier(ee), work)
    row = {"name": folder_name, "lines": lines_of(folder), "text": text_bytes(folder, work, "gcc", []),
           "compile s": compile_seconds(folder, work)}
    if arm:
        row["m4 text"] = text_bytes(folder, work, "arm-none-eabi-gcc",
                                    ["-mcpu=cortex-m4", "-mthumb", "-mfloat-abi=hard",
                                     "-mfpu=fpv4-sp-d16", "-ffunction-sections"])
    row.update(callgrind_counts(exe, data, work))
    return row


def pinocchio_times(rows, work):
    """{n: (fk ns, jacobian ns)} of Pinocchio, interleaved with the generated C's timing."""
    try:
        import pinocchio  # noqa: F401  (the wheel brings the headers and libraries)
    except ImportError:
        return None, "Pinocchio (pip install pin cmeel-eigen) is not installed"
    prefix = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(
        os.path.dirname(pinocchio.__file__))))))
    if not os.path.isdir(os.path.join(prefix, "include", "eigen3")):
        return None, f"no Eigen headers under {prefix} (pip install cmeel-eigen)"
    code = [PIN_HARNESS_HEAD] + [pin_model_code(r["n"], r["joints"]) for r in rows]
    code.append("int main(int argc, char **argv) { int n = std::atoi(argv[1]); "
                "int k = std::atoi(argv[3]); FILE *f = std::fopen(argv[2], \"rb\"); "
                "std::vector<double> all(%d * (2 * n + 16)); if (std::fread(all.data(), "
                "sizeof(double), all.size(), f) != all.size()) return 2; std::fclose(f); "
                "std::vector<double> qs; for (int i = 0; i < %d; ++i) for (int j = 0; j < n; "
                "++j) qs.push_back(all[i * (2 * n + 16) + j]); switch (n) {" % (STATES, STATES)
                + "".join(f" case {r['n']}: chain_{r['n']}(qs.data(), {STATES}, k); break;"
                          for r in rows) + " } return 0; }")
    source = os.path.join(work, "pin_bench.cpp")
    with open(source, "w") as handle:
        handle.write("\n".join(code))
    exe = os.path.join(work, "pin_bench")
    run(["g++", "-O2", "-std=c++17", "-DNDEBUG", "-DBOOST_MPL_CFG_NO_PREPROCESSED_HEADERS",
         "-DBOOST_MPL_LIMIT_LIST_SIZE=30", "-DBOOST_MPL_LIMIT_VECTOR_SIZE=30",
         "-I", os.path.join(prefix, "include"), "-I", os.path.join(prefix, "include", "eigen3"),
         source, "-L", os.path.join(prefix, "lib"), "-lpinocchio_default",
         f"-Wl,-rpath,{os.path.join(prefix, 'lib')}", "-o", exe])
    times = {}
    for r in rows:
        k = max(20000, 2000000 // r["n"])
        ours, theirs = [], []
        for _ in range(5):
            ours.append([float(v) for v in run([r["exe"], "time", r["data"], str(k)]).stdout.split()])
            out = run([exe, str(r["n"]), r["data"], str(k)]).stdout.splitlines()
            check = np.array([float(v) for v in out[0].split()[1:]])
            if np.max(np.abs(check - r["check"])) > 1e-9:
                raise SystemExit(f"chain {r['n']}: Pinocchio's FK differs from tripgen's by "
                                 f"{np.max(np.abs(check - r['check'])):.3g}")
            theirs.append([float(v) for v in out[1].split()])
        times[r["n"]] = (np.median(ours, axis=0), np.median(theirs, axis=0))
    return times, ""


# --- the report ---------------------------------------------------------------------------------
def ratio(a, b):
    return f"{a / b:.2f}×" if b else "n/a"


def report(rows, shipped, humanoid, times, note, arm):
    out = ["# The generated C as the robot grows", "",
           f"Regenerate with `python benchmarks/scale_c.py --out benchmarks/SCALE.md` (method: its "
           f"docstring). tripgen {tripgen.__version__}, casadi {casadi.__version__}, "
           f"{platform.platform()}, {os.cpu_count()} cores, "
           f"{run(['gcc', '--version']).stdout.splitlines()[0]}; tripgen source: "
           f"{source_version()}.", "",
           "## Size and build time (one end effector, double; the humanoid: every leaf)", "",
           f"| chain | lines | {OPT['size']} text (x86-64) | "
           + (f"{OPT['size']} text (Cortex-M4F) | " if arm else "")
           + f"gcc {OPT['speed']} compile s | generate s |",
           "|---|---:|---:|" + ("---:|" if arm else "") + "---:|---:|"]
    for r in rows + shipped + humanoid:
        out.append(f"| {r['name']} | {r['lines']:,} | {r['text']:,} | "
                   + (f"{r['m4 text']:,} | " if arm else "")
                   + f"{r['compile s']:.1f} | " + (f"{r['generate s']:.1f} |" if 'generate s' in r
                                                   else "– |"))
    ns = [r["n"] for r in rows]
    if len(rows) > 1:
        out.append("")
        out.append(f"Growth {ns[0]}→{ns[-1]} joints (log-log slope): lines "
                   f"{slope(ns, [r['lines'] for r in rows]):.2f}, -Os text "
                   f"{slope(ns, [r['text'] for r in rows]):.2f}, compile time "
                   f"{slope(ns, [r['compile s'] for r in rows]):.2f}.")
    out += ["", f"## Instructions per call (callgrind, {OPT['speed']}, mean over {STATES} states)", "",
            "| chain | FK | direct FK | FK ratio | Jacobian | direct Jacobian | Jacobian ratio | "
            "IK step (pose) | IK step (position) | plain DLS iteration | position IK per solve | "
            "plain DLS per solve | solve ratio | converged (ours / DLS) |",
            "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for r in rows:
        out.append(f"| {r['name']} | {r['fk']:,.0f} | {r['direct_fk']:,.0f} | "
                   f"{ratio(r['fk'], r['direct_fk'])} | {r['jacobian']:,.0f} | "
                   f"{r['direct_jacobian']:,.0f} | {ratio(r['jacobian'], r['direct_jacobian'])} | "
                   f"{r['step']:,.0f} | {r['step_position']:,.0f} | {r['dls_iteration']:,.0f} | "
                   f"{r['ik_position']:,.0f} | {r['dls_solve']:,.0f} | "
                   f"{ratio(r['ik_position'], r['dls_solve'])} | {r['ik_ok']}/{r['dls_ok']} of "
                   f"{STATES} |")
    for r in shipped:
        track = f"; tracking FK {r['track_fk']:,.0f}" if "track_fk" in r else ""
        out.append(f"| {r['name']} | {r['fk']:,.0f} | – | – | {r['jacobian']:,.0f} | – | – | "
                   f"{r['step']:,.0f} | {r['step_position']:,.0f} | – | {r['ik_position']:,.0f} | "
                   f"– | – | {r['ik_ok']} of {STATES}{track} |")
    if len(rows) > 1:
        out.append("")
        out.append(f"Growth {ns[0]}→{ns[-1]} joints: FK {slope(ns, [r['fk'] for r in rows]):.2f}, "
                   f"Jacobian {slope(ns, [r['jacobian'] for r in rows]):.2f}, IK step (pose) "
                   f"{slope(ns, [r['step'] for r in rows]):.2f}, IK step (position) "
                   f"{slope(ns, [r['step_position'] for r in rows]):.2f}.")
    out += ["", "## ns per call beside Pinocchio's C++ (median of 5 interleaved batches)", ""]
    if times is None:
        out.append(f"Not measured: {note}.")
    else:
        out += ["| chain | FK (tripgen) | FK (Pinocchio) | Jacobian (tripgen) | "
                "Jacobian (Pinocchio) | Jacobian ratio |", "|---|---:|---:|---:|---:|---:|"]
        for n, (ours, theirs) in times.items():
            out.append(f"| chain {n} | {ours[0]:.0f} | {theirs[0]:.0f} | {ours[1]:.0f} | "
                       f"{theirs[1]:.0f} | {ratio(ours[1], theirs[1])} |")
    return "\n".join(out) + "\n"


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[6, 12, 24, 48])
    parser.add_argument("--out", help="also write the report here")
    parser.add_argument("--no-pinocchio", action="store_true")
    parser.add_argument("--no-shipped", action="store_true")
    parser.add_argument("--no-humanoid", action="store_true")
    parser.add_argument("--keep", metavar="DIR", help="work in DIR and keep it (to look inside)")
    parser.add_argument("--smoke", action="store_true",
                        help="chains of 2 and 3 joints and the TriPed leg at -O0, figures "
                             "meaningless (CI)")
    args = parser.parse_args(argv)
    if args.smoke:
        args.sizes, args.no_pinocchio, args.no_humanoid = [2, 3], True, True
        OPT.update(size="-O0", speed="-O0")
    for tool in ("gcc", "valgrind", "callgrind_annotate"):
        if shutil.which(tool) is None:
            raise SystemExit(f"scale_c.py needs {tool}")
    # (the smoke run measures no Cortex-M text: a compile per folder more)
    arm = shutil.which("arm-none-eabi-gcc") is not None and not args.smoke
    work = args.keep or tempfile.mkdtemp(prefix="tripgen_scale_")
    try:
        rows = []
        for n in args.sizes:
            rows.append(measure_chain(n, work, arm))
            print(f"chain {n}: measured", file=sys.stderr)
        # (the smoke run: the TriPed leg alone, whose sampler once crashed)
        shipped = [] if args.no_shipped else [measure_shipped(f, p, e, work, arm)
                                              for f, p, e in SHIPPED
                                              if not args.smoke or f == "triped_leg"]
        humanoid = [] if args.no_humanoid else [measure_humanoid(work, arm, real)
                                                for real in ("double", "float")]
        times, note = (None, "--no-pinocchio") if args.no_pinocchio else \
            pinocchio_times([r for r in rows if r["n"] <= 24], work)
        text = report(rows, shipped, humanoid, times, note, arm)
    finally:
        if not args.keep:
            shutil.rmtree(work, ignore_errors=True)
    print(text)
    if args.out:
        with open(args.out, "w", encoding="utf-8") as handle:
            handle.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
