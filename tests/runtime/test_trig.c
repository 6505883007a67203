/* The float sine and cosine of tgrt_math.c against double libm (which reduces exactly): a
 * dense grid over [-3100, 3100] (the fast reduction and past it), then floats of every
 * magnitude up to the largest; sincos against sin and cos. Prints the largest errors; exit 1
 * above 3e-7 (a few float ulps). */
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
    return worst <= 3e-7 ? 0 : 1;
}
