#include "semihost.h"

#if defined(FIRMWARE_UART_CMSDK) || defined(FIRMWARE_UART_NRF51)
/* The board's UART, which qemu connects to its stdout (-serial stdio) and nothing else: tripgen's
 * budget and firmware-test images run with semihosting off, so an image cannot reach the host's
 * commands or files. The exit status is a last line, "\x04EXIT <status>", at which the runner
 * (tripgen.firmware.emulator) ends qemu. */
#if defined(FIRMWARE_UART_CMSDK)
/* Arm CMSDK APB UART (the MPS2 boards): DATA, STATE (bit 0: TX full), CTRL (bit 0: TX enable),
 * BAUDDIV (qemu transmits only with a divider of at least 16) */
#define UART_REGISTER(offset) (*(volatile unsigned long *)(FIRMWARE_UART_CMSDK + (offset)))

static void uart_put(char c)
{
    static int ready;
    if (!ready) {
        UART_REGISTER(0x10UL) = 16UL;
        UART_REGISTER(0x08UL) = 1UL;
        ready = 1;
    }
    while (UART_REGISTER(0x04UL) & 1UL) {
    }
    UART_REGISTER(0x00UL) = (unsigned long)(unsigned char)c;
}
#else
/* Nordic nRF51 UART (the BBC micro:bit): ENABLE = 4, TASKS_STARTTX, then TXD per character */
#define UART_REGISTER(offset) (*(volatile unsigned long *)(FIRMWARE_UART_NRF51 + (offset)))

static void uart_put(char c)
{
    static int ready;
    if (!ready) {
        UART_REGISTER(0x500UL) = 4UL;
        UART_REGISTER(0x008UL) = 1UL;
        ready = 1;
    }
    UART_REGISTER(0x11CUL) = 0UL;             /* EVENTS_TXDRDY */
    UART_REGISTER(0x51CUL) = (unsigned long)(unsigned char)c;
    while (UART_REGISTER(0x11CUL) == 0UL) {
    }
}
#endif

void semihost_print(const char *text)
{
    while (*text != '\0') {
        uart_put(*text++);
    }
}

void semihost_exit(int status)
{
    semihost_print("\n\x04" "EXIT ");   /* (split: \x04E would be one hex escape) */
    semihost_print_int(status);
    semihost_print("\n");
    for (;;) {
        __asm__ volatile("wfi");
    }
}
#elif defined(__ARM_ARCH_PROFILE) && __ARM_ARCH_PROFILE == 'M'   /* a Cortex-M, not ARM Linux */
/* ARM semihosting (the firmware kit's run target): BKPT 0xAB with the operation in r0 and its
 * argument in r1 */
static long semihost_call(long operation, const void *argument)
{
    register long r0 __asm__("r0") = operation;
    register const void *r1 __asm__("r1") = argument;
    __asm__ volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
    return r0;
}

void semihost_print(const char *text)
{
    (void)semihost_call(0x04, text);          /* SYS_WRITE0 (qemu writes it to stderr) */
}

void semihost_exit(int status)
{
    long block[2];
    block[0] = 0x20026;                       /* ADP_Stopped_ApplicationExit */
    block[1] = status;
    (void)semihost_call(0x20, block);         /* SYS_EXIT_EXTENDED */
    for (;;) {
    }
}
#else
#include <stdio.h>
#include <stdlib.h>

void semihost_print(const char *text)
{
    (void)fputs(text, stdout);
    (void)fflush(stdout);
}

void semihost_exit(int status)
{
    exit(status);
}
#endif

void semihost_print_int(long value)
{
    char buffer[24];
    int i = 23;
    unsigned long magnitude = value < 0 ? 0UL - (unsigned long)value : (unsigned long)value;
    buffer[i] = '\0';
    do {
        unsigned long digit = magnitude % 10UL;
        buffer[--i] = (char)('0' + (int)digit);
        magnitude /= 10UL;
    } while (magnitude != 0UL && i > 1);
    if (value < 0) {
        buffer[--i] = '-';
    }
    semihost_print(buffer + i);
}

void semihost_print_real(double value, int decimals)
{
    double scale = 1.0, quotient, remainder;
    unsigned long whole, fraction;
    char digits[12];
    int i;
    if (value != value) {
        semihost_print("nan");
        return;
    }
    if (value < 0.0) {
        semihost_print("-");
        value = -value;
    }
    if (value >= 1e9) {
        semihost_print("huge");
        return;
    }
    decimals = decimals < 0 ? 0 : (decimals > 9 ? 9 : decimals);
    for (i = 0; i < decimals; ++i) {
        scale *= 10.0;
    }
    value = value * scale + 0.5;              /* rounded to 'decimals' digits */
    quotient = value / scale;
    whole = (unsigned long)quotient;
    remainder = value - (double)whole * scale;
    fraction = (unsigned long)remainder;
    semihost_print_int((long)whole);
    if (decimals > 0) {
        digits[decimals] = '\0';
        for (i = decimals - 1; i >= 0; --i) {
            unsigned long digit = fraction % 10UL;
            digits[i] = (char)('0' + (int)digit);
            fraction /= 10UL;
        }
        semihost_print(".");
        semihost_print(digits);
    }
}
