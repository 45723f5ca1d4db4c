/*
 * test_sample.c - the set point of the pressure-control valve in the
 * sample (and so in traces and compare rows): none for onoff, the spring's
 * for fixed, the controller's delayed command for pid.
 */
#include "testutil.h"

#include <stdlib.h>
#include <string.h>

#include "airstart/campaign.h"

/* The sample after t seconds of a start in mode. */
static void
sample_after(const char *mode, double t, as_sample *out)
{
	as_scenario *sc = tu_scenario_mode(mode);
	char err[256];
	as_sim *s = as_sim_new(sc, err, sizeof err);

	assert_non_null(s);
	assert_int_equal(as_sim_start(s, err, sizeof err), 0);
	assert_true(as_sim_run(s, AS_RUN_TIME, t, 0, err, sizeof err) <
	            AS_ERR_STATE);
	as_sim_sample(s, out);
	as_sim_free(s);
	as_scenario_free(sc);
}

static void
test_setpoint_by_mode(void **state)
{
	as_sample smp;

	(void)state;
	sample_after("onoff", 2.0, &smp);
	assert_true(isinf(smp.setpoint) && smp.setpoint > 0);
	sample_after("fixed", 2.0, &smp);
	assert_near(smp.setpoint, 14.2e5, 1e-6);      /* the default spring */
	/* purging at the reference, the PID holds the set point well under
	 * the pipe pressure it may not exceed (Eq. 6.7) */
	sample_after("pid", 3.0, &smp);
	assert_true(smp.setpoint > 0.0 && smp.setpoint < smp.p_pipe);
}

/* compare's rows are whole samples: the set point comes with them. */
static void
test_compare_rows_carry_setpoint(void **state)
{
	as_scenario *sc = tu_scenario_mode("onoff");
	const char *const modes[] = { "onoff", "fixed" };
	as_compare c;
	char err[256];

	(void)state;
	if (as_compare_run(sc, 2, modes, 3, NULL, &c, err, sizeof err) != 0)
		fail_msg("compare: %s", err);
	assert_true(isinf(as_compare_at(&c, 2, 0)->setpoint));
	assert_near(as_compare_at(&c, 2, 1)->setpoint, 14.2e5, 1e-6);
	as_compare_free(&c);
	as_scenario_free(sc);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_setpoint_by_mode),
		cmocka_unit_test(test_compare_rows_carry_setpoint),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
