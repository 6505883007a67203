/* A small test harness for generated kinematics, for the host and for Cortex-M under qemu.
 * It counts checks, reports failures with what was expected, and ends with the line
 * "N passed, N failed"; the program's exit status is non-zero if anything failed. */
#ifndef TRIPGEN_HARNESS_H
#define TRIPGEN_HARNESS_H

void harness_print(const char *text);
void harness_print_real(double value);

/* record one check; 'what' names it when it fails */
void harness_check(int ok, const char *what);
void harness_check_status(int status, int expected, const char *what);
/* max |a - b| / max(1, |b|) over n values <= tolerance */
void harness_check_close(const double *actual, const double *expected, int n, double tolerance,
                         const char *what);
void harness_check_close_f(const float *actual, const double *expected, int n, double tolerance,
                           const char *what);

int harness_finish(void);   /* prints the summary line, returns the exit status */
void harness_exit(int status);

#endif
