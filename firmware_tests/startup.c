/* Minimal Cortex-M startup for the qemu mps2 boards: vector table, .data/.bss set-up, FPU on,
 * fault handlers that end the run with a failing status instead of a qemu "Lockup". */
#include "harness.h"

extern unsigned long __data_load, __data_start, __data_end, __bss_start, __bss_end;
extern unsigned long __stack_top;
int main(void);

void reset_handler(void);
void fault_handler(void);

__attribute__((section(".vectors"), used))
static void (*const vectors[16])(void) = {
    (void (*)(void))(&__stack_top), reset_handler, fault_handler, fault_handler, fault_handler,
    fault_handler, fault_handler, 0, 0, 0, 0, fault_handler, fault_handler, 0, fault_handler,
    fault_handler,
};

void reset_handler(void)
{
    unsigned long *source = &__data_load, *target = &__data_start;
    while (target < &__data_end) {
        *target++ = *source++;
    }
    for (target = &__bss_start; target < &__bss_end; ++target) {
        *target = 0UL;
    }
    /* CPACR: full access to CP10 and CP11 before the first floating-point instruction */
    *(volatile unsigned long *)0xE000ED88UL |= 0xFUL << 20;
    __asm__ volatile("dsb\n isb");
    harness_exit(main());
}

void fault_handler(void)
{
    harness_print("FAULT: the processor took an exception\n");
    harness_exit(3);
}

/* newlib's libm may call these; nothing here allocates or does I/O through them */
void _exit(int status)
{
    harness_exit(status);
}
