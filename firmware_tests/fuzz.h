/* fuzz.h: what the seeded random-input harness of the generated C shares across robots.
 *
 * Every robot's <p>_fuzz.c (rendered from templates/tests/PREFIX_fuzz.c.j2) calls its generated
 * functions with random, extreme and hostile inputs and checks each answer independently of the
 * generated code: statuses against the inputs, results against the limits, every OK by FK. The
 * checks here are written in double, apart from the generated code, so they do not share its bugs.
 */
#ifndef FUZZ_H
#define FUZZ_H

typedef struct {
    long calls;            /* generated functions called */
    long ok;               /* calls that returned OK */
    long false_ok;         /* OK whose result does not hold (checked by FK or the inverse map) */
    long outside_limits;   /* a result outside the limits */
    long bad_status;       /* a status the inputs do not allow */
    long alias_mismatch;   /* aliased buffers gave another answer than separate ones */
    long missed;           /* closed-form IK: a target's source state not among the solutions */
    long uncalled;         /* a function of the table of entry points never called */
    /* (counted, not failed) float closed-form IK: a target made from a state within a hair of a
     * singularity (manipulability below the floor) reported unreachable -- rounding decides its
     * angles there to the square root of the precision only */
    long singular_unreached;
} fuzz_counts_t;

typedef struct {
    unsigned long long state;
} fuzz_rng_t;

void fuzz_seed(fuzz_rng_t *rng, unsigned long long seed);
unsigned long long fuzz_next(fuzz_rng_t *rng);
double fuzz_uniform(fuzz_rng_t *rng, double lo, double hi);   /* in [lo, hi) */
int fuzz_below(fuzz_rng_t *rng, int n);                       /* in [0, n) */

/* A value for a coordinate with limits [lower, upper] (±HUGE_VAL where unbounded): mostly inside,
 * sometimes at or just beyond a limit, sometimes extreme, non-finite or denormal. `real_max` is
 * the largest finite value of the generated real type. */
double fuzz_value(fuzz_rng_t *rng, double lower, double upper, double real_max);
/* Only values inside the limits (the box [-pi, pi] where unbounded). */
double fuzz_inside(fuzz_rng_t *rng, double lower, double upper);

int fuzz_all_finite(const double *x, int n);
int fuzz_all_within(const double *x, int n, double bound);   /* every |x_i| <= bound */
/* The rule of the generated header: column-major 4x4 t is rigid to `tolerance`. */
int fuzz_is_rigid(const double t[16], double tolerance);
/* Turn a rigid target into one that is not: scaled, reflected, zero, sheared, bad last row. */
void fuzz_break_rigidity(fuzz_rng_t *rng, double t[16]);
/* A half turn (or within 1e-9 of one) about a random axis of the tool frame: t = t * R. */
void fuzz_flip(fuzz_rng_t *rng, double t[16]);
/* Rotation vector of the row-major 3x3 rotation m, by its quaternion (exact up to pi). */
void fuzz_rotation_vector(const double m[9], double v[3]);
/* Position error |p_t - p| and rotation error angle of R_t R^T (each over the weighted axes),
 * computed by a quaternion (exact at every angle up to pi). */
void fuzz_pose_error(const double target[16], const double pose[16], const double weights[6],
                     double *position, double *orientation);

/* Print one entry point's counts (each robot's harness calls it for every row of its table). */
void fuzz_entry(const char *robot, const char *function, long calls, long ok);

/* Report a failed check (the first few of each robot are printed) and count it. */
void fuzz_fail(long *counter, const char *robot, const char *what, long input);
void fuzz_fail_status(long *counter, const char *robot, const char *what, long input, int status);

#endif /* FUZZ_H */
