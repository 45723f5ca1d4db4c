/*
 * test_image_members.c - every member of struct as_sim has its check in
 * image_check.c: the list of members checked there covers the struct end
 * to end, leaving no gap wider than alignment padding, so a member added
 * to engine_impl.h without a check (and without its line in the list)
 * fails here.
 */
#include "testutil.h"

#include <stddef.h>

#include "sim/engine_impl.h"
#include "sim/image_check.h"

static void
test_members_cover_the_struct(void **state)
{
	int n;
	const img_member *m = img_sim_members(&n);
	size_t end = 0;

	(void)state;
	assert_true(n > 0);
	for (int i = 0; i < n; i++) {
		/* in order, and what lies between two is padding only */
		if (m[i].offset < end || m[i].offset - end >= sizeof(double))
			fail_msg("as_sim: %zu bytes before %s are no member the "
			         "image checks cover (a member added? give it a "
			         "check in image_check.c and list it there)",
			         m[i].offset - end, m[i].name);
		end = m[i].offset + m[i].size;
	}
	if (sizeof(as_sim) - end >= sizeof(double))
		fail_msg("as_sim: %zu bytes after %s are no member the image "
		         "checks cover", sizeof(as_sim) - end, m[n - 1].name);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_members_cover_the_struct),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
