#!/bin/sh
# report --html FILE: the page parses (every element closed in order,
# nothing fetched, each inline SVG well-formed XML; html_check.py) and
# holds one <svg> per plot with the right series and points, counted
# against what airstart itself says the run held: after `compare onoff
# pid' a line per mode in each plot, with as many points as the mode's
# rows in `compare --csv -'; after `start; run' as many points per series
# as the trace file's rows; after a campaign a mark per start, ok or
# failed as `campaign --csv -' says.  Then: the same session writes the
# same bytes, text from the session is escaped (a design file named
# a&b<c>.ini), and the refusals (nothing has run; a folder that does not
# exist).  An exercise's assessment record: the trainee, the objectives,
# each criterion with the penalty the score's breakdown printed, the
# remarks, the signatures and an A4 print style.  Needs python3, no
# terminal.
command -v python3 >/dev/null 2>&1 || { echo "python3 not installed"; exit 77; }
check=$(cd "$(dirname "$0")" && pwd)/html_check.py
top=$(cd "$(dirname "$0")/../.." && pwd)
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-html.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
cd "$tmp" || exit 1
export LC_ALL=C SOURCE_DATE_EPOCH=1798156800   # the page's date: the same bytes

run() { "$airstart" -q -c "$1" >out 2>err || { echo "$1:"; cat err; exit 1; }; }
page() { python3 "$check" "$1" >"$1.plots" || { echo "$1:"; cat "$1.plots"; exit 1; }; }
same() {
	diff -u "$1" "$2" >/dev/null && return 0
	echo "$3"; diff -u "$1" "$2"; exit 1
}

# ---- compare: the acceptance check's command, then the plots' rows
run "compare onoff pid; report --html r.html"
grep -q '<html' r.html && grep -q '<svg' r.html || { echo "no <html or <svg in r.html"; exit 1; }
page r.html
run "compare onoff pid --csv -"
# each mode's plot: a sample every 10 ms from the button to its last row
# (the mode run again; compare keeps one a revolution), that row's
# instant last; the CSV is a row per mode and revolution (mode,rev,t_s,...)
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "t_s") c = i; next }
         { if (!($1 in t)) name[++n] = $1; t[$1] = $c }
         END { for (k = 1; k <= n; k++) { x = t[name[k]]
                   s = int(x / 0.01 + 1e-9); s += 1 + (x > s * 0.01 + 1e-9)
                   print name[k] "\t" s } }' out >modes
[ "$(wc -l <modes)" -eq 2 ] || { echo "compare --csv has no two modes:"; cat modes; exit 1; }
: >want
for title in "compare: speed by mode" "compare: bottle by mode" "compare: air used by mode"; do
	printf 'svg\t%s\n' "$title" >>want
	sed 's/^/series\t/' modes >>want
done
same want r.html.plots "compare: the page's plots differ from compare --csv's rows"

# ---- one start: every series as many points as the trace's rows
run "trace t.csv; start; run; report --html s.html"
page s.html
rows=$(awk -F, 'NR > 1 && $1 == 1' t.csv | wc -l)
[ "$rows" -gt 100 ] || { echo "only $rows trace rows"; exit 1; }
printf 'svg\tstart 1: speed against time\nseries\tspeed (rpm)\t%d\n' "$rows" >want
printf 'svg\tstart 1: bottle, pipe and starter against time\n' >>want
for s in bottle pipe starter; do printf 'series\t%s (bar)\t%d\n' $s "$rows" >>want; done
printf 'svg\tstart 1: valve and purge against time\nseries\tvalve (%%)\t%d\nseries\tpurge (%%)\t%d\n' \
	"$rows" "$rows" >>want
same want s.html.plots "start: the page's plots differ from the trace's rows"
for h in '<h2>Current start: start 1, onoff</h2>' '<td>air_used_kg</td>' \
         '<td>fuel-on</td>' '<td>bottle_start_bar</td><td class="num">24.9</td><td>bar</td>'; do
	grep -Fq "$h" s.html || { echo "s.html has no $h"; exit 1; }
done
# the events table: a row per event `run' printed
ev=$(grep -c '^<tr><td class="num">[0-9.]*</td><td>' s.html)
"$airstart" -c "start; run" 2>/dev/null | grep -c '^ *[0-9][0-9.]* s  ' >n
[ "$ev" -eq "$(cat n)" ] || { echo "$ev event rows, run printed $(cat n)"; exit 1; }

# ---- a campaign: the bottle line, then a mark per start
run "set tank.volume 1 m3; campaign; report --html c.html"
page c.html
run "set tank.volume 1 m3; campaign --csv -"
awk -F, 'NR > 1 { n++; ok += $2 == "success" }
         END { printf "svg\tcampaign, onoff: bottle before each start\n"
               printf "series\tbottle before the start (bar)\t%d\n", n
               printf "series\tstart succeeded\t%d\nseries\tstart failed\t%d\n", ok, n - ok }' \
	out >want
same want c.html.plots "campaign: the page's plots differ from campaign --csv"

# ---- the same session, the same bytes (the page's date is SOURCE_DATE_EPOCH's)
run "trace t.csv; start; run; report --html s2.html"
cmp s.html s2.html || { echo "two runs of one session wrote different pages"; exit 1; }

# ---- text from the session is escaped: a design named by its file
printf '[tank]\nvolume = 1.0\n' >'a&b<c>.ini'
cp 'a&b<c>.ini' plain.ini
run "compare a&b<c>.ini plain.ini; report --html e.html"
page e.html
grep -q '^series	a&b<c>	' e.html.plots || { echo "no series a&b<c>:"; cat e.html.plots; exit 1; }
grep -Fq 'a&b<c>' e.html && { echo "a&b<c> unescaped in the page"; exit 1; }
grep -Fq '<th>a&amp;b&lt;c&gt;</th>' e.html || { echo "no escaped a&b<c> heading"; exit 1; }

# ---- an exercise: the assessment record, for a trainee's certificate
# file, first on the page: the trainee, the exercise and its objectives
# as its file states them, each criterion with the penalty the score's
# breakdown gave, the total and the score against the pass mark, the
# remarks, a block to sign, and a print style for A4
ex=$top/scenarios/exercises/normal-start.air
sess="trainee Ann <Lee>; exercise $ex; start; turning-gear disengage; start; run
remark took the <gear> out late; exercise end; report --html x.html"
"$airstart" -q -k -c "$sess" >xo 2>xe
grep -q 'start refused by the turning-gear interlock' xe || { echo "exercise session:"; cat xe; exit 1; }
page x.html
python3 - "$ex" xo x.html <<'PY' || exit 1
import re, sys, html
ex, out, page = sys.argv[1], open(sys.argv[2]).read(), open(sys.argv[3]).read()
def need(cond, what):
    if not cond:
        print("assessment record: " + what); sys.exit(1)
sec = re.search(r'<section id="assessment">(.*?)</section>', page, re.S)
need(sec, "no assessment section")
need(page.index('id="assessment"') < page.index('id="scenario"'), "the record is not first")
rec = sec.group(1)
cells = lambda row: [html.unescape(c) for c in re.findall(r'<t[dh][^>]*>(.*?)</t[dh]>', row)]
rows = [cells(r) for r in re.findall(r'<tr>.*?</tr>|<tr class="total">.*?</tr>', rec)]
need(["Trainee", "Ann <Lee>"] in rows, "trainee row: %s" % rows[:2])
title = re.search(r'^exercise title (.*)$', open(ex).read(), re.M).group(1)
need(["Exercise", title] in rows, "exercise title %r" % title)
objs = re.findall(r'^exercise objective (.*)$', open(ex).read(), re.M)
lis = [html.unescape(x) for x in re.findall(r'<li>(.*?)</li>', rec)]
need(objs and lis == objs, "objectives %s, the file has %s" % (lis, objs))
# each criterion of the printed breakdown, with its penalty
crit = {r[0]: r for r in rows if len(r) == 5}
n = 0
for m in re.finditer(r'^  (.*?): (?:([0-9.]+) s outside x ([0-9.]+) points/s|([0-9]+) x ([0-9.]+) points) = ([0-9.]+) points', out, re.M):
    n += 1
    what, pts = m.group(1), m.group(6)
    need(what in crit, "no criterion row %r" % what)
    need(crit[what][3] == pts, "%s: %s points on the page, %s in the breakdown" % (what, crit[what][3], pts))
need(n >= 4, "only %d breakdown lines in the output" % n)
need(crit["starts refused by an interlock"][3] == "10.0" and "turning-gear 1" in crit["starts refused by an interlock"][4],
     "the refused start: %s" % crit.get("starts refused by an interlock"))
sc = re.search(r'^score: ([0-9.]+) points of 100 \(penalties ([0-9.]+) points\); (passed|not passed) \(pass mark ([0-9.]+) points\)', out, re.M)
need(sc, "no score line in the output")
need(any(r[0] == "penalties" and r[3] == sc.group(2) for r in rows), "total row")
need(re.search(r'Score <strong>%s points</strong> of 100, pass mark %s points: <strong>%s</strong>' %
               (re.escape(sc.group(1)), sc.group(4), sc.group(3)), rec), "score and pass mark")
need(any(len(r) == 3 and r[2] == "took the <gear> out late" and re.match(r'at [0-9.]+ s of start 1 \(exercise [0-9.]+ s\)$', r[1])
         for r in rows), "remark row")
need(["Instructor", "", "", ""] in rows and ["Trainee", "Ann <Lee>", "", ""] in rows, "signature block")
need("@page{size:A4" in page and "@media print{" in page, "no A4 print style")
PY
"$airstart" -q -k -c "$sess" >/dev/null 2>&1
mv x.html x1.html
"$airstart" -q -k -c "$sess" >/dev/null 2>&1
cmp -s x.html x1.html || { echo "two runs of one exercise wrote different records"; exit 1; }
# an exercise loaded, nothing started yet: a record of it under way
"$airstart" -q -c "exercise $ex; report --html y.html" >out 2>err ||
	{ echo "record before a start:"; cat err; exit 1; }
page y.html
grep -Fq '<tr><th>State</th><td>under way: the score may still change</td></tr>' y.html ||
	{ echo "y.html: no state under way"; exit 1; }

# ---- refusals: nothing has run; a file that cannot be written
printf 'report --html n.html\n' >none.air
"$airstart" -q -f none.air >out 2>err && { echo "nothing run: exit 0"; exit 1; }
grep -q '^none.air:1: report --html: nothing has run in this session yet' err ||
	{ echo "nothing run said:"; cat err; exit 1; }
[ -e n.html ] && { echo "n.html written with nothing run"; exit 1; }
"$airstart" -q -c "start; run; report --html nodir/r.html" >out 2>err &&
	{ echo "unwritable: exit 0"; exit 1; }
grep -q '^-c:1: report: nodir/r.html: cannot create a temporary file beside it: No such file or directory$' err ||
	{ echo "unwritable said:"; cat err; exit 1; }
"$airstart" -q -c "start; run; report --html" >out 2>err &&
	{ echo "--html without a file: exit 0"; exit 1; }
grep -q '^-c:1: usage: report \[--csv | --html FILE\]$' err || { cat err; exit 1; }
exit 0
