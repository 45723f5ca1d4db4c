#!/bin/sh
# Check that the Debian packages airstart builds and tests with are present.
# As root it installs the missing ones with apt-get; otherwise it prints the
# exact command to run and fails.
missing=""
for pkg in "$@"; do
	dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" ||
		missing="$missing $pkg"
done
[ -z "$missing" ] && exit 0
if [ "$(id -u)" = 0 ]; then
	echo "deps: installing$missing"
	apt-get update -qq || exit 1
	DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $missing || exit 1
	exit 0
fi
echo "deps: missing Debian packages:$missing" >&2
echo "deps: run: sudo apt-get install -y$missing" >&2
exit 1
