/* The runtime's own tests, on hand-made kernels: a planar two-link arm (links 1 and 0.5, both
 * joints about z) and the closure x^2 = a. Prints one line per failed check; exit 1 if any. */
#include <math.h>
#include <stdio.h>

#include "tgrt.h"

static int failures = 0;

static void check(int ok, const char *what)
{
    if (!ok) {
        printf("FAIL %s\n", what);
        ++failures;
    }
}

/* ---- the arm's kernels (casadi's calling convention) ------------------------------------- */

static void arm_pose(const double *q, double *pose)
{
    double c1 = cos(q[0]), s1 = sin(q[0]), c12 = cos(q[0] + q[1]), s12 = sin(q[0] + q[1]);
    int i;
    for (i = 0; i < 16; ++i) {
        pose[i] = 0.0;
    }
    pose[0] = c12; pose[1] = s12; pose[4] = -s12; pose[5] = c12; pose[10] = 1.0; pose[15] = 1.0;
    pose[12] = c1 + 0.5 * c12;
    pose[13] = s1 + 0.5 * s12;
}

static void arm_jac(const double *q, double *jac)
{
    double s1 = sin(q[0]), c1 = cos(q[0]), s12 = sin(q[0] + q[1]), c12 = cos(q[0] + q[1]);
    int i;
    for (i = 0; i < 12; ++i) {
        jac[i] = 0.0;
    }
    jac[0] = -s1 - 0.5 * s12; jac[1] = c1 + 0.5 * c12; jac[5] = 1.0;
    jac[6] = -0.5 * s12; jac[7] = 0.5 * c12; jac[11] = 1.0;
}

static int arm_fk(const double **arg, double **res, int *iw, double *w, int mem)
{
    (void)iw; (void)w; (void)mem;
    arm_pose(arg[0], res[0]);
    return 0;
}

static int arm_jacobian(const double **arg, double **res, int *iw, double *w, int mem)
{
    double pose[16];
    int i;
    (void)iw; (void)w; (void)mem;
    arm_jac(arg[0], res[0]);
    if (res[1] != 0) {
        arm_pose(arg[0], pose);
        for (i = 0; i < 16; ++i) {
            res[1][i] = pose[i];
        }
    }
    return 0;
}

static const int arm_index[2] = { 0, 1 };
static const double arm_lower[2] = { -3.0, 0.05 };   /* elbow bent one way only */
static const double arm_upper[2] = { 3.0, 3.0 };
static const tgrt_chain_t arm = {
    2, 2, arm_index, 1, 0, arm_lower, arm_upper, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0
};
static const tgrt_ik_kernels_t arm_kernels = { arm_jacobian, 0 };

static void target_at(double x, double y, double angle, double *t)
{
    int i;
    for (i = 0; i < 16; ++i) {
        t[i] = 0.0;
    }
    t[0] = cos(angle); t[1] = sin(angle); t[4] = -sin(angle); t[5] = cos(angle);
    t[10] = 1.0; t[15] = 1.0; t[12] = x; t[13] = y;
}

static void settings_default(tgrt_ik_settings_t *s, int position_only)
{
    int i;
    s->max_iterations = 100;
    s->max_restarts = 20;
    s->tolerance_position = 1e-10;
    s->tolerance_orientation = 1e-10;
    for (i = 0; i < 6; ++i) {
        s->weights[i] = (position_only && i >= 3) ? 0.0 : 1.0;
    }
    s->damping = 1e-9;
    s->stall_iterations = 10;
    s->stall_ratio = 0.01;
    s->max_halvings = 8;
}

static void test_arm_ik(void)
{
    double q_true[2] = { 0.4, 1.1 }, pose[16], target[16], seed[2] = { 0.0, 0.5 }, q[2];
    tgrt_ik_settings_t s;
    tgrt_ik_report_t r;
    arm_pose(q_true, pose);
    settings_default(&s, 1);
    check(tgrt_ik(&arm, &arm_kernels, pose, seed, &s, 0, q, &r) == TGRT_OK, "position IK converges");
    check(fabs(q[0] - 0.4) < 1e-8 && fabs(q[1] - 1.1) < 1e-8, "position IK finds the elbow-up q");
    check(r.position_error <= 1e-10 && r.orientation_error == 0.0, "position IK residuals");
    settings_default(&s, 0);
    check(tgrt_ik(&arm, &arm_kernels, pose, seed, &s, 0, q, &r) == TGRT_OK, "full-pose IK converges");
    check(r.orientation_error <= 1e-10, "full-pose orientation residual");
    /* out of reach: the best state, stretched towards the target, inside the limits */
    target_at(2.0, 0.0, 0.0, target);
    settings_default(&s, 1);
    check(tgrt_ik(&arm, &arm_kernels, target, seed, &s, 0, q, &r) == TGRT_ERR_NOT_CONVERGED,
          "unreachable target is not converged");
    check(fabs(r.position_error - 0.5) < 1e-3, "closest pose of an unreachable target");
    check(q[1] >= arm_lower[1] && q[1] <= arm_upper[1], "q_out inside the limits");
    check((r.active_limits & 2UL) != 0, "the elbow is reported at its limit");
    check(r.restarts == 20, "an unreachable target uses every restart");
}

static void test_arm_errors(void)
{
    double target[16], seed[2] = { 0.0, 0.5 }, q[2], next[2], res[3];
    tgrt_ik_settings_t s;
    tgrt_ik_report_t r;
    target_at(1.0, 0.5, 0.0, target);
    settings_default(&s, 1);
    check(tgrt_ik(&arm, &arm_kernels, 0, seed, &s, 0, q, &r) == TGRT_ERR_NULL, "NULL target");
    s.weights[0] = -1.0;
    check(tgrt_ik(&arm, &arm_kernels, target, seed, &s, 0, q, &r) == TGRT_ERR_OPTIONS, "negative weight");
    s.weights[0] = NAN;
    check(tgrt_ik(&arm, &arm_kernels, target, seed, &s, 0, q, &r) == TGRT_ERR_NONFINITE, "NaN weight");
    settings_default(&s, 1);
    target[0] = 1.1;
    check(tgrt_ik(&arm, &arm_kernels, target, seed, &s, 0, q, &r) == TGRT_ERR_NOT_RIGID, "not rigid");
    check(tgrt_ik_step(&arm, &arm_kernels, seed, target, &s, next, res) == TGRT_ERR_NOT_RIGID,
          "step: not rigid");
    target[0] = 1.0;
    seed[0] = INFINITY;
    check(tgrt_ik(&arm, &arm_kernels, target, seed, &s, 0, q, &r) == TGRT_ERR_NONFINITE, "infinite seed");
    check(r.position_error == HUGE_VAL && r.iterations == 0, "error report");
}

/* the m x m (rows of non-zero weight) and n x n forms of the step are the same step */
static void test_step_forms_agree(void)
{
    double target[16], q[2] = { 0.3, 0.9 }, dual[2], primal[2], res[3];
    tgrt_ik_settings_t s;
    target_at(0.8, 0.9, 0.0, target);
    settings_default(&s, 1);
    s.weights[2] = 0.0;   /* m = 2 = n: J W J^T */
    check(tgrt_ik_step(&arm, &arm_kernels, q, target, &s, dual, res) == TGRT_OK, "dual step");
    s.weights[2] = 1.0;   /* m = 3 > n: J^T W J */
    check(tgrt_ik_step(&arm, &arm_kernels, q, target, &s, primal, res) == TGRT_OK, "primal step");
    check(fabs(dual[0] - primal[0]) < 1e-12 && fabs(dual[1] - primal[1]) < 1e-12,
          "both forms of the step agree");
    check(fabs(res[2] - sqrt(pow(0.8 - (cos(0.3) + 0.5 * cos(1.2)), 2) +
                             pow(0.9 - (sin(0.3) + 0.5 * sin(1.2)), 2))) < 1e-12,
          "residuals of the step");
}

/* the runtime's pose error is exact up to half turns, about any axis */
static void test_half_turn_errors(void)
{
    double q[2] = { 0.3, 0.9 }, pose[16], target[16], next[2], res[3], pi = 3.14159265358979323846;
    int i;
    tgrt_ik_settings_t s;
    settings_default(&s, 0);
    arm_pose(q, pose);
    target_at(pose[12], pose[13], 1.2 + pi, target);   /* a half turn about z */
    check(tgrt_ik_step(&arm, &arm_kernels, q, target, &s, next, res) == TGRT_OK &&
          fabs(res[1] - pi) < 1e-12 && res[0] < 1e-15, "a half turn about z is an error of pi");
    for (i = 0; i < 16; ++i) {   /* a half turn about the tool's x axis */
        target[i] = (i >= 4 && i < 12) ? -pose[i] : pose[i];
    }
    check(tgrt_ik_step(&arm, &arm_kernels, q, target, &s, next, res) == TGRT_OK &&
          fabs(res[1] - pi) < 1e-12, "a half turn about x is an error of pi");
    target_at(pose[12], pose[13], 1.2 + 1e-9, target);
    check(tgrt_ik_step(&arm, &arm_kernels, q, target, &s, next, res) == TGRT_OK &&
          fabs(res[1] - 1e-9) < 1e-15, "a tiny turn is its angle");
}

static void test_jacobian_scatter(void)
{
    double q[2] = { 0.2, 0.7 }, jac[12], expected[12], pose[16], reference[16];
    check(tgrt_fk(&arm, arm_fk, q, 0, pose) == TGRT_OK, "fk");
    arm_pose(q, reference);
    check(pose[12] == reference[12] && pose[13] == reference[13], "fk pose");
    q[1] = NAN;
    check(tgrt_fk(&arm, arm_fk, q, 0, pose) == TGRT_ERR_NONFINITE, "fk of NaN");
    q[1] = HUGE_VAL;
    check(tgrt_jacobian(&arm, arm_jacobian, q, 0, jac) == TGRT_ERR_NONFINITE, "jacobian of inf");
    q[1] = 0.7;
    check(tgrt_jacobian(&arm, arm_jacobian, q, 0, jac) == TGRT_OK, "jacobian");
    arm_jac(q, expected);
    check(fabs(jac[0] - expected[0]) < 1e-15 && fabs(jac[11] - expected[11]) < 1e-15,
          "jacobian columns");
}

/* ---- the closure x^2 = a, x >= 0 ----------------------------------------------------------- */

/* g = x^2 - a, dg/dx = 2 x, assembly-mode signature x, dg/da = -1 */
static int sq_system(const double **arg, double **res, int *iw, double *w, int mem)
{
    (void)iw; (void)w; (void)mem;
    res[0][0] = arg[0][0] * arg[0][0] - arg[1][0];
    res[1][0] = 2.0 * arg[0][0];
    res[2][0] = arg[0][0];
    res[3][0] = -1.0;
    return 0;
}

static const double sq_lower[1] = { 0.0 }, sq_upper[1] = { 10.0 };
static const double sq_fallback_x[1] = { 1.0 }, sq_fallback_f[1] = { 1.0 };
static const tgrt_closure_t square = {
    sq_system, 1, 1, 1, 1, sq_lower, sq_upper, sq_fallback_x, sq_fallback_f, 0, 1e-12, 60
};

static void test_closure(void)
{
    double a = 4.0, warm = 1.5, x = 0.0, previous = 2.25, minus = -1.0, sign = 0.0, slope = 0.0;
    check(tgrt_closure_solve(&square, &a, &warm, &previous, &x, &sign, &slope) == TGRT_OK,
          "closure solves");
    check(fabs(x - 2.0) < 1e-12, "closure solution");
    check(sign == 1.0, "closure solution's assembly-mode sign");
    check(fabs(slope - 0.25) < 1e-12, "closure solution's slope dx/da = 1 / (2 x)");
    /* a warm start in the other assembly mode (outside the limits) falls back to the build
     * state's mode */
    check(tgrt_closure_solve(&square, &a, &minus, 0, &x, 0, 0) == TGRT_OK, "closure falls back");
    check(fabs(x - 2.0) < 1e-12, "fallback solution");
    a = -1.0;
    check(tgrt_closure_solve(&square, &a, &warm, &previous, &x, 0, 0) == TGRT_ERR_NO_CLOSURE,
          "no closure");
    /* continuation: a large change from previous is followed in sub-steps */
    a = 81.0;
    warm = 1.0;
    previous = 1.0;
    check(tgrt_closure_solve(&square, &a, &warm, &previous, &x, 0, 0) == TGRT_OK && fabs(x - 9.0) < 1e-12,
          "closure follows a large change");
    /* a solution just past a limit (within the slack) is clamped onto it; farther out it is
     * none */
    a = 100.0 + 1e-13;
    check(tgrt_closure_solve(&square, &a, &warm, 0, &x, 0, 0) == TGRT_OK && x == 10.0,
          "a solution within the slack is clamped onto the limit");
    a = 100.001;
    check(tgrt_closure_solve(&square, &a, &warm, 0, &x, 0, 0) == TGRT_ERR_NO_CLOSURE,
          "a solution beyond the slack is none");
    /* out aliasing the input */
    x = 16.0;
    check(tgrt_closure_solve(&square, &x, &warm, 0, &x, 0, 0) == TGRT_OK && fabs(x - 4.0) < 1e-12,
          "closure output may alias its input");
}

/* a one-coordinate chain closed by x^2 = q: its closure state is x, x's sign, dx/dq */
static const int rod_index[1] = { 0 };
static const tgrt_closure_use_t rod_closures[1] = { { &square, 0, 0, rod_index, 0, 0, 0, 0 } };
static const double rod_initial_vc[1] = { 1.0 }, rod_initial_q[1] = { 1.0 };
static const double rod_lower[1] = { 0.0 }, rod_upper[1] = { 100.0 };
static const tgrt_chain_t rod = {
    1, 1, rod_index, 1, 1, rod_lower, rod_upper, 1, 1, 1, 1, rod_closures, rod_initial_vc,
    rod_initial_q, tgrt_chain_closures, tgrt_chain_record, 0, 0, 0
};

/* the rod's end is at (x, 0, 0); after the pose its closure's residual and signature, counting
 * the calls that ask for them */
static int rod_fk_closing_calls = 0;
static int rod_fk(const double **arg, double **res, int *iw, double *w, int mem)
{
    int i;
    (void)iw; (void)w; (void)mem;
    for (i = 0; i < 16; ++i) {
        res[0][i] = i % 5 == 0 ? 1.0 : 0.0;
    }
    res[0][12] = arg[1][0];
    if (res[1] != 0) {
        ++rod_fk_closing_calls;
        res[1][0] = arg[1][0] * arg[1][0] - arg[0][0];
        res[2][0] = arg[1][0];
    }
    return 0;
}

static void test_tracking(void)
{
    double track_q[1] = { 4.0 }, track_vc[1] = { 2.0 }, track_mode[1] = { 1.0 };
    double track_slope[1] = { 0.25 }, q = 4.41, state[4] = { 0.0, 0.0, 0.0, 0.0 };
    double warm[3] = { 2.1, 1.0, 0.0 }, previous = 4.41, anchor_q[1] = { 4.0 };
    double anchor_vc[1] = { 2.0 };
    int solved[1] = { TGRT_TRACK_SLOPED };
    tgrt_track_t track;
    track.q = track_q;
    track.vc = track_vc;
    track.mode = track_mode;
    track.slope = track_slope;
    track.solved = solved;
    track.anchor_q = anchor_q;
    track.anchor_vc = anchor_vc;
    /* predicted 2 + 0.25 * 0.41, then Newton to the tolerance */
    check(tgrt_chain_closures(&rod, &q, 0, 0, &track, state) == TGRT_OK &&
          fabs(state[0] - 2.1) < 1e-12 && state[1] == 1.0 &&
          fabs(state[2] - 1.0 / 4.2) < 1e-12, "closure state from the track's prediction");
    tgrt_chain_record(&rod, &q, state, 1, &track);
    check(track_q[0] == 4.41 && track_vc[0] == state[0] && track_mode[0] == 1.0 &&
          track_slope[0] == state[2] && state[3] == 0.0 && solved[0] == TGRT_TRACK_SLOPED &&
          anchor_q[0] == 4.41 && anchor_vc[0] == state[0],
          "closure state recorded (its prediction needed steps: the anchor too)");
    /* at the anchor the prediction is the anchor itself: it solves to itself, and the slope
     * that predicted it is kept */
    track_slope[0] = 0.2;
    check(tgrt_chain_closures(&rod, &q, 0, 0, &track, state) == TGRT_OK &&
          state[0] == track_vc[0] && state[2] == 0.2 && state[3] == 0.0,
          "a tracked state solves to itself (which tells nothing of its predictions)");
    tgrt_chain_record(&rod, &q, state, 0, &track);
    check(solved[0] == TGRT_TRACK_SOLVED, "a closure state without slopes records none");
    q = 4.0;
    check(tgrt_chain_closures(&rod, &q, 0, 0, &track, state) == TGRT_OK &&
          fabs(state[0] - 2.0) < 1e-12 && fabs(state[2] - 0.25) < 1e-9,
          "a track without slopes predicts from its slope at the anchor");
    /* a jump whose prediction is far off is not followed: the answer is the untracked one
     * (here the same solution, polished) */
    q = 16.0;
    check(tgrt_chain_closures(&rod, &q, 0, 0, &track, state) == TGRT_OK &&
          state[0] == 4.0 && state[3] == 0.0, "a jump is solved as without a track");
    q = 4.0;
    check(tgrt_chain_closures(&rod, &q, warm, &previous, 0, state) == TGRT_OK &&
          fabs(state[0] - 2.0) < 1e-12 && state[1] == 1.0, "closure state from a closure state");
    solved[0] = TGRT_TRACK_UNSOLVED;
    check(tgrt_chain_closures(&rod, &q, 0, 0, &track, state) == TGRT_OK &&
          fabs(state[0] - 2.0) < 1e-12, "an unsolved track starts from the generation state");
}

static void test_tracked_fk(void)
{
    double track_q[1] = { 4.0 }, track_vc[1] = { 2.0 }, track_mode[1] = { 1.0 };
    double track_slope[1] = { 0.25 }, q = 4.0, pose[16], state[4], anchor_q[1] = { 4.0 };
    double anchor_vc[1] = { 2.0 };
    int solved[1] = { TGRT_TRACK_SLOPED };
    tgrt_track_t track;
    track.q = track_q;
    track.vc = track_vc;
    track.mode = track_mode;
    track.slope = track_slope;
    track.solved = solved;
    track.anchor_q = anchor_q;
    track.anchor_vc = anchor_vc;
    rod_fk_closing_calls = 0;
    /* a track whose last prediction is not known to have closed: solved from the prediction;
     * at the tracked q that tells nothing, across a change that closes it is recorded */
    check(tgrt_track_fk(&rod, rod_fk, rod_fk, &q, &track, pose) == TGRT_OK && pose[12] == 2.0 &&
          rod_fk_closing_calls == 0 && track_slope[0] == 0.25 &&
          solved[0] == TGRT_TRACK_SLOPED, "a tracked fk at the tracked q");
    q = 4.0 + 1e-7;   /* predicted 2 + 0.25e-7: |g| = 6e-16, within the tolerance */
    check(tgrt_track_fk(&rod, rod_fk, rod_fk, &q, &track, pose) == TGRT_OK &&
          fabs(pose[12] - (2.0 + 0.25e-7)) < 1e-15 && rod_fk_closing_calls == 0 &&
          solved[0] == TGRT_TRACK_PREDICTED && anchor_q[0] == 4.0 && anchor_vc[0] == 2.0 &&
          track_q[0] == q, "a tracked fk records a prediction that closed (not as an anchor)");
    /* then the next tries its prediction with the pose: one kernel call, slope and signs kept */
    q = 4.0 + 2e-7;
    check(tgrt_track_fk(&rod, rod_fk, rod_fk, &q, &track, pose) == TGRT_OK &&
          fabs(pose[12] - (2.0 + 0.5e-7)) < 1e-15 && rod_fk_closing_calls == 1 &&
          track_slope[0] == 0.25 &&
          solved[0] == TGRT_TRACK_PREDICTED,
          "a tracked fk at a closing prediction evaluates its kernel once");
    /* a prediction that does not close and is off by more than a continuation allows (the
     * slope is off by a fifth) is solved as without a track, and so recorded */
    q = 4.41;
    track_slope[0] = 0.2;
    check(tgrt_track_fk(&rod, rod_fk, rod_fk, &q, &track, pose) == TGRT_OK &&
          fabs(pose[12] - 2.1) < 1e-12 && rod_fk_closing_calls == 2 && track_q[0] == 4.41 &&
          track_vc[0] == pose[12] && fabs(track_slope[0] - 1.0 / 4.2) < 1e-12 &&
          solved[0] == TGRT_TRACK_SLOPED, "a prediction that does not close is solved");
    /* after a prediction that needed steps the next call does not try the shortcut; it tries
     * again after a prediction that closed */
    check(tgrt_track_fk(&rod, rod_fk, rod_fk, &q, &track, pose) == TGRT_OK &&
          fabs(pose[12] - 2.1) < 1e-12 && rod_fk_closing_calls == 2 &&
          solved[0] == TGRT_TRACK_SLOPED, "after a miss the shortcut waits");
    q = 4.41 + 1e-7;
    check(tgrt_track_fk(&rod, rod_fk, rod_fk, &q, &track, pose) == TGRT_OK && rod_fk_closing_calls == 2 &&
          solved[0] == TGRT_TRACK_PREDICTED, "... for a prediction that closes");
    /* the prediction's assembly mode must be the track's */
    q = 4.0;
    anchor_q[0] = 4.0;
    anchor_vc[0] = 2.0;
    track_mode[0] = -1.0;
    solved[0] = TGRT_TRACK_PREDICTED;
    check(tgrt_chain_predicted_fk(&rod, rod_fk, &q, &track, state, pose) == 0,
          "a prediction in another assembly mode is no shortcut");
    track_mode[0] = 1.0;
    check(tgrt_chain_predicted_fk(&rod, rod_fk, &q, &track, state, pose) == 1 && state[3] == 1.0,
          "a prediction in the track's assembly mode is");
    solved[0] = TGRT_TRACK_SLOPED;
    check(tgrt_chain_predicted_fk(&rod, rod_fk, &q, &track, state, pose) == 0,
          "a track whose last prediction needed steps is no shortcut");
    check(tgrt_track_fk(&rod, rod_fk, rod_fk, &q, 0, pose) == TGRT_ERR_NULL, "a tracked fk needs a track");
}

/* a tool 0.25 further along the arm's last link, turned 90 degrees about z: the arm with a
 * last link of 0.75 whose frame is turned so */
static const double arm_tool[16] = {
    0.0, 1.0, 0.0, 0.0,   -1.0, 0.0, 0.0, 0.0,   0.0, 0.0, 1.0, 0.0,   0.25, 0.0, 0.0, 1.0
};
static const tgrt_chain_t arm_with_tool = {
    2, 2, arm_index, 1, 0, arm_lower, arm_upper, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, tgrt_tool, arm_tool
};

static void test_tool(void)
{
    double q[2] = { 0.2, 0.7 }, pose[16], jac[12], target[16], seed[2] = { 0.0, 0.5 }, out[2];
    double c1 = cos(0.2), s1 = sin(0.2), c12 = cos(0.9), s12 = sin(0.9);
    tgrt_ik_settings_t s;
    tgrt_ik_report_t r;
    check(tgrt_fk(&arm_with_tool, arm_fk, q, 0, pose) == TGRT_OK &&
          fabs(pose[12] - (c1 + 0.75 * c12)) < 1e-15 && fabs(pose[13] - (s1 + 0.75 * s12)) < 1e-15 &&
          fabs(pose[0] + s12) < 1e-15 && fabs(pose[1] - c12) < 1e-15 &&
          fabs(pose[4] + c12) < 1e-15 && pose[10] == 1.0 && pose[15] == 1.0,
          "a tool's pose is the kernels' pose times the tool");
    check(tgrt_jacobian(&arm_with_tool, arm_jacobian, q, 0, jac) == TGRT_OK &&
          fabs(jac[0] - (-s1 - 0.75 * s12)) < 1e-15 && fabs(jac[1] - (c1 + 0.75 * c12)) < 1e-15 &&
          fabs(jac[6] + 0.75 * s12) < 1e-15 && fabs(jac[7] - 0.75 * c12) < 1e-15 &&
          jac[5] == 1.0 && jac[11] == 1.0, "a tool's Jacobian is at the tool point");
    /* IK of the tool reaches a pose of it */
    q[0] = 0.4;
    q[1] = 1.1;
    (void)tgrt_fk(&arm_with_tool, arm_fk, q, 0, target);
    settings_default(&s, 0);
    check(tgrt_ik(&arm_with_tool, &arm_kernels, target, seed, &s, 0, out, &r) == TGRT_OK &&
          fabs(out[0] - 0.4) < 1e-8 && fabs(out[1] - 1.1) < 1e-8, "IK of a tool");
}

static void test_halton(void)
{
    check(tgrt_halton(1, 0) == 0.5 && tgrt_halton(2, 0) == 0.25 && tgrt_halton(3, 0) == 0.75,
          "halton base 2");
    check(fabs(tgrt_halton(1, 1) - 1.0 / 3.0) < 1e-16 && fabs(tgrt_halton(5, 1) - 7.0 / 9.0) < 1e-15,
          "halton base 3");
    check(tgrt_halton(1, 20) == 0.5, "halton bases cycle after 20 coordinates");
}

int main(void)
{
    test_arm_ik();
    test_arm_errors();
    test_half_turn_errors();
    test_step_forms_agree();
    test_jacobian_scatter();
    test_closure();
    test_tracking();
    test_tracked_fk();
    test_tool();
    test_halton();
    printf("%s\n", failures ? "runtime tests FAILED" : "runtime tests passed");
    return failures ? 1 : 0;
}
