/* The float sine, cosine and atan2 of tgrt_math.c against double libm (which reduces
 * exactly): sin and cos on a dense grid over [-3100, 3100] (the fast reduction and past it),
 * then on floats of every magnitude up to the largest, sincos against sin and cos; atan2 on a
 * grid of the plane and its signed zeros. Prints the largest errors; exit 1 above 3e-7 for
 * sin/cos and 4e-7 (under 2 float ulps of pi) for atan2. */
#include <math.h>
#include <stdio.h>

#include "tgrt.h"

static double worst = 0.0, at = 0.0;

static void check(float x)
{
    float s, c;
    double es = fabs((double)tgrt_sin(x) - sin((double)x));
    double ec = fabs((double)tgrt_cos(x) - cos((double)x));
    tgrt_sincos(x, &s, &c);
    if (s != tgrt_sin(x) || c != tgrt_cos(x)) {
        es = 1.0;
    }
    if (es > worst || ec > worst) {
        worst = es > ec ? es : ec;
        at = (double)x;
    }
}

static double atan2_error(void)
{
    double largest = 0.0, e;
    long i, j;
    for (i = -400; i <= 400; ++i) {
        for (j = -400; j <= 400; ++j) {
            float y = (float)i * 0.0137f, x = (float)j * 0.0113f;
            if (i == 0 && j == 0) {
                continue;
            }
            e = fabs((double)tgrt_atan2(y, x) - atan2((double)y, (double)x));
            largest = e > largest ? e : largest;
        }
    }
    for (i = 0; i < 100000; ++i) {
        float z = (float)i * 1e-4f;
        e = fabs((double)tgrt_atan2(z, 1.0f) - atan((double)z));
        largest = e > largest ? e : largest;
    }
    {
        /* the special cases against libm: signed zeros, infinities, NaN */
        static const float special[] = { 0.0f, -0.0f, 1.0f, -1.0f, 1e30f, -1e30f, INFINITY,
                                         -INFINITY };
        int a, b;
        for (a = 0; a < 8; ++a) {
            for (b = 0; b < 8; ++b) {
                float mine = tgrt_atan2(special[a], special[b]);
                float libm = atan2f(special[a], special[b]);
                if (fabs((double)mine - (double)libm) > 4e-7 || signbit(mine) != signbit(libm)) {
                    printf("FAIL atan2(%g, %g) = %g, libm %g\n", (double)special[a],
                           (double)special[b], (double)mine, (double)libm);
                    largest = 1.0;
                }
            }
        }
        if (!isnan(tgrt_atan2(NAN, 1.0f)) || !isnan(tgrt_atan2(1.0f, NAN))) {
            largest = 1.0;
        }
    }
    printf("atan2 largest error %.3g\n", largest);
    return largest;
}

int main(void)
{
    long i;
    float x;
    for (i = -3100000; i <= 3100000; ++i) {
        check((float)i * 0.001f);
    }
    printf("largest error up to 3100: %.3g at %.9g\n", worst, at);
    for (x = 1.0f; x < 3.0e38f; x *= 1.0001f) {
        check(x);
        check(-x);
        check(nextafterf(x, 0.0f));
    }
    check(3.4028234e38f);
    check(-3.4028234e38f);
    printf("largest error overall: %.3g at %.9g\n", worst, at);
    {
        float s, c;
        tgrt_sincos((float)INFINITY, &s, &c);
        if (!isnan(tgrt_sin(NAN)) || !isnan(tgrt_cos((float)INFINITY)) ||
            !isnan(tgrt_sin(-(float)INFINITY)) || !isnan(s) || !isnan(c)) {
            printf("FAIL: NaN and infinities must give NaN\n");
            worst = 1.0;
        }
    }
    return worst <= 3e-7 && atan2_error() <= 4e-7 ? 0 : 1;
}
