/* startup.c: the reset of a Cortex-M image -- vector table, .data copied from flash, .bss zeroed,
 * the FPU enabled where there is one -- then main(), whose return value ends the run.  A fault
 * ends the run with status 3 instead of leaving qemu in a lockup. */
#include "semihost.h"

extern unsigned long __data_load, __data_start, __data_end, __bss_start, __bss_end;
extern unsigned long __stack_top;
int main(void);

void reset_handler(void);
void fault_handler(void);
void systick_handler(void);
void _exit(int status);

/* an entry is the initial stack pointer or a handler: a union, so that no object pointer is
 * cast to a function pointer (which ISO C leaves undefined and -Wpedantic rejects) */
union vector {
    void (*handler)(void);
    const void *stack;
};

__attribute__((section(".vectors"), used))
static const union vector vectors[16] = {
    {.stack = &__stack_top}, {.handler = reset_handler}, {.handler = fault_handler},
    {.handler = fault_handler}, {.handler = fault_handler}, {.handler = fault_handler},
    {.handler = fault_handler}, {.handler = 0}, {.handler = 0}, {.handler = 0}, {.handler = 0},
    {.handler = fault_handler}, {.handler = fault_handler}, {.handler = 0},
    {.handler = fault_handler}, {.handler = systick_handler},
};

void reset_handler(void)
{
    unsigned long *source = &__data_load, *target = &__data_start;
    while (target < &__data_end) {
        *target++ = *source++;
    }
    target = &__bss_start;
    while (target < &__bss_end) {
        *target++ = 0UL;
    }
#if defined(__ARM_FP)
    /* CPACR: full access to CP10 and CP11 before the first floating-point instruction */
    *(volatile unsigned long *)0xE000ED88UL |= 0xFUL << 20;
    __asm__ volatile("dsb\n isb");
#endif
    semihost_exit(main());
}

void fault_handler(void)
{
    semihost_print("FAULT: the processor took an exception\n");
    semihost_exit(3);
}

/* SysTick: a firmware that uses it defines its own handler (tripgen budget's measure.c does) */
__attribute__((weak)) void systick_handler(void)
{
    fault_handler();
}

/* newlib's libm may refer to it; nothing here reaches it */
void _exit(int status)
{
    semihost_exit(status);
}
