#!/bin/sh
# journal-trainee.sh - a lesson with a trainee joined: the journal says
# who gave each command (instructor, or trainee N for one typed at the
# joined terminal), and it replays to its end with every event at its
# recorded time, the trainee's commands run in the trainee's view.  The
# instructor at the prompt (tmux), the trainee a batch `airstart --join'.
. "$(dirname "$0")/lib.sh"

top=$(cd "$(dirname "$0")/../.." && pwd)
ssock=$tmp/share/s.sock
J=$tmp/lesson.jnl
start_repl
wait_for 's> *$'
keys "record $J" Enter
wait_for 'recording to'
keys "exercise $top/scenarios/exercises/misfire-runup.air" Enter
wait_for 'exercise begins'
keys "share $ssock" Enter
wait_for 'a trainee joins with'
out=$(printf 'status\nstart\n' | "$airstart" --join "$ssock" 2>&1) ||
	fail "join exited $?: $out"
wait_for "share: trainee 1 ran 'start': ok"
keys 'run' Enter
wait_for 'success|failure'
out=$(printf 'stop\n' | "$airstart" --join "$ssock" 2>&1) ||
	fail "join exited $?: $out"
wait_for "share: trainee 2 ran 'stop': ok"
keys 'run' Enter 'remark stopped it in time' Enter 'purge' Enter 'run' Enter 'exercise end' Enter
wait_for '^score: '
keys 'record off' Enter
wait_for 'closed'

for want in "instructor	exercise $top/scenarios/exercises/misfire-runup.air" \
	"trainee 1	status" "trainee 1	start" "instructor	run" \
	"trainee 2	stop" "instructor	remark stopped it in time" "instructor	purge" \
	"instructor	exercise end"; do
	grep -q "^cmd	[0-9.]*	[0-9]*	[0-9.e-]*	$want\$" "$J" ||
		fail "no journal line '$want': $(grep '^cmd' "$J")"
done
[ "$(grep -c '^cmd.*	share ' "$J")" = 1 ] || fail "share is not journaled once"
# the exercise's hidden fault acted: its event is in the journal
grep -q '^event	.*	fault	' "$J" || fail "no fault event in the journal"
out=$(cd "$tmp" && "$airstart" -c "replay $J" </dev/null 2>&1)
echo "$out" | grep -Eq "^replay .*: [0-9]+ commands, [1-9][0-9]* events, every one as recorded$" ||
	fail "the lesson does not replay: $out"
# the remark is made again by the replay, at the time it was made
rec=$(cd "$tmp" && "$airstart" -q -c "replay $J; remark" </dev/null 2>&1 | grep '^remark 1 at')
echo "$rec" | grep -Eq '^remark 1 at [0-9.]+ s of start 1 \(exercise [0-9.]+ s\): stopped it in time$' ||
	fail "the replay's remark: $rec"
exit 0
