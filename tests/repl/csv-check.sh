#!/bin/sh
# csv-check.sh - the checker every study's CSV test uses (csv_check.py)
# refuses what is not one tidy table: a text cell in a column with a unit,
# a short row, the header again as data, a repeated column name; and
# passes a good table, printing its shape and column kinds.
top=$(cd "$(dirname "$0")/../.." && pwd)
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-csvcheck.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
fail=0
bad() { echo "$*"; fail=1; }
check() { python3 "$top/tests/repl/csv_check.py" "$@"; }

printf 'run,air_used_kg,outcome\n1,3.6,success\n2,,failure\n' >"$tmp/good.csv"
check "$tmp/good.csv" --rows 2 --numeric run,air_used_kg --text outcome \
	>"$tmp/out" 2>/dev/null || bad "a tidy table refused: $(cat "$tmp/out")"
printf 'rows 2 cols 3\nrun num\nair_used_kg num\noutcome text\n' |
	cmp -s - "$tmp/out" || bad "the layout printed: $(cat "$tmp/out")"
check "$tmp/good.csv" --rows 3 >/dev/null 2>&1 && bad "--rows 3 held for 2 rows"
check "$tmp/good.csv" --has t_end_s >/dev/null 2>&1 && bad "--has held for a missing column"

refuse() {  # NAME CONTENT MESSAGE-PART
	printf "$2" >"$tmp/$1.csv"
	if check "$tmp/$1.csv" >/dev/null 2>"$tmp/err"; then
		bad "$1: passed"
	elif ! grep -q "$3" "$tmp/err"; then
		bad "$1: $(cat "$tmp/err")"
	fi
}
refuse unit-text 'a_s,b\n1,x\nslow,y\n' '3: column a_s has a unit'
refuse short 'a_s,b\n1,x\n2\n' '3: 1 fields, the header has 2'
refuse header-again 'a_s,b\n1,x\na_s,b\n' '3: the header again'
refuse repeated 'a,a\n1,2\n' '1: a column name repeats'
refuse spaced 'air used,b\n1,2\n' 'has spaces'
refuse empty '' '1: empty file'
exit $fail
