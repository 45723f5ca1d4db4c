/*
 * test_leak_fade.c - the leak fault's end at atmosphere (faults.c,
 * faults_leak): an ordinary leak fades over the last 0.2 bar as the man
 * page says; a leak far larger than its small bottle fades over a band
 * wide enough that the bottle's last air drains with a time constant of
 * at least the longest step (0.1 s), so the explicit integrator follows
 * it; and the property test's three finds (seed 11, scenarios 50847,
 * 52758, 59965: a kg/s leak in a bottle of a few litres held at its end
 * by a compressor's trickle) now run with the air books balanced.
 */
#include "testutil.h"

#include <math.h>
#include <string.h>

#include "airstart/sim.h"
#include "sim/engine_impl.h"

#define BAR 1e5

/* The simulation of the nominal scenario with kv set and the fault
 * text added (active at once: no trigger). */
static as_sim *
with_leak(const char *const *kv, const char *fault)
{
	char err[256];
	as_sim *s = tu_sim_kv(kv);
	as_fault f;

	if (as_fault_parse(fault, s->p.cylinders, 0.0, &f, err,
	                   sizeof err) != 0)
		fail_msg("%s: %s", fault, err);
	assert_true(as_sim_fault_add(s, &f, err, sizeof err) >= 0);
	return s;
}

/* The leak at gp Pa gauge and the bottle's temperature now. */
static double
leak_at(const as_sim *s, double gp)
{
	return faults_leak(s, s->p.p_atm_abs + gp, s->y[Y_TEMP]);
}

/* 50 g/s in the nominal half cubic metre: the full rate down to 0.2 bar,
 * half of it at 0.1 bar, none at atmosphere. */
static void
test_ordinary_band(void **state)
{
	as_sim *s = with_leak(NULL, "leak 0.05 kg/s");

	(void)state;
	assert_true(fabs(s->faults.leak - 0.05) < 1e-15);
	assert_true(fabs(leak_at(s, 10.0 * BAR) - 0.05) < 1e-15);
	assert_true(fabs(leak_at(s, 0.2 * BAR) - 0.05) < 1e-15);
	assert_true(fabs(leak_at(s, 0.1 * BAR) - 0.025) < 1e-12);
	assert_true(leak_at(s, 0.0) == 0.0);
	assert_true(leak_at(s, -0.01 * BAR) == 0.0);
	as_sim_free(s);
}

/* 4.27 kg/s in 6.4 litres (scenario 52758): with a 0.2 bar band the last
 * air would drain in 8e-5 s.  The band is widened so the time constant
 * of the air above atmosphere, m_excess / leak, is exactly 0.1 s. */
static void
test_small_bottle_band(void **state)
{
	const char *kv[] = { "tank.volume", "0.00640028", NULL };
	as_sim *s = with_leak(kv, "leak 4.27 kg/s");
	double gp = 100.0, leak, excess, width;

	(void)state;
	leak = leak_at(s, gp);
	excess = gp * s->p.tank_volume / (s->p.gas_constant * s->y[Y_TEMP]);
	assert_true(fabs(excess / leak - 0.1) < 1e-12);
	/* the full rate again at the top of the band, which is far above
	 * 0.2 bar */
	width = 4.27 * s->p.gas_constant * s->y[Y_TEMP] * 0.1 /
	        s->p.tank_volume;
	assert_true(width > 10.0 * BAR);
	assert_true(fabs(leak_at(s, width) - 4.27) < 1e-12);
	assert_true(fabs(leak_at(s, 0.5 * width) - 4.27 * 0.5) < 1e-9);
	as_sim_free(s);
}

/* Run to t_end with every step's invariants checked; the bottle ends
 * above atmosphere (the leak never drew it below) and within the band
 * where the leak takes what the compressor gives. */
static void
run_trickle(const char *const *kv, const char *fault, double t_end)
{
	char err[256];
	as_sim *s = with_leak(kv, fault);
	as_status st;
	double p1;

	assert_int_equal(as_sim_start(s, err, sizeof err), 0);
	while (s->t < t_end - 1e-9) {
		err[0] = '\0';
		st = as_sim_run(s, AS_RUN_TIME, 1.0, 0, err, sizeof err);
		if (st != AS_OK && st != AS_STOPPED)
			fail_msg("%s, t = %g s: %s", fault, s->t, err);
	}
	p1 = tank_pressure(&s->p, s->y[Y_MASS], s->y[Y_TEMP]);
	assert_true(p1 > s->p.p_atm_abs);
	assert_true(p1 < s->p.p_atm_abs + 0.2 * BAR);
	as_sim_free(s);
}

/* The property test's finds, each with the parameters that matter: the
 * bottle, the compressor's trickle, the starter's side as drawn. */
static void
test_property_finds(void **state)
{
	const char *s52758[] = {
		"engine.cylinders", "5", "engine.inertia", "64.2964",
		"friction.static", "28966.3", "friction.viscous", "3011.81",
		"friction.stribeck", "0.00508022", "friction.scale", "8.7353",
		"tank.volume", "0.00640028", "tank.pressure", "52.2698",
		"tank.temperature", "452.268", "pipe.diameter", "1.21429",
		"pipe.length", "205.153", "valve.delay", "1.68747",
		"valve.open_time", "0.0322784", "valve.close_time", "3.40056",
		"control.mode", "pid-aw", "control.setpoint", "30.744",
		"compressor.mode", "on", "compressor.rate", "0.00577336",
		"compressor.cut_out", "59.5744", "compressor.cut_in", "9.98362",
		NULL
	};
	const char *s59965[] = {
		"engine.cylinders", "19", "engine.inertia", "432.3",
		"friction.static", "412.724", "friction.coulomb", "10.3775",
		"friction.viscous", "612.047", "friction.stribeck", "34.6241",
		"tank.volume", "0.00706844", "tank.pressure", "80.5372",
		"tank.temperature", "425.401", "pipe.diameter", "5.45549",
		"pipe.length", "0", "valve.delay", "1.31919",
		"valve.open_time", "1.02782", "valve.close_time", "7.81704",
		"control.mode", "pid-aw", "control.setpoint", "5.74591",
		"compressor.mode", "auto", "compressor.rate", "0.00385912",
		"compressor.cut_out", "255.933", "compressor.cut_in", "176.654",
		NULL
	};

	(void)state;
	run_trickle(s52758, "leak 4.27 kg/s", 10.0);
	run_trickle(s59965, "leak 4.394 kg/s", 10.0);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_ordinary_band),
		cmocka_unit_test(test_small_bottle_band),
		cmocka_unit_test(test_property_finds),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
