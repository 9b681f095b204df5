#!/bin/sh
# run.sh BILAYER DIR protocol|browser [SCREENSHOT.png]: starts DIR/watched.lua (a short run with
# a live view on a free port) and checks it from outside: `protocol` sends good, malformed,
# oversized and writing requests (protocol.py), checks a taken port and a bad view= argument;
# `browser` opens the page in headless Chromium (browser.py), checks that frames arrive and that
# it drew every particle, and saves the screenshot (docs/view.png for the README). The run must
# then end normally: watching never disturbs it.
bilayer=$1 dir=$2 mode=$3 shot=${4:-$(pwd)/view.png}
python=/usr/bin/python3 # Debian's, as docs say; a python3 earlier on PATH may differ
work=$(mktemp -d) || exit 1
fail() { echo "FAIL: $*"; touch "$work/stop"; wait; rm -rf "$work"; exit 1; }
(cd "$work" && exec "$bilayer" scenario "$dir/watched.lua" stop="$work/stop" >out.txt 2>err.txt) &
run=$!
for _ in $(seq 300); do grep -q '^VIEW' "$work/out.txt" 2>/dev/null && break; sleep 0.1; done
line=$(grep '^VIEW' "$work/out.txt") || fail "no view started: $(cat "$work/err.txt")"
echo "$line"
url=$(echo "$line" | awk '{print $2}') n=$(echo "$line" | awk '{print $4}')
heavy=$(echo "$line" | awk '{print $6}') light=$(echo "$line" | awk '{print $8}')
port=$(echo "$url" | sed 's|.*:\([0-9]*\)/$|\1|')
case $mode in
  protocol)
    "$python" "$dir/protocol.py" "$port" "$n" "$run" || fail "protocol checks"
    err=$("$bilayer" scenario "$dir/watched.lua" view="$port" 2>&1 >/dev/null)
    status=$?
    echo "a taken port -> $status: $err"
    [ "$status" = 1 ] && [ "$(printf '%s\n' "$err" | wc -l)" = 1 ] &&
      printf '%s' "$err" | grep -q "127.0.0.1:$port: Address already in use" || fail "a taken port"
    err=$("$bilayer" scenario "$dir/watched.lua" view=80a 2>&1 >/dev/null)
    status=$?
    echo "view=80a -> $status: $err"
    [ "$status" = 2 ] && printf '%s' "$err" | grep -q "view=80a" || fail "a bad view= argument"
    # -i --view=0: the first simulation made at the prompt gets the view, sim:view() its URL
    out=$(printf 'sim = bilayer.new{dt = 1e-5}\nprint("URL " .. sim:view())\n' |
      "$bilayer" -i --view=0 2>&1)
    said=$(printf '%s' "$out" | sed -n 's|.*live view at \(http://127.0.0.1:[0-9]*/\).*|\1|p')
    echo "-i --view=0: announced ${said:-nothing}, sim:view() = $(printf "%s\n" "$out" | sed -n "s/^URL //p")"
    [ -n "$said" ] && printf '%s' "$out" | grep -q "URL $said" || fail "-i --view: $out"
    ;;
  browser)
    report=$("$python" "$dir/browser.py" "$url" "$shot" 90) || fail "browser: $report"
    echo "page report: $report"
    echo "$report" | "$python" -c "
import json, sys
r = json.load(sys.stdin)
ok = r['webgl'] and not r['error'] and r['frames'] >= 3 and r['drawn'] == r['particles'] == $n \
     and r['spheres_by_species'] == {'heavy': $heavy, 'light': $light} \
     and all(abs(r['radius_mm'][k] - 1.5) < 1e-6 for k in ('heavy', 'light'))
print('drew %d of %d particles (%s) over %d frames, sphere radii %s mm (the run: 1.5 mm)'
      % (r['drawn'], $n, r['spheres_by_species'], r['frames'], r['radius_mm']))
sys.exit(0 if ok else 1)" || fail "the page did not draw what the run holds"
    [ -s "$shot" ] || fail "no screenshot"
    echo "screenshot: $shot"
    ;;
  *) fail "mode $mode" ;;
esac
touch "$work/stop"
wait "$run"
status=$?
grep -q '^DONE' "$work/out.txt" && [ "$status" = 0 ] ||
  fail "the watched run ended with status $status: $(cat "$work/err.txt")"
echo "the watched run ended normally: $(grep '^DONE' "$work/out.txt")"
rm -rf "$work"
