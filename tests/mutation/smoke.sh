#!/usr/bin/env bash
# Mutation.Smoke: five fixed mutants of different kinds and files (an operator in weight.v, an
# ap_memory address, an FSM transition, a loop that never stops and a running minimum that takes
# the larger cost in mppi_accel.v), each built (-O0, shallow trace: the fastest build) and run
# through a short regression, which must fail on each. The loop's fault shows at no port: the
# generated idle checks (Verilator --assert) must be what catches it; the minimum's, the check
# that each weight module's cost is at least j_min, before any output is wrong. The ci design
# (K = 64, P = 2): its plugins build in a fraction of the paper design's time.
#   smoke.sh MPPI RTL_DIR BUILD_ACCEL_PLUGIN WORK_DIR VECTORS_DIR
set -euo pipefail
mppi=$1 rtl=$2 build=$3 work=$4 vectors=$5
mkdir -p "$work"
# ccache (when installed) keeps the Verilator runtime and unchanged model files between runs.
command -v ccache >/dev/null && export OBJCACHE=ccache CCACHE_DIR=${CCACHE_DIR:-$work/ccache}
sigs=("weight.v:operator:weight_sub_n2" "mppi_accel.v:address:u_out_address0+1" "mppi_accel.v:fsm:next:S_TREE->S_TAIL"
      "mppi_accel.v:reset:restart:nl_active:dropped" "mppi_accel.v:operator:cmin_1_0:<->>")
# The failure a mutant must give, when it matters (a regex on the first-failure line).
declare -A must_fail_by=(["mppi_accel.v:reset:restart:nl_active:dropped"]="design_assertions\\] the design's assertion at [^ ]*/mppi_accel.v:[0-9]+ \\(idle: loop nl is active\\) failed"
                         ["mppi_accel.v:operator:cmin_1_0:<->>"]="design_assertions\\] the design's assertion at [^ ]*/mppi_accel.v:[0-9]+ \\(data: l[0-9]_weight_[0-9]'s cost below j_min\\) failed")
select=()
for s in "${sigs[@]}"; do select+=(--select "$s"); done
"$mppi" mutate --rtl "$rtl" --out "$work/mutants" "${select[@]}"

check() {  # the plugin of mutant $1, then the regression: exit 1 (a failed check) is the pass
  local id=$1 rc=0 sig first
  sig=$(sed -n "$(( 10#${id#m} + 2 ))p" "$work/mutants/mutants.tsv" | cut -f2)
  "$build" --rtl "$work/mutants/$id" --out "$work/$id.so" --design "$id" --opt -O0 --trace-depth 1 --jobs 1 --quiet \
    --work "$work/$id.work" || { echo "smoke: $id: plugin build failed" >&2; return 1; }
  rm -rf "$work/$id.work"
  "$mppi" regress --design "$work/$id.so" --vectors "$vectors" --tests 2 --transactions 3 --out "$work/$id.regress" -q >"$work/$id.txt" 2>&1 || rc=$?
  if [ "$rc" -ne 1 ]; then
    echo "smoke: $id ($sig): regress exit $rc, expected 1 (killed)" >&2
    return 1
  fi
  first=$(grep -m 1 '^regress: first failure:' "$work/$id.txt" | sed 's/^regress: first failure: //')
  local want=${must_fail_by[$sig]:-}
  if [ -n "$want" ] && ! grep -Eq "$want" <<<"$first"; then
    echo "smoke: $id ($sig): first failure '$first', expected one matching '$want'" >&2
    return 1
  fi
  echo "smoke: $id ($sig) killed: $first"
}
pids=()
for (( i = 0; i < ${#sigs[@]}; ++i )); do
  id=$(printf 'm%03d' "$i")
  check "$id" & pids+=($!)
  [ ${#pids[@]} -ge 2 ] && { wait "${pids[0]}" || fail=1; pids=("${pids[@]:1}"); }
done
for p in "${pids[@]}"; do wait "$p" || fail=1; done
[ "${fail:-0}" -eq 0 ] && echo "smoke: all ${#sigs[@]} mutants killed"
exit "${fail:-0}"
