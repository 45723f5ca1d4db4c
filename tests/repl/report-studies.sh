#!/bin/sh
# report --html documents a design study: a section per study the session
# ran, each against what the study itself printed.  A session of `size'
# alone writes a page (its volumes, campaigns and starts as size's table
# prints them); sensitivity's rows in the order and with the values it
# printed; how the designs of `compare A.ini B.ini' differ (the values the
# files set, the rest as `show' gives them), none for two equal designs
# and none after a compare of modes; an outcome per sweep row as
# `sweep --csv' has it (a campaign sweep's starts_ok of starts); the
# ensemble's members and seed; the version --version prints, the date of
# SOURCE_DATE_EPOCH (a bad one refused), and the scenario's fingerprint,
# the one a sweep's shard file carries.  Needs python3.
command -v python3 >/dev/null 2>&1 || { echo "python3 not installed"; exit 77; }
check=$(cd "$(dirname "$0")" && pwd)/html_check.py
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-studies.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
cd "$tmp" || exit 1
export LC_ALL=C SOURCE_DATE_EPOCH=1798156800
fail=0
bad() { echo "$*"; fail=1; }
run() { "$airstart" -q -c "$1" >"${2:-out}" 2>err || { echo "$1:"; cat err; exit 1; }; }
page() { python3 "$check" "$1" >/dev/null || { echo "$1:"; python3 "$check" "$1"; exit 1; }; }
# cells FILE SECTION: the rows of the section's tables, a line each, cells
# tab-separated, text as the reader sees it (entities and <wbr> undone)
cells() {
	python3 - "$1" "$2" <<'PY'
import html, re, sys
t = open(sys.argv[1]).read()
m = re.search(r'<section id="%s">(.*?)</section>' % sys.argv[2], t, re.S)
if not m:
    sys.exit("no section " + sys.argv[2])
for r in re.findall(r'<tr[^>]*>(.*?)</tr>', m.group(1), re.S):
    c = re.findall(r'<t[hd][^>]*>(.*?)</t[hd]>', r, re.S)
    print("\t".join(html.unescape(x.replace("<wbr>", "")) for x in c))
PY
}

# ---- size alone: a page, its row as size printed it
run "size 6; report --html z.html" size.out
page z.html
cells z.html size >z.rows || bad "size: $(cat z.rows)"
# size prints 4 decimals (rounded outward: the volume up, the failing one
# down), the page 6 digits: within one last place
awk '$1 == "onoff" { print $2, $3, $4, $5 }' size.out >want
awk -F'\t' '$1 == "onoff" { print $2, $3, $4, $5 }' z.rows >got
paste -d' ' want got | awk '{ if (NF != 8 || $1 - $5 > 1e-4 || $5 - $1 > 1e-4 ||
                              $2 - $6 > 1e-4 || $6 - $2 > 1e-4 || $3 != $7 || $4 != $8) exit 1 }' ||
	bad "size row: page $(cat got), size printed $(cat want)"
grep -q '6 starts in a row' z.rows || bad "size: no outcome: $(cat z.rows)"

# ---- sensitivity: every row, in the order printed, with its values
run "sensitivity air_used_kg; report --html s.html" sens.out
page s.html
cells s.html sensitivity >s.rows || bad "sensitivity: $(cat s.rows)"
# the parameters' rows, not the lines that say one is not smooth
# ("  engine.inertia: ... jumps ..."); on the page, the study's table,
# not the table of its answers after it
awk 'NR > 2 && NF >= 5 && $1 !~ /:$/ && ($1 ~ /\./ || $1 ~ /^starter/) { print $1 }' sens.out | sed -n '/^[a-z]/p' >want
awk -F'\t' '$1 == "answer" { done = 1 } NR > 1 && !done { print $1 }' s.rows >got
[ "$(wc -l <got)" -ge 5 ] && cmp -s want got || bad "sensitivity rows: page $(tr '\n' ' ' <got), printed $(tr '\n' ' ' <want)"
# the largest swing's two measures, as printed (6 digits)
set -- $(sed -n 3p sens.out)
low=$3; high=$5
sed -n 2p s.rows | awk -F'\t' -v l="$low" -v h="$high" '$5 != l || $6 != h { exit 1 }' ||
	bad "sensitivity: first row $(sed -n 2p s.rows), printed $low and $high"

# ---- version, date, fingerprint
ver=$("$airstart" --version)
grep -Fq "<td>$ver</td>" z.html || bad "no '$ver' on the page"
want=$(date -u -d @1798156800 '+%Y-%m-%d %H:%M UTC')
grep -Fq "<tr><th>Date</th><td>$want</td></tr>" z.html || bad "no date $want on the page"
SOURCE_DATE_EPOCH=yesterday "$airstart" -q -c "size 2; report --html bad.html" >out 2>err &&
	bad "a bad SOURCE_DATE_EPOCH: exit 0"
grep -q "report --html: SOURCE_DATE_EPOCH=yesterday is not a count of seconds" err ||
	bad "bad SOURCE_DATE_EPOCH said: $(cat err)"
[ -e bad.html ] && bad "bad.html written with a bad SOURCE_DATE_EPOCH"
for set in "" "set tank.volume 1 m3; "; do
	rm -f sh.csv sh.csv.shard
	run "${set}sweep tank.pressure=20,30 --shard 1/2 --csv sh.csv; size 1; report --html f.html"
	want=$(sed -n 's/^# scenario //p' sh.csv.shard)
	grep -Fq "<code>$want</code>" f.html || bad "${set}fingerprint: page $(grep -o '<code>[^<]*' f.html), shard file $want"
	echo "$want" >>prints
done
[ "$(sort -u prints | wc -l)" -eq 2 ] || bad "one fingerprint for two scenarios: $(cat prints)"

# ---- how the designs differ
printf '[tank]\nvolume = 1.0\n' >A.ini
printf '[tank]\nvolume = 1.5\n[pipe]\ndiameter = 50\n' >B.ini
cp A.ini A2.ini
run "show pipe.diameter"
d0=$(awk '{ print $2, $3; exit }' out)
run "compare A.ini B.ini; report --html d.html"
page d.html
cells d.html compare | sed -n '/^parameter	A	B$/,/^metric/p' >got
printf 'parameter\tA\tB\ntank.volume\t1 m3\t1.5 m3\npipe.diameter\t%s\t50 mm\nmetric\tunit\tA\tB\n' "$d0" >want
cmp -s want got || { bad "designs A, B differ:"; diff want got; }
run "compare A.ini A2.ini; report --html d2.html"
grep -Fq 'The designs are the same in every parameter' d2.html || bad "A, A2: no 'same'"
run "compare A.ini B.ini; compare onoff pid; report --html d3.html"
grep -Fq 'How the designs differ' d3.html && bad "a compare of modes says how designs differ"

# ---- an outcome per sweep row, as sweep --csv has it
run "sweep tank.pressure=12..30/4 --csv sw.csv; report --html w.html"
page w.html
cells w.html sweep | awk -F'\t' '$1 == "answer" { done = 1 } NR > 1 && !done { print $1 "," $2 }' >got
awk -F, 'NR > 1 { print $1 "," $2 }' sw.csv >want
[ "$(wc -l <want)" -eq 4 ] && cmp -s want got || { bad "sweep outcomes:"; diff want got; }
grep -q ',none$' want && grep -q ',success$' want || bad "the sweep has no refused and no good start: $(cat want)"
run "sweep tank.pressure=12,30 --campaign --csv swc.csv; report --html wc.html"
cells wc.html sweep | awk -F'\t' '$1 == "answer" { done = 1 } NR > 1 && !done { print $1 "," $2 }' >got
awk -F, 'NR > 1 { print $1 "," $2 " of " $3 " starts" }' swc.csv >want
cmp -s want got || { bad "campaign sweep outcomes:"; diff want got; }

# ---- the ensemble: its members and seed
run "campaign --ensemble 4 --ensemble-seed 7; report --html e.html"
page e.html
grep -Fq "The last ensemble: &#39;campaign --ensemble 4&#39;, ensemble seed 7" e.html ||
	bad "no ensemble section of 4 members, seed 7"
[ "$(cells e.html ensemble | grep -c '	x')" -ge 4 ] || bad "ensemble: no factor rows"
exit $fail
