/* The float sine and cosine of tgrt_math.c against double libm over [-3100, 3100] (the fast
 * range and past it into libm's); prints the largest error and exits 1 above 3e-7. */
#include <math.h>
#include <stdio.h>

#include "tgrt.h"

int main(void)
{
    double worst = 0.0, at = 0.0;
    long i;
    for (i = -3100000; i <= 3100000; ++i) {
        float x = (float)i * 0.001f;
        double s = fabs((double)tgrt_sin(x) - sin((double)x));
        double c = fabs((double)tgrt_cos(x) - cos((double)x));
        if (s > worst || c > worst) {
            worst = s > c ? s : c;
            at = (double)x;
        }
    }
    printf("largest error %.3g at %.6g\n", worst, at);
    return worst <= 3e-7 ? 0 : 1;
}
