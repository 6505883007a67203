#include "measure.h"

extern unsigned long __stack_limit;   /* the linker script's end of the stack */
#define PAINT 0xC5A5C5A5UL

static unsigned long *paint_top;
unsigned long measure_stack_reference;

void measure_stack_paint(void)
{
    unsigned long sp;
    unsigned long *p;
    __asm__ volatile("mov %0, sp" : "=r"(sp));
    paint_top = (unsigned long *)(sp - 32UL);   /* leave this frame alone */
    for (p = &__stack_limit; p < paint_top; ++p) {
        *p = PAINT;
    }
}

unsigned long measure_stack_used(void)
{
    unsigned long *p = &__stack_limit;
    while (p < paint_top && *p == PAINT) {
        ++p;
    }
    if (p >= paint_top) {
        return 0UL;
    }
    return measure_stack_reference - (unsigned long)p;
}

#define SYST_CSR (*(volatile unsigned long *)0xE000E010UL)
#define SYST_RVR (*(volatile unsigned long *)0xE000E014UL)
#define SYST_CVR (*(volatile unsigned long *)0xE000E018UL)
static unsigned long counter_start;
static volatile unsigned long counter_wraps;

/* SysTick counts 24 bits: a call longer than 2^24 ticks (about 670 million instructions on the
 * mps2 boards under qemu -icount) wraps it, so each wrap is counted here (startup.c's vector
 * table points at this handler) */
void systick_handler(void)
{
    ++counter_wraps;
}

void measure_counter_start(void)
{
    SYST_CSR = 0UL;
    SYST_RVR = 0x00FFFFFFUL;
    SYST_CVR = 0UL;
    counter_wraps = 0UL;
    SYST_CSR = 7UL;                     /* enable, processor clock, interrupt on each wrap */
    counter_start = SYST_CVR;
}

unsigned long measure_counter_ticks(void)
{
    unsigned long wraps, now;
    do {                                /* a wrap between the two reads: read again */
        wraps = counter_wraps;
        now = SYST_CVR;
    } while (wraps != counter_wraps);
    return wraps * 0x01000000UL + ((counter_start - now) & 0x00FFFFFFUL);
}
