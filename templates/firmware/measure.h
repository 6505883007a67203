/* measure.h: what a budget image measures of one call on a Cortex-M under qemu -- the stack it
 * uses (painting) and SysTick ticks, which qemu -icount makes a deterministic instruction count. */
#ifndef MEASURE_H
#define MEASURE_H

/* paint the free stack below the caller, then (after the call) the bytes the call used, measured
 * from the caller's stack pointer (a call using less than about 48 bytes reads as 0) */
extern unsigned long measure_stack_reference;
void measure_stack_paint(void);
unsigned long measure_stack_used(void);
#define MEASURE_STACK_PAINT() \
    do { __asm__ volatile("mov %0, sp" : "=r"(measure_stack_reference)); \
         measure_stack_paint(); } while (0)

void measure_counter_start(void);
unsigned long measure_counter_ticks(void);   /* SysTick ticks since measure_counter_start */

#endif
