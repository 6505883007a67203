/* semihost.h: text output and the exit status of a firmware image run under qemu-system-arm: with
 * ARM semihosting (-semihosting-config enable=on,target=native; the firmware kit's run target),
 * or with -DFIRMWARE_UART_CMSDK=<base> or -DFIRMWARE_UART_NRF51=<base> over the board's UART and
 * a last line "\x04EXIT <status>" (tripgen's budget and firmware tests: semihosting off, so an
 * image cannot touch the host); plain stdio on the host. */
#ifndef SEMIHOST_H
#define SEMIHOST_H

void semihost_print(const char *text);
void semihost_print_int(long value);
/* a real number in fixed notation with 'decimals' digits after the point (at most 9), no printf */
void semihost_print_real(double value, int decimals);
/* ends the program; under qemu its exit status becomes qemu's */
#if defined(__GNUC__)
__attribute__((noreturn))
#endif
void semihost_exit(int status);

#endif
