/* Part of the C runtime of tripgen 0.1.0, copied for ur5f.h with its prefix. Do not edit. */
/* ur5f_rt_math.c: sine, cosine and atan2 for the kernels of float robots; atan2 for double ones.
 *
 * A float build's kernels call these instead of sinf/cosf: the reduction x = k pi/2 + r
 * (|r| <= pi/4) in three float parts of pi/2 (Cody and Waite; k P1 and k P2 are exact for
 * |k| < 2048), then minimax polynomials of sin and cos on [-pi/4, pi/4] to r^7 and r^8 (the
 * coefficients of Cephes' sinf and cosf), whose error (below 6e-9) is far under float's
 * rounding. Beyond |x| = 3000 that reduction would lose bits: there x 2/pi mod 4 is computed
 * exactly enough in integers from a 64-bit window of the bits of 2/pi (Payne and Hanek): every
 * finite float's sine and cosine within 1.1e-7 (absolute), without libm's large reduction
 * tables; NaN and infinities give NaN. About half of newlib's sinf cost per call on a
 * Cortex-M4F, a tenth of its code. A double build keeps libm's sine and cosine; its atan2 is
 * below. */
#include <float.h>
#include <math.h>

#include "ur5f_rt.h"

#if UR5F_RT_FAST_TRIG

#define UR5F_RT_TRIG_LIMIT 3000.0f

/* the hot path inlined, the rare large reduction not, also at -Os */
#if defined(__GNUC__)
#define UR5F_RT_HOT static inline __attribute__((always_inline))
#define UR5F_RT_COLD static __attribute__((noinline))
#else
#define UR5F_RT_HOT static inline
#define UR5F_RT_COLD static
#endif

/* the bits of 2/pi after the binary point, most significant first */
static const unsigned long ur5f_rt_two_over_pi[8] = {
    0xA2F9836EUL, 0x4E441529UL, 0xFC2757D1UL, 0xF534DDC0UL,
    0xDB629599UL, 0x3C439041UL, 0xFE5163ABUL, 0xDEBBC561UL
};

/* bits s .. s + 63 of 2/pi (bit 1 is the first after the point; bits before it are 0) */
static unsigned long long ur5f_rt_window(int s)
{
    unsigned long long hi;
    int j, o, back = 1 - s, rest;
    if (s < 1) {
        hi = ((unsigned long long)ur5f_rt_two_over_pi[0] << 32) | ur5f_rt_two_over_pi[1];
        return (back >= 64) ? 0ULL : (hi >> (unsigned int)back);
    }
    j = (s - 1) / 32;
    o = (s - 1) % 32;
    rest = 32 - o;
    hi = ((unsigned long long)ur5f_rt_two_over_pi[j] << 32) | ur5f_rt_two_over_pi[j + 1];
    return (o == 0) ? hi
                    : ((hi << (unsigned int)o) | (ur5f_rt_two_over_pi[j + 2] >> (unsigned int)rest));
}

/* x = k pi/2 + r with |r| <= pi/4 for large |x|: r, and k in *quadrant; x finite */
UR5F_RT_COLD float ur5f_rt_reduce_large(float x, int *quadrant)
{
    union {
        float f;
        unsigned int u;
    } bits;
    unsigned long long product, fraction;
    unsigned long mantissa;
    unsigned int biased;
    int exponent, q;
    float r;
    /* |x| = mantissa 2^exponent; x 2/pi mod 4 = mantissa (bits from exponent - 1) 2^-62,
     * whose low 64 bits hold the quadrant (top two) and the fraction of a quadrant */
    bits.f = x;
    if (((bits.u >> 23) & 0xFFu) == 0xFFu) {   /* NaN or an infinity: NaN */
        *quadrant = 0;
        return x - x;
    }
    biased = (bits.u >> 23) & 0xFFu;
    exponent = (int)biased - 150;
    mantissa = (bits.u & 0x7FFFFFu) | 0x800000u;
    product = (unsigned long long)mantissa * ur5f_rt_window(exponent - 1);
    q = (int)(product >> 62);
    fraction = product << 2;
    if (fraction >= 0x8000000000000000ULL) {   /* past half a quadrant: from the next one */
        ++q;
        /* the top 32 bits are more than float keeps (a 32-bit conversion is one instruction) */
        r = -(float)(unsigned long)((0ULL - fraction) >> 32) * 3.6572952e-10f;   /* 2^-32 pi/2 */
    } else {
        r = (float)(unsigned long)(fraction >> 32) * 3.6572952e-10f;
    }
    if (x < 0.0f) {
        q = -q;
        r = -r;
    }
    *quadrant = q;
    return r;
}

/* x = k pi/2 + r with |r| <= pi/4: r, and k (its low two bits: k mod 4) in *quadrant */
UR5F_RT_HOT float ur5f_rt_reduce(float x, int *quadrant)
{
    float k, shifted;
    int whole;
    if (!((x <= UR5F_RT_TRIG_LIMIT) && (x >= -UR5F_RT_TRIG_LIMIT))) {
        return ur5f_rt_reduce_large(x, quadrant);
    }
    shifted = x * 0.636619772f + ((x >= 0.0f) ? 0.5f : -0.5f);
    whole = (int)shifted;   /* rounded half away from zero */
    k = (float)whole;
    *quadrant = whole;
    return ((x - k * 1.5703125f) - k * 4.837512969970703e-4f) - k * 7.549790126404332e-8f;
}

/* sin r and cos r on [-pi/4, pi/4] */
UR5F_RT_HOT float ur5f_rt_sin_poly(float r, float r2)
{
    return r + r * r2 * (-1.6666654611e-1f + r2 * (8.3321608736e-3f + r2 * -1.9515295891e-4f));
}

UR5F_RT_HOT float ur5f_rt_cos_poly(float r2)
{
    return 1.0f + r2 * (-0.5f + r2 * (4.166664568298827e-2f + r2 * (-1.388731625493765e-3f
                                                                 + r2 * 2.443315711809948e-5f)));
}

/* sin(x + shift pi/2): sin or cos of the reduced r by the quadrant k + shift */
static float ur5f_rt_trig(float x, unsigned int shift)
{
    int quadrant;
    float r = ur5f_rt_reduce(x, &quadrant), r2 = r * r, y;
    /* the low two bits of k + shift (two's complement) are the quadrant mod 4 */
    unsigned int turns = (unsigned int)quadrant + shift;
    y = ((turns & 1u) != 0u) ? ur5f_rt_cos_poly(r2) : ur5f_rt_sin_poly(r, r2);
    return ((turns & 2u) != 0u) ? -y : y;
}

/* sin and cos of one x, one reduction for both: the kernels' call where both are needed */
void ur5f_rt_sincos(float x, float *s, float *c)
{
    int quadrant;
    float r = ur5f_rt_reduce(x, &quadrant), r2 = r * r;
    float sin_r = ur5f_rt_sin_poly(r, r2), cos_r = ur5f_rt_cos_poly(r2);
    switch ((unsigned int)quadrant & 3u) {
    case 0u:
        *s = sin_r;
        *c = cos_r;
        break;
    case 1u:
        *s = cos_r;
        *c = -sin_r;
        break;
    case 2u:
        *s = -sin_r;
        *c = -cos_r;
        break;
    default:
        *s = -cos_r;
        *c = sin_r;
        break;
    }
}

/* atan2(y, x) in (-pi, pi]: atan of z = min/max in [0, 1], past tan(pi/8) as
 * pi/4 + atan((z - 1)/(z + 1)), by the series to z^15 on |z| <= tan(pi/8) (truncation below
 * 4e-8), then the octant; NaN, infinities and signed zeros as C99's atan2 defines them. */
float ur5f_rt_atan2(float y, float x)
{
    float ay = y < 0.0f ? -y : y, ax = x < 0.0f ? -x : x, z, z2, a, base = 0.0f;
    bool swap;
    if (x != x || y != y) {
        return x + y;   /* NaN */
    }
    if (ay > 3.4028235e38f || ax > 3.4028235e38f) {   /* an infinity: the limiting angles */
        a = ay > 3.4028235e38f ? (ax > 3.4028235e38f ? (x > 0.0f ? 0.78539816f : 2.3561945f)
                                                      : 1.5707963f)
                               : (x > 0.0f ? 0.0f : 3.1415927f);
        return copysignf(a, y);
    }
    if (ay == 0.0f && ax == 0.0f) {   /* the signed zeros: 0 or pi, with y's sign */
        return copysignf(signbit(x) ? 3.1415927f : 0.0f, y);
    }
    swap = (ay > ax);
    z = swap ? ax / ay : ay / ax;
    if (z > 0.41421356f) {
        z = (z - 1.0f) / (z + 1.0f);
        base = 0.785398185f;   /* pi/4 in two parts: this and -2.1855694e-8 below */
    }
    z2 = z * z;
    a = base + (z + (base != 0.0f ? -2.1855694e-8f : 0.0f)) + z * z2 * (-3.3333333e-1f + z2 * (2.0e-1f + z2 * (-1.4285714e-1f
        + z2 * (1.1111111e-1f + z2 * (-9.0909091e-2f + z2 * (7.6923077e-2f
        + z2 * -6.6666667e-2f))))));
    /* the octant, with pi/2 and pi in two parts each */
    if (swap) {
        a = (1.57079637f - a) + -4.3711388e-8f;
    }
    if (x < 0.0f) {
        a = (3.14159274f - a) + -8.7422777e-8f;
    }
    return copysignf(a, y);
}

float ur5f_rt_sin(float x)
{
    return ur5f_rt_trig(x, 0u);
}

float ur5f_rt_cos(float x)
{
    return ur5f_rt_trig(x, 1u);
}

#else

/* atan2 of finite x, y that are not both zero, with |x| + |y| finite: atan of z = min/max in
 * [0, 1], past tan(pi/8) as pi/4 + atan((min - max)/(min + max)) (one division either way), as
 * z + z^3 P(z^2) with P the Chebyshev fit of degree 10 on [0, tan^2(pi/8)] (relative error
 * 5e-18) in Estrin's scheme, then the octant, with pi/4, pi/2 and pi in two parts each. Without
 * branches (the octant of a solver's angle is data, which a branch predictor cannot learn): each
 * choice is an integer 0 or 1 from a comparison, used as a factor (exact) or an index. */
static double ur5f_rt_atan2_finite(double y, double x)
{
    /* the angle from the first octant's a: a, pi/2 - a (|y| > |x|), pi - a (x < 0), pi/2 + a
     * (both); the offset in two parts */
    static const double offset[4] = { 0.0, 1.5707963267948966, 3.141592653589793,
                                      1.5707963267948966 };
    static const double offset_low[4] = { 0.0, 6.123233995736766e-17, 1.2246467991473532e-16,
                                          6.123233995736766e-17 };
    static const double sign[4] = { 1.0, -1.0, -1.0, 1.0 };
    double ay = fabs(y), ax = fabs(x), small = (ay < ax) ? ay : ax, large = (ax < ay) ? ay : ax;
    double z, w, w2, w4, p, a, past;
    int octant = 0, reduced = 0;   /* (set by ifs that compile to set-on-condition, not jumps) */
    if (ay > ax) {
        octant = 1;
    }
    if (x < 0.0) {
        octant += 2;
    }
    if (small > (0.41421356237309503 * large)) {
        reduced = 1;   /* past tan(pi/8): pi/4 + atan((min - max)/(min + max)) */
    }
    past = (double)reduced;
    z = (small - (past * large)) / (large + (past * small));
    w = z * z;
    w2 = w * w;
    w4 = w2 * w2;
    p = ((-0.3333333333333333 + (0.1999999999999552 * w)) +
         (w2 * (-0.14285714284666542 + (0.11111111015256361 * w)))) +
        (w4 * (((-0.09090904578123903 + (0.07692183190826087 * w)) +
                (w2 * (-0.06664511447381948 + (0.0585814891280221 * w)))) +
               (w4 * ((-0.0508544973794026 + (0.03923165829558719 * w)) +
                      (w2 * -0.01917688711906226)))));
    a = (past * 0.7853981633974483) + (z + ((past * 3.061616997868383e-17) + (z * w * p)));
    a = (offset[octant] + (sign[octant] * a)) + offset_low[octant];
    return copysign(a, y);
}

/* atan2(y, x) of double builds (their kernels keep libm's sin and cos), for the runtime's own
 * angles: within 2 ulps of libm's (tests/runtime/test_atan2.c) in about two thirds of glibc's
 * instructions; NaN, infinities and signed zeros as C99's atan2 defines them. */
double ur5f_rt_atan2(double y, double x)
{
    double ay = fabs(y), ax = fabs(x), sum = ay + ax, a;
    if ((sum > 0.0) && (sum <= DBL_MAX)) {   /* the common case, in one test */
        return ur5f_rt_atan2_finite(y, x);
    }
    if (isnan(sum) != 0) {
        return x + y;
    }
    if ((isinf(ay) != 0) || (isinf(ax) != 0)) {   /* the limiting angles */
        if (isinf(ay) != 0) {
            a = (isinf(ax) != 0) ? ((x > 0.0) ? 0.7853981633974483 : 2.356194490192345)
                                 : 1.5707963267948966;
        } else {
            a = (x > 0.0) ? 0.0 : 3.141592653589793;
        }
        return copysign(a, y);
    }
    if (sum > 0.0) {   /* finite, their sum past DBL_MAX: a quarter of each has the same angle */
        return ur5f_rt_atan2_finite(0.25 * y, 0.25 * x);
    }
    return copysign((signbit(x) != 0) ? 3.141592653589793 : 0.0, y);   /* the signed zeros */
}

#endif
