#include "harness.h"

#include <math.h>

static long passed;
static long failed;

#ifdef HARNESS_SEMIHOSTING
/* ARM semihosting: operations are requested with BKPT 0xAB, r0 = operation, r1 = argument */
static long semihost(long operation, const void *argument)
{
    register long r0 __asm__("r0") = operation;
    register const void *r1 __asm__("r1") = argument;
    __asm__ volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
    return r0;
}

void harness_print(const char *text)
{
    semihost(0x04, text);   /* SYS_WRITE0 */
}

void harness_exit(int status)
{
    long block[2];
    block[0] = 0x20026;     /* ADP_Stopped_ApplicationExit */
    block[1] = status;
    semihost(0x20, block);  /* SYS_EXIT_EXTENDED: qemu exits with 'status' */
    for (;;) {
    }
}
#else
#include <stdio.h>
#include <stdlib.h>

void harness_print(const char *text)
{
    fputs(text, stdout);
    fflush(stdout);
}

void harness_exit(int status)
{
    exit(status);
}
#endif

void harness_print_int(long value)
{
    char buffer[24];
    int i = 23;
    unsigned long magnitude = value < 0 ? (unsigned long)(-value) : (unsigned long)value;
    buffer[i] = '\0';
    do {
        buffer[--i] = (char)('0' + (int)(magnitude % 10UL));
        magnitude /= 10UL;
    } while (magnitude != 0UL && i > 1);
    if (value < 0) {
        buffer[--i] = '-';
    }
    harness_print(buffer + i);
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
    harness_print_int(exponent);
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
    harness_print_int(status);
    harness_print(", expected ");
    harness_print_int(expected);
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

#ifdef HARNESS_SEMIHOSTING
extern unsigned long __stack_limit;   /* from the linker script */
#define PAINT 0xC5A5C5A5UL

static unsigned long *paint_top;
unsigned long harness_stack_reference;

void harness_stack_paint(void)
{
    unsigned long sp;
    unsigned long *p;
    __asm__ volatile("mov %0, sp" : "=r"(sp));
    paint_top = (unsigned long *)(sp - 32UL);   /* leave this frame alone */
    for (p = &__stack_limit; p < paint_top; ++p) {
        *p = PAINT;
    }
}

unsigned long harness_stack_used(void)
{
    unsigned long *p = &__stack_limit;
    while (p < paint_top && *p == PAINT) {
        ++p;
    }
    if (p >= paint_top) {
        return 0UL;
    }
    return harness_stack_reference - (unsigned long)p;
}

#define SYST_CSR (*(volatile unsigned long *)0xE000E010UL)
#define SYST_RVR (*(volatile unsigned long *)0xE000E014UL)
#define SYST_CVR (*(volatile unsigned long *)0xE000E018UL)
static unsigned long counter_start;

void harness_counter_start(void)
{
    SYST_RVR = 0x00FFFFFFUL;
    SYST_CVR = 0UL;
    SYST_CSR = 5UL;                     /* enable, processor clock, no interrupt */
    counter_start = SYST_CVR;
}

/* SysTick ticks since harness_counter_start (qemu -icount makes them deterministic) */
unsigned long harness_counter_ticks(void)
{
    unsigned long now = SYST_CVR;
    return (counter_start - now) & 0x00FFFFFFUL;
}
#else
unsigned long harness_stack_reference;

void harness_stack_paint(void)
{
}

unsigned long harness_stack_used(void)
{
    return 0UL;
}

void harness_counter_start(void)
{
}

unsigned long harness_counter_ticks(void)
{
    return 0UL;
}
#endif

int harness_finish(void)
{
    harness_print_int(passed);
    harness_print(" passed, ");
    harness_print_int(failed);
    harness_print(" failed\n");
    return failed == 0 && passed > 0 ? 0 : 1;
}
