#!/bin/sh
# Every numeric parameter at its minimum, its maximum and just inside both
# (the range `show' states), in three control modes: `set' must take each
# value, and the start it gives must print no nan or inf in status,
# events, report or the trace CSV, and end without an integrator error.
# Each start is bounded by 40 s of simulated time (run 40 s stops earlier
# at the outcome).  One airstart process per mode reads a generated script.
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-ext.XXXXXX") || exit 1
trap '[ -n "$KEEP" ] || rm -rf "$tmp"' EXIT INT TERM
fail=0

# The three values the issue found first, as a user types them: set
# refuses with a message, or the start prints no nan or inf.
for s in 'fuel.purge_factor 0' 'friction.stribeck_scale 0' \
    'friction.static 1000000'; do
	LC_ALL=C "$airstart" -q -k -c "set $s; status; start; run; events; report" \
		>"$tmp/one" 2>&1
	if grep -Eiq '(^|[^a-z])-?(nan|inf)([^a-z]|$)' "$tmp/one"; then
		echo "set $s:"
		cat "$tmp/one"
		fail=1
	fi
done

LC_ALL=C "$airstart" -q -c show >"$tmp/show" 2>&1 ||
	{ echo "show failed"; cat "$tmp/show"; exit 1; }

# NAME LO HI UNIT DEFAULT per numeric parameter (choices and files have no
# "lo .. hi"); the unit is empty for "-".
awk '{
	r = 0; d = 0
	for (i = 2; i <= NF; i++) {
		if ($i == "default" && !d) d = i
		if ($i == "range") { r = i; break }
	}
	if (!r || $(r + 2) != "..") next
	# a unitless value has nothing between it and the next word
	unit = (d + 2 == r) ? "" : $(r + 4)
	if (unit == "-") unit = ""
	def = $(d + 1)
	print $1, $(r + 1), $(r + 3), (unit == "" ? "_" : unit), def
}' "$tmp/show" >"$tmp/params"
n=$(wc -l <"$tmp/params")
[ "$n" -gt 80 ] || { echo "only $n numeric parameters in show"; exit 1; }

# The values per parameter: integer ranges step inside by whole numbers
# (counts must stay whole), others by a thousandth of the span.
awk '{
	lo = $2 + 0; hi = $3 + 0; span = hi - lo
	if (lo == int(lo) && hi == int(hi) && $5 == int($5)) {
		k = int(span / 1000); if (k < 1) k = 1
		ilo = lo + k; ihi = hi - k
	} else {
		ilo = lo + span / 1000; ihi = hi - span / 1000
	}
	printf "%s %s %.9g %.9g %s %s %s\n", $1, $2, ilo, ihi, $3, $4, $5
}' "$tmp/params" >"$tmp/values"

for mode in onoff pid smc; do
	{
		echo "onerror continue"
		# the model at its extremes is studied, not the operating
		# rules: a start below the least starting pressure must run
		echo "set interlock.low_air off"
		echo "set control.mode $mode"
		echo "trace $tmp/$mode.csv 100 ms"
		while read -r name lo ilo ihi hi unit def; do
			[ "$unit" = _ ] && unit=
			[ "$name" = control.mode ] && continue
			# the compressor's switch needs cut-in < cut-out:
			# its partner goes to the end of its range first
			# so does the friction's static term >= its Coulomb
			# term (param_check.c)
			case $name in
			compressor.cut_in) echo "set compressor.cut_out 400 bar" ;;
			compressor.cut_out) echo "set compressor.cut_in 0 bar" ;;
			friction.static) echo "set friction.coulomb 0 Nm" ;;
			friction.coulomb) echo "set friction.static 1000000 Nm" ;;
			friction.static_scale) echo "set friction.coulomb_scale 0" ;;
			friction.coulomb_scale) echo "set friction.static_scale 10" ;;
			esac
			for v in "$lo" "$ilo" "$ihi" "$hi"; do
				echo "echo CASE $name $v $unit"
				echo "set $name $v $unit"
				echo "reset"
				echo "start"
				echo "run 40 s"
				echo "status"
				echo "events"
				echo "report"
				echo "set $name $def $unit"
			done
			case $name in
			compressor.cut_in) echo "set compressor.cut_out 25 bar" ;;
			compressor.cut_out) echo "set compressor.cut_in 21 bar" ;;
			friction.static) echo "set friction.coulomb 155 Nm" ;;
			friction.coulomb) echo "set friction.static 1400 Nm" ;;
			friction.static_scale) echo "set friction.coulomb_scale 1" ;;
			friction.coulomb_scale) echo "set friction.static_scale 1" ;;
			esac
		done <"$tmp/values"
	} >"$tmp/$mode.air"
	LC_ALL=C "$airstart" -q -f "$tmp/$mode.air" >"$tmp/$mode.out" \
		2>"$tmp/$mode.err"
	# every error names its script line: show the case it belongs to
	if [ -s "$tmp/$mode.err" ]; then
		echo "$mode: errors:"
		head -20 "$tmp/$mode.err"
		fail=1
	fi
	bad=$(grep -Ein '(^|[^a-z])-?(nan|inf)([^a-z]|$)' "$tmp/$mode.out" |
	      head -5)
	if [ -n "$bad" ]; then
		echo "$mode: nan or inf in the output:"
		for l in $(echo "$bad" | cut -d: -f1); do
			sed -n "1,${l}p" "$tmp/$mode.out" | grep '^CASE' | tail -1
			sed -n "${l}p" "$tmp/$mode.out"
		done
		fail=1
	fi
	if grep -Eiq '(^|[^a-z])-?(nan|inf)([^a-z]|$)' "$tmp/$mode.csv"; then
		echo "$mode: nan or inf in the trace:"
		grep -Ein '(^|[^a-z])-?(nan|inf)([^a-z]|$)' "$tmp/$mode.csv" | head -3
		fail=1
	fi
	cases=$(grep -c '^CASE' "$tmp/$mode.out")
	[ "$cases" -eq $((4 * n)) ] ||
		{ echo "$mode: $cases cases ran, expected $((4 * n))"; fail=1; }
	rm -f "$tmp/$mode.csv"
done
exit $fail
