#!/bin/sh
# debrief: the session's record, one block (text) or row (CSV) a start:
# the settings that differed from the scenario, the faults, every metric
# as `report --csv' gave it at the time, the alarms with an
# acknowledgement made after the outcome, and the events.  Needs no
# terminal.
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-debrief.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
cd "$tmp" || exit 1
fail=0
bad() { echo "$*"; fail=1; }

"$airstart" -q -k -c "set tank.volume 1.5; inject misfire all; start; run
report --csv; ack 1; remark the gas alarm stood; purge; run; events; clear all; set control.mode pid; start
run; report --csv; debrief d.txt; debrief --csv d.csv" </dev/null >o 2>e ||
	bad "session failed: $(cat e)"
# the blow-through between the starts, with the manifold's gas at its
# begin as its own blow-start event said it, and the re-purge that the
# failed ignition left pending
gas=$(sed -n 's/.*blow-start .*manifold \([0-9.]*\) %LEL.*/\1/p' o)
[ -n "$gas" ] || bad "no blow-start event in the session's output"
grep -q '^airstart debrief: scenario c26-33l9, 2 starts, 1 blow-through, ' d.txt ||
	bad "heading: $(head -1 d.txt)"
sed -n '/^blow-through 1  after start 1$/,/^$/p' d.txt >b.txt
grep -q "^  done; manifold $gas %LEL at its begin; by [0-9.]* s of its own: [0-9.]* rev, [0-9.]* kg of air, bottle [0-9.]* -> [0-9.]* bar, manifold [0-9.]* %LEL; required (a re-purge was pending)\$" b.txt &&
	grep -q '^  blow-through done after [0-9.]* rev' b.txt ||
	bad "no blow-through after start 1 in the debrief: $(grep -A3 '^blow' d.txt)"
# it lies between the two starts
awk '/^start 1 /{ s = 1 } /^blow-through 1 /{ if (s == 1) b = 1 } /^start 2 /{ if (b) ok = 1 }
     END { exit !ok }' d.txt || bad "the blow-through is not between start 1 and 2"
grep -q '^  1  at [0-9.]* s of start 1: the gas alarm stood$' d.txt ||
	bad "remark: $(sed -n '/^remarks/,/^$/p' d.txt)"
grep -q '^start 1  onoff  failure: failed ignition' d.txt &&
	grep -q '^start 2  pid  success: running on its own' d.txt ||
	bad "start headings: $(grep '^start' d.txt)"
grep -q '^  settings  tank.volume 1.5 m3 (scenario 0.5 m3)$' d.txt &&
	grep -q '^  settings  tank.volume 1.5 m3 (scenario 0.5 m3); control.mode pid (scenario onoff)$' d.txt ||
	bad "settings lines: $(grep settings d.txt)"
grep -q '^  faults    #1 misfire 1,2,3,4,5,6,7,8,9$' d.txt &&
	grep -q '^  faults    none$' d.txt || bad "faults lines"
# alarm 1 acknowledged after the outcome, alarm 2 not at all
grep -q '^     1  gas-warning  raised  *[0-9.]* s  acked  *[0-9.]* s  cleared' d.txt &&
	grep -q '^     2  gas-alarm    raised  *[0-9.]* s  acked  *-  cleared' d.txt ||
	bad "alarm lines: $(grep -A3 '^  alarms' d.txt)"
grep -q '^ *[0-9.]* s  failure  *failed ignition' d.txt || bad "no failure event"
python3 - o d.csv <<'PY' || fail=1
import csv, sys
out = open(sys.argv[1]).read().splitlines()
rep = [l for i, l in enumerate(out) if i > 0 and out[i - 1].startswith("outcome,")]
hdr = [l for l in out if l.startswith("outcome,")][0].split(",")
rows = list(csv.DictReader(open(sys.argv[2])))
ok = True
if len(rows) != 2:
    print("debrief --csv: %d rows, want 2" % len(rows)); sys.exit(1)
for r, line in zip(rows, rep):
    got = list(csv.reader([line]))[0]
    for k, v in zip(hdr, got):
        if r[k] != v:
            print("start %s %s: debrief %r, report %r" % (r["start"], k, r[k], v))
            ok = False
want = [("1", "onoff", "2", "1"), ("2", "pid", "0", "0")]
for r, (n, mode, al, un) in zip(rows, want):
    if (r["start"], r["mode"], r["alarms"], r["alarms_unacked"]) != (n, mode, al, un):
        print("row", r["start"], r["mode"], r["alarms"], r["alarms_unacked"]); ok = False
sys.exit(0 if ok else 1)
PY
mkdir dir
"$airstart" -q -c "debrief dir" </dev/null >/dev/null 2>e2
[ $? = 2 ] && grep -q "debrief: dir: is a directory" e2 || bad "to a directory: $(cat e2)"
"$airstart" -q -c "debrief --csv" </dev/null >/dev/null 2>e3
grep -q "usage: debrief \[--csv\] FILE" e3 || bad "usage: $(cat e3)"
"$airstart" -q -c "debrief empty.txt" </dev/null >/dev/null 2>e4 &&
	grep -q '^airstart debrief: scenario c26-33l9, 0 starts' empty.txt ||
	bad "no starts: $(cat e4)"
exit $fail
