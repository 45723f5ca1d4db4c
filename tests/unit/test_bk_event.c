/*
 * test_bk_event.c - a blackout event's line (src/cli/cmd-blackout.c's
 * bk_event_text), the one the REPL's `blackout' prints and the
 * dashboard's plant view lists live: the time in 8 columns with 3
 * decimals, the engine's name (PMS for the PMS's own, the part's for a
 * receiver's fault) in 4, the event's name in 14, then its text; and the
 * live events of a blackout on gensets-4, taken as the view takes them
 * (as_plant_seq_events after each step), read line for line as the
 * whole blackout's.  Run from the project root.
 */
#include "testutil.h"
#include "plant_testutil.h"

#include <math.h>
#include <string.h>

#include "airstart/pms.h"
#include "airstart/sim.h"
#include "cli/cmd-blackout.h"

static void
test_line_columns(void **state)
{
	as_plant_desc *d = load_ok(GENSETS);
	as_pms_event e;
	char buf[400];

	(void)state;
	memset(&e, 0, sizeof e);
	e.t = 0.0;
	e.engine = -1;
	e.kind = -1;
	snprintf(e.text, sizeof e.text, "presses G1's start button");
	bk_event_text(d, &e, buf, sizeof buf);
	assert_string_equal(buf, "   0.000 s  PMS                   presses G1's "
	                    "start button");
	e.t = 6.4251;
	e.engine = 2;                /* G3, file order */
	e.kind = AS_EV_SUCCESS;
	snprintf(e.text, sizeof e.text, "running on its own at 180 rpm");
	bk_event_text(d, &e, buf, sizeof buf);
	assert_string_equal(buf, "   6.425 s  G3    success         running on "
	                    "its own at 180 rpm");
	/* a receiver's fault: the part's name, not the PMS's */
	e.t = 12.5;
	e.engine = -1;
	e.kind = AS_EV_FAULT;
	snprintf(e.part, sizeof e.part, "R1");
	snprintf(e.text, sizeof e.text, "#1 isolated");
	bk_event_text(d, &e, buf, sizeof buf);
	assert_string_equal(buf, "  12.500 s  R1    fault           #1 isolated");
	as_plant_desc_free(d);
}

/* The plant view's lines, frame by frame, are the whole blackout's. */
static void
test_live_lines_are_the_whole(void **state)
{
	as_plant_desc *d = load_ok(GENSETS);
	as_plant *whole = new_ok(d), *live = new_ok(d);
	as_pms_outcome o;
	char err[800], a[400], b[400];
	int n = 0, r = 0, steps = 0;

	(void)state;
	assert_int_equal(as_plant_blackout(whole, as_plant_desc_pms(d), &o, err,
	                                   sizeof err), 0);
	assert_true(o.nev > 20);
	assert_int_equal(as_plant_blackout_begin(live, as_plant_desc_pms(d), err,
	                                         sizeof err), 0);
	while (r == 0) {
		const as_pms_event *ev;
		int m;

		r = as_plant_seq_step(live, INFINITY, err, sizeof err);
		assert_true(r >= 0);
		m = as_plant_seq_events(live, &ev);
		assert_true(m >= n);     /* a growing list */
		assert_true(m <= o.nev);
		for (int k = 0; k < m; k++) {
			bk_event_text(d, &ev[k], a, sizeof a);
			bk_event_text(d, &o.ev[k], b, sizeof b);
			assert_string_equal(a, b);
		}
		n = m;
		steps++;
	}
	/* the list grew over many frames, not at the end at once */
	assert_true(steps > 10);
	as_pms_outcome_free(&o);
	as_plant_free(whole);
	as_plant_free(live);
	as_plant_desc_free(d);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_line_columns),
		cmocka_unit_test(test_live_lines_are_the_whole),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
