/* Runs the tests of the robots named by -DROBOTS="X(name) X(other)" and ends with the summary. */
#include "harness.h"

#define X(name) void name##_tests(void);
ROBOTS
#undef X

int main(void)
{
#define X(name) name##_tests();
    ROBOTS
#undef X
    return harness_finish();
}
