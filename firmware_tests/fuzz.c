/* fuzz.c: the robot-independent part of the fuzzing harness (see fuzz.h). */
#include "fuzz.h"

#include <math.h>
#include <stdio.h>

#define FUZZ_PI 3.14159265358979323846
#define FUZZ_REPORTED 5   /* failures printed per counter and robot */

void fuzz_seed(fuzz_rng_t *rng, unsigned long long seed)
{
    rng->state = seed * 0x9E3779B97F4A7C15ULL + 0x2545F4914F6CDD1DULL;
    if (rng->state == 0) {
        rng->state = 1;
    }
}

/* xorshift64*: small, fast and the same on every platform */
unsigned long long fuzz_next(fuzz_rng_t *rng)
{
    unsigned long long x = rng->state;
    x ^= x >> 12;
    x ^= x << 25;
    x ^= x >> 27;
    rng->state = x;
    return x * 0x2545F4914F6CDD1DULL;
}

double fuzz_uniform(fuzz_rng_t *rng, double lo, double hi)
{
    double unit = (double)(fuzz_next(rng) >> 11) * (1.0 / 9007199254740992.0);
    return lo + unit * (hi - lo);
}

int fuzz_below(fuzz_rng_t *rng, int n)
{
    return (int)(fuzz_next(rng) % (unsigned long long)n);
}

double fuzz_inside(fuzz_rng_t *rng, double lower, double upper)
{
    double lo = isfinite(lower) && lower > -1e3 ? lower : -FUZZ_PI;
    double hi = isfinite(upper) && upper < 1e3 ? upper : FUZZ_PI;
    if (lo < lower) {
        lo = lower;
    }
    if (hi > upper) {
        hi = upper;
    }
    if (hi < lo) {
        hi = lo;
    }
    return fuzz_uniform(rng, lo, hi);
}

double fuzz_value(fuzz_rng_t *rng, double lower, double upper, double real_max)
{
    int kind = fuzz_below(rng, 40);
    if (kind < 24) {
        return fuzz_inside(rng, lower, upper);
    }
    switch (kind) {
    case 24: return isfinite(lower) ? lower : -real_max;
    case 25: return isfinite(upper) ? upper : real_max;
    case 26: return isfinite(lower) ? lower - 1e-9 * (1.0 + fabs(lower)) : -1e300;
    case 27: return isfinite(upper) ? upper + 1e-9 * (1.0 + fabs(upper)) : 1e300;
    case 28: return fuzz_uniform(rng, -10.0, 10.0);
    case 29: return 0.0;
    case 30: return -0.0;
    case 31: return fuzz_below(rng, 2) ? real_max : -real_max;
    case 32: return fuzz_below(rng, 2) ? 1e-310 : -1e-40;
    case 33: return fuzz_below(rng, 2) ? HUGE_VAL : -HUGE_VAL;
    case 34: return NAN;
    case 35: return fuzz_below(rng, 2) ? FUZZ_PI : -FUZZ_PI / 2;
    case 36: return fuzz_below(rng, 2) ? 1e155 : -1e19;
    default: return fuzz_uniform(rng, -1e6, 1e6);
    }
}

int fuzz_all_finite(const double *x, int n)
{
    int i;
    for (i = 0; i < n; ++i) {
        if (!isfinite(x[i])) {
            return 0;
        }
    }
    return 1;
}

int fuzz_all_within(const double *x, int n, double bound)
{
    int i;
    for (i = 0; i < n; ++i) {
        if (!(fabs(x[i]) <= bound)) {
            return 0;
        }
    }
    return 1;
}

int fuzz_is_rigid(const double t[16], double tolerance)
{
    int i, j, k;
    double dot, det;
    if (!fuzz_all_finite(t, 16)) {
        return 0;
    }
    if (fabs(t[3]) > tolerance || fabs(t[7]) > tolerance || fabs(t[11]) > tolerance ||
        fabs(t[15] - 1.0) > tolerance) {
        return 0;
    }
    for (i = 0; i < 3; ++i) {
        for (j = i; j < 3; ++j) {
            dot = 0.0;
            for (k = 0; k < 3; ++k) {
                dot += t[4 * i + k] * t[4 * j + k];
            }
            if (fabs(dot - (i == j ? 1.0 : 0.0)) > tolerance) {
                return 0;
            }
        }
    }
    det = t[0] * (t[5] * t[10] - t[6] * t[9]) - t[4] * (t[1] * t[10] - t[2] * t[9]) +
          t[8] * (t[1] * t[6] - t[2] * t[5]);
    return fabs(det - 1.0) <= tolerance;
}

void fuzz_break_rigidity(fuzz_rng_t *rng, double t[16])
{
    int i;
    switch (fuzz_below(rng, 6)) {
    case 0:   /* scaled */
        for (i = 0; i < 12; ++i) {
            if (i % 4 != 3) {
                t[i] *= 2.0;
            }
        }
        break;
    case 1:   /* reflected: one column negated */
        for (i = 0; i < 3; ++i) {
            t[4 * 2 + i] = -t[4 * 2 + i];
        }
        break;
    case 2:   /* zero rotation block */
        for (i = 0; i < 12; ++i) {
            if (i % 4 != 3) {
                t[i] = 0.0;
            }
        }
        break;
    case 3:   /* sheared */
        t[4] += 0.1;
        break;
    case 4:   /* last row */
        t[3] = 0.5;
        break;
    default:
        t[15] = 2.0;
        break;
    }
}

void fuzz_flip(fuzz_rng_t *rng, double t[16])
{
    double axis[3], n = 0.0, r[9], out[9], angle, c, s;
    int i, j, k;
    for (i = 0; i < 3; ++i) {
        axis[i] = fuzz_below(rng, 3) == 0 ? 0.0 : fuzz_uniform(rng, -1.0, 1.0);
        n += axis[i] * axis[i];
    }
    if (n < 1e-6) {
        axis[0] = 0.0, axis[1] = 0.0, axis[2] = 1.0, n = 1.0;
    }
    n = sqrt(n);
    for (i = 0; i < 3; ++i) {
        axis[i] /= n;
    }
    angle = FUZZ_PI - (fuzz_below(rng, 2) ? 0.0 : fuzz_uniform(rng, 0.0, 1e-9));
    c = cos(angle), s = sin(angle);
    for (i = 0; i < 3; ++i) {          /* r = rotation about axis, row-major */
        for (j = 0; j < 3; ++j) {
            r[3 * i + j] = (1.0 - c) * axis[i] * axis[j] + (i == j ? c : 0.0);
        }
    }
    r[1] -= s * axis[2], r[2] += s * axis[1], r[3] += s * axis[2];
    r[5] -= s * axis[0], r[6] -= s * axis[1], r[7] += s * axis[0];
    for (i = 0; i < 3; ++i) {          /* out = T_rot * r (row-major out, column-major t) */
        for (j = 0; j < 3; ++j) {
            out[3 * i + j] = 0.0;
            for (k = 0; k < 3; ++k) {
                out[3 * i + j] += t[4 * k + i] * r[3 * k + j];
            }
        }
    }
    for (i = 0; i < 3; ++i) {
        for (j = 0; j < 3; ++j) {
            t[4 * j + i] = out[3 * i + j];
        }
    }
}

/* rotation vector of the row-major 3x3 rotation m, through its quaternion (Shepperd) */
void fuzz_rotation_vector(const double m[9], double v[3])
{
    double q[4], trace = m[0] + m[4] + m[8], s, norm, angle;
    if (trace >= m[0] && trace >= m[4] && trace >= m[8]) {
        s = 2.0 * sqrt(1.0 + trace);
        q[0] = s / 4.0;
        q[1] = (m[7] - m[5]) / s;
        q[2] = (m[2] - m[6]) / s;
        q[3] = (m[3] - m[1]) / s;
    } else if (m[0] >= m[4] && m[0] >= m[8]) {
        s = 2.0 * sqrt(fmax(1.0 + m[0] - m[4] - m[8], 0.0));
        q[0] = (m[7] - m[5]) / s;
        q[1] = s / 4.0;
        q[2] = (m[1] + m[3]) / s;
        q[3] = (m[2] + m[6]) / s;
    } else if (m[4] >= m[8]) {
        s = 2.0 * sqrt(fmax(1.0 + m[4] - m[0] - m[8], 0.0));
        q[0] = (m[2] - m[6]) / s;
        q[1] = (m[1] + m[3]) / s;
        q[2] = s / 4.0;
        q[3] = (m[5] + m[7]) / s;
    } else {
        s = 2.0 * sqrt(fmax(1.0 + m[8] - m[0] - m[4], 0.0));
        q[0] = (m[3] - m[1]) / s;
        q[1] = (m[2] + m[6]) / s;
        q[2] = (m[5] + m[7]) / s;
        q[3] = s / 4.0;
    }
    if (q[0] < 0.0) {
        q[0] = -q[0], q[1] = -q[1], q[2] = -q[2], q[3] = -q[3];
    }
    norm = sqrt(q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    angle = 2.0 * atan2(norm, q[0]);
    v[0] = norm > 0.0 ? angle * q[1] / norm : 2.0 * q[1];
    v[1] = norm > 0.0 ? angle * q[2] / norm : 2.0 * q[2];
    v[2] = norm > 0.0 ? angle * q[3] / norm : 2.0 * q[3];
}

void fuzz_pose_error(const double target[16], const double pose[16], const double weights[6],
                     double *position, double *orientation)
{
    double m[9], v[3], p = 0.0, o = 0.0, d;
    int i, j, k;
    for (i = 0; i < 3; ++i) {
        d = target[12 + i] - pose[12 + i];
        p += weights[i] > 0.0 ? d * d : 0.0;
    }
    for (i = 0; i < 3; ++i) {          /* m = R_target * R^T, row-major */
        for (j = 0; j < 3; ++j) {
            m[3 * i + j] = 0.0;
            for (k = 0; k < 3; ++k) {
                m[3 * i + j] += target[4 * k + i] * pose[4 * k + j];
            }
        }
    }
    fuzz_rotation_vector(m, v);
    for (i = 0; i < 3; ++i) {
        o += weights[3 + i] > 0.0 ? v[i] * v[i] : 0.0;
    }
    *position = sqrt(p);
    *orientation = sqrt(o);
}

void fuzz_entry(const char *robot, const char *function, long calls, long ok)
{
    printf("  entry %s %s %ld calls %ld OK\n", robot, function, calls, ok);
}

void fuzz_fail(long *counter, const char *robot, const char *what, long input)
{
    if (*counter < FUZZ_REPORTED) {
        printf("  FAIL %s: %s (input %ld)\n", robot, what, input);
    }
    ++*counter;
}

void fuzz_fail_status(long *counter, const char *robot, const char *what, long input, int status)
{
    if (*counter < FUZZ_REPORTED) {
        printf("  FAIL %s: %s (input %ld, status %d)\n", robot, what, input, status);
    }
    ++*counter;
}
