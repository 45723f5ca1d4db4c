#!/bin/sh
# The fuzz targets' seed corpora, from the files the project ships and
# tests with, into OUT/NAME/ (libFuzzer adds what it finds there too):
#   scenario   the scenario files, alone and as base chains in the
#              target's parts (a.ini %% b.ini ... %% e.csv: fuzz_scenario.c)
#   catalogue  the catalogue CSV files
#   units      values of each quantity (a quantity byte, a unit byte, text)
#   cmdline    each command line of the shipped and tested scripts
#   script     the shipped and tested scripts whole
#   frame      the streams a real shared session sends a trainee (recorded
#              by BUILD/fuzz/gen-frames, beside OUT), and the crafted ones
#   share_line a trainee's lines: the tests', a control room's commands
#   journal    journals `record' writes (build/airstart, made now: never
#              stale), version 2 and as version 1
#   shard      shard files of `sweep --shard 1/2' and 2/2, split at %%
#   exercise   the shipped exercises
#   snap       snapshot files build/airstart writes (fresh, started,
#              an exercise, two receivers, faults): fuzz_snap.c
# and for every target its kept findings, tests/fuzz-regress/NAME/.
# OUT/NAME is made afresh: every run starts from these seeds, so a short
# run stays short (libFuzzer runs its whole corpus before the clock starts,
# and the script target does a few inputs a second).
# Usage: sh tools/fuzz-corpus.sh OUT NAME...
set -eu
top=$(cd "$(dirname "$0")/.." && pwd)
out=$1
shift
cat=$top/scenarios/starter-catalogue.csv
ini=$top/scenarios/c26-33l9.ini
scripts=$(find "$top/scenarios" "$top/tests/scripts" -name '*.air' | sort)

# seed DIR NAME: stdin into DIR/NAME
seed() { cat >"$1/$2"; }

# real files: the program writes them, from this tree, in a scratch folder
bin=$top/build/airstart
real() {
	if [ ! -x "$bin" ]; then
		# not the fuzz build's flags: a plain build of the program
		env -u MAKEFLAGS -u MFLAGS -u MAKELEVEL make -C "$top" -j2 build/airstart >&2 ||
			{ echo "fuzz-corpus: cannot build $bin" >&2; exit 2; }
	fi
	scratch=$(mktemp -d "${TMPDIR:-/tmp}/airstart-corpus.XXXXXX")
}
# journal NAME COMMANDS: the journal `record j.txt; COMMANDS; record off'
journal() {
	rm -f "$scratch"/j.txt "$scratch"/j.txt.snap
	(cd "$scratch" && "$bin" -q -k -c "record j.txt; $2; record off" >/dev/null 2>&1) || :
	seed "$d" "$1" <"$scratch/j.txt"
}

for name; do
	d=$out/$name
	rm -rf "$d"
	mkdir -p "$d"
	case $name in
	scenario)
		for f in $(find "$top/scenarios" "$top/tests" -name '*.ini' | sort); do
			seed "$d" "ini-$(basename "$f")" <"$f"
		done
		# a.ini -> b.ini -> the built-in one, with its own catalogue
		printf 'base = b.ini\nname = chain\n[tank]\npressure = 20 bar\n%%%%\nbase = c26-33l9.ini\n[engine]\ninertia = 900 kgm2\n%%%%\n%%%%\n%%%%\n' |
			cat - "$cat" | seed "$d" chain-3
		printf '[starter]\ncatalogue = e.csv\n[faults]\n1 = misfire 2 at 1 s\n%%%%\n%%%%\n%%%%\n%%%%\n' |
			cat - "$cat" | seed "$d" own-catalogue
		printf 'base = b.ini\n%%%%\nbase = a.ini\n' | seed "$d" cycle
		cat "$ini" | seed "$d" nominal-copy
		;;
	catalogue)
		for f in $(find "$top/scenarios" "$top/tests" -name '*.csv' | sort); do
			grep -q '^speed_rpm,pressure_bar' "$f" &&
				seed "$d" "csv-$(basename "$f")" <"$f"
		done
		;;
	units)
		i=0
		# quantity byte (octal: as_quantity's order, params.h), unit byte
		for v in '\002\000 24.9 bar' '\002\001 435 psi' '\003\000 1.2 bara' \
			'\005\001 1500 l' '\006\000 80 rpm' '\006\001 8.38 rad/s' \
			'\007\000 40 deg' '\010\001 300 ms' '\011\000 420 kgm2' \
			'\014\001 -5 degC' '\015\002 36 mm' '\026\000 12 %%' \
			'\001\000 9' '\000\000 1.5e-3' '\020\000 50 MJ/kg' \
			'\031\000 3.5 m3/min' '\004\003 2 bar/min'; do
			i=$((i + 1))
			printf "$v" | seed "$d" "value-$i"
		done
		;;
	cmdline)
		i=0
		# shellcheck disable=SC2086
		cat $scripts | sed 's/^[ \t]*//' | grep -av '^#' | grep -av '^$' |
			sort -u | while IFS= read -r line; do
			i=$((i + 1))
			printf '%s' "$line" | seed "$d" "line-$i"
		done
		;;
	script)
		for f in $scripts; do
			seed "$d" "air-$(basename "$(dirname "$f")")-$(basename "$f")" <"$f"
		done
		;;
	frame)
		"$(dirname "$out")/fuzz/gen-frames" "$d"
		# its messages are seeds one by one (real-msg-*): the whole
		# start's stream, ten times a frame, would slow every input
		rm -f "$d/real-start"
		;;
	share_line)
		i=0
		for v in '#panel\nstatus\nstart\nstop\n' 'ack all\nshutdown\n' \
			'shutdown reset\ninterlocks\nalarms\nscore\n' \
			'inject misfire 3\nset tank.pressure 10 bar\nview instructor\n' \
			'st\nevents\nquit\nstart; stop\n' 'status \\\n\033]0;x\007\n' \
			'#panel\nstart\npurge\nair\nstatus\nstop\nack\n' 'start\nstatus'; do
			i=$((i + 1))
			printf "$v" | seed "$d" "lines-$i"
		done
		# the trainees' lines of the share tests
		grep -ah "printf '.*' *|$" "$top"/tests/repl/share*.sh |
			sed "s/.*printf '\(.*\)' *|$/\1/" | while IFS= read -r v; do
			i=$((i + 1))
			printf "$v" | seed "$d" "test-$i"
		done
		;;
	journal)
		real
		journal start-run 'start; run 1 s'
		journal reco-off 'start; run 2 s; reco off'
		journal faults 'inject misfire 1,4 on ignition; inject friction all 1.5 at 1 s; start; run 3 s; faults; clear all'
		journal stop-again 'start; run 1 s; stop; run 1 s; start; run 0.5 s'
		journal exercise "exercise $top/scenarios/exercises/misfire-runup.air; turning-gear disengage; start; run 2 s; score"
		journal settings 'set tank.pressure 20 bar; status; start; run until 1.5 s'
		# as version 1 (no BY field), and a trainee's command
		sed -e '1s/ 2$/ 1/' -e 's/^\(cmd	[^	]*	[^	]*	[^	]*\)	instructor	/\1	/' \
			"$d/start-run" | seed "$d" version-1
		sed 's/	instructor	faults$/	trainee 1	faults/' "$d/faults" | seed "$d" trainee
		rm -rf "$scratch"
		;;
	shard)
		real
		i=0
		for sw in 'tank.pressure=18..30/3 --starts 2 --seed 11' \
			'tank.pressure=18..30/3 engine.crank_angle=uniform(0,720) --starts 2 --seed 3' \
			'tank.pressure=15,30 --starts 2 --campaign --max 3'; do
			i=$((i + 1))
			for k in 1 2; do
				(cd "$scratch" && "$bin" -q -c "sweep $sw --shard $k/2 --csv s$k.csv" >/dev/null 2>&1) || :
			done
			{ cat "$scratch/s1.csv.shard"; echo '%%'; cat "$scratch/s2.csv.shard"; } |
				seed "$d" "two-$i"
			seed "$d" "half-$i" <"$scratch/s1.csv.shard"
			rm -f "$scratch"/s*.csv*
		done
		rm -rf "$scratch"
		;;
	exercise)
		for f in "$top"/scenarios/exercises/*.air; do
			seed "$d" "air-$(basename "$f")" <"$f"
		done
		;;
	snap)
		# snapshot files the real binary writes now (an image is good
		# only for the build that wrote it: none is kept as a seed),
		# each as it is and after a mode byte 1 (fuzz_snap.c: sums
		# made good after the change)
		real
		a=$bin
		w=$scratch
		ex=$top/scenarios/exercises/misfire-runup.air
		i=0
		for c in '' 'start; run 2 s' "exercise $ex; start; run 2 s" \
			'set tank.count 2; receiver 2; compressor on; start; run 3 s' \
			'inject leak 0.01 kg/s; inject misfire 2 at 1 s; inject friction static 2 when speed > 50 rpm; inject starter-wear 0.8 on fuel-on; start; run 3 s' \
			'set control.mode pid; start; run 3 s' 'start; run; stop; run 2 s'; do
			i=$((i + 1))
			(cd "$w" && "$a" -q -c "$c${c:+; }snapshot a; snapshot save a s.snap" \
				>/dev/null 2>&1) || true
			[ -s "$w/s.snap" ] || continue
			seed "$d" "file-$i" <"$w/s.snap"
			{ printf '\001'; cat "$w/s.snap"; } | seed "$d" "fixed-$i"
			rm -f "$w/s.snap"
		done
		rm -rf "$w"
		;;
	*)
		echo "fuzz-corpus: no target $name" >&2
		exit 2
		;;
	esac
	if [ -d "$top/tests/fuzz-regress/$name" ]; then
		for f in "$top/tests/fuzz-regress/$name"/*; do
			[ -f "$f" ] && seed "$d" "regress-$(basename "$f")" <"$f"
		done
	fi
done
exit 0
