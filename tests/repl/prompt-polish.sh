#!/bin/sh
# At the prompt: `set' says what the value became, in the display unit and
# to the parameter's precision, and what it was (scripts and -q say
# nothing: see the transcripts in tests/scripts); `show' rounds a value
# converted from another unit; Tab completes a file name on the second
# line as on the first (libedit's buffer still holds the first line).
. "$(dirname "$0")/lib.sh"

mkdir -p "$tmp/w/lessons"
: >"$tmp/w/lessons/start-drill.air"
start_repl
wait_for 'READY 0\.0s> *$'

# 435 psi x 0.0689476 bar/psi = 29.9922 bar
keys 'set tank.pressure 435 psi' Enter
wait_for '^tank\.pressure = 29\.9922 bar \(was 24\.9 bar\)$'
# 9 rad/s x 30 / pi = 85.9437 rpm
keys 'set fuel.on_speed 9 rad/s' Enter
wait_for '^fuel\.on_speed = 85\.9437 rpm \(was 80\.0231 rpm\)$'
keys 'show fuel.on_speed' Enter
wait_for '^fuel\.on_speed +85\.9437 rpm +default 80\.0231 rpm'
keys 'set fuel.on_speed 80 rpm' Enter
wait_for '^fuel\.on_speed = 80 rpm \(was 85\.9437 rpm\)$'
screen | grep -q '80\.0231053\|85\.943669' && fail "a value shown with every digit"

# a long first line, then Tab on a shorter second one: the word is only
# what is before the cursor
keys "echo $tmp/w/lessons/start-drill.air-is-the-file-for-this-test" Enter
wait_for 'start-drill\.air-is-the-file-for-this-test$'
keys "source $tmp/w/less" Tab
wait_for '> source .*/w/lessons/ *$'
keys 'start' Tab
wait_for '> source .*/w/lessons/start-drill\.air *$'
keys Enter
wait_for 'READY 0\.0s> *$'
exit 0
