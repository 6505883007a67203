#include "harness.h"

#include <math.h>

#include "semihost.h"

static long passed;
static long failed;

/* output and exit through tripgen's semihost.c (templates/firmware/: semihosting on Cortex-M,
 * stdio on the host), which the firmware projects of `tripgen init firmware` use too */
void harness_print(const char *text)
{
    semihost_print(text);
}

void harness_exit(int status)
{
    semihost_exit(status);
}

/* scientific notation with 6 significant digits, without printf */
void harness_print_real(double value)
{
    int exponent = 0, digit, i;
    char buffer[4];
    if (value != value) {
        harness_print("nan");
        return;
    }
    if (value < 0) {
        harness_print("-");
        value = -value;
    }
    if (value > 1e300) {
        harness_print("inf");
        return;
    }
    if (value != 0.0) {
        while (value >= 10.0) {
            value /= 10.0;
            ++exponent;
        }
        while (value < 1.0) {
            value *= 10.0;
            --exponent;
        }
    }
    buffer[1] = '\0';
    for (i = 0; i < 6; ++i) {
        digit = (int)value;
        buffer[0] = (char)('0' + digit);
        harness_print(buffer);
        if (i == 0) {
            harness_print(".");
        }
        value = (value - digit) * 10.0;
    }
    harness_print("e");
    semihost_print_int(exponent);
}

void harness_check(int ok, const char *what)
{
    if (ok) {
        ++passed;
        return;
    }
    ++failed;
    harness_print("FAIL ");
    harness_print(what);
    harness_print("\n");
}

void harness_check_status(int status, int expected, const char *what)
{
    if (status == expected) {
        ++passed;
        return;
    }
    ++failed;
    harness_print("FAIL ");
    harness_print(what);
    harness_print(": status ");
    semihost_print_int(status);
    harness_print(", expected ");
    semihost_print_int(expected);
    harness_print("\n");
}

static void report_close(double error, double tolerance, const char *what)
{
    if (error <= tolerance) {
        ++passed;
        return;
    }
    ++failed;
    harness_print("FAIL ");
    harness_print(what);
    harness_print(": error ");
    harness_print_real(error);
    harness_print(" > ");
    harness_print_real(tolerance);
    harness_print("\n");
}

static double relative(double actual, double expected)
{
    double scale = fabs(expected) > 1.0 ? fabs(expected) : 1.0;
    double error = fabs(actual - expected) / scale;
    return error == error ? error : 1e308;   /* NaN is the largest error */
}

void harness_check_close(const double *actual, const double *expected, int n, double tolerance,
                         const char *what)
{
    double error = 0.0, e;
    int i;
    for (i = 0; i < n; ++i) {
        e = relative(actual[i], expected[i]);
        error = e > error ? e : error;
    }
    report_close(error, tolerance, what);
}

void harness_check_close_f(const float *actual, const double *expected, int n, double tolerance,
                           const char *what)
{
    double error = 0.0, e;
    int i;
    for (i = 0; i < n; ++i) {
        e = relative((double)actual[i], expected[i]);
        error = e > error ? e : error;
    }
    report_close(error, tolerance, what);
}

int harness_finish(void)
{
    semihost_print_int(passed);
    harness_print(" passed, ");
    semihost_print_int(failed);
    harness_print(" failed\n");
    return failed == 0 && passed > 0 ? 0 : 1;
}
