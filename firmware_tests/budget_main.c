/* Main of the budget images: with MEASURE == -2 it calibrates SysTick ticks against a loop of a
 * known instruction count, then measures every function of the robots in -DROBOTS. */
#include "harness.h"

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
    harness_counter_start();
    /* two instructions per pass: subs, bne */
    __asm__ volatile("1: subs %0, %0, #1\n bne 1b" : "+r"(n));
    ticks = harness_counter_ticks();
    harness_print("CALIBRATE ");
    harness_print_int((long)ticks);
    harness_print(" ");
    harness_print_int((long)(2UL * CALIBRATION_LOOPS));
    harness_print("\n");
#endif
#define X(name) (void)name##_budget();
    ROBOTS
#undef X
    return 0;
}
