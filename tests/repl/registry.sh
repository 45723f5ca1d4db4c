#!/bin/sh
# The man page, `help' and the library's tables say the same things:
#  - every command of the table (as `help' lists it) has an item in the
#    page's COMMANDS whose synopsis is its usage line, and every item
#    there names a command of the table;
#  - every fault word `help inject' lists is an item of the page's fault
#    list, and the other way round;
#  - the events `help events' lists are exactly the page's EVENTS items,
#    the metrics `help report' lists exactly its METRICS items;
#  - the options `help COMMAND' lists (from the command's option table,
#    src/cli/cmd-opt.h) are exactly the `.It Fl' items of the command's
#    description in the page, each with its argument, for every command.
# The page's synopses are read from its mdoc source as a reader sees them
# (macros dropped, Op and Oo/Oc as brackets, Fl as a dash); both sides are
# then compared in lower case with the spacing around | [ ] , and ...
# taken out, so that "MODE... [OPTION...]" and "mode ... [option ...]"
# agree.  Skipped without mandoc, like man-page.sh.
command -v mandoc >/dev/null 2>&1 || { echo "mandoc not installed"; exit 77; }
page=$(dirname "$airstart")/airstart.1
[ -f "$page" ] || { echo "no $page"; exit 1; }
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-registry.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
bad=0

norm() {
	tr 'A-Z' 'a-z' | sed 's/ *| */|/g; s/\[ */[/g; s/ *\]/]/g;
		s/ *\.\.\./.../g; s/ *, */,/g; s/  */ /g; s/^ *//; s/ *$//'
}

# The synopsis of each .It line read on stdin, one a line.
synopsis() {
	awk '
	{
		out = ""; glue = 0; opens = 0; flag = 0
		for (i = 2; i <= NF; i++) {
			w = $i
			if (w ~ /^(Ic|Ar|Cm|Li|Sy|Em|Pa)$/) continue
			if (w == "Fl") { flag = 1; continue }
			if (w == "Ns") { glue = 1; continue }
			if (w == "Op") { tok = "["; opens++ }
			else if (w == "Oo") tok = "["
			else if (w == "Oc") { out = out "]"; continue }
			else { gsub(/\\&/, "", w); tok = (flag ? "-" : "") w; flag = 0 }
			if (out == "" || glue || out ~ /\[$/ || tok == ",")
				out = out tok
			else
				out = out " " tok
			glue = 0
		}
		for (; opens > 0; opens--) out = out "]"
		print out
	}'
}

# The synopsis of every .It of section SEC (a .Sh heading), one a line.
items() {
	awk -v want="$1" '/^\.Sh / { sec = substr($0, 5) }
		/^\.It / && sec == want' "$page" | synopsis
}

# The synopses of the `.It Fl' items of command CMD's description in
# COMMANDS: from its `.It Ic CMD' items to the next command's item or
# subsection.
opt_items() {
	awk -v want="$1" '
	/^\.Sh / { sec = $2 }
	/^\.S[hs] / { c = "" }
	sec == "COMMANDS" {
		if ($0 ~ /^\.It Ic /) c = $3
		if (c == want && $0 ~ /^\.It Fl /) print
	}' "$page" | synopsis
}

# --- commands: `help' lists "  USAGE  help", USAGE with single spaces
"$airstart" -q -c help >"$tmp/help" 2>&1 || { cat "$tmp/help"; exit 1; }
grep '^  [a-z]' "$tmp/help" | sed 's/^  //; s/  .*//' >"$tmp/usage"
[ -s "$tmp/usage" ] || { echo "help lists no command"; exit 1; }
items COMMANDS | norm >"$tmp/man"
norm <"$tmp/usage" >"$tmp/table"
while read -r use; do
	grep -Fxq "$use" "$tmp/man" ||
		{ echo "help: '$use' has no item of that synopsis in the page"; bad=1; }
done <"$tmp/table"
# each item's first word is a command (or a fault word, trigger word or
# option of the lists nested in the commands' descriptions)
cut -d' ' -f1 "$tmp/table" | sort -u >"$tmp/names"
"$airstart" -q -c 'help inject' | sed -n 's/^  \([a-z][a-z-]*\) .*/\1/p' |
	sort -u >"$tmp/faults"
[ -s "$tmp/faults" ] || { echo "help inject lists no fault"; exit 1; }
awk '/^\.Sh /{ s = $2 } s == "COMMANDS"' "$page" | grep '^\.It Ic ' |
	awk '{ print $3 }' | sort -u >"$tmp/man-names"
comm -13 "$tmp/names" "$tmp/man-names" | while read -r n; do
	echo "page: item for '$n', which is not a command of the table"
	exit 1
done || bad=1

# --- fault words: those of help inject, the page's .It Cm after inject
awk '/^\.It Ic inject /{ f = 1 } /^\.It Ic faults/{ f = 0 } f' "$page" |
	sed -n 's/^\.It Cm \([a-z][a-z-]*\).*/\1/p' | sort -u >"$tmp/man-faults"
# the trigger words are items of the same description, not fault words
grep -vx 'at\|after\|on\|when' "$tmp/man-faults" >"$tmp/man-faults2"
# `help inject' also lists its example line ("  inject leak ...")
grep -vx inject "$tmp/faults" >"$tmp/faults2"
if ! cmp -s "$tmp/faults2" "$tmp/man-faults2"; then
	echo "fault words: help inject (<) and the page (>) differ:"
	diff "$tmp/faults2" "$tmp/man-faults2"
	bad=1
fi

# --- events and metrics: the lists after `help events' and `help report'
"$airstart" -q -c 'help events' | sed -n 's/^  \([a-z][a-z-]*\) .*/\1/p' |
	sort >"$tmp/events"
items EVENTS | sort >"$tmp/man-events"
[ -s "$tmp/events" ] || { echo "help events lists no event"; exit 1; }
if ! cmp -s "$tmp/events" "$tmp/man-events"; then
	echo "events: help events (<) and the page's EVENTS (>) differ:"
	diff "$tmp/events" "$tmp/man-events"
	bad=1
fi
"$airstart" -q -c 'help report' | sed -n 's/^  \([a-z_0-9]*\).*/\1/p' |
	grep . | sort >"$tmp/metrics"
items METRICS | awk '{ print $1 }' | sort >"$tmp/man-metrics"
[ -s "$tmp/metrics" ] || { echo "help report lists no metric"; exit 1; }
if ! cmp -s "$tmp/metrics" "$tmp/man-metrics"; then
	echo "metrics: help report (<) and the page's METRICS (>) differ:"
	diff "$tmp/metrics" "$tmp/man-metrics"
	bad=1
fi

# --- options: every command's `help' list against its page items
names=$(cut -d' ' -f1 "$tmp/names" | tr '\n' ' ')
for n in $names; do
	"$airstart" -q -c "help $n" >"$tmp/h" 2>&1 ||
		{ echo "help $n: $(cat "$tmp/h")"; bad=1; continue; }
	sed -n '/^options:$/,$p' "$tmp/h" | grep '^  --' |
		sed 's/^  //; s/  .*//' | norm | sort >"$tmp/help-opts"
	opt_items "$n" | norm | sort >"$tmp/man-opts"
	if ! cmp -s "$tmp/help-opts" "$tmp/man-opts"; then
		echo "options of $n: help $n (<) and the page (>) differ:"
		diff "$tmp/help-opts" "$tmp/man-opts"
		bad=1
	fi
	# the options an option table has are listed by help
	[ -s "$tmp/help-opts" ] && echo "$n" >>"$tmp/with-opts"
done
# the commands with option tables: a help that lost its list fails
for n in campaign compare size sensitivity sweep plot report debrief watch \
	reset; do
	grep -qx "$n" "$tmp/with-opts" 2>/dev/null ||
		{ echo "help $n lists no option"; bad=1; }
done
exit $bad
