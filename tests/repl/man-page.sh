#!/bin/sh
# The generated man page as man shows it: every parameter's unit in
# parentheses after its name, as `help params' lists it (a unit of "Nm"
# was read by mandoc as its name macro and printed "(airstart)"), and no
# mandoc warning.  Skipped without mandoc.
command -v mandoc >/dev/null 2>&1 || { echo "mandoc not installed"; exit 77; }
page=$(dirname "$airstart")/airstart.1
[ -f "$page" ] || { echo "no $page"; exit 1; }
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-man.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM

mandoc -Tlint -W warning "$page" >"$tmp/lint" 2>&1 ||
	{ echo "mandoc -Tlint -W warning:"; cat "$tmp/lint"; exit 1; }
bs=$(printf '\b')   # -Tascii overstrikes bold and underlined text
mandoc -Tascii -O width=200 "$page" | sed "s/.$bs//g" >"$tmp/page"
bad=0
if grep -n '(airstart)' "$tmp/page"; then
	echo "a unit printed as the page's name"
	bad=1
fi
"$airstart" -q -c 'help params' | while read -r name unit rest; do
	case $name in *.*) ;; *) continue ;; esac
	[ "$unit" = - ] && continue
	grep -Fq "$name ($unit)" "$tmp/page" ||
		{ echo "$name: no '($unit)' in the page"; exit 1; }
done || bad=1
exit $bad
