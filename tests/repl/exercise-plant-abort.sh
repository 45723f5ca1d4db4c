#!/bin/sh
# exercise-plant-abort.sh - a plant exercise's gas abort is judged at the
# exercise's own abort level, from the engine's own gas at the exhaust
# stroke, not from the engine's gas alarm: G2 of the four-set plant fails
# to fire (every cylinder misfires, the ignition timeout long) with its
# exhaust.gas_alarm at 95 %, far above the exercise's level.  At `abort
# gas 40 %LEL' the abort names G2 at a level of 40 to 95 %LEL, before
# G2's gas alarm; at 60 %LEL later than at 40, at 60 to 95 %LEL.
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-expa.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
top=$(cd "$(dirname "$0")/../.." && pwd)
fail=0
bad() { echo "$*"; fail=1; }
sed 's|= \.\./|= '"$top"'/scenarios/|' "$top/scenarios/plants/gensets-4.ini" |
	awk '{ print } /^\[engine G2\]$/ { print "set = sequence.ignition_timeout 10 s"; print "set = exhaust.gas_alarm 95 %" }' >"$tmp/p.ini"
for lvl in 40 60; do
	cat >"$tmp/ab$lvl.air" <<EOF2
exercise results off
exercise title plant abort at $lvl
exercise plant $tmp/p.ini
exercise abort gas $lvl %LEL
inject misfire all engine G2
exercise begin
EOF2
	"$airstart" -c "exercise $tmp/ab$lvl.air; start all; run 60 s; exercise end" </dev/null >"$tmp/o$lvl" 2>&1 ||
		bad "session at $lvl: $(cat "$tmp/o$lvl")"
done
python3 - "$tmp/o40" "$tmp/o60" <<'PY' || fail=1
import re, sys
def read(path, lvl):
    text = open(path).read()
    m = re.search(r"^  abort: G2: gas admitted with ([0-9.]+) %LEL in the "
                  r"exhaust manifold \(abort at " + str(lvl) + r" %LEL\), "
                  r"start \d at ([0-9.]+) s: the exercise is failed$", text,
                  re.M)
    a = re.search(r"^ *([0-9.]+) s  G2 +alarm +gas alarm: ", text, re.M)
    if not m or not a:
        print("no abort of G2 at %d %%LEL or no gas alarm:\n%s" % (lvl, text))
        sys.exit(1)
    lel, t, t_alarm = float(m.group(1)), float(m.group(2)), float(a.group(1))
    if not (lvl <= lel < 95.0 and t < t_alarm):
        print("abort at %d %%LEL: %.1f %%LEL at %.3f s, the alarm at %.3f s"
              % (lvl, lel, t, t_alarm))
        sys.exit(1)
    return t
t40, t60 = read(sys.argv[1], 40), read(sys.argv[2], 60)
if not t40 < t60:
    print("abort at 40 %%LEL at %.3f s, at 60 at %.3f s" % (t40, t60))
    sys.exit(1)
PY
exit $fail
