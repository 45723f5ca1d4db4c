/*
 * zrun.c - the zero-run encoding of zrun.h: encode in one pass into a
 * block that cannot outgrow the input by more than a varint a group,
 * decode with every count checked against what is left and the limit,
 * and the length and checksum of what came out against the header's.
 */
#include "airstart/zrun.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define ZRUN_HEAD 16   /* the raw length and its checksum */

static uint64_t
fnv1a(const unsigned char *p, size_t n)
{
	uint64_t h = 1469598103934665603ull;

	while (n-- > 0)
		h = (h ^ *p++) * 1099511628211ull;
	return h;
}

static void
put_u64(unsigned char *p, uint64_t v)
{
	for (int i = 0; i < 8; i++)
		p[i] = (unsigned char)(v >> (8 * i));
}

static uint64_t
get_u64(const unsigned char *p)
{
	uint64_t v = 0;

	for (int i = 0; i < 8; i++)
		v |= (uint64_t)p[i] << (8 * i);
	return v;
}

static unsigned char *
put_varint(unsigned char *p, size_t v)
{
	do {
		unsigned char b = v & 0x7f;

		v >>= 7;
		*p++ = b | (v ? 0x80 : 0);
	} while (v);
	return p;
}

/* A varint at *p (before end) into *v; 0, or -1 cut short or too long. */
static int
get_varint(const unsigned char **p, const unsigned char *end, size_t *v)
{
	size_t r = 0;

	for (int shift = 0; shift < 64; shift += 7) {
		if (*p == end)
			return -1;
		r |= (size_t)(**p & 0x7f) << shift;
		if (!(*(*p)++ & 0x80)) {
			*v = r;
			return 0;
		}
	}
	return -1;
}

/* The length of the run of zeros at in[i] (up to n). */
static size_t
zeros_at(const unsigned char *in, size_t i, size_t n)
{
	size_t j = i;

	while (j < n && in[j] == 0)
		j++;
	return j - i;
}

int
as_zrun_encode(const void *in_, size_t n, unsigned char **out,
               size_t *outlen)
{
	const unsigned char *in = in_;
	/* a group is at least ZRUN_MIN bytes of input or the last one, and
	 * costs at most two 10-byte varints more than its literal */
	size_t cap = ZRUN_HEAD + n + 20 * (n / ZRUN_MIN + 1);
	unsigned char *buf = malloc(cap), *p = buf;
	size_t i = 0;

	if (buf == NULL)
		return -1;
	put_u64(p, n);
	put_u64(p + 8, fnv1a(in, n));
	p += ZRUN_HEAD;
	while (i < n) {
		size_t lit = i, z = 0;

		/* the literal: up to a run of zeros long enough to skip */
		while (lit < n && (in[lit] != 0 ||
		                   (z = zeros_at(in, lit, n)) < ZRUN_MIN)) {
			lit += in[lit] != 0 ? 1 : z;
			z = 0;
		}
		p = put_varint(p, lit - i);
		memcpy(p, in + i, lit - i);
		p += lit - i;
		p = put_varint(p, z);
		i = lit + z;
	}
	*out = buf;
	*outlen = (size_t)(p - buf);
	return 0;
}

int
as_zrun_decode(const void *in_, size_t n, size_t max, unsigned char **out,
               size_t *outlen, char *err, size_t errlen)
{
	const unsigned char *start = in_, *p = start + ZRUN_HEAD, *end;
	unsigned char *buf = NULL;
	uint64_t raw, sum;
	size_t len = 0;

	if (n < ZRUN_HEAD) {
		snprintf(err, errlen, "damaged (%zu bytes, no header)", n);
		return -1;
	}
	end = start + n;
	raw = get_u64(start);
	sum = get_u64(start + 8);
	if (raw > max) {
		snprintf(err, errlen, "larger than %zu bytes", max);
		return -1;
	}
	if ((buf = malloc(raw ? (size_t)raw : 1)) == NULL) {
		snprintf(err, errlen, "out of memory");
		return -1;
	}
	while (p < end) {
		const unsigned char *from;
		size_t lit, z;

		if (get_varint(&p, end, &lit) != 0 || lit > (size_t)(end - p) ||
		    lit > raw - len)
			break;
		from = p;
		p += lit;
		if (get_varint(&p, end, &z) != 0 || z > raw - len - lit)
			break;
		memcpy(buf + len, from, lit);
		memset(buf + len + lit, 0, z);
		len += lit + z;
	}
	if (p < end || len != raw) {
		snprintf(err, errlen, "damaged (malformed at byte %zu)",
		         (size_t)(p - start));
		free(buf);
		return -1;
	}
	if (fnv1a(buf, len) != sum) {
		snprintf(err, errlen, "damaged (checksum)");
		free(buf);
		return -1;
	}
	*out = buf;
	*outlen = len;
	return 0;
}
