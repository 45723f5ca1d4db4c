#!/bin/sh
# The per-receiver figures of a start across a switch-over (receiver1_
# start_bar ... receiver2_end_bar) read the same in report --csv, the
# debrief (text and CSV) and report --html; a start on one receiver lists
# none of them anywhere.  Needs no terminal.
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-recviews.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
cd "$tmp" || exit 1
fail=0
bad() { echo "$*"; fail=1; }

"$airstart" -q -c "set tank.count 2; set tank.pressure 16 bar; start; run
report --csv; debrief d.txt; debrief --csv d.csv; report --html r.html" \
	</dev/null >o 2>e || bad "two receivers: $(cat e)"
"$airstart" -q -c "start; run; report --csv; debrief d1.txt
debrief --csv d1.csv; report --html r1.html" </dev/null >o1 2>e1 ||
	bad "one receiver: $(cat e1)"
python3 - <<'PY' || fail=1
import csv, re
names = ["receiver1_start_bar", "receiver1_end_bar",
         "receiver2_start_bar", "receiver2_end_bar"]
ok = True
def bad(*a):
    global ok
    print(*a); ok = False
rows = list(csv.reader(open("o").read().splitlines()))
rep = dict(zip(rows[0], rows[1]))
for n in names:
    if n not in rep or rep[n] == "":
        bad("report --csv has no %s" % n); continue
    want = float(rep[n])
    deb = list(csv.DictReader(open("d.csv")))[0]
    if float(deb[n]) != want:
        bad("debrief --csv %s %s, report %s" % (n, deb[n], want))
    m = re.search(r"^    %s +([0-9.e+-]+) bar$" % n, open("d.txt").read(), re.M)
    if not m or float(m.group(1)) != want:
        bad("debrief %s: %s, report %s" % (n, m and m.group(1), want))
    m = re.search(r"<td>%s</td><td class=\"num\">([0-9.e+-]+)</td><td>bar</td>"
                  % n, open("r.html").read())
    if not m or float(m.group(1)) != want:
        bad("report --html %s: %s, report %s" % (n, m and m.group(1), want))
# the drop is the air the start took from both receivers
drop = (float(rep["receiver1_start_bar"]) - float(rep["receiver1_end_bar"]) +
        float(rep["receiver2_start_bar"]) - float(rep["receiver2_end_bar"]))
if abs(drop - float(rep["bottle_drop_bar"])) > 1e-4:
    bad("bottle_drop_bar %s, the receivers' drops %g" % (rep["bottle_drop_bar"], drop))
for f in ("o1", "d1.txt", "d1.csv", "r1.html"):
    if "receiver1_" in open(f).read():
        bad("one receiver: %s names the per-receiver figures" % f)
exit(0 if ok else 1)
PY
exit $fail
