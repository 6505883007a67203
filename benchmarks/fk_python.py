"""Time per call of tripgen's Python forward kinematics, state update and Jacobian.

Run: python benchmarks/fk_python.py   (prints a table; nothing is asserted)
     python benchmarks/fk_python.py --smoke   (tiny counts, figures meaningless: CI)
"""
import argparse
import platform
import timeit

import numpy as np

from tripgen import forward_kinematics
from tripgen.robots import EXAMPLES

CASES = [("triped_leg", "A_LL_Joint_FCS"), ("ur5", "tool0"), ("panda", "panda_hand_tcp"),
         ("excavator", "link_2"), ("excavator_closure", "link_2")]


SCALE = [1]   # (--smoke: a hundredth of the calls)


def per_call_us(statement, number):
    number = max(1, number // SCALE[0])
    best = min(timeit.repeat(statement, number=number, repeat=5 if SCALE[0] == 1 else 1))
    return best / number * 1e6


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--smoke", action="store_true", help="tiny counts (CI)")
    if parser.parse_args(argv).smoke:
        SCALE[0] = 100
    rng = np.random.default_rng(1)
    print(f"python {platform.python_version()}, numpy {np.__version__}, {platform.machine()}")
    print(f"{'robot':<18} {'end effector':<16} {'FK (us)':>9} {'set state + FK (us)':>20} "
          f"{'Jacobian (us)':>14}")
    for name, ee in CASES:
        robot = EXAMPLES[name]()
        states = []
        for _ in range(64):
            state = {}
            for n, (lo, hi) in robot.actuated_limits.items():
                state[n] = rng.uniform(max(lo, -1.0), min(hi, 1.0)) if name != "triped_leg" \
                    else rng.uniform(-0.4, 0.4)
            states.append(state)
        robot.set_actuated_state(states[0])
        fk = per_call_us(lambda: forward_kinematics(robot, ee), 2000)
        cycle = iter(states * 1000)
        update = per_call_us(lambda: (robot.set_actuated_state(next(cycle)),
                                      forward_kinematics(robot, ee)), 500)
        robot.jacobian(ee)
        jac = per_call_us(lambda: robot.jacobian(ee), 500)
        print(f"{name:<18} {ee:<16} {fk:>9.1f} {update:>20.1f} {jac:>14.1f}")


if __name__ == "__main__":
    main()
