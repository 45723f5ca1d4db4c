/*
 * zrun.h - runs of zero bytes squeezed out of a block, for snapshot files.
 *
 * A snapshot is structs written as they are, and most of their bytes are
 * zeros: text buffers sized for the longest name, tables sized for the
 * most faults, alarms or events a start may have.  The encoding is the
 * block's length and FNV-1a checksum (two little-endian 64-bit words),
 * then groups of (literal count, the literal bytes, zero count), the
 * counts as LEB128 varints; a run of fewer than ZRUN_MIN zeros stays in
 * the literal.  It is no compressor (a table of doubles stays as long),
 * but it takes a fresh session's snapshot from 36 KB to 14 KB with no
 * dependency, and the checksum finds a damaged block.
 */
#ifndef AIRSTART_ZRUN_H
#define AIRSTART_ZRUN_H

#include <stddef.h>

#define ZRUN_MIN 8

/* The n bytes at in encoded into a malloc'd block (*out, *outlen); 0, or
 * -1 out of memory. */
int as_zrun_encode(const void *in, size_t n, unsigned char **out,
                   size_t *outlen);
/* The encoded n bytes at in decoded into a malloc'd block (*out, *outlen)
 * of at most max bytes; 0, or -1 with the reason (damaged: malformed or
 * its checksum wrong; too large; out of memory). */
int as_zrun_decode(const void *in, size_t n, size_t max, unsigned char **out,
                   size_t *outlen, char *err, size_t errlen);

#endif
