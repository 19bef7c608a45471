#!/usr/bin/env python3
"""formal/cut_sweep.py can fail, both ways, on the rollout's divider floor max(cos(delta), 0)
with an unsigned compare (rollout.v:signedness:rollout_divide_max_n278:unsigned):

1. cut at the steering angle u + w before the module's clamp (the table's cut): proven, every
   value of the cut gives the original's wire;
2. cut at the angle after the clamp, in turns (every value of a full circle, most unreachable):
   the sweep finds the values where cos < 0 and says unproven;
3. cut at u alone (w reaches the wire another way): the structure check says unproven.

    tests/formal/cut_sweep_checks.py MPPI RTL_DIR WORK
"""
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, 'formal'))
import cut_sweep  # noqa: E402
import equiv  # noqa: E402
import fv  # noqa: E402

SITE = 'rollout.v:signedness:rollout_divide_max_n278:unsigned'


def fail(msg):
    print('cut_sweep_checks: FAIL: ' + msg)
    sys.exit(1)


def main():
    mppi, rtl, work = sys.argv[1:4]
    os.makedirs(work, exist_ok=True)
    mod = fv.Design(rtl).datapaths['rollout']
    row = equiv.manifest_rows(mppi, rtl, [SITE], work)[SITE]
    table_cut = cut_sweep.cut_of(SITE, cut_sweep.read_table())
    cases = [(table_cut, 'proven'), ('rollout_resize_n160', 'unproven (rollout_divide_max_n278 differs for'),
             ('rollout_u_steer_n5', 'unproven (structure:')]
    for cut, want in cases:
        r = cut_sweep.sweep_one(mod, row, cut, os.path.join(work, cut), 120)
        if not r['result'].startswith(want):
            fail('cut at %s: "%s", expected "%s..."' % (cut, r['result'], want))
        print('cut_sweep_checks: cut at %s: %s (%.0f s)' % (cut, r['result'], r['seconds']))
    print('cut_sweep_checks: PASS')


if __name__ == '__main__':
    main()
