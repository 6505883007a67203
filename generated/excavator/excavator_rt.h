/* Part of the C runtime of tripgen 0.1.0, copied for excavator.h with its prefix. Do not edit. */
/* excavator_rt.h: the tripgen C runtime -- the iterative algorithms of generated robots, written once.
 *
 * The damped Newton IK loop (limits, stall test, deterministic restarts) and the closure
 * Gauss-Newton solve (assembly mode, limits, continuation, fallback) run here on the kernels of
 * a robot, which a generated folder hands over in const descriptors. Every generated folder
 * carries its own copy of these files, their prefix renamed to the robot's (<p>_rt), so
 * several robots link into one image. No dynamic memory, no globals that change, no stdio; every
 * array lives on the stack, sized by the robot's maxima in excavator_rt_config.h.
 *
 * The Python reference (tripgen.solvers.newton, tripgen.model.closure) runs the same algorithm;
 * its constants come from the same place (tripgen.constants) through excavator_rt_config.h.
 */
#ifndef EXCAVATOR_RT_H
#define EXCAVATOR_RT_H

#include <math.h>
#include <stdbool.h>
#include <stddef.h>

#include "excavator_rt_config.h"

/* array bounds of the solvers' stack arrays (at least 1: C has no empty arrays) */
#define EXCAVATOR_RT_N (EXCAVATOR_RT_MAX_N > 0 ? EXCAVATOR_RT_MAX_N : 1)
#define EXCAVATOR_RT_VC (EXCAVATOR_RT_MAX_VC > 0 ? EXCAVATOR_RT_MAX_VC : 1)
#define EXCAVATOR_RT_NQ (EXCAVATOR_RT_MAX_NQ > 0 ? EXCAVATOR_RT_MAX_NQ : 1)

/* A casadi-generated kernel: arg/res pointer arrays, integer and real work. */
typedef int (*excavator_rt_eval_t)(const excavator_rt_real_t **arg, excavator_rt_real_t **res, int *iw, excavator_rt_real_t *w,
                           int mem);

/* One direction of a closure group's solve: find x with g(x, fixed) = 0. */
typedef struct {
    /* (x, fixed) -> g[ng], dg/dx[ng nx], assembly-mode signature[nm], dg/dfixed[ng nf]
     * (matrices column-major; dg/dfixed, which only a tracking slope needs, only when solving
     * for the virtual side) */
    excavator_rt_eval_t system;
    int nx, nf, ng, nm;              /* sizes of x, fixed, g and the signature */
    const excavator_rt_real_t *lower;        /* nx: limits of x (-HUGE/HUGE where unbounded) */
    const excavator_rt_real_t *upper;
    const excavator_rt_real_t *fallback_x;   /* the state the group was built in: x ... */
    const excavator_rt_real_t *fallback_f;   /* ... and fixed */
    int group;                       /* its number among the robot's closure groups */
    excavator_rt_real_t tolerance;           /* |g| at a solution */
    int max_iterations;              /* Gauss-Newton bound of one solve */
} excavator_rt_closure_t;

/* A closure group on a chain: its virtual side, solved for the chain's coordinates. */
typedef struct {
    const excavator_rt_closure_t *virtual_side;
    int vc_start;                    /* its first coordinate in the chain's vc */
    int robot_vc_start;              /* ... and in the robot's (the tracking state's) vc */
    const int *a_index;              /* its actuated coordinates in the chain's q */
    int mode_start;                  /* its assembly-mode signs in the chain's closure state */
    int robot_mode_start;            /* ... and in the tracking state's */
    int slope_start;                 /* its d x / d fixed in the chain's closure state */
    int robot_slope_start;           /* ... and in the tracking state's */
} excavator_rt_closure_use_t;

typedef struct excavator_rt_chain excavator_rt_chain_t;
typedef struct excavator_rt_track excavator_rt_track_t;

/* One end effector: the coordinates that move it and, on a closed chain, its closures. Its
 * kernels are passed with each call (so an image that calls only FK links only FK's kernel). */
struct excavator_rt_chain {
    int n;                           /* coordinates solved (at most EXCAVATOR_RT_MAX_N) */
    int nq;                          /* the robot's q (at most EXCAVATOR_RT_MAX_NQ) */
    const int *index;                /* n: their positions in the robot's q */
    bool contiguous;                 /* index is 0 .. nq - 1 (n == nq) */
    /* true if any entry of a result may be non-finite (explicit mappings, quaternion joints);
     * else only translations and linear rows can overflow (and, on a closed chain, the
     * Jacobian's closure terms), and only they are checked */
    bool check_all;
    const excavator_rt_real_t *q_lower;      /* nq: the robot's limits */
    const excavator_rt_real_t *q_upper;
    /* A closed chain's closure state: its nvc closure coordinates vc, then the nmode
     * assembly-mode signs of their solution, which a solve warm-started from it must keep
     * (carried along, so that solve need not evaluate them again), then -- where a tracking
     * state is given -- the nslope entries of each group's d x / d fixed there, from which the
     * next tracked solve predicts its start, and per group 1 where it closed at that
     * prediction without a step (else 0) */
    int nvc;                         /* closure coordinates on the chain (0: none) */
    int nmode;
    int nslope;
    int n_closures;
    const excavator_rt_closure_use_t *closures;
    const excavator_rt_real_t *initial_vc;   /* nvc: their values in the generation state ... */
    const excavator_rt_real_t *initial_q;    /* n: ... at these coordinates */
    /* closed chains: excavator_rt_chain_closures and excavator_rt_chain_record (excavator_rt_closure_chain.c); NULL on
     * open chains, which then link no closure code */
    int (*solve_closures)(const excavator_rt_chain_t *chain, const excavator_rt_real_t *q,
                          const excavator_rt_real_t *vc_warm, const excavator_rt_real_t *q_previous,
                          const excavator_rt_track_t *track, excavator_rt_real_t *vc);
    void (*record)(const excavator_rt_chain_t *chain, const excavator_rt_real_t *q, const excavator_rt_real_t *vc,
                   bool with_slopes, excavator_rt_track_t *track);
    /* chains with mappings: true if every mapping has a value at the robot's q (then a non-finite
     * result is an overflow, else q is outside a mapping's domain); NULL for open chains */
    bool (*mappings_defined)(const excavator_rt_real_t *q_full);
    /* where the kernels are another end effector's on the same moving frame (it carries
     * several: they share the kernels): excavator_rt_tool, and the end effector's pose in that one's
     * frame (16, column-major, rigid); else NULL, NULL (and excavator_rt_tool is not linked) */
    void (*apply_tool)(const excavator_rt_chain_t *chain, excavator_rt_real_t pose[16], excavator_rt_real_t *jac);
    const excavator_rt_real_t *tool;
};

/* The kernels of one end effector's IK, on its own coordinates (and closure coordinates). */
typedef struct {
    excavator_rt_eval_t jacobian;            /* (q[n] [, vc]) -> jac[6 n], pose[16] */
    excavator_rt_eval_t project;             /* (q[n]) -> wrapped angles, unit quaternions; or NULL */
} excavator_rt_ik_kernels_t;

/* IK settings: the public options' fields, checked by excavator_rt_ik_check. */
typedef struct {
    int max_iterations;
    int max_restarts;
    excavator_rt_real_t tolerance_position;
    excavator_rt_real_t tolerance_orientation;
    excavator_rt_real_t weights[6];
    excavator_rt_real_t damping;
    int stall_iterations;
    excavator_rt_real_t stall_ratio;
    int max_halvings;
} excavator_rt_ik_settings_t;

typedef struct {
    int status;
    int iterations;
    int restarts;
    excavator_rt_real_t position_error;
    excavator_rt_real_t orientation_error;
    unsigned long active_limits;     /* bit i: q_out[i] at a limit (i < 32) */
} excavator_rt_ik_report_t;

/* A tracking caller's closure state: the robot's q, closure coordinates vc and their
 * assembly-mode signs as last solved; the anchor (anchor_q, anchor_vc), where each group was
 * last solved by Gauss-Newton rather than predicted, and d vc / d q there, from which the next
 * solves predict; and per closure group whether it has been solved (EXCAVATOR_RT_TRACK_*; unsolved
 * groups start from the generation state). Each call predicts from it (excavator_rt_chain_closures) and
 * records what it solved. */
#define EXCAVATOR_RT_TRACK_UNSOLVED 0
#define EXCAVATOR_RT_TRACK_SOLVED 1              /* q, vc, the signs and the anchor hold the group */
#define EXCAVATOR_RT_TRACK_SLOPED 2              /* ... and its slope: the next solve predicts */
#define EXCAVATOR_RT_TRACK_PREDICTED 3           /* ... and it closed at its last prediction: the next
                                          * tracked FK tries its prediction first */
struct excavator_rt_track {
    excavator_rt_real_t *q;
    excavator_rt_real_t *vc;
    excavator_rt_real_t *mode;
    excavator_rt_real_t *slope;
    int *solved;
    excavator_rt_real_t *anchor_q;
    excavator_rt_real_t *anchor_vc;
};

/* Evaluate a kernel with work arrays of the robot's largest kernel (EXCAVATOR_RT_MAX_W, EXCAVATOR_RT_MAX_IW). */
void excavator_rt_call(const excavator_rt_eval_t kernel, const excavator_rt_real_t **arg, excavator_rt_real_t **res);

/* small helpers every solver calls in its loops: inline, so a copy costs its loads and stores */
static inline void excavator_rt_copy(const excavator_rt_real_t *from, excavator_rt_real_t *to, int n)
{
    while (n-- > 0) {
        *to++ = *from++;
    }
}

/* |x| (fabs: one bit cleared, no branch on the sign) */
static inline excavator_rt_real_t excavator_rt_abs(excavator_rt_real_t x)
{
    return EXCAVATOR_RT_FABS(x);
}

static inline bool excavator_rt_all_finite(const excavator_rt_real_t *x, int n)
{
    while (n-- > 0) {
        if (!isfinite(*x++)) {
            return false;
        }
    }
    return true;
}

/* EXCAVATOR_RT_OK or the status of the first option out of range (iteration counts are capped). */
int excavator_rt_ik_check(excavator_rt_ik_settings_t *settings);
/* true if the column-major 4x4 t is a rigid transform to EXCAVATOR_RT_RIGID_TOLERANCE. */
bool excavator_rt_is_rigid(const excavator_rt_real_t t[16]);

/* Forward kinematics / Jacobian (6 x nq, zero columns for the coordinates that do not move the
 * end effector) of a chain at the robot's q; track may be NULL (closures from the generation state). */
int excavator_rt_fk(const excavator_rt_chain_t *chain, excavator_rt_eval_t fk, const excavator_rt_real_t *q,
            excavator_rt_track_t *track, excavator_rt_real_t pose[16]);
int excavator_rt_jacobian(const excavator_rt_chain_t *chain, excavator_rt_eval_t jacobian, const excavator_rt_real_t *q,
                  excavator_rt_track_t *track, excavator_rt_real_t *jac);
/* The same Jacobian, 6 x n: only the columns of the chain's own coordinates (its index). */
int excavator_rt_jacobian_compact(const excavator_rt_chain_t *chain, excavator_rt_eval_t jacobian, const excavator_rt_real_t *q,
                          excavator_rt_real_t *jac);
/* An end effector that shares its kernels: from their pose and Jacobian (jac: 6 x n, or NULL) to
 * its own, by the chain's tool. */
void excavator_rt_tool(const excavator_rt_chain_t *chain, excavator_rt_real_t pose[16], excavator_rt_real_t *jac);
/* excavator_rt_fk of a closed chain with a track (not NULL): where the track's last prediction closed the
 * chain, first fk_closing (the pose, then the residuals and signatures of its closure groups)
 * at the next prediction, which in a control loop closes as it is -- one kernel call. */
int excavator_rt_track_fk(const excavator_rt_chain_t *chain, excavator_rt_eval_t fk, excavator_rt_eval_t fk_closing,
                  const excavator_rt_real_t *q, excavator_rt_track_t *track, excavator_rt_real_t pose[16]);
/* One damped Newton step from q (settings checked); residuals at q. */
int excavator_rt_ik_step(const excavator_rt_chain_t *chain, const excavator_rt_ik_kernels_t *kernels,
                 const excavator_rt_real_t *q, const excavator_rt_real_t target[16],
                 const excavator_rt_ik_settings_t *settings, excavator_rt_real_t *q_next,
                 excavator_rt_real_t residuals[3]);
/* The IK loop; q_out is the robot's q (its other coordinates: the clamped seed). */
int excavator_rt_ik(const excavator_rt_chain_t *chain, const excavator_rt_ik_kernels_t *kernels,
            const excavator_rt_real_t target[16], const excavator_rt_real_t *q_seed,
            const excavator_rt_ik_settings_t *settings, excavator_rt_track_t *track, excavator_rt_real_t *q_out,
            excavator_rt_ik_report_t *report);

/* Newton steps (at most max_steps, from the robot's q, overwritten) until q reaches target within
 * the settings' tolerances, checked by the FK kernel fk: true if it does; residuals (position,
 * orientation) at the final q. q[held] (held >= 0, a position in the robot's q) stays. Open
 * chains (no closures). */
bool excavator_rt_polish(const excavator_rt_chain_t *chain, const excavator_rt_ik_kernels_t *kernels, excavator_rt_eval_t fk,
                 const excavator_rt_real_t target[16], const excavator_rt_ik_settings_t *settings, int max_steps,
                 int held, excavator_rt_real_t *q, excavator_rt_real_t residuals[2]);

/* The closed-form families (excavator_rt_closed_parallel.c, excavator_rt_closed_wrist.c; EXCAVATOR_RT_CLOSED_MAX: most
 * branch solutions, 8) */
#define EXCAVATOR_RT_CLOSED_THREE_PARALLEL 1     /* axes 2, 3, 4 parallel, joint 6's point on axis 5 */
#define EXCAVATOR_RT_CLOSED_SPHERICAL_WRIST 2    /* axes 4, 5, 6 meet; axes 2 and 3 parallel */
#define EXCAVATOR_RT_CLOSED_SPHERICAL_WRIST_MEET 3  /* axes 4, 5, 6 meet; axes 1 and 2 meet */
#define EXCAVATOR_RT_CLOSED_PLANAR 4             /* planar 2R/3R, SCARA: every axis parallel */

/* An arm's geometry at the zero state (base frame): unit joint axes, the offsets between the
 * joints' points, the tool's rotation and the points the method rests on. reversed: the arm seen
 * from its tool (joints tip to base, axes negated: the target's inverse is solved). A 7R arm
 * (given >= 0) holds its joint[given] at the caller's angle: the joints after it turn with it. */
typedef struct {
    int method;                      /* EXCAVATOR_RT_CLOSED_* */
    int n;                           /* joints: 6; 7 with one given; planar 2, 3 or 4 */
    int prismatic;                   /* planar: the position in joint[] of a prismatic joint, or -1 */
    bool position_only;              /* planar 2R: the position is all it reaches */
    bool reversed;
    int given;                       /* -1, or 7R: the position in joint[] of the given joint */
    int joint[7];                    /* the joints' positions in the robot's q, in order */
    excavator_rt_real_t h[7][3];             /* axes */
    int axis[7];                     /* +-(i + 1): h is exactly +-e_i (a cheap turn); else 0 */
    excavator_rt_real_t p01[3];              /* base origin to joint 1's point */
    excavator_rt_real_t p[6][3];             /* joint i's point to joint i + 1's */
    excavator_rt_real_t p6t[3];              /* the last joint's point to the tool's origin */
    excavator_rt_real_t tool_rotation[9];    /* the tool's rotation at the zero state, row-major */
    excavator_rt_real_t centre[3];           /* spherical wrist: the point axes 4, 5, 6 meet in */
    excavator_rt_real_t meet[3];             /* _SPHERICAL_WRIST_MEET: the point axes 1 and 2 meet in */
    bool centre_moves, meet_moves;   /* 7R: the given joint comes before those points' joints */
    excavator_rt_real_t sign3, sign4;        /* three parallel axes: sign of h3.h2 and of h4.h2 */
} excavator_rt_closed_form_t;

/* Every solution of a 6R arm's IK within the limits (excavator_rt_closed.c): at most max_solutions
 * robot q (row after row in solutions), the others of each from q_rest (NULL: zero clamped into
 * the limits; a 7R arm's given joint: q_rest's, required within its limits, else
 * EXCAVATOR_RT_ERR_NULL or EXCAVATOR_RT_ERR_LIMITS); with q_near (not NULL) only the one nearest to it. EXCAVATOR_RT_OK with *count written;
 * EXCAVATOR_RT_ERR_UNREACHABLE with *count 0 and, where a branch gives one, the least-squares closest
 * pose in solutions[0]. */
int excavator_rt_ik_all(const excavator_rt_chain_t *chain, const excavator_rt_ik_kernels_t *kernels, excavator_rt_eval_t fk,
                const excavator_rt_closed_form_t *geometry, const excavator_rt_ik_settings_t *settings,
                const excavator_rt_real_t target[16], const excavator_rt_real_t *q_rest,
                const excavator_rt_real_t *q_near, excavator_rt_real_t *solutions, int max_solutions, int *count);

/* A closed chain's closure state (vc and signs) at its coordinates q (chain-local): from the
 * closure state vc_warm, the solution at q_previous; each group instead from the tracking state
 * where that has it and the tracked solve can tell (a continuation of its anchor), and else from
 * the generation state, as without either: a tracked answer is the untracked one. */
int excavator_rt_chain_closures(const excavator_rt_chain_t *chain, const excavator_rt_real_t *q,
                        const excavator_rt_real_t *vc_warm, const excavator_rt_real_t *q_previous,
                        const excavator_rt_track_t *track, excavator_rt_real_t *vc);
/* Record a closed chain's solved closure state in the tracking state (track may be NULL);
 * with_slopes: the state holds the slopes (excavator_rt_chain_closures was given a track). */
void excavator_rt_chain_record(const excavator_rt_chain_t *chain, const excavator_rt_real_t *q, const excavator_rt_real_t *vc,
                       bool with_slopes, excavator_rt_track_t *track);

/* excavator_rt_track_fk's shortcut (q chain-local): where the track holds every closure group with its
 * slope, the closure state predicted from its anchors and the pose there by fk_closing; true if
 * every closure closes at its prediction without a step (else solve: excavator_rt_chain_closures). */
bool excavator_rt_chain_predicted_fk(const excavator_rt_chain_t *chain, excavator_rt_eval_t fk_closing,
                            const excavator_rt_real_t *q, const excavator_rt_track_t *track, excavator_rt_real_t *vc,
                            excavator_rt_real_t pose[16]);

/* Solve one closure side for fixed from warm (the solution at previous, if not NULL), keeping the
 * assembly mode; where that fails, again from the group's build state. EXCAVATOR_RT_OK or
 * EXCAVATOR_RT_ERR_NO_CLOSURE; out may alias the inputs. signs (nm) and slope (d x / d fixed, nx nf
 * column-major) receive the solution's, where not NULL. */
int excavator_rt_closure_solve(const excavator_rt_closure_t *closure, const excavator_rt_real_t *fixed,
                       const excavator_rt_real_t *warm, const excavator_rt_real_t *previous, excavator_rt_real_t *out,
                       excavator_rt_real_t *signs, excavator_rt_real_t *slope);

/* Cholesky factor of the symmetric k x k matrix a in place (row-major, its lower triangle read
 * and overwritten); false if a is not numerically positive definite. */
bool excavator_rt_cholesky_factor(excavator_rt_real_t *a, int k);
/* Solve L L^T x = b in place (b becomes x) for a factored by excavator_rt_cholesky_factor. */
void excavator_rt_cholesky_substitute(const excavator_rt_real_t *a, excavator_rt_real_t *b, int k);
/* Both: solve a x = b in place; false (b unchanged) if a is not numerically positive definite. */
bool excavator_rt_cholesky_solve(excavator_rt_real_t *a, excavator_rt_real_t *b, int k);

/* The Halton point 'index' (>= 1) of dimension 'dimension' in [0, 1): the restart seeds. */
excavator_rt_real_t excavator_rt_halton(int index, int dimension);

#if EXCAVATOR_RT_FAST_TRIG
/* sin and cos of float kernels (excavator_rt_math.c) */
float excavator_rt_sin(float x);
float excavator_rt_cos(float x);
void excavator_rt_sincos(float x, float *s, float *c);
float excavator_rt_atan2(float y, float x);
#else
/* atan2 of double builds (excavator_rt_math.c) */
double excavator_rt_atan2(double y, double x);
#endif

#endif /* EXCAVATOR_RT_H */
