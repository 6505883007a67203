/* tgrt_config.h for the runtime's own C tests: double, small bounds; the statuses and constants
 * of tripgen.constants (tests/test_runtime.py checks they agree). */
#ifndef TGRT_CONFIG_H
#define TGRT_CONFIG_H

#include <math.h>

typedef double tgrt_real_t;
#define TGRT_R(x) x
#define TGRT_SQRT sqrt
#define TGRT_FABS fabs
#define TGRT_CEIL ceil
#define TGRT_FLOOR floor
#define TGRT_ATAN2 tgrt_atan2
#define TGRT_HUGE HUGE_VAL
#define TGRT_FAST_TRIG 0

#define TGRT_MAX_N 4
#define TGRT_MAX_NQ 4
#define TGRT_MAX_VC 4
#define TGRT_MAX_CLOSURE 2
#define TGRT_MAX_MODE 1
#define TGRT_MAX_EQUATIONS 1
#define TGRT_MAX_CHAIN_EQUATIONS 1
#define TGRT_MAX_W 4
#define TGRT_MAX_IW 1

#define TGRT_OK 0
#define TGRT_ERR_NULL 1
#define TGRT_ERR_NONFINITE 2
#define TGRT_ERR_NOT_CONVERGED 3
#define TGRT_ERR_LIMITS 4
#define TGRT_ERR_NO_CLOSURE 5
#define TGRT_ERR_OPTIONS 6
#define TGRT_ERR_NOT_RIGID 7
#define TGRT_ERR_UNREACHABLE 8

#define TGRT_MAX_ITERATIONS 1000
#define TGRT_MAX_RESTARTS 32
#define TGRT_RIGID_TOLERANCE 1e-6
#define TGRT_MAX_WEIGHT 1000000.0
#define TGRT_LIMIT_SLACK 1e-09
#define TGRT_SAMPLING_BOUND 1000.0
#define TGRT_LOG_FLOOR 1e-12
#define TGRT_CLOSED_EXACT 1e-09
#define TGRT_CLOSED_FREE 5e-13
#define TGRT_CLOSED_TANGENT 4e-16
#define TGRT_CLOSED_SLACK 1e-06
#define TGRT_CLOSED_POLISH 2
#define TGRT_CLOSED_RESCUE 6
#define TGRT_CLOSED_RESCUE_MISS 3e-05
#define TGRT_CLOSED_RESCUE_DAMPING 1e-12
#define TGRT_CLOSED_TOLERANCE 1e-12
#define TGRT_CLOSED_CHECK 1e-12
#define TGRT_CLOSED_MAX 8
#define TGRT_CLOSURE_DAMPING_START 1e-09
#define TGRT_CLOSURE_DAMPING_DOWN 0.1
#define TGRT_CLOSURE_DAMPING_MIN 1e-12
#define TGRT_CLOSURE_DAMPING_UP 100.0
#define TGRT_CLOSURE_DAMPING_MAX 1000000000000.0
#define TGRT_CLOSURE_POLISH 2
#define TGRT_CLOSURE_MAX_PIECES 8
#define TGRT_CLOSURE_TRACK_STEPS 4
#define TGRT_CLOSURE_TRACK_ACCURACY 0.1

#endif
