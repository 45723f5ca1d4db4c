/*
 * test_share_uid.c - a trainee joins only a session of its own user: the
 * uid the kernel gives for the other end of a connected socket
 * (share_peer_uid, the one check both ends make) is ours on a socket
 * pair and unknown on a descriptor that is not a socket; the trainee's
 * decision (share_same_user) takes the same uid and refuses any other,
 * or an unknown one, naming both uids.  A real server of another user is
 * refused in tests/repl/share-race.sh when the tests run as root.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <sys/socket.h>
#include <unistd.h>

#include "cli/share_client.h"

static void
test_peer_uid_of_a_pair(void **state)
{
	int sv[2];

	(void)state;
	assert_int_equal(socketpair(AF_UNIX, SOCK_STREAM, 0, sv), 0);
	assert_int_equal(share_peer_uid(sv[0]), (long)geteuid());
	assert_int_equal(share_peer_uid(sv[1]), (long)geteuid());
	close(sv[0]);
	close(sv[1]);
}

static void
test_peer_uid_unknown(void **state)
{
	int p[2];

	(void)state;
	assert_int_equal(pipe(p), 0);
	assert_int_equal(share_peer_uid(p[0]), -1);   /* not a socket */
	close(p[0]);
	close(p[1]);
	assert_int_equal(share_peer_uid(-1), -1);
}

static void
test_same_user_taken(void **state)
{
	char err[256] = "";

	(void)state;
	assert_int_equal(share_same_user(1000, 1000, "/x/s.sock", err,
	                                 sizeof err), 0);
	assert_string_equal(err, "");
	assert_int_equal(share_same_user(0, 0, "/x/s.sock", err, sizeof err), 0);
}

static void
test_other_user_refused(void **state)
{
	char err[256];

	(void)state;
	assert_int_equal(share_same_user(65534, 1000, "/x/s.sock", err,
	                                 sizeof err), -1);
	assert_non_null(strstr(err, "join: refused: the session at '/x/s.sock' "
	                       "belongs to uid 65534, not to you (uid 1000)"));
	/* root is no exception either way: the server refuses a root
	 * trainee of another user's session, and root is refused a user's */
	assert_int_equal(share_same_user(0, 1000, "/x/s.sock", err, sizeof err),
	                 -1);
	assert_int_equal(share_same_user(1000, 0, "/x/s.sock", err, sizeof err),
	                 -1);
	errno = ENOTSOCK;
	assert_int_equal(share_same_user(-1, 1000, "/x/s.sock", err, sizeof err),
	                 -1);
	assert_non_null(strstr(err, "cannot tell whose session '/x/s.sock' is"));
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_peer_uid_of_a_pair),
		cmocka_unit_test(test_peer_uid_unknown),
		cmocka_unit_test(test_same_user_taken),
		cmocka_unit_test(test_other_user_refused),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
