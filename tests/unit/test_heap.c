/*
 * test_heap.c - the program's heap policy (src/cli/heap.h): with it, a
 * block freed stays in the heap for the next allocation instead of going
 * back to the kernel, which would hand it out again a page fault at a
 * time (a plant made afresh paid 70 of them, as much as its start).
 * glibc only, and not under AddressSanitizer, whose allocator is its own.
 */
#include "testutil.h"

#include <stdlib.h>
#include <string.h>

#include "cli/heap.h"

#if defined(__SANITIZE_ADDRESS__)
#define OWN_ALLOCATOR 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define OWN_ALLOCATOR 1
#endif
#endif

#define BLOCK (4u << 20)   /* bytes: above glibc's own mmap threshold */

static void
freed_memory_stays_in_the_heap(void **state)
{
	(void)state;
#if defined(__GLIBC__) && !defined(OWN_ALLOCATOR)
	{
		unsigned char *a;
		struct mallinfo2 mi;

		assert_int_equal(heap_keep_freed(), 0);
		a = malloc(BLOCK);
		assert_non_null(a);
		memset(a, 1, BLOCK);   /* its pages taken */
		free(a);
		/* glibc alone maps a block this large and unmaps it at free,
		 * or, from the heap, gives all but 128 KB of the top back */
		mi = mallinfo2();
		assert_true(mi.keepcost >= BLOCK);
	}
#else
	skip();
#endif
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(freed_memory_stays_in_the_heap),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
