#!/usr/bin/env python3
"""The quick part of formal/u1_sweep.py (the sweep itself runs in the nightly, ci/formal.sh):

1. its structure check passes for a compare of -2 ln U1 and a saturation of R, and fails for a
   CORDIC compare cut at -2 ln U1 (that wire reaches the outputs another way): it can fail;
2. its check of the directed table accepts the sweep results the committed table describes, and
   names a missing value of U1, one no mutant differs at, and a wrong mask of showing words.

    tests/formal/u1_sweep_checks.py MPPI RTL_DIR WORK
"""
import fnmatch
import os
import shutil
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, 'formal'))
import equiv  # noqa: E402
import fv  # noqa: E402
import u1_sweep  # noqa: E402


def fail(msg):
    print('u1_sweep_checks: FAIL: ' + msg)
    sys.exit(1)


def structure(mppi, rtl, work):
    mod = fv.Design(rtl).modules['noise']
    sites = [s['signature'] for s in equiv.list_sites(mppi, rtl)]
    def pick(glob):
        return next(s for s in sites if fnmatch.fnmatchcase(s, glob))

    good = [pick('noise.v:corner:noise_neg2_ln_le_*'), pick('noise.v:saturation:noise_sqrt_digit_*')]
    bad = pick('noise.v:corner:noise_cordic_*')
    rows = equiv.manifest_rows(mppi, rtl, good + [bad], work)
    probes = [u1_sweep.Probe(mod, f) for f in u1_sweep.FUNCTIONS]
    ok = u1_sweep.structure_check(mod, [rows[s] for s in good], [probes[u1_sweep.FUNCTIONS.index(u1_sweep.function_of(s))]
                                                                    for s in good], work, 120)
    if ok is not None:
        fail('structure check of %s: %s' % (', '.join(good), ok))
    refuted = u1_sweep.structure_check(mod, [rows[bad]], [probes[0]], work, 120)
    if refuted is None:
        fail('the structure check passed %s cut at -2 ln U1' % bad)
    print('u1_sweep_checks: structure check passes %s, fails %s (%s)' % (', '.join(good), bad, refuted))


def table():
    entries = []
    for line in open(u1_sweep.TABLE):
        m = u1_sweep.TABLE_RE.match(line)
        if m:
            entries.append((int(m.group(1)), int(m.group(2)), sum(int(m.group(3 + i), 16) << (64 * i) for i in range(4))))
    if not entries:
        fail('no entries in %s' % u1_sweep.TABLE)
    shown = sum(1 for _, _, mask in entries if mask)

    def results(drop=None, mask_of=lambda mask: mask):
        r = []
        for it in range(1, max(i for _, i, _ in entries) + 1):
            mine = [(m1, mask) for m1, i, mask in entries if i == it and m1 != drop]
            r.append(dict(signature='noise.v:corner:noise_neg2_ln_le_n%d:boundary' % (100 + it),
                          first_m1=','.join(str(m1) for m1, _ in mine),
                          killing_words=','.join('%d:%064x' % (m1, mask_of(mask)) for m1, mask in mine if mask)))
        return r

    if u1_sweep.table_problems(results()):
        fail('the table check rejects the results it describes: %s' % u1_sweep.table_problems(results()))
    if len(u1_sweep.table_problems(results(drop=entries[0][0]))) != 1:
        fail('a value of U1 no mutant differs at was not named once')
    extra = results()
    extra[0]['first_m1'] += ',12345'
    if len(u1_sweep.table_problems(extra)) != 1:
        fail('a missing value of U1 was not named once')
    if len(u1_sweep.table_problems(results(mask_of=lambda mask: mask ^ 1))) != shown:
        fail('a wrong mask was not named for every row with one')
    print('u1_sweep_checks: table check: %d entries accepted; a missing, an extra and a wrong mask named' % len(entries))


def main():
    if len(sys.argv) != 4:
        print('usage: u1_sweep_checks.py MPPI RTL_DIR WORK', file=sys.stderr)
        return 2
    mppi, rtl, work = sys.argv[1:]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    table()
    structure(mppi, rtl, work)
    print('u1_sweep_checks: PASS')
    return 0


if __name__ == '__main__':
    sys.exit(main())
