/* fuzz_main.c: runs the fuzzing harness of every robot in ROBOTS (an X-macro list given with -D)
 * and prints its counts; exits 1 if any check failed.
 *
 *     fuzz CALLS_PER_ROBOT [SEED]
 */
#include <stdio.h>
#include <stdlib.h>

#include "fuzz.h"

#define X(prefix) void prefix##_fuzz(unsigned long long seed, long calls, fuzz_counts_t *counts);
ROBOTS
#undef X

static int report(const char *robot, const fuzz_counts_t *c)
{
    long failures = c->false_ok + c->outside_limits + c->bad_status + c->alias_mismatch +
                    c->missed + c->uncalled;
    printf("%-20s %9ld calls %9ld OK %5ld false OK %5ld outside limits %5ld unexpected status "
           "%5ld alias mismatches %5ld missed source states %5ld functions uncalled "
           "%5ld singular float unreached\n", robot, c->calls, c->ok, c->false_ok,
           c->outside_limits, c->bad_status, c->alias_mismatch, c->missed, c->uncalled,
           c->singular_unreached);
    return failures != 0;
}

int main(int argc, char **argv)
{
    long calls = argc > 1 ? atol(argv[1]) : 100000;
    unsigned long long seed = argc > 2 ? strtoull(argv[2], 0, 10) : 1;
    fuzz_counts_t total = {0, 0, 0, 0, 0, 0, 0, 0, 0};
    int failed = 0;
#define X(prefix)                                                             \
    {                                                                         \
        fuzz_counts_t counts = {0, 0, 0, 0, 0, 0, 0, 0, 0};                   \
        prefix##_fuzz(seed, calls, &counts);                                  \
        failed |= report(#prefix, &counts);                                   \
        total.calls += counts.calls, total.ok += counts.ok;                   \
        total.false_ok += counts.false_ok, total.outside_limits += counts.outside_limits; \
        total.bad_status += counts.bad_status, total.alias_mismatch += counts.alias_mismatch; \
        total.missed += counts.missed, total.uncalled += counts.uncalled;     \
        total.singular_unreached += counts.singular_unreached;                \
        fflush(stdout);                                                       \
    }
    ROBOTS
#undef X
    report("all", &total);
    printf("fuzz %s (seed %llu)\n", failed ? "FAILED" : "passed", seed);
    return failed;
}
