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
echo "layering: ok"
