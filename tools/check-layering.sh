#!/bin/sh
# The engine library (src/model, src/control, src/sim) must not include
# curses or libedit, print to the terminal or end the process: front ends
# decide where messages go.  Prints each offending line and fails.
bad=$(grep -nE '#include *<(n?curses|ncursesw/|histedit|editline|readline)|[^a-z_](printf|puts|putchar|perror|exit|abort)[ ]*\(|(stdout|stderr)' \
	src/model/*.c src/model/*.h src/control/*.c src/control/*.h src/sim/*.c src/sim/*.h 2>/dev/null |
	grep -vE 'snprintf|vsnprintf|fprintf *\( *(fp|f|out|file)[,)]')
if [ -n "$bad" ]; then
	echo "layering: the engine library must not print, exit or use the terminal:" >&2
	echo "$bad" >&2
	exit 1
fi
# The plotting library takes numbers and gives text: no engine, front
# end or terminal headers, no printing of its own.
bad=$(grep -nE '#include *"(airstart|sim|model|control|cli|tui)/|#include *<(n?curses|ncursesw/|histedit|editline)|[^a-z_](printf|puts|putchar|perror|exit|abort)[ ]*\(|(stdout|stderr)' \
	src/plot/*.c src/plot/*.h 2>/dev/null | grep -vE 'snprintf|fprintf *\( *fp[,)]')
if [ -n "$bad" ]; then
	echo "layering: the plotting library must not use the engine, print or use the terminal:" >&2
	echo "$bad" >&2
	exit 1
fi
# The command language (src/cli, and the fuzz targets that link it alone)
# never names the dashboard: no tui header, no tui_ identifier, no curses.
# The front end hands the dashboard in as operations (cli/front.h), so the
# unit tests and fuzz targets link src/cli without src/tui.
bad=$(grep -nE '#include *"tui/|#include *<(n?curses|ncursesw/)|[^A-Za-z_]tui_[a-z_]+' \
	src/cli/*.c src/cli/*.h fuzz/*.c fuzz/*.h 2>/dev/null)
if [ -n "$bad" ]; then
	echo "layering: the command language must not name the dashboard or curses:" >&2
	echo "$bad" >&2
	exit 1
fi
# The view layer (src/view) is what both the trainee server (src/cli) and
# the dashboard (src/tui) read: no curses, and nothing above it.
bad=$(grep -nE '#include *"(tui|cli)/|#include *<(n?curses|ncursesw/|term\.h)' \
	src/view/*.c src/view/*.h 2>/dev/null)
if [ -n "$bad" ]; then
	echo "layering: the view layer must not use curses, the dashboard or the command language:" >&2
	echo "$bad" >&2
	exit 1
fi
echo "layering: ok"
