#!/bin/sh
# `report' prints the whole reason a start ended with: the table's reason
# is the one the CSV and the failure event carry, however long (a start
# from 1 bar fails with a reason of about a hundred characters; the table
# used to cut it at 63).  Needs no terminal.  The low-air interlock, which
# would refuse a start from 1 bar, is off: the failure is what is studied.
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-reason.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM

"$airstart" -c 'set interlock.low_air off; set tank.pressure 1 bar; start; run; report; report --csv' \
	</dev/null >"$tmp/out" 2>&1
table=$(sed -n 's/^reason  *//p' "$tmp/out")
event=$(sed -n 's/^ *[0-9.]* s  failure  *//p' "$tmp/out")
if [ -z "$event" ] || [ "${#event}" -le 63 ]; then
	echo "want a failure event with a reason over 63 characters:"
	cat "$tmp/out"
	exit 1
fi
[ "$table" = "$event" ] || { printf 'report:  %s\nevent:   %s\n' "$table" "$event"; exit 1; }
sed -n '/^outcome,/{n;p;}' "$tmp/out" | grep -qF "$event" ||
	{ echo "report --csv lacks the reason '$event'"; exit 1; }
exit 0
