#!/bin/sh
# The fuzz targets' seed corpora, from the files the project ships and
# tests with, into OUT/NAME/ (libFuzzer adds what it finds there too):
#   scenario   the scenario files, alone and as base chains in the
#              target's parts (a.ini %% b.ini ... %% e.csv: fuzz_scenario.c)
#   catalogue  the catalogue CSV files
#   units      values of each quantity (a quantity byte, a unit byte, text)
#   cmdline    each command line of the shipped and tested scripts
#   script     the shipped and tested scripts whole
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
	snap)
		# snapshot files the real binary writes now (an image is good
		# only for the build that wrote it: none is kept as a seed),
		# each as it is and after a mode byte 1 (fuzz_snap.c: sums
		# made good after the change)
		a=$top/build/airstart
		[ -x "$a" ] || env -u MAKEFLAGS -u MFLAGS -u MAKELEVEL \
			make -C "$top" FUZZ= -j2 all >/dev/null
		w=$(mktemp -d)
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
