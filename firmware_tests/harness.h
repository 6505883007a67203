/* A small test harness for generated kinematics, for the host and for Cortex-M under qemu.
 * It counts checks, reports failures with what was expected, and ends with the line
 * "N passed, N failed"; the program's exit status is non-zero if anything failed. */
#ifndef TRIPGEN_HARNESS_H
#define TRIPGEN_HARNESS_H

void harness_print(const char *text);
void harness_print_int(long value);
void harness_print_real(double value);

/* record one check; 'what' names it when it fails */
void harness_check(int ok, const char *what);
void harness_check_status(int status, int expected, const char *what);
/* max |a - b| / max(1, |b|) over n values <= tolerance */
void harness_check_close(const double *actual, const double *expected, int n, double tolerance,
                         const char *what);
void harness_check_close_f(const float *actual, const double *expected, int n, double tolerance,
                           const char *what);

/* stack painting: paint before a call, measure the deepest word it touched after, relative to
 * the caller's stack pointer (a call using less than about 48 bytes reads as 0) */
extern unsigned long harness_stack_reference;
void harness_stack_paint(void);
unsigned long harness_stack_used(void);
#ifdef HARNESS_SEMIHOSTING
#define HARNESS_STACK_PAINT() \
    do { __asm__ volatile("mov %0, sp" : "=r"(harness_stack_reference)); \
         harness_stack_paint(); } while (0)
#else
#define HARNESS_STACK_PAINT() harness_stack_paint()
#endif

/* a deterministic counter under qemu -icount (SysTick); see budget.c for the conversion */
void harness_counter_start(void);
unsigned long harness_counter_ticks(void);   /* SysTick ticks since start (0 on the host) */

int harness_finish(void);   /* prints the summary line, returns the exit status */
void harness_exit(int status);

#endif
