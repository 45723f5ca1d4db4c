#!/bin/sh
# plant-faults.sh - the fault menu's clear on a plant acts on the chosen
# engine only, as its other keys do: with misfires prepared on G1 and G2
# and receiver R1 isolated, G2's panel's f c clears G2's two faults (the
# REPL's `clear ID' for each, journaled) and keeps G1's and R1's; f C then
# clears every fault of the plant (`clear all', journaled).
# Usage: sh tests/tui/plant-faults.sh BUILD/airstart
airstart=$1
. "$(dirname "$0")/lib.sh"

top=$(cd "$(dirname "$0")/../.." && pwd)
G=$top/scenarios/plants/gensets-4.ini
J=$tui_home/pf.journal
# the REPL's `faults' in the pane, by the `:' line
faults() {
	tmx send-keys -t pf : faults Enter
	tui_wait pf "faults: [0-9]+ lines of output above|^no faults$" || return 1
	tui_cap pf >"$tui_home/$1"
	tmx send-keys -t pf Space
}

r=ok
tui_open pf 80 24 "$airstart" || r=fail
tui_wait pf 's> *$' || r=fail
tmx send-keys -t pf "plant $G" Enter "record $J" Enter \
	"inject misfire 3 engine G1" Enter "inject misfire 2 engine G2" Enter \
	"inject misfire 4 engine G2" Enter "inject receiver R1 isolated" Enter \
	watch Enter
tui_wait pf 'AIRSTART PLANT' || r=fail
tmx send-keys -t pf 2
tui_wait pf '^ AIRSTART G2 genset' || r=fail
tmx send-keys -t pf f
tui_wait pf 'c its C all|c clear its  C the plant' || { r=fail; say "the menu does not say c and C"; }
tmx send-keys -t pf c
tui_wait pf 'G2: 2 faults cleared; the other engines' || r=fail
faults f1.txt || r=fail
grep -qE '^G2 +#' "$tui_home/f1.txt" && { r=fail; say "G2's faults left"; }
grep -qE '^G1 +#1 +prepared +misfire 3' "$tui_home/f1.txt" || { r=fail; say "G1's misfire cleared with G2's"; }
grep -qE '^R1 +#4 +active +isolated' "$tui_home/f1.txt" || { r=fail; say "R1's fault cleared with G2's"; }
tui_check $r "f c on G2's panel clears G2's faults only; G1's and R1's stay"

r=ok
tmx send-keys -t pf f C
tui_wait pf 'every fault of the plant cleared' || r=fail
faults f2.txt || r=fail
grep -q '^no faults' "$tui_home/f2.txt" || { r=fail; say "faults left after f C"; }
# again: nothing of G2's to clear, said so
tmx send-keys -t pf f c
tui_wait pf 'G2: no fault to clear' || r=fail
tmx send-keys -t pf q
tui_wait pf 's> *$' || r=fail
tmx send-keys -t pf 'record off' Enter
tui_wait pf 'closed' || r=fail
for c in 'clear 2' 'clear 3' 'clear all'; do
	grep -q "	$c\$" "$J" || { r=fail; say "journal has no '$c'"; }
done
grep -q '	clear 1$' "$J" && { r=fail; say "G1's fault cleared by f c"; }
tui_check $r "f C clears every fault of the plant; f c and f C are journaled as the REPL's clear"
tmx kill-session -t pf 2>/dev/null
exit $tui_fail
