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
# (mutants in flight, 2), MUTATION_KINDS (the seeded choice from these kinds only, space-separated:
# e.g. "timing handshake reset signedness width corner"), MUTATION_SELECT (exactly these site
# signatures of `mppi mutate --list`, space-separated, instead of a seeded choice), MUTATION_BUILD_JOBS (make jobs per plugin build, 1), MUTATION_SUBSET
# ("--tests 3 --transactions 5"), MUTATION_TIMEOUT (s per regression run, 600), MUTATION_RANDOM
# (constrained-random tests of 20 transactions for the recorded set's survivors, 10), MUTATION_RESUME=1
# (keep the mutants and results of the last run; redo the triage and the summary). A kill marked
# [full only] is one the subset missed: the measure of the subset's strength; [random only] one
# that only the constrained-random tests find. A survivor in a traced datapath module also goes
# through that module's own ctest (module-killed if it fails).
# Survivors listed in mutation/equivalent.tsv (signature or glob, reason, proof) are equivalent;
# any other survivor, or a mutant whose plugin does not build, makes the exit status non-zero.
set -euo pipefail

# One mutant: plugin, subset, the full set if the subset passed. Writes runs/<id>/result (one
# line: result, first failing check, build s, regress s). Runs in a subshell of its own.
run_one() {
  set +e  # every step's status is handled here
  local id=$1 dir=$out/runs/$1 t0 t1 t2 rc=0 result check="" stage=subset
  mkdir -p "$dir"
  t0=$(date +%s)
  if ! "$root/verilator/build_accel_plugin.sh" --rtl "$out/mutants/$id" --out "$out/plugins/$id.so" --design "$id" \
       --opt -O0 --trace-depth 1 --jobs "$build_jobs" --quiet --work "$out/work/$id" >"$dir/build.txt" 2>&1; then
    cp "$out/work/$id/build.log" "$dir/build.log" 2>/dev/null
    printf 'build-failed\t%s\t%s\t0\n' "$(head -n 1 "$dir/build.txt" | tr '\t' ' ')" "$(( $(date +%s) - t0 ))" >"$dir/result"
    rm -rf "$out/work/$id"
    return 0
  fi
  rm -rf "$out/work/$id"
  t1=$(date +%s)
  # shellcheck disable=SC2086
  regress "$id" subset $subset || rc=$?
  if [ "$rc" -eq 0 ]; then
    regress "$id" full --tests all --transactions 0 || rc=$?
    stage="full only"
  fi
  t2=$(date +%s)
  case $rc in
    0) result=survived ;;
    1) result=killed
       check=$(grep -h -m 1 '^regress: first failure:' "$dir/full.txt" "$dir/subset.txt" 2>/dev/null | head -n 1 |
               sed 's/^regress: first failure: //')
       [ -n "$check" ] || check=$(grep -h -m 1 'error' "$dir/subset.txt" | head -n 1)
       check="$check [$stage]" ;;
    124) result=timeout; check="no end within ${limit} s [$stage]" ;;
    *) result=error; check="exit $rc: $(grep -h -m 1 . "$dir/subset.txt" | head -n 1)" ;;
  esac
  printf '%s\t%s\t%s\t%s\n' "$result" "$(printf '%s' "$check" | tr '\t' ' ' | cut -c1-300)" "$(( t1 - t0 ))" \
    "$(( t2 - t1 ))" >"$dir/result"
  [ "$result" = survived ] || rm -f "$out/plugins/$id.so"  # a survivor's is kept for triage
}

# Triage of the survivors of the recorded transactions. First $random_tests constrained-random
# tests (mppi regress --random: limits, clamps, flat weights, saturation that the recorded steps
# miss): a mutant they kill is killed, marked [random only]. A remaining survivor in a traced
# datapath module goes through that module's own bit-exact test (module_check). Then
# transaction 0 of the first test is traced (mppi_accel's own signals) on the unmutated design
# and on each survivor: the first signal that differs, if any, is where the fault shows although
# no check sees it. Writes runs/<id>/result (when killed), /module and /internal.
triage() {
  local id ids=() left=() rc
  for id in $(tail -n +2 "$manifest" | cut -f1); do
    [ "$(cut -f1 "$out/runs/$id/result")" = survived ] && ids+=("$id")
  done
  [ ${#ids[@]} -gt 0 ] || return 0
  echo "mutation: triage of ${#ids[@]} survivor(s): $random_tests random tests, module tests, traces"
  plugin "$rtl" original || { echo "mutation: the unmutated design did not build" >&2; return 0; }
  if [ "$random_tests" -gt 0 ] && ! regress original random --tests none --random "$random_tests" --jobs 2; then
    echo "mutation: the unmutated design fails the random tests: random stage skipped" >&2
    random_tests=0
  fi
  for id in "${ids[@]}"; do
    rc=0
    if [ "$random_tests" -gt 0 ] && plugin "$out/mutants/$id" "$id"; then
      regress "$id" random --tests none --random "$random_tests" --jobs 2 || rc=$?
    fi
    if [ "$rc" -eq 0 ]; then
      left+=("$id")
      continue
    fi
    local result=killed check
    [ "$rc" -eq 124 ] && result=timeout
    check="$(grep -h -m 1 '^regress: first failure:' "$out/runs/$id/random.txt" | sed 's/^regress: first failure: //')"
    [ "$rc" -ne 1 ] && [ "$rc" -ne 124 ] && result=error check="exit $rc"
    printf '%s\t%s [random only]\t%s\t%s\n' "$result" "$(printf '%s' "$check" | tr '\t' ' ' | cut -c1-300)" \
      "$(cut -f3 "$out/runs/$id/result")" "$(cut -f4 "$out/runs/$id/result")" >"$out/runs/$id/result"
  done
  # Survivors that mutation/equivalent.tsv lists with a proof ("proven") need no module test
  # or trace to explain them (the random tests above still catch a stale entry).
  local proven unexplained=()
  proven=" $(proven_equivalents | tr '\n' ' ') "
  for id in "${left[@]}"; do [[ $proven == *" $id "* ]] || unexplained+=("$id"); done
  left=("${unexplained[@]}")
  [ ${#left[@]} -gt 0 ] || return 0
  for id in "${left[@]}"; do module_check "$id" >"$out/runs/$id/module"; done
  trace original || return 0
  for id in "${left[@]}"; do
    plugin "$out/mutants/$id" "$id" && trace "$id" &&
      vcd_difference "$out/runs/original.vcd" "$out/runs/$id.vcd" >"$out/runs/$id/internal"
    rm -f "$out/runs/$id.vcd"
  done
  rm -f "$out/runs/original.vcd"
}

# The ids of the manifest's mutants that mutation/equivalent.tsv lists with a proof that starts
# "proven" (an entry is a signature or a glob).
proven_equivalents() {
  python3 - "$manifest" "$equivalent_file" "$root/mutation" <<'EOF'
import csv, sys
sys.path.insert(0, sys.argv[3])
import equivalents
entries = [e for e in equivalents.read(sys.argv[2]) if e['proof'].startswith('proven')]
for m in csv.DictReader(open(sys.argv[1]), delimiter='\t', quoting=csv.QUOTE_NONE):
    if equivalents.listed(m['signature'], entries):
        print(m['id'])
EOF
}

plugin() {  # plugin DIR NAME: plugins/NAME.so built from DIR unless it exists
  [ -f "$out/plugins/$2.so" ] && return 0
  "$root/verilator/build_accel_plugin.sh" --rtl "$1" --out "$out/plugins/$2.so" --design "$2" --opt -O0 --trace-depth 1 \
    --jobs 2 --quiet --work "$out/work/$2" >/dev/null 2>&1
  local rc=$?
  rm -rf "$out/work/$2"
  return $rc
}

# module_check ID: the mutated module, if it is one of the traced datapaths (noise, rollout,
# weight, seed) and otherwise the one of rtl/datapaths, through its own ctest
# (tests/test_rtl_datapaths.cpp: bit-exact against the C simulation on 2x10^4 vectors at the
# formats' edges and 10^5 realistic ones), built as tests/rtl_datapaths/ builds it. One line.
module_check() {
  local id=$1 file m M d=$out/modtest/$1 dp=$root/$build_dir/rtl/datapaths launcher=()
  file=$(awk -F'\t' -v id="$id" '$1 == id {print $3}' "$manifest")
  m=${file%.v}
  case $m in noise|rollout|weight|seed) ;; *) return 0 ;; esac
  cmp -s "$rtl/$file" "$dp/$file" || { echo "no module test: $file differs from $dp/$file"; return 0; }
  M=$(tr '[:lower:]' '[:upper:]' <<<"${m:0:1}")${m:1}
  rm -rf "$d"
  mkdir -p "$d/src"
  cp "$dp"/*.v "$dp"/*_ports.h "$d/src/"
  # The test project lints with -Wall as errors; a mutant may leave a signal unread or a width
  # unmatched, which does not change what it computes.
  { echo '/* verilator lint_off UNUSED */ /* verilator lint_off WIDTH */'; cat "$out/mutants/$id/$file"; } >"$d/src/$file"
  command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  if ! cmake -S "$root/tests/rtl_datapaths" -B "$d/build" -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" \
         -DMPPI_SOURCE_DIR="$root" -DMPPI_DATAPATHS_DIR="$d/src" -DMPPI_DATAPATHS_DIR_4NS="$dp"_4ns \
         -DMPPI_RTL_GEN_LIB="$root/$build_dir/rtl_gen/libmppi_rtl_gen.a" -DMPPI_HLS_LIB="$root/$build_dir/hls/libmppi_hls.a" \
         -DMPPI_COMMON_LIB="$root/$build_dir/common/libmppi_common.a" \
         -DMPPI_VERILATOR_OPT=-O1 >"$d/configure.log" 2>&1 ||
     ! cmake --build "$d/build" -j 2 >"$d/build.log" 2>&1; then
    echo "module test did not build ($d/configure.log, build.log)"
    return 0
  fi
  if "$d/build/test_rtl_datapaths" --gtest_filter="RtlDatapaths.$M" >"$d/test.log" 2>&1; then
    echo "module test RtlDatapaths.$M passes"
  else
    echo "killed by ctest RtlDatapaths.$M (first failing $(grep -m 1 -o 'vector [0-9]*' "$d/test.log" || echo check))"
  fi
  rm -rf "$d/build"
}

trace() {  # trace NAME: runs/NAME.vcd, transaction 0 of the first test on plugins/NAME.so
  "$mppi" regress --design "$out/plugins/$1.so" --tests 1 --transactions 1 --trace "$out/runs/$1.vcd" --out "$out/runs/trace_$1" -q \
    >/dev/null 2>&1
  [ -f "$out/runs/$1.vcd" ]
}

# regress ID NAME SELECTION...: the regression on mutant ID's plugin, reports in runs/ID/NAME.
regress() {
  local id=$1 name=$2 dir=$out/runs/$1
  mkdir -p "$dir"
  shift 2
  timeout --foreground "$limit" "$mppi" regress --design "$out/plugins/$id.so" "$@" --out "$dir/$name" -q \
    >"$dir/$name.txt" 2>&1
}

# vcd_difference A B: the earliest signals (by name) whose values differ between two traces of
# the same stimulus, counted in ap_clk cycles from ap_start; differences before the first
# ap_start (random initial values) are ignored.
vcd_difference() {
  python3 - "$1" "$2" <<'EOF'
import sys

def load(path):
    names, changes, scope, t, header = {}, {}, [], 0, True
    for line in open(path):
        if header:
            tok = line.split()
            if tok[:1] == ['$scope']:
                scope.append(tok[2])
            elif tok[:1] == ['$upscope']:
                scope.pop()
            elif tok[:1] == ['$var']:
                names.setdefault(tok[3], []).append('.'.join(scope[1:] + [tok[4]]))
            elif tok[:1] == ['$enddefinitions']:
                header = False
            continue
        c = line[:1]
        if c == '#':
            t = int(line[1:])
        elif c in ('b', 'r'):
            v, i = line[1:].split()
            changes.setdefault(i, []).append((t, v.lstrip('0') or '0'))
        elif c in ('0', '1', 'x', 'z'):
            changes.setdefault(line[1:].strip(), []).append((t, c))
    return {n: changes.get(i, []) for i, ns in names.items() for n in ns}

def first_difference(a, b, after):
    ia = ib = 0
    va = vb = None
    for t in sorted(set(x for x, _ in a) | set(x for x, _ in b)):
        while ia < len(a) and a[ia][0] <= t:
            va = a[ia][1]
            ia += 1
        while ib < len(b) and b[ib][0] <= t:
            vb = b[ib][1]
            ib += 1
        if t >= after and va != vb:
            return t
    return None

a, b = load(sys.argv[1]), load(sys.argv[2])
pick = lambda sig, name: next((s for n, s in sig.items() if n.split('.')[-1] == name), [])
start = next((t for t, v in pick(a, 'ap_start') if v == '1'), 0)
clk = [t for t, v in pick(a, 'ap_clk') if v == '1']
diffs = sorted((t, n) for n in a.keys() & b.keys() for t in [first_difference(a[n], b[n], start)] if t is not None)
if not diffs:
    print('no internal difference: every traced mppi_accel signal is identical over transaction 0')
else:
    t0 = diffs[0][0]
    cycle = sum(1 for t in clk if start <= t <= t0)
    first = sorted(set(n.split('.')[-1] for t, n in diffs if t == t0))
    print('internal difference from cycle %d of transaction 0 in %s (%d signals differ)' % (
        cycle, ', '.join(first[:4]) + (' ...' if len(first) > 4 else ''), len(set(n.split('.')[-1] for _, n in diffs))))
EOF
}

# The table (summary.md, results.tsv) with the equivalence list honoured, and the kill rates.
# Exit status 1 when a mutant survived unlisted or did not build.
summarise() {
  python3 - "$manifest" "$out" "$equivalent_file" "$1" "$subset" "$root/mutation" <<'EOF'
import collections, csv, os, sys
manifest, out, eq_file, wall, subset = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4]), sys.argv[5]
sys.path.insert(0, sys.argv[6])
import equivalents
entries = equivalents.read(eq_file)
rows = []
for m in csv.DictReader(open(manifest), delimiter='\t', quoting=csv.QUOTE_NONE):
    res = open(os.path.join(out, 'runs', m['id'], 'result')).read().rstrip('\n').split('\t')
    result, check, build_s, regress_s = (res + ['', '', '0', '0'])[:4]
    # An entry is a signature or a glob over signatures (a class of equivalent mutants).
    listed = equivalents.listed(m['signature'], entries)
    m['listed'] = listed[0]['pattern'] if listed else ''
    note = lambda name: (open(os.path.join(out, 'runs', m['id'], name)).read().strip()
                         if os.path.exists(os.path.join(out, 'runs', m['id'], name)) else '')
    if result == 'survived':
        check = '; '.join(x for x in ['no regression check', note('module'), note('internal')] if x)
        if note('module').startswith('killed by ctest'):
            result = 'module-killed'
    if result == 'survived' and listed:
        # The reason, and the proof (ci/formal.sh's result) in the survivor's row of the table.
        e = listed[0]
        result, check = 'equivalent', e['reason'] + ' [proof: %s]' % (e['proof'] or 'none')
    rows.append(dict(m, result=result, check=check, build_s=int(build_s or 0), regress_s=int(regress_s or 0)))
stale = [r['id'] for r in rows if r['listed'] and r['result'] != 'equivalent']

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
        t.setdefault(r[key], collections.Counter())[r['result']] += 1
    lines = ['| %s | mutants | killed | timeout | module-killed | survived | equivalent | build-failed | kill rate '
             '(regression) | kill rate (+ module tests) |' % key, '|---|---|---|---|---|---|---|---|---|---|']
    for k, c in list(t.items()) + [('all', sum(t.values(), collections.Counter()))]:
        n = sum(c.values())
        judged = n - c['equivalent'] - c['build-failed']
        regression = c['killed'] + c['timeout'] + c['error']
        pct = lambda x: '%.0f%%' % (100.0 * x / judged) if judged else '-'
        lines.append('| %s | %d | %d | %d | %d | %d | %d | %d | %s | %s |' % (
            k, n, c['killed'] + c['error'], c['timeout'], c['module-killed'], c['survived'], c['equivalent'],
            c['build-failed'], pct(regression), pct(regression + c['module-killed'])))
    return '\n'.join(lines)

total = collections.Counter(r['result'] for r in rows)
built = [r for r in rows if r['result'] != 'build-failed']
kills = [r for r in rows if r['result'] in ('killed', 'timeout')]
full_only = [r['id'] for r in kills if r['check'].endswith('[full only]')]
random_only = [r['id'] for r in kills if r['check'].endswith('[random only]')]
text = ['# Mutation testing of mppi_accel (ci/mutation.sh)', '',
        '%d mutants; regression subset `%s`, its survivors rerun on all 55 tests x 20 recorded transactions, then on '
        'constrained-random tests. '
        'Wall %d s, %.1f s per mutant; per mutant (2 in flight) plugin build %.1f s, regression %.1f s on average.'
        % (len(rows), subset, wall, wall / max(len(rows), 1), sum(r['build_s'] for r in built) / max(len(built), 1),
           sum(r['regress_s'] for r in built) / max(len(built), 1)), '',
        'Killed %d, timeout %d, killed only by a module test %d, survived %d, equivalent %d, build-failed %d, error %d. '
        'The subset alone killed %d of the %d killed by the regression (by the full recorded set only: %s; by the '
        'constrained-random tests only: %s).' % (
            total['killed'], total['timeout'], total['module-killed'], total['survived'], total['equivalent'],
            total['build-failed'], total['error'], len(kills) - len(full_only) - len(random_only), len(kills),
            ', '.join(full_only) or 'none', ', '.join(random_only) or 'none'),
        '']
if stale:
    text += ['Listed in mutation/equivalent.tsv but not surviving (stale entries): %s' % ', '.join(stale), '']
text += ['| id | stage | kind | description | result | first failing check |', '|---|---|---|---|---|---|']
for r in rows:
    result = '**%s**' % r['result'] if r['result'] in ('survived', 'module-killed', 'build-failed', 'error') else r['result']
    text.append('| %s | %s | %s | %s | %s | %s |' % (r['id'], r['stage'], r['kind'], md(r['description']), result,
                                                   md(r['check'])))
text += ['', '## Kill rate per stage', '', rates('stage'), '', '## Kill rate per kind', '', rates('kind'), '',
         'Kill rate (regression) = (killed + timeout) / (mutants - equivalent - build-failed); module-killed: '
         'survived the RTL regression, killed by the mutated datapath module\'s own ctest (RtlDatapaths.*). '
         'Stages: 1 noise, 2 rollout and cost, 3 weights, 4 tail and update.', '']
open(os.path.join(out, 'summary.md'), 'w').write('\n'.join(text))
print('\n'.join(text[2:5]))
print(rates('stage'))
print(rates('kind'))
bad = [r for r in rows if r['result'] in ('survived', 'build-failed')]
for r in bad:
    print('mutation: %s %s: %s (%s)' % (r['result'].upper(), r['id'], r['signature'], r['description']))
sys.exit(1 if bad else 0)
EOF
}

# Everything runs from functions, read whole before the first command: editing this file during
# a run is safe.
main() {
  cd "$(dirname "$0")/.."
  root=$(pwd)
  local build_dir=${BUILD_DIR:-build}
  local count=${MUTANTS:-60} seed=${MUTATION_SEED:-1} rtl=${MUTATION_RTL:-$build_dir/rtl/accel_paper}
  local parallel=${MUTATION_PARALLEL:-2} resume=${MUTATION_RESUME:-0} t_start id run_seconds
  out=${MUTATION_OUT:-$build_dir/mutation}
  build_jobs=${MUTATION_BUILD_JOBS:-1}
  subset=${MUTATION_SUBSET:---tests 3 --transactions 5}
  limit=${MUTATION_TIMEOUT:-600}
  random_tests=${MUTATION_RANDOM:-10}
  equivalent_file=$root/mutation/equivalent.tsv
  t_start=$(date +%s)

  if [ -f "$build_dir/CMakeCache.txt" ]; then
    cmake --build "$build_dir" -j "$(nproc)" --target mppi rtl_accel mppi_rtl_gen mppi_hls >/dev/null
  else
    ci/setup.sh
  fi
  [ -f "$rtl/mppi_accel.v" ] || { echo "mutation: $rtl: no mppi_accel.v" >&2; exit 2; }
  mkdir -p "$out"
  out=$(cd "$out" && pwd)
  manifest=$out/mutants/mutants.tsv
  if [ "$resume" = 1 ] && [ ! -f "$out/run_seconds" ]; then
    echo "mutation: MUTATION_RESUME=1 but $out holds no finished run" >&2
    exit 2
  fi
  [ "$resume" = 1 ] || rm -rf "$out/runs" "$out/plugins" "$out/work" "$out/modtest" "$out/run_seconds"
  mkdir -p "$out/runs" "$out/plugins" "$out/work" "$out/bin"
  # A private copy: a rebuild of build/apps/mppi during the run must not change or break it.
  cp "$build_dir/apps/mppi" "$out/bin/mppi"
  mppi=$out/bin/mppi

  # ccache: the Verilator runtime and the model files a mutant leaves unchanged compile once.
  if ! command -v ccache >/dev/null && [ "$(id -u)" -eq 0 ] && command -v apt-get >/dev/null; then
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends ccache >/dev/null 2>&1 || true
  fi
  if command -v ccache >/dev/null; then
    export OBJCACHE=ccache CCACHE_DIR=${CCACHE_DIR:-$out/ccache}
  fi

  # MUTATION_RESUME=1: the mutants and their results are kept; only the survivors' triage and
  # the summary are redone (after an edit of mutation/equivalent.tsv, say).
  if [ "$resume" != 1 ]; then
    local choice=()
    for k in ${MUTATION_KINDS:-}; do choice+=(--kinds "$k"); done
    if [ -n "${MUTATION_SELECT:-}" ]; then
      local sigs=()
      read -ra sigs <<<"$MUTATION_SELECT"  # no pathname expansion: a trailing * is mppi mutate's prefix match
      choice=(--select "${sigs[@]}")
      count=${#sigs[@]}
    fi
    "$mppi" mutate --rtl "$rtl" --out "$out/mutants" --count "$count" --seed "$seed" "${choice[@]}" | tee "$out/mutate.txt"
    echo "mutation: $(( $(wc -l <"$manifest") - 1 )) mutants, $parallel at a time (make -j$build_jobs each); subset: $subset"
    for id in $(tail -n +2 "$manifest" | cut -f1); do
      while [ "$(jobs -rp | wc -l)" -ge "$parallel" ]; do wait -n || true; done
      ( run_one "$id"; printf 'mutation: %s %s\n' "$id" "$(cut -f1,2 "$out/runs/$id/result" | tr '\t' ' ')" ) &
    done
    wait
    echo "$(( $(date +%s) - t_start ))" >"$out/run_seconds"
    t_start=$(date +%s)
  fi
  run_seconds=$(cat "$out/run_seconds")

  triage
  local status=0
  summarise "$(( run_seconds + $(date +%s) - t_start ))" || status=$?
  echo "mutation: summary in $out/summary.md, per mutant in $out/results.tsv"
  exit "$status"
}

main "$@"
