/* Part of the C runtime of tripgen 0.1.0, copied for ur5f.h with its prefix. Do not edit. */
/* ur5f_rt_math.c: sine and cosine for the kernels of float robots.
 *
 * A float build's kernels call these instead of sinf/cosf: the reduction x = k pi/2 + r
 * (|r| <= pi/4) in three float parts of pi/2 (Cody and Waite; k P1 and k P2 are exact for
 * |k| < 2048), then the Taylor polynomials of sin and cos on [-pi/4, pi/4] to r^9 and r^10,
 * whose truncation error (below 2e-9) is far under float's rounding. Beyond |x| = 3000 the
 * reduction would lose bits and libm's sinf/cosf take over. About a fifth of newlib's sinf
 * cost per call on a Cortex-M4F. A double build uses libm and does not call these. */
#include <math.h>

#include "ur5f_rt.h"

#if UR5F_RT_FAST_TRIG

#define UR5F_RT_TRIG_LIMIT 3000.0f

/* sin(x + shift pi/2): x = k pi/2 + r, then sin or cos of r by the quadrant k + shift */
static float ur5f_rt_trig(float x, int shift)
{
    float k = (float)(int)(x * 0.636619772f + (x >= 0.0f ? 0.5f : -0.5f));
    int quadrant = (int)k + shift;   /* its low two bits are the quadrant mod 4 */
    float r = ((x - k * 1.5703125f) - k * 4.837512969970703e-4f) - k * 7.549790126404332e-8f;
    float r2 = r * r, y;
    if (quadrant & 1) {
        y = 1.0f + r2 * (-0.5f + r2 * (4.1666667e-2f + r2 * (-1.3888889e-3f
                                                           + r2 * (2.4801587e-5f
                                                                   + r2 * -2.7557319e-7f))));
    } else {
        y = r + r * r2 * (-1.6666667e-1f + r2 * (8.3333333e-3f + r2 * (-1.9841270e-4f
                                                                      + r2 * 2.7557319e-6f)));
    }
    return (quadrant & 2) ? -y : y;
}

/* sin and cos of one x, one reduction for both: the kernels' call where both are needed */
void ur5f_rt_sincos(float x, float *s, float *c)
{
    float k, r, r2, sin_r, cos_r;
    int quadrant;
    if (!(x <= UR5F_RT_TRIG_LIMIT && x >= -UR5F_RT_TRIG_LIMIT)) {
        *s = sinf(x);
        *c = cosf(x);
        return;
    }
    k = (float)(int)(x * 0.636619772f + (x >= 0.0f ? 0.5f : -0.5f));
    quadrant = (int)k;
    r = ((x - k * 1.5703125f) - k * 4.837512969970703e-4f) - k * 7.549790126404332e-8f;
    r2 = r * r;
    sin_r = r + r * r2 * (-1.6666667e-1f + r2 * (8.3333333e-3f + r2 * (-1.9841270e-4f
                                                                      + r2 * 2.7557319e-6f)));
    cos_r = 1.0f + r2 * (-0.5f + r2 * (4.1666667e-2f + r2 * (-1.3888889e-3f
                                                           + r2 * (2.4801587e-5f
                                                                   + r2 * -2.7557319e-7f))));
    switch (quadrant & 3) {
    case 0:
        *s = sin_r;
        *c = cos_r;
        break;
    case 1:
        *s = cos_r;
        *c = -sin_r;
        break;
    case 2:
        *s = -sin_r;
        *c = -cos_r;
        break;
    default:
        *s = -cos_r;
        *c = sin_r;
        break;
    }
}

float ur5f_rt_sin(float x)
{
    return x <= UR5F_RT_TRIG_LIMIT && x >= -UR5F_RT_TRIG_LIMIT ? ur5f_rt_trig(x, 0) : sinf(x);
}

float ur5f_rt_cos(float x)
{
    return x <= UR5F_RT_TRIG_LIMIT && x >= -UR5F_RT_TRIG_LIMIT ? ur5f_rt_trig(x, 1) : cosf(x);
}

#else

/* double builds: libm's sin and cos (this file only keeps the unit non-empty) */
typedef int ur5f_rt_math_unused;

#endif
