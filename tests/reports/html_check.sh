#!/usr/bin/env bash
# The regression summary page (issue 11 item 5): index.html of a ci regression with a failing
# test, rendered by headless Chromium (no server, no network): the screenshot is not blank, and
# the rendered page names every test and links the failing test's trace and view.
# Usage: html_check.sh MPPI VECTORS_CI WORK_DIR
set -euo pipefail
mppi=$1 vectors=$2 work=$3
rm -rf "$work"; mkdir -p "$work"
fail() { echo "html_check: FAIL: $*" >&2; exit 1; }
chromium=$(command -v chromium || command -v chromium-browser || true)
[ -n "$chromium" ] || fail "chromium missing (apt-get install chromium)"
# Three passing tests; then one whose watchdog is too short for the design: it fails, with a trace.
"$mppi" regress --vectors "$vectors" --tests 3 --transactions 2 --out "$work/run" -q >/dev/null
set +e
"$mppi" regress --vectors "$vectors" --tests track2_start00 --transactions 2 --watchdog 100 --trace-on-fail \
  --out "$work/fail" -q >/dev/null 2>&1
set -e
for run in run fail; do
  page="$work/$run/index.html"
  [ -s "$page" ] || fail "no $page"
  flags=(--headless --no-sandbox --disable-gpu --no-first-run --disable-extensions --hide-scrollbars
         --user-data-dir="$work/profile" --window-size=1100,1400)
  timeout 120 "$chromium" "${flags[@]}" --screenshot="$work/$run.png" "file://$page" >/dev/null 2>&1 ||
    fail "chromium could not render $page"
  timeout 120 "$chromium" "${flags[@]}" --dump-dom "file://$page" > "$work/$run.dom" 2>/dev/null ||
    fail "chromium could not load $page"
  python3 - "$work/$run.png" <<'PY'
import struct, sys, zlib
data = open(sys.argv[1], "rb").read()
assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
pos, idat, w, h = 8, b"", 0, 0
while pos < len(data):
    n, kind = struct.unpack(">I4s", data[pos:pos + 8])
    body = data[pos + 8:pos + 8 + n]
    if kind == b"IHDR":
        w, h = struct.unpack(">II", body[:8])
    elif kind == b"IDAT":
        idat += body
    pos += 12 + n
raw = zlib.decompress(idat)
stride = len(raw) // h
# Distinct byte patterns over rows: a blank page is one colour (every row alike).
rows = {raw[i * stride + 1:(i + 1) * stride] for i in range(h)}
sys.exit(0 if len(rows) > 20 else "html_check: FAIL: the screenshot looks blank (%d distinct rows of %d)" % (len(rows), h))
PY
done
for t in track1_start00 track2_start00 track3_start00; do
  grep -q ">$t<" "$work/run.dom" || fail "the rendered page does not name $t"
done
grep -q "<svg" "$work/run.dom" || fail "no latency plot"
grep -q 'class="fail"' "$work/fail.dom" || fail "the failing test is not marked"
grep -q 'href="track2_start00_fail.vcd"' "$work/fail.dom" && grep -q 'href="track2_start00_fail.gtkw"' "$work/fail.dom" ||
  fail "no links to the failing test's trace and view"
echo "html_check: PASS"
