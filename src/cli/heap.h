/*
 * heap.h - the program's heap policy: memory freed is kept for the next
 * allocation, not handed back to the kernel at every free.
 *
 * Why.  glibc gives the top of the heap back to the kernel whenever more
 * than 128 KB of it lies free, and the next allocation takes it back a
 * page at a time, each page a fault (on the virtual machines this runs on
 * about 10 us).  A plant made afresh (its description, its engine's
 * scenario as the plant runs it, its model and its engine at rest: 430 KB
 * for one engine) is made and freed again by every candidate of `size
 * --plant', every line of `rules' and every row of `blackout --table', and
 * paid 70 such faults each time: as much again as the start it was made
 * for (a single start, 150 KB, stays under the line).  Keeping up to 64 MB
 * free (the program's heap is a few MB) ends that.  The mmap threshold is
 * set with it (setting the first stops glibc from raising the second as
 * large blocks come and go), high enough that what the program allocates
 * again and again comes from the heap.  Not glibc: nothing to do.
 *
 * The engine library keeps no such policy (it keeps no global state): the
 * program sets it once, first thing in main(), and `make bench' measures
 * the library as the program runs it.
 */
#ifndef AS_CLI_HEAP_H
#define AS_CLI_HEAP_H

#ifdef __GLIBC__
#include <malloc.h>
#endif

#define HEAP_KEEP_FREE (64 << 20)   /* bytes free kept at the heap's top */
#define HEAP_MMAP_FROM (32 << 20)   /* bytes: larger blocks are mapped */

/* 0 when the policy is set, -1 where the allocator takes none. */
static inline int
heap_keep_freed(void)
{
#ifdef __GLIBC__
	if (mallopt(M_TRIM_THRESHOLD, HEAP_KEEP_FREE) == 1 &&
	    mallopt(M_MMAP_THRESHOLD, HEAP_MMAP_FROM) == 1)
		return 0;
#endif
	return -1;
}

#endif
