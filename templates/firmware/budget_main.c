/* budget_main.c: main of the budget images of `tripgen budget`.  With MEASURE == -2 it calibrates
 * SysTick ticks against a loop of a known instruction count, then measures every function of the
 * robots in -DROBOTS="X(prefix) ..."; with MEASURE == i it only references function i (the image
 * whose size shows that function's code). */
#include "semihost.h"
#include "measure.h"

#ifndef MEASURE
#define MEASURE -2
#endif

#define X(name) int name##_budget(void);
ROBOTS
#undef X

#define CALIBRATION_LOOPS 100000UL

int main(void)
{
#if MEASURE == -2
    unsigned long ticks;
    register unsigned long n __asm__("r4") = CALIBRATION_LOOPS;
    measure_counter_start();
    /* two instructions per pass: a flag-setting subtract, bne (ARMv6-M's assembler reads
     * GCC's inline assembly in divided syntax, where Thumb-1's sub sets the flags) */
#if defined(__ARM_ARCH_6M__)
    __asm__ volatile("1: sub %0, %0, #1\n bne 1b" : "+r"(n));
#else
    __asm__ volatile("1: subs %0, %0, #1\n bne 1b" : "+r"(n));
#endif
    ticks = measure_counter_ticks();
    semihost_print("CALIBRATE ");
    semihost_print_int((long)ticks);
    semihost_print(" ");
    semihost_print_int((long)(2UL * CALIBRATION_LOOPS));
    semihost_print("\n");
#endif
#define X(name) (void)name##_budget();
    ROBOTS
#undef X
    return 0;
}
