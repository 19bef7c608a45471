#!/usr/bin/env bash
# Fault injection: does the RTL regression notice a broken accelerator? Generates mutants of the
# generated design (mppi mutate: one changed line each, linted), builds each one's model plugin,
# runs the regression on a subset of the recorded transactions and, for a mutant the subset does
# not kill, on all of them (55 tests x 20) before calling it a survivor. Writes
# $MUTATION_OUT/summary.md (per mutant, then kill rates per stage and per kind) and results.tsv.
#
#   MUTANTS=60 MUTATION_OUT=build/mutation ci/mutation.sh
#
# Other knobs: MUTATION_SEED (1), MUTATION_RTL (build/rtl/accel_paper), MUTATION_PARALLEL
# (mutants in flight, 2), MUTATION_BUILD_JOBS (make jobs per plugin build, 1), MUTATION_SUBSET
# ("--tests 3 --transactions 5"), MUTATION_TIMEOUT (s per regression run, 600),
# MUTATION_CHECK_SUBSET=1 (also run the full set on killed mutants: does the subset kill as well?).
# Survivors listed in rtl_gen/mutation_equivalent.tsv (signature, reason) count as equivalent;
# any other survivor, or a mutant whose plugin does not build, makes the exit status non-zero.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
BUILD_DIR=${BUILD_DIR:-build}
out=${MUTATION_OUT:-$BUILD_DIR/mutation}
count=${MUTANTS:-60}
seed=${MUTATION_SEED:-1}
rtl=${MUTATION_RTL:-$BUILD_DIR/rtl/accel_paper}
parallel=${MUTATION_PARALLEL:-2}
build_jobs=${MUTATION_BUILD_JOBS:-1}
subset=${MUTATION_SUBSET:---tests 3 --transactions 5}
limit=${MUTATION_TIMEOUT:-600}
check_subset=${MUTATION_CHECK_SUBSET:-0}
equivalent_file=$root/rtl_gen/mutation_equivalent.tsv
t_start=$(date +%s)

if [ -f "$BUILD_DIR/CMakeCache.txt" ]; then
  cmake --build "$BUILD_DIR" -j "$(nproc)" --target mppi rtl_accel >/dev/null
else
  ci/setup.sh
fi
mppi=$root/$BUILD_DIR/apps/mppi
[ -f "$rtl/mppi_accel.v" ] || { echo "mutation: $rtl: no mppi_accel.v" >&2; exit 2; }

# ccache: the Verilator runtime and the model files a mutant leaves unchanged compile once.
if ! command -v ccache >/dev/null && [ "$(id -u)" -eq 0 ] && command -v apt-get >/dev/null; then
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends ccache >/dev/null 2>&1 || true
fi
if command -v ccache >/dev/null; then
  export OBJCACHE=ccache CCACHE_DIR=${CCACHE_DIR:-$root/$out/ccache}
fi

mkdir -p "$out"
out=$(cd "$out" && pwd)
rm -rf "$out/runs" "$out/plugins" "$out/work"
mkdir -p "$out/runs" "$out/plugins" "$out/work"
"$mppi" mutate --rtl "$rtl" --out "$out/mutants" --count "$count" --seed "$seed" | tee "$out/mutate.txt"
manifest=$out/mutants/mutants.tsv

# One mutant: build, subset, full set if the subset passed. Writes runs/<id>/result (one line:
# result, first failing check, build s, regress s).
run_one() {
  set +e  # each step's status is handled here (this runs in a subshell of its own)
  local id=$1 dir=$out/runs/$1 t0 t1 t2 rc=0 result check=""
  mkdir -p "$dir"
  t0=$(date +%s)
  if ! "$root/verilator/build_accel_plugin.sh" --rtl "$out/mutants/$id" --out "$out/plugins/$id.so" --design "$id" \
       --opt -O0 --trace-depth 1 --jobs "$build_jobs" --quiet --work "$out/work/$id" >"$dir/build.txt" 2>&1; then
    cp "$out/work/$id/build.log" "$dir/build.log" 2>/dev/null || true
    printf 'build-failed\t%s\t%s\t0\n' "$(head -n 1 "$dir/build.txt" | tr '\t' ' ')" "$(( $(date +%s) - t0 ))" >"$dir/result"
    rm -rf "$out/work/$id"
    return 0
  fi
  rm -rf "$out/work/$id"
  t1=$(date +%s)
  regress() {  # $1: report name, rest: selection
    local name=$1; shift
    timeout "$limit" "$mppi" regress --design "$out/plugins/$id.so" "$@" --out "$dir/$name" -q >"$dir/$name.txt" 2>&1
  }
  # shellcheck disable=SC2086
  regress subset $subset || rc=$?
  local stage=subset
  if [ "$rc" -eq 0 ] || [ "$check_subset" = 1 ]; then
    local subset_rc=$rc
    rc=0
    regress full --tests all --transactions 0 || rc=$?
    stage=full
    [ "$subset_rc" -ne 0 ] && [ "$rc" -ne 0 ] && stage=subset
    [ "$subset_rc" -eq 0 ] && [ "$rc" -ne 0 ] && stage="full only"
  fi
  t2=$(date +%s)
  case $rc in
    0) result=survived ;;
    1) result=killed
       check=$(grep -h -m 1 '^regress: first failure:' "$dir/full.txt" "$dir/subset.txt" 2>/dev/null | head -n 1 |
               sed 's/^regress: first failure: //')
       [ -n "$check" ] || check=$(grep -h -m 1 'error' "$dir/subset.txt" | head -n 1)
       check="$check [$stage]" ;;
    124) result=timeout; check="no end within ${limit} s" ;;
    *) result=error; check="exit $rc: $(grep -h -m 1 . "$dir/subset.txt" | head -n 1)" ;;
  esac
  printf '%s\t%s\t%s\t%s\n' "$result" "$(printf '%s' "$check" | tr '\t' ' ' | cut -c1-300)" "$(( t1 - t0 ))" "$(( t2 - t1 ))" \
    >"$dir/result"
  rm -f "$out/plugins/$id.so"
}

ids=$(tail -n +2 "$manifest" | cut -f1)
n=$(printf '%s\n' "$ids" | grep -c . || true)
echo "mutation: $n mutants, $parallel at a time (make -j$build_jobs each); subset: $subset"
done_count=0
for id in $ids; do
  while [ "$(jobs -rp | wc -l)" -ge "$parallel" ]; do wait -n || true; done
  ( run_one "$id"; printf 'mutation: %s %s\n' "$id" "$(cut -f1,2 "$out/runs/$id/result" | tr '\t' ' ')" ) &
done
wait
t_end=$(date +%s)

# The results table, the equivalence list honoured, the kill rates.
status=0
python3 - "$manifest" "$out" "$equivalent_file" "$(( t_end - t_start ))" "$subset" <<'EOF' || status=$?
import collections, csv, os, sys
manifest, out, eq_file, wall, subset = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4]), sys.argv[5]
equivalent = {}
if os.path.exists(eq_file):
    for line in open(eq_file):
        if line.strip() and not line.startswith('#'):
            sig, _, reason = line.rstrip('\n').partition('\t')
            equivalent[sig] = reason
rows = []
for m in csv.DictReader(open(manifest), delimiter='\t', quoting=csv.QUOTE_NONE):
    res = open(os.path.join(out, 'runs', m['id'], 'result')).read().rstrip('\n').split('\t')
    result, check, build_s, regress_s = (res + ['', '', '0', '0'])[:4]
    if result == 'survived' and m['signature'] in equivalent:
        result, check = 'equivalent', equivalent[m['signature']]
    rows.append(dict(m, result=result, check=check, build_s=int(build_s or 0), regress_s=int(regress_s or 0)))
stale = [r['id'] for r in rows if r['signature'] in equivalent and r['result'] in ('killed', 'timeout')]

cols = ['id', 'signature', 'stage', 'kind', 'file', 'line', 'description', 'result', 'check', 'build_s', 'regress_s']
with open(os.path.join(out, 'results.tsv'), 'w') as f:
    f.write('\t'.join(cols) + '\n')
    for r in rows:
        f.write('\t'.join(str(r[c]).replace('\t', ' ') for c in cols) + '\n')

def md(s):
    return str(s).replace('|', '\\|')
def rates(key):
    t = collections.OrderedDict()
    for r in sorted(rows, key=lambda r: str(r[key])):
        c = t.setdefault(r[key], collections.Counter())
        c[r['result']] += 1
    lines = ['| %s | mutants | killed | timeout | survived | equivalent | build-failed | kill rate |' % key,
             '|---|---|---|---|---|---|---|---|']
    for k, c in list(t.items()) + [('all', sum(t.values(), collections.Counter()))]:
        n = sum(c.values())
        judged = n - c['equivalent'] - c['build-failed']
        rate = '%.0f%%' % (100.0 * (c['killed'] + c['timeout'] + c['error']) / judged) if judged else '-'
        lines.append('| %s | %d | %d | %d | %d | %d | %d | %s |' % (k, n, c['killed'] + c['error'], c['timeout'],
                     c['survived'], c['equivalent'], c['build-failed'], rate))
    return '\n'.join(lines)

total = collections.Counter(r['result'] for r in rows)
builds = [r['build_s'] for r in rows if r['result'] != 'build-failed']
with open(os.path.join(out, 'summary.md'), 'w') as f:
    f.write('# Mutation testing of mppi_accel (ci/mutation.sh)\n\n')
    f.write('%d mutants; regression subset `%s`, survivors of it rerun on all 55 tests x 20 transactions. '
            'Wall %d s (%.1f s per mutant; plugin build %.1f s mean).\n\n' % (len(rows), subset, wall,
            wall / max(len(rows), 1), sum(builds) / max(len(builds), 1)))
    f.write('Killed %d, timeout %d, survived %d, equivalent %d, build-failed %d, error %d.\n\n' % (
        total['killed'], total['timeout'], total['survived'], total['equivalent'], total['build-failed'], total['error']))
    if stale:
        f.write('Listed as equivalent but killed (stale entries of mutation_equivalent.tsv): %s\n\n' % ', '.join(stale))
    f.write('| id | stage | kind | description | result | first failing check |\n|---|---|---|---|---|---|\n')
    for r in rows:
        f.write('| %s | %s | %s | %s | %s | %s |\n' % (r['id'], r['stage'], r['kind'], md(r['description']),
                '**%s**' % r['result'] if r['result'] == 'survived' else r['result'], md(r['check'])))
    f.write('\n## Kill rate per stage\n\n' + rates('stage') + '\n\n## Kill rate per kind\n\n' + rates('kind') + '\n')
    f.write('\nKill rate = (killed + timeout) / (mutants - equivalent - build-failed).\n')
print(open(os.path.join(out, 'summary.md')).read().split('| id |')[0].strip())
print(rates('stage'))
print(rates('kind'))
bad = [r for r in rows if r['result'] in ('survived', 'build-failed')]
for r in bad:
    print('mutation: %s %s: %s (%s)' % (r['result'].upper(), r['id'], r['signature'], r['description']))
sys.exit(1 if bad else 0)
EOF
echo "mutation: summary in $out/summary.md, per mutant in $out/results.tsv"
exit $status
