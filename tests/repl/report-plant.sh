#!/bin/sh
# report-plant.sh - report --html with a plant loaded: the page parses
# (html_check.py: every element closed in order, nothing fetched) and has its plant
# section, whose figures are what the REPL itself says: each engine's
# outcome row against `report' of that engine (engine NAME; the page's 3
# decimals against report's 6 digits), each receiver
# against `air', the books closing to 1e-12 kg, every table of the
# section within a 1280 px window (by an estimate of its widest cells);
# after a blackout the studies' answers, each as `answers' lists it;
# a plant loaded and nothing started is refused as before; `report' and
# `report --csv' name the engine they report; the assessment record of
# an exercise on a plant names the plant.  Needs python3.
command -v python3 >/dev/null 2>&1 || { echo "python3 not installed"; exit 77; }
check=$(cd "$(dirname "$0")" && pwd)/html_check.py
top=$(cd "$(dirname "$0")/../.." && pwd)
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-rplant.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
cd "$tmp" || exit 1
export LC_ALL=C
G=$top/scenarios/plants/gensets-4.ini
F=$top/scenarios/plants/ferry.ini
fail=0
bad() { echo "$*"; fail=1; }

# ---- the ferry: two engines started of five, on their receivers
s="plant $F; engine G2; start; run; start P1; run; report --html p.html"
"$airstart" -q -c "$s" >out 2>err || { echo "$s:"; cat err; exit 1; }
python3 "$check" p.html >plots || { echo "p.html:"; cat plots; exit 1; }
engines=$(grep '^\[engine ' "$F" | sed 's/^\[engine \(.*\)\]$/\1/')
for e in $engines; do
	"$airstart" -q -c "plant $F; engine G2; start; run; start P1; run; engine $e; report" \
		>"r.$e" 2>&1 || bad "report of $e: $(cat "r.$e")"
done
"$airstart" -q -c "plant $F; engine G2; start; run; start P1; run; air" >air 2>&1 ||
	bad "air: $(cat air)"
python3 - p.html air "$F" $engines <<'PY' || fail=1
import html, re, sys
page, air, pfile, engines = open(sys.argv[1]).read(), open(sys.argv[2]).read(), sys.argv[3], sys.argv[4:]
bad = []
sec = re.search(r'<section id="plant">(.*?)</section>', page, re.S)
if not sec:
    print("no plant section"); sys.exit(1)
sec = sec.group(1)
def table(cls):
    t = re.search(r'<table class="%s">(.*?)</table>' % cls, sec, re.S)
    if not t:
        bad.append("no table " + cls); return []
    return [[html.unescape(c) for c in re.findall(r'<t[hd][^>]*>(.*?)</t[hd]>', r)]
            for r in re.findall(r'<tr>(.*?)</tr>', t.group(1))]
# every engine of the file, with its role
roles = dict(re.findall(r'^\[engine (\S+)\]\n(?:.*\n)*?role = (\S+)', open(pfile).read(), re.M))
eng = {r[0]: r for r in table("plant-engines")[1:]}
for e in engines:
    if e not in eng or eng[e][1] != roles.get(e):
        bad.append("engine %s: %s (role %s in the file)" % (e, eng.get(e), roles.get(e)))
# each outcome row as `report' of the engine says
out = {r[0]: r for r in table("plant-outcomes")[1:]}
for e in engines:
    rep = dict(l.split(None, 1) for l in open("r." + e).read().splitlines() if len(l.split(None, 1)) == 2)
    row = out.get(e)
    if row is None:
        bad.append("no outcome row for " + e); continue
    if rep.get("outcome") == "success":
        t = float(rep["t_end_s"].split()[0]); kg = float(rep["air_used_kg"].split()[0])
        if row[2] != "yes" or abs(float(row[3]) - t) > 1e-3 or abs(float(row[4]) - kg) > 1e-3:
            bad.append("%s: row %s, report t_end %s s air %s kg" % (e, row, t, kg))
    elif rep.get("outcome") == "none":
        if row[2] != "not started" or row[1] != "READY":
            bad.append("%s not started: row %s" % (e, row))
    else:
        bad.append("%s: outcome %s" % (e, rep.get("outcome")))
started = [e for e in engines if out.get(e, ["", "", ""])[2] == "yes"]
if sorted(started) != ["G2", "P1"]:
    bad.append("engines run: %s, not G2 and P1" % started)
# each receiver now as `air' says
for m in re.finditer(r'^receiver (\S+) +([0-9.]+) m3 +([0-9.]+) bar +([0-9.]+) K +([0-9.]+) kg', air, re.M):
    row = [r for r in table("plant-receivers")[1:] if r[0] == m.group(1)]
    if not row or abs(float(row[0][4]) - float(m.group(3))) > 0.006 or abs(float(row[0][6]) - float(m.group(5))) > 0.006:
        bad.append("receiver %s: %s, air says %s bar %s kg" % (m.group(1), row, m.group(3), m.group(5)))
# the books close
for r in table("plant-closing")[1:]:
    if abs(float(r[1])) > 1e-12:
        bad.append("books: %s = %s kg" % (r[0], r[1]))
books = {r[0]: float(r[1]) for r in table("plant-books")[1:]}
if not books.get("to the starters", 0) > 0:
    bad.append("no air to the starters: %s" % books)
# 1280 px: each table's widest cells at 0.55 em a character of 16 px
# and 1.2 em of padding a cell, within the page's 60 em column
for t in re.findall(r'<table class="([^"]*)">', sec):
    rows = table(t)
    cols = max(len(r) for r in rows)
    widest = [max(len(r[k]) if k < len(r) else 0 for r in rows) for k in range(cols)]
    px = sum(16 * (0.55 * w + 1.2) for w in widest)
    if px > min(1280 - 32, 60 * 16):
        bad.append("table %s is about %.0f px wide" % (t, px))
if bad:
    print("\n".join(bad)); sys.exit(1)
PY

# ---- a blackout: its answers on the page, each as `answers' lists it
"$airstart" -q -c "plant $G; blackout; report --html b.html; answers" >ans 2>&1 || bad "blackout: $(cat ans)"
python3 "$check" b.html >/dev/null || bad "b.html: $(python3 "$check" b.html)"
python3 - b.html ans <<'PY' || fail=1
import html, re, sys
page, ans = open(sys.argv[1]).read(), open(sys.argv[2]).read()
sec = re.search(r'<section id="answers">(.*?)</section>', page, re.S)
if not sec:
    print("no answers section after a blackout"); sys.exit(1)
rows = [[html.unescape(c) for c in re.findall(r'<td[^>]*>(.*?)</td>', r)]
        for r in re.findall(r'<tr>(.*?)</tr>', sec.group(1))][1:]
want = []
for l in ans.splitlines():
    m = re.match(r'^(blackout\.\S+) +(not reached|(\S+)(?: (\S+))?)$', l)
    if m:
        want.append([m.group(1), m.group(3) or "not reached", m.group(4) or ""])
if len(want) < 5 or rows != want:
    print("answers on the page %s, answers says %s" % (rows, want)); sys.exit(1)
PY

# ---- a plant loaded, nothing started: nothing to report
"$airstart" -q -c "plant $G; report --html n.html" >out 2>err && bad "plant, nothing started: exit 0"
grep -q "report --html: nothing has run in this session yet" err || bad "nothing started said: $(cat err)"
[ -e n.html ] && bad "n.html written with nothing started"

# ---- report and report --csv say which engine
"$airstart" -q -c "plant $F; engine G2; start; run; report" >out 2>&1 || bad "report: $(cat out)"
[ "$(head -n 1 out)" = "engine G2 of plant ferry ('engine NAME' chooses another)" ] ||
	bad "report's first line: $(head -n 1 out)"
"$airstart" -q -c "plant $F; engine G2; start; run; report --csv" >out 2>&1 || bad "report --csv: $(cat out)"
head -n 1 out | grep -q '^engine,outcome,' || bad "report --csv header: $(head -n 1 out)"
sed -n 2p out | grep -q '^G2,success,' || bad "report --csv row: $(sed -n 2p out)"
[ "$(wc -l <out)" -eq 2 ] || bad "report --csv: $(wc -l <out) lines"
"$airstart" -q -c "start; run; report --csv" >out 2>&1
head -n 1 out | grep -q '^outcome,' || bad "report --csv without a plant: $(head -n 1 out)"

# ---- an exercise on a plant: its record names the plant
cat >ex.air <<EOT
exercise title Two sets on the bus
exercise plant $G
exercise require running >= 2 weight 30
exercise results off
exercise begin
start G1
start G2
run
exercise end
report --html x.html
EOT
"$airstart" -q -f ex.air >out 2>err || bad "exercise on a plant: $(cat err)"
python3 "$check" x.html >/dev/null || bad "x.html: $(python3 "$check" x.html)"
grep -Fq "<tr><th>Plant</th><td>$G</td></tr>" x.html || bad "the record names no plant"
grep -Fq '<td>running &gt;= 2 engines at the end</td>' x.html || bad "no requirement row: $(grep -c criterion x.html)"
grep -q '^score: 100.0 points' out || bad "two sets run: $(grep '^score' out)"
exit $fail
