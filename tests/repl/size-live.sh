#!/bin/sh
# `size N' and the start button agree (one predicate, as_sim_try_start):
# take the volume `size 6 --from 30 bar' prints, then six live starts at
# it as a lesson makes them (start; run; stop; run), the low-air
# interlock on: all six are made and succeed, none is refused, and `air'
# before the first says 6 of 6.  Then, on a receiver without the room's
# heat (tank.heat_tau 0), where a live start takes the receiver cold as
# the last left it, from the failing volume of `size --keep-temperature'
# (the same rule between starts): the sixth start is refused by the
# low-air interlock, where size's campaign stopped.  (Before the predicate `size' answered 1.7969
# m3, from which the sixth start was refused at 14.23 bar.)  Needs no
# terminal.
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-sizelive.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM

"$airstart" -q -c 'size 6 --from 30 bar' </dev/null >"$tmp/size" 2>&1
v=$(awk '$1 == "onoff" { print $2 }' "$tmp/size")
"$airstart" -q -c 'set tank.heat_tau 0; size 6 --from 30 bar --keep-temperature' \
	</dev/null >"$tmp/size-cold" 2>&1
bad=$(awk '$1 == "onoff" { print $3 }' "$tmp/size-cold")
[ -n "$v" ] && [ -n "$bad" ] || { echo "size gave no onoff volume:"; cat "$tmp/size"; exit 1; }

live() {
	{ echo "set tank.volume $1 m3"; echo "set tank.pressure 30 bar"
	  [ -n "${2:-}" ] && echo "$2"
	  echo "onerror continue"; echo air
	  for _ in 1 2 3 4 5 6; do printf 'start\nrun\nstop\nrun\n'; done
	  echo runs; } >"$tmp/live.air"
	"$airstart" -q -k -f "$tmp/live.air" </dev/null >"$tmp/live" 2>&1
}

live "$v"
ok=$(grep -cE '^ *[0-9]+ .*success' "$tmp/live")
if [ "$ok" -ne 6 ] || grep -qi refused "$tmp/live"; then
	echo "size 6 says $v m3, but $ok live starts succeed there:"
	cat "$tmp/live"
	exit 1
fi
grep -q '^low-air interlock on: ' "$tmp/size" ||
	{ echo "size does not say how it meets the low-air interlock:"; cat "$tmp/size"; exit 1; }
grep -q '^starts remaining 6 of 6 required from 30.00 bar' "$tmp/live" ||
	{ echo "air before the first start does not say 6 of 6:"; grep remaining "$tmp/live"; exit 1; }

live "$bad" "set tank.heat_tau 0"
ok=$(grep -cE '^ *[0-9]+ .*success' "$tmp/live")
if [ "$ok" -ne 5 ] || ! grep -q 'start refused by the low-air interlock' "$tmp/live"; then
	echo "at the failing volume $bad m3 want 5 starts and the sixth refused by low air, got $ok:"
	cat "$tmp/live"
	exit 1
fi
grep -q '^starts remaining 5 of 6 required (short) from 30.00 bar.*below the low-air interlock' "$tmp/live" ||
	{ echo "air at $bad m3 does not say 5 of 6, ended by the interlock:"; grep remaining "$tmp/live"; exit 1; }
exit 0
