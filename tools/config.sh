#!/bin/sh
# Writes the compiler and linker flags of the libraries airstart links, as
# make variables, from pkg-config.  The Makefile includes the result
# (BUILD/config.mk) and writes it only after `make deps', so that on a
# fresh machine pkg-config is asked after the packages are installed, not
# when make first reads the Makefile.  A module pkg-config does not know
# is listed in CONFIG_MISSING_PC, with its Debian package in
# CONFIG_MISSING_DEB, for the Makefile to stop on: an empty flag would only
# show up later as a link error.
# Usage: sh tools/config.sh PKG_CONFIG > BUILD/config.mk
pc=${1:-pkg-config}
missing_pc=""
missing_deb=""

echo "# written by tools/config.sh from $pc; make writes it again when the"
echo "# Makefile changes, or delete it"
if ! command -v "${pc%% *}" >/dev/null 2>&1; then
	echo "CONFIG_MISSING_PC := $pc"
	echo "CONFIG_MISSING_DEB := pkg-config"
	exit 0
fi

# flag VAR OPTION MODULE DEBIAN-PACKAGE
flag() {
	if out=$($pc "$2" "$3" 2>/dev/null); then
		echo "$1 := $out"
		return
	fi
	echo "$1 :="
	case " $missing_pc " in
	*" $3 "*) ;;
	*) missing_pc="$missing_pc $3"; missing_deb="$missing_deb $4" ;;
	esac
}

# the engine library: scenario files
flag LIB_CFLAGS --cflags inih libinih-dev
flag LIB_LIBS --libs inih libinih-dev
# the unit tests
flag TEST_CFLAGS --cflags cmocka libcmocka-dev
flag TEST_LIBS --libs cmocka libcmocka-dev
# the front end's line editor and the dashboard; -I only, as their
# -D_XOPEN_SOURCE=600 would clash with our 700
flag APP_CFLAGS --cflags-only-I libedit libedit-dev
flag APP_LIBS --libs libedit libedit-dev
flag TUI_CFLAGS --cflags-only-I ncursesw libncurses-dev
flag TUI_LIBS --libs ncursesw libncurses-dev

# `plot --png/--pdf': the SVG rendered by librsvg onto cairo
flag RSVG_CFLAGS --cflags librsvg-2.0 librsvg2-dev
flag RSVG_LIBS --libs librsvg-2.0 librsvg2-dev

echo "CONFIG_MISSING_PC :=$missing_pc"
echo "CONFIG_MISSING_DEB :=$missing_deb"
