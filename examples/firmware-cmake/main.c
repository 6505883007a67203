/* The control-loop use of generated kinematics: where is the tool, and which joint angles put it
 * somewhere else.  Exits 0 when the IK lands on the target, 1 otherwise. */
#include <stdio.h>

#include "arm.h"

int main(void)
{
    const arm_real_t q_goal[ARM_NQ] = {0.4f, -1.1f, 1.3f, -0.6f, 0.9f, 0.2f};
    arm_real_t q_seed[ARM_NQ] = {0};
    arm_real_t target[16], q_out[ARM_NQ], pose[16];
    arm_ik_result_t result;
    int i, status;

    if (arm_fk_tool0(q_goal, target) != ARM_OK) {
        return 1;
    }
    status = arm_ik_tool0(target, q_seed, NULL, q_out, &result);
    if (arm_fk_tool0(q_out, pose) != ARM_OK) {
        return 1;
    }
    printf("ik status %d after %d iterations, %d restarts\n", status, result.iterations,
           result.restarts);
    printf("position error %g m, orientation error %g rad\n", (double)result.position_error,
           (double)result.orientation_error);
    for (i = 0; i < ARM_NQ; ++i) {
        printf("  %-20s %+.5f\n", arm_actuated_names[i], (double)q_out[i]);
    }
    printf("tool at (%.5f, %.5f, %.5f), target (%.5f, %.5f, %.5f)\n", (double)pose[12],
           (double)pose[13], (double)pose[14], (double)target[12], (double)target[13],
           (double)target[14]);
    return status == ARM_OK ? 0 : 1;
}
