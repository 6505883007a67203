/* The double atan2 of tgrt_math.c against libm's: 4 million pairs over the plane, a third of
 * them with y scaled over 40 decades, both octant boundaries (|y| = |x| tan(pi/8) and |y| =
 * |x|) and their neighbours, huge and tiny pairs, and the special cases (signed zeros,
 * infinities, NaN). Prints the largest error in ulps of the result (2 where measured: the
 * rounding of min - max and of pi/4 + atan); exit 1 above 3 ulps or on any special case that
 * differs (sign included). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "tgrt.h"

static double worst = 0.0, worst_y = 0.0, worst_x = 0.0;

static void check(double y, double x)
{
    double mine = tgrt_atan2(y, x), libm = atan2(y, x), r = fabs(libm);
    double ulp = (r > 0.0) ? (nextafter(r, INFINITY) - r) : 5e-324;
    double e = fabs(mine - libm) / ulp;
    if (e > worst) {
        worst = e;
        worst_y = y;
        worst_x = x;
    }
}

int main(void)
{
    static const double special[] = { 0.0, -0.0, 1.0, -1.0, 1e300, -1e300, 1.7e308, -1.7e308,
                                      5e-324, -5e-324, INFINITY, -INFINITY };
    unsigned long state = 16u;
    int failed = 0, a, b;
    long i;
    for (i = 0; i < 4000000; ++i) {
        double u, v;
        state = (state * 6364136223846793005UL) + 1442695040888963407UL;
        u = ((double)(state >> 11) * 0x1.0p-53 * 2.0) - 1.0;
        state = (state * 6364136223846793005UL) + 1442695040888963407UL;
        v = ((double)(state >> 11) * 0x1.0p-53 * 2.0) - 1.0;
        if ((i % 3) == 0) {
            u *= pow(10.0, (double)((long)(state >> 58) % 40) - 20.0);
        }
        check(u, v);
        if ((i % 4) == 0) {
            /* at the boundaries of the reduction and the octant, and just beside them */
            double t = 0.41421356237309503 * v;
            check(t, v);
            check(nextafter(t, 0.0), v);
            check(nextafter(t, 2.0 * t), v);
            check(v, v);
            check(nextafter(v, 0.0), v);
            check(v, nextafter(v, 0.0));
            check(u * 1e300, v * 1.7e308);
            check(u * 1e-300, v * 1e-300);
        }
    }
    for (a = 0; a < 12; ++a) {
        for (b = 0; b < 12; ++b) {
            double mine = tgrt_atan2(special[a], special[b]), libm = atan2(special[a], special[b]);
            if ((fabs(mine - libm) > 4.5e-16) || (signbit(mine) != signbit(libm))) {
                printf("FAIL atan2(%g, %g) = %.17g, libm %.17g\n", special[a], special[b], mine,
                       libm);
                failed = 1;
            }
        }
    }
    if (!isnan(tgrt_atan2(NAN, 1.0)) || !isnan(tgrt_atan2(1.0, NAN))) {
        printf("FAIL atan2 of NaN is not NaN\n");
        failed = 1;
    }
    printf("atan2 largest error %.2f ulps at (%.17g, %.17g)\n", worst, worst_y, worst_x);
    return (failed || (worst > 3.0)) ? 1 : 0;
}
