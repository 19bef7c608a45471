#!/usr/bin/env python3
"""The quick part of formal/u1_sweep.py (the sweep itself runs in the nightly, ci/formal.sh):

1. its structure check passes for a compare of -2 ln U1 and a saturation of R, and fails for a
   CORDIC compare cut at -2 ln U1 (that wire reaches the outputs another way): it can fail;
2. its check of the directed table accepts the sweep results the committed table describes, and
   names a missing value of U1, one no mutant differs at, and a word that shows nothing.

    tests/formal/u1_sweep_checks.py MPPI RTL_DIR WORK
"""
import fnmatch
import os
import re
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
    entries = [(int(m.group(1)), int(m.group(2)), int(m.group(3), 16)) for m in
               (u1_sweep.TABLE_RE.match(l) for l in open(u1_sweep.TABLE)) if m]
    if not entries:
        fail('no entries in %s' % u1_sweep.TABLE)
    shows = {m1 for m1, _, w in entries if re.search(r'0x%08Xu\},\s*//' % w, open(u1_sweep.TABLE).read(), re.I)}
    iterations = sorted({i for _, i, _ in entries})

    def results(drop=None, word_of=None):
        r = []
        for it in range(1, max(iterations) + 1):
            mine = [(m1, w) for m1, i, w in entries if i == it and m1 != drop]
            words = [word_of(m1, w) if word_of else w for m1, w in mine if m1 in shows]
            r.append(dict(signature='noise.v:corner:noise_neg2_ln_le_n%d:boundary' % (100 + it), first_m1=','.join(
                str(m1) for m1, _ in mine), killing_words=','.join('0x%08x' % w for w in words)))
        return r

    if u1_sweep.table_problems(results()):
        fail('the table check rejects the results it describes: %s' % u1_sweep.table_problems(results()))
    m1 = entries[0][0]
    if len(u1_sweep.table_problems(results(drop=m1))) != 1:
        fail('a value of U1 no mutant differs at was not named once')
    extra = results()
    extra[0]['first_m1'] += ',12345'
    if len(u1_sweep.table_problems(extra)) != 1:
        fail('a missing value of U1 was not named once')
    shifted = results(word_of=lambda m1, w: w ^ 1)
    if len(u1_sweep.table_problems(shifted)) != len(shows):
        fail('a word that shows nothing was not named for every such row')
    print('u1_sweep_checks: table check: %d entries accepted; a missing, an extra and a wrong word named' % len(entries))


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
