#!/bin/sh
# Check that the Debian packages airstart builds and tests with are present.
# As root it installs the missing ones with apt-get; otherwise it prints the
# exact command to run and fails.
# Usage: sh tools/deps.sh PACKAGE...
if ! command -v dpkg-query >/dev/null 2>&1; then
	echo "deps: dpkg-query not found: this is not a Debian system; install" \
		"the packages that give pkg-config these Debian ones: $*" >&2
	exit 1
fi
missing=""
for pkg in "$@"; do
	dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" ||
		missing="$missing $pkg"
done
[ -z "$missing" ] && exit 0
if [ "$(id -u)" = 0 ]; then
	echo "deps: installing$missing"
	if ! apt-get update -qq ||
		! DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $missing; then
		echo "deps: apt-get could not install$missing" >&2
		exit 1
	fi
	exit 0
fi
echo "deps: missing Debian packages:$missing" >&2
echo "deps: run: sudo apt-get install -y$missing" >&2
exit 1
