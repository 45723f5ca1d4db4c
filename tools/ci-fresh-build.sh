#!/bin/sh
# CI: the first build on a fresh Debian machine, simulated.  The packages
# here are installed already and must stay so (others build on this
# machine), so their absence is simulated by fakes first on PATH:
#   dpkg-query  reports every package missing until "apt-get install" ran,
#   apt-get     only notes the install (runs only when id -u says root),
#   pkg-config  answers nothing, and fails, until "apt-get install" ran,
#               and fails for any module listed in $state/refuse,
#   id          id -u answers the uid in $state/uid.
# Each case runs in a fresh copy of the source tree with no build folder.
# Prints "ok fresh: ..." or "FAIL fresh: ..." per check; exits 1 on failure.
# Usage: sh tools/ci-fresh-build.sh [MAKE-OPTIONS...]   e.g. WERROR=1
top=$(cd "$(dirname "$0")/.." && pwd) || exit 2
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-fresh.XXXXXX") || exit 2
trap 'rm -rf "$tmp"' EXIT INT TERM
unset MAKEFLAGS MAKELEVEL MFLAGS PKG_CONFIG
# the options for every make below (variable settings: no spaces in them)
mkopts=$*
state=$tmp/state
bin=$tmp/bin
mkdir -p "$state" "$bin"
bad=0

fake() {
	printf '#!/bin/sh\n%s\n' "$2" >"$bin/$1"
	chmod +x "$bin/$1"
}
for tool in pkg-config dpkg-query id; do
	command -v $tool >/dev/null 2>&1 || {
		echo "FAIL fresh: $tool is not installed, nothing to wrap"
		exit 1
	}
done
fake pkg-config "[ -e '$state/installed' ] || exit 1
for a; do grep -qxF -- \"\$a\" '$state/refuse' 2>/dev/null && exit 1; done
exec '$(command -v pkg-config)' \"\$@\""
fake dpkg-query "[ -e '$state/installed' ] && exec '$(command -v dpkg-query)' \"\$@\"
echo \"dpkg-query: no packages found matching \$*\" >&2
exit 1"
fake apt-get "echo \"\$*\" >>'$state/apt.log'
case \" \$* \" in *' install '*) : >'$state/installed' ;; esac
exit 0"
fake id "[ \"\$1\" = -u ] && exec cat '$state/uid'
exec '$(command -v id)' \"\$@\""

# fresh NAME: a copy of the source tree, without build output, in $tmp/NAME
fresh() {
	mkdir "$tmp/$1" &&
		(cd "$top" && tar -cf - --exclude=./build --exclude=./build-san \
			--exclude=./build-fuzz --exclude=./build-clang \
			--exclude=./.git .) |
		(cd "$tmp/$1" && tar -xf -)
}

# check WHAT COMMAND...: report ok when COMMAND succeeds, else FAIL with
# the last make's output, less its compile lines and passing tests (CI
# shows only part of a long output: the failure must be in that part)
check() {
	what=$1
	shift
	if "$@"; then
		echo "ok fresh: $what"
	else
		echo "FAIL fresh: $what"
		grep -v -e '^ok ' -e '^cc ' -e '^ar ' "$tmp/log" | sed 's/^/    /'
		bad=1
	fi
}

# mk DIR ARGS...: make in DIR with the fakes first on PATH, output in $tmp/log
mk() {
	d=$1
	shift
	# shellcheck disable=SC2086
	(cd "$tmp/$d" && PATH=$bin:$PATH make $mkopts "$@") >"$tmp/log" 2>&1
}

no_objects() {
	[ -z "$(find "$tmp/$1" -name '*.o' 2>/dev/null)" ] &&
		[ ! -e "$tmp/$1/build/config.mk" ]
}

# the Makefile's DEB_PACKAGES, in its order
all_pkgs="build-essential pkg-config libinih-dev libcmocka-dev libedit-dev libncurses-dev mandoc tmux libxml2-utils python3 librsvg2-dev"
line="sudo apt-get install -y $all_pkgs"

# 1. Not root, nothing installed: deps prints the exact apt-get line and
# fails; so does the first `make test', before compiling anything.
rm -f "$state/installed" "$state/refuse" "$state/apt.log"
echo 1000 >"$state/uid"
fresh user
check "make deps as a user fails" eval '! mk user deps'
check "make deps as a user prints: $line" grep -qxF "deps: run: $line" "$tmp/log"
check "make -j2 test as a user fails" eval '! mk user -j2 test'
check "make -j2 test as a user prints the same line" grep -qxF "deps: run: $line" "$tmp/log"
check "make -j2 test as a user compiles nothing" no_objects user
check "make clean works before the packages are there" mk user clean

# 2. The packages are there but pkg-config does not know inih: make stops
# with an error naming it and its package, and asks again next time.
: >"$state/installed"
echo inih >"$state/refuse"
fresh nopc
check "make without inih's pkg-config file fails" eval '! mk nopc -j2'
check "make without inih's pkg-config file names it and the apt-get line" \
	grep -qF "pkg-config finds no inih; install with: sudo apt-get install -y libinih-dev" "$tmp/log"
check "make without inih's pkg-config file compiles nothing" no_objects nopc
# ... then, once it is there, the first `make run' writes the flags again,
# builds and starts the program (which ends at the end of its input)
rm -f "$state/refuse"
check "once it is there, the first make -j2 run works" eval 'mk nopc -j2 run </dev/null'
check "make run started the program it built" grep -qx './build/airstart' "$tmp/log"
check "build/config.mk links inih" grep -q '^LIB_LIBS := .*-linih' "$tmp/nopc/build/config.mk"

# 3. Root, nothing installed: the first `make -j2 test' installs the
# packages and passes.
rm -f "$state/installed" "$state/apt.log"
echo 0 >"$state/uid"
fresh root
check "the first make -j2 test as root passes" mk root -j2 test
check "the first make -j2 test as root installed: $all_pkgs" \
	grep -qx "install -y -qq $all_pkgs" "$state/apt.log"
check "the suite ran and nothing failed" grep -qE '^[1-9][0-9]* passed, 0 failed$' "$tmp/log"
exit $bad
