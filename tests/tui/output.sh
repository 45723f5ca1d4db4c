#!/bin/sh
# output.sh - the dashboard's output pane at 80x24 (issue 17): an answer
# longer than the pane scrolls (Up Down PgUp PgDn Home End, shown in the
# `?' help) so its top can be read, and a line longer than the screen is
# wrapped in the pane, not cut.
# Usage: sh tests/tui/output.sh BUILD/airstart
airstart=$1
. "$(dirname "$0")/lib.sh"

S=out
# rows: the pane's "rows A-B of N"
rows() { tui_cap $S | grep -oE 'rows [0-9]+-[0-9]+ of [0-9]+' | head -1; }

r=ok
tui_open $S 80 24 "$airstart --dashboard"
tui_wait $S 's start  \? keys' || r=fail
first=$("$airstart" -q -c 'show tank' | head -1 | cut -c1-30)
tmx send-keys -t $S ':'
tmx send-keys -t $S 'show tank' Enter
tui_wait $S '^OUTPUT .*rows [0-9]+-[0-9]+ of [0-9]+' || r=fail
end=$(rows)
set -- $(echo "$end" | tr -c '0-9\n' ' ')
[ "$2" = "$3" ] && [ "$1" -gt 1 ] || { r=fail; echo "    at first: $end" >&2; }
tui_cap $S | grep -qF -- "$first" && { r=fail; echo "    the top shows at once?" >&2; }
tmx send-keys -t $S PPage
sleep 0.3
up=$(rows)
tmx send-keys -t $S Home
tui_wait $S 'rows 1-' || r=fail
tui_cap $S | grep -qF -- "$first" || { r=fail; echo "    Home: no '$first'" >&2; }
tmx send-keys -t $S End
tui_wait $S "$end" || r=fail
tui_check $r "a long answer scrolls back to its top ($end; PgUp $up)"

r=ok
tmx send-keys -t $S Escape
long=someverylongmodenamethatdoesnotexistatallnotevenclose
tmx send-keys -t $S ':'
tmx send-keys -t $S "set control.mode $long" Enter
tui_wait $S 'whole answer is above' || r=fail
# the error's words, joined again from the pane's rows (blanks aside:
# the pane's copy drops a row's trailing blank)
want=$("$airstart" -q -c "set control.mode $long" 2>&1 | sed 's/^-c:1: //' |
	tr -d ' ')
got=$(tui_cap $S | sed -n '/^OUTPUT/,/whole answer/p' | sed '1d;$d' |
	tr -d ' \n')
case "$got" in
*"$want"*) ;;
*) r=fail; echo "    want '$want'" >&2; echo "    got  '$got'" >&2 ;;
esac
tui_check $r "a long error line is wrapped in the pane, not cut"

r=ok
tmx send-keys -t $S Escape '?' '?' '?' '?'
tui_wait $S 'PgUp PgDn' || r=fail
tui_check $r "the ? help shows the pane's scroll keys"
exit $tui_fail
