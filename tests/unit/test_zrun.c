/*
 * test_zrun.c - the zero-run encoding of snapshot records: sizes counted
 * by hand for blocks of known shape, blocks of every mix read back the
 * same, and a damaged, cut or oversized block refused with the reason.
 */
#include "testutil.h"

#include <stdlib.h>
#include <string.h>

#include "airstart/zrun.h"

static void
round_trip(const unsigned char *in, size_t n, size_t *enc_len)
{
	unsigned char *enc, *dec;
	size_t elen, dlen;
	char err[128];

	assert_int_equal(as_zrun_encode(in, n, &enc, &elen), 0);
	if (as_zrun_decode(enc, elen, n + 1, &dec, &dlen, err, sizeof err) != 0)
		fail_msg("%s", err);
	assert_int_equal(dlen, n);
	if (n > 0)
		assert_memory_equal(dec, in, n);
	free(enc);
	free(dec);
	if (enc_len != NULL)
		*enc_len = elen;
}

/* By hand: the 16-byte header, then (literal count, literal, zero count)
 * groups with one-byte varints below 128 and two below 16384. */
static void
test_sizes(void **state)
{
	unsigned char buf[1200];
	size_t len;

	(void)state;
	memset(buf, 0, sizeof buf);
	round_trip(buf, 1000, &len);
	assert_int_equal(len, 16 + 1 + 2);           /* 0, 1000 */
	round_trip(buf, 0, &len);
	assert_int_equal(len, 16);
	memset(buf, 0xab, 10);                        /* 10 bytes, 990 zeros */
	round_trip(buf, 1000, &len);
	assert_int_equal(len, 16 + 1 + 10 + 2);
	/* a run shorter than ZRUN_MIN stays in the literal */
	memset(buf, 0xab, 100);
	memset(buf + 40, 0, ZRUN_MIN - 1);
	round_trip(buf, 100, &len);
	assert_int_equal(len, 16 + 1 + 100 + 1);
	/* one of ZRUN_MIN zeros is squeezed out: two groups */
	memset(buf + 40, 0, ZRUN_MIN);
	round_trip(buf, 100, &len);
	assert_int_equal(len, 16 + (1 + 40 + 1) + (1 + 100 - 40 - ZRUN_MIN + 1));
}

/* Random blocks with zero runs of random lengths read back the same. */
static void
test_mixes(void **state)
{
	static unsigned char buf[20000];
	unsigned seed = 12345;

	(void)state;
	for (int round = 0; round < 200; round++) {
		size_t n = 0, want = (size_t)(round * 97) % sizeof buf;

		while (n < want) {
			size_t run;

			seed = seed * 1103515245u + 12345u;
			run = (seed >> 16) % 40 + 1;
			if (run > want - n)
				run = want - n;
			for (size_t i = 0; i < run; i++) {
				seed = seed * 1103515245u + 12345u;
				buf[n + i] = (seed >> 20) & 1 ? 0 : (unsigned char)(seed >> 8);
			}
			n += run;
		}
		round_trip(buf, n, NULL);
	}
}

static void
test_damage_refused(void **state)
{
	unsigned char buf[300], *enc, *dec = NULL;
	size_t elen, dlen;
	char err[128];

	(void)state;
	memset(buf, 0, sizeof buf);
	memcpy(buf + 100, "some text among zeros", 21);
	assert_int_equal(as_zrun_encode(buf, sizeof buf, &enc, &elen), 0);

	/* header 16; (0, -, 100) 2 bytes; (21, the text, 179) 1 + 21 + 2 */
	assert_int_equal(elen, 16 + 2 + 1 + 21 + 2);
	enc[25] ^= 0x01;   /* a byte of the text */
	assert_int_equal(as_zrun_decode(enc, elen, 1000, &dec, &dlen, err,
	                                sizeof err), -1);
	assert_string_equal(err, "damaged (checksum)");
	enc[25] ^= 0x01;
	assert_int_equal(as_zrun_decode(enc, elen - 1, 1000, &dec, &dlen, err,
	                                sizeof err), -1);
	assert_non_null(strstr(err, "damaged (malformed"));
	assert_int_equal(as_zrun_decode(enc, 10, 1000, &dec, &dlen, err,
	                                sizeof err), -1);
	assert_non_null(strstr(err, "no header"));
	assert_int_equal(as_zrun_decode(enc, elen, 299, &dec, &dlen, err,
	                                sizeof err), -1);
	assert_string_equal(err, "larger than 299 bytes");
	assert_int_equal(as_zrun_decode(enc, elen, 300, &dec, &dlen, err,
	                                sizeof err), 0);
	assert_memory_equal(dec, buf, sizeof buf);
	free(dec);
	free(enc);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_sizes),
		cmocka_unit_test(test_mixes),
		cmocka_unit_test(test_damage_refused),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
