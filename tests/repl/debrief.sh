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
report --csv; ack 1; purge; run; clear all; set control.mode pid; start
run; report --csv; debrief d.txt; debrief --csv d.csv" </dev/null >o 2>e ||
	bad "session failed: $(cat e)"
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
