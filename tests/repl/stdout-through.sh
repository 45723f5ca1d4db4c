#!/bin/sh
# Every writer that takes a file name writes through to the session's own
# standard output when the name is /dev/stdout (or /dev/fd/1,
# /proc/self/fd/1): into a pipe (no temporary beside /proc/self/fd), and
# into a redirected file without replacing it, so what the session
# printed before and after the write stays, appended where it appends.
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-through.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
cd "$tmp" || exit 1
fail=0
no() { echo "$*"; fail=1; }

# WRITER|COMMANDS (the file name is @) |a line the output holds
cat >writers <<'W'
save|save @|^\[tank\]
trace|trace @; start; run 0.05 s; trace off|^1,0\.01,
plot|start; run 1 s; stop; plot speed --svg @|^<svg
sweep|sweep tank.pressure=20..22/2 --csv @|^tank\.pressure_bar,
report|start; run 1 s; stop; report --html @|^<!DOCTYPE html>
debrief|start; run 1 s; stop; debrief @|^airstart debrief:
W
while IFS='|' read -r w cmds want; do
	for name in /dev/stdout /dev/fd/1 /proc/self/fd/1; do
		c=$(printf '%s' "$cmds" | sed "s#@#$name#")
		# a pipe
		timeout 60 "$airstart" -q -c "echo BEFORE; $c; echo AFTER" \
			2>err | cat >pipe.out
		grep -Eq -- "$want" pipe.out ||
			no "$w $name into a pipe: no '$want': $(head -c 120 err)"
		grep -q BEFORE pipe.out && grep -q AFTER pipe.out ||
			no "$w $name into a pipe: lost the output around it"
		# a redirected file: not replaced, the lines around it stay
		echo KEEP >file.out
		timeout 60 "$airstart" -q -c "echo BEFORE; $c; echo AFTER" \
			>>file.out 2>err
		grep -Eq -- "$want" file.out ||
			no "$w $name into a file: no '$want': $(head -c 120 err)"
		[ "$(head -n 1 file.out)" = KEEP ] ||
			no "$w $name appended to a file: the file's old line is gone"
		grep -q BEFORE file.out && [ "$(tail -n 1 file.out)" = AFTER ] ||
			no "$w $name into a file: lost the output around it"
		timeout 60 "$airstart" -q -c "echo BEFORE; $c; echo AFTER" \
			>file.out 2>err
		[ "$(head -n 1 file.out)" = BEFORE ] &&
			[ "$(tail -n 1 file.out)" = AFTER ] ||
			no "$w $name into a truncated file: lost the output around it"
		ls file.out.tmp.* >/dev/null 2>&1 && no "$w $name: a temporary left"
	done
done <writers
# standard error too: the scenario on fd 2, nothing on fd 1
timeout 30 "$airstart" -q -c 'save /dev/stderr' >out 2>err.out
grep -q '^\[tank\]' err.out || no "save /dev/stderr: no scenario on standard error"
[ -s out ] && no "save /dev/stderr: wrote to standard output"
exit $fail
