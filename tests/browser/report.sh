#!/bin/sh
# report.sh AIRSTART - the HTML report opened in a real browser: headless
# Chromium (Debian's package) at 1280 x 900 px loads a page of a session
# that ran every study (a start, compare of designs, campaign, sweep, size,
# sensitivity, an ensemble) and must show no console message (the page
# has no script; a console line is the browser's complaint: an SVG it
# could not read, an error), every <svg> and <img> laid out at a non-zero
# size, no horizontal scroll at 1280 px (the scrolling element no wider
# than the window) and nothing past the page's right margin (a table that
# runs off beside the headings).  Its screenshots stay beside the binary,
# in the build folder, for a person to look at: report-1280.png (the
# first screen) and report-1280-full.png (the whole page).
# Without chromium: skipped (exit 77), but under CI=true a failure.
airstart=${1:-$airstart}
[ -x "$airstart" ] || { echo "usage: report.sh AIRSTART"; exit 2; }
build=$(cd "$(dirname "$airstart")" && pwd)
airstart=$build/$(basename "$airstart")
if ! command -v chromium >/dev/null 2>&1; then
	echo "chromium not installed (make test-browser installs it)"
	[ "${CI:-}" = true ] && exit 1
	exit 77
fi
command -v python3 >/dev/null 2>&1 || { echo "python3 not installed"; exit 77; }
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-browser.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
cd "$tmp" || exit 1
export LC_ALL=C SOURCE_DATE_EPOCH=1798156800

printf '[tank]\nvolume = 1.0\n' >A.ini
printf '[tank]\nvolume = 1.5\n[pipe]\ndiameter = 50\n' >B.ini
# the campaign's last start stalls, with a long reason
sess="start; run; sweep tank.pressure=12..30/4; size 6 --from 30 bar
sensitivity air_used_kg; campaign --ensemble 4; compare A.ini B.ini
set interlock.low_air off; campaign; report --html r.html"
"$airstart" -q -c "$sess" >out 2>err || { echo "session:"; cat err; exit 1; }
nsvg=$(grep -c '<svg' r.html)
[ "$nsvg" -ge 5 ] || { echo "only $nsvg plots in the page"; exit 1; }

# the page with a probe: errors collected before anything else runs, and
# after the load what the browser laid out, written into the DOM that
# --dump-dom prints
python3 "$here/page_probe.py" probe r.html >probed.html || exit 1
url=file://$tmp/probed.html
timeout 60 chromium --headless --no-sandbox --disable-gpu --no-first-run \
	--window-size=1280,900 --enable-logging=stderr --v=0 \
	--virtual-time-budget=5000 --dump-dom "$url" >dom.html 2>log ||
	{ echo "chromium --dump-dom failed:"; tail -n 20 log; exit 1; }
python3 "$here/page_probe.py" verdict dom.html log 1280 "$nsvg" || exit 1

# the screenshots, of the page as it is (no probe): the first screen, and
# the whole page at the height the probe measured
height=$(sed -n 's/.*"height": *\([0-9]*\).*/\1/p' dom.html | head -n 1)
for shot in "report-1280.png 1280,900" "report-1280-full.png 1280,${height:-900}"; do
	set -- $shot
	rm -f "$build/$1"
	timeout 60 chromium --headless --no-sandbox --disable-gpu --no-first-run \
		--hide-scrollbars --window-size="$2" --screenshot="$build/$1" \
		"file://$tmp/r.html" >/dev/null 2>shot.log
	[ -s "$build/$1" ] || { echo "no screenshot $1:"; tail -n 20 shot.log; exit 1; }
done
echo "ok: $nsvg figures laid out, no console message, no scroll at 1280 px; $build/report-1280.png"
exit 0
