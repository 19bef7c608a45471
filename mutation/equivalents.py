"""mutation/equivalent.tsv, read in one place (ci/mutation.sh, formal/equiv.py).

One entry per line: a signature of `mppi mutate --list` or a glob over signatures, a tab, why the
mutant behaves like the original, a tab, its proof (proven / bounded to depth D / unproven
(why)); # comments and blank lines are skipped.
"""
import fnmatch
import os


def read(path):
    """The entries as dicts (pattern, reason, proof); none when the file does not exist."""
    entries = []
    if not os.path.exists(path):
        return entries
    for line in open(path):
        if not line.strip() or line.startswith('#'):
            continue
        f = line.rstrip('\n').split('\t') + ['', '']
        entries.append(dict(pattern=f[0], reason=f[1], proof=f[2]))
    return entries


def listed(signature, entries):
    """The entries whose pattern matches the signature, in the file's order."""
    return [e for e in entries if fnmatch.fnmatchcase(signature, e['pattern'])]
