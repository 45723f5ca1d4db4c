/*
 * test_heat_volume.c - a receiver's time constant toward the room follows
 * its volume: tank.heat_tau holds for tank.heat_volume (0.5 m3, the
 * README's estimate), and tau = m c_v / (h A) grows as the diameter at
 * one shape, (V / 0.5 m3)^(1/3) (README, "The receiver and the room").
 * Each case at rest, at constant mass, against the closed form T(t) =
 * T_room + (T0 - T_room) exp(-t / tau) with tau worked out by hand.
 */
#include "testutil.h"

#include <string.h>

#include "model/air.h"
#include "model/params.h"

#define T_ROOM 318.0

static as_sim *
cold(const char *const *kv, double temp)
{
	char err[256];
	as_scenario *sc = tu_nominal();
	as_bottle b;
	as_sim *s;

	for (; kv != NULL && kv[0] != NULL; kv += 2)
		if (as_scenario_set(sc, kv[0], kv[1], err, sizeof err) != 0)
			fail_msg("%s: %s", kv[0], err);
	as_bottle_full(sc, &b);
	b.pressure = 15e5;
	b.temperature = temp;
	b.r2_set = 1;
	b.r2_pressure = 15e5;
	b.r2_temperature = temp;
	s = as_sim_new_bottle(sc, &b, err, sizeof err);
	if (s == NULL)
		fail_msg("as_sim_new_bottle: %s", err);
	as_scenario_free(sc);
	return s;
}

static double
closed_t(double t0, double t, double tau)
{
	return T_ROOM + (t0 - T_ROOM) * exp(-t / tau);
}

static void
rest(as_sim *s, double dt)
{
	char err[256];

	assert_int_equal(as_sim_run(s, AS_RUN_TIME, dt, 0, err, sizeof err),
	                 AS_OK);
}

/* The model's one derivation, by hand: 1.5 m3 is 3 x 0.5 m3, so 90 s x
 * 3^(1/3) = 129.80 s (the README's "about 130 s"); 4 m3 is 8 x, 180 s;
 * tank.heat_volume 0 keeps 90 s for every volume. */
static void
test_tau_by_hand(void **state)
{
	as_params p;

	(void)state;
	memset(&p, 0, sizeof p);
	p.tank_heat_tau = 90.0;
	p.tank_heat_volume = 0.5;
	assert_near(tank_heat_tau(&p, 0.5), 90.0, 1e-12);
	assert_near(tank_heat_tau(&p, 1.5), 129.80, 0.005);
	assert_near(tank_heat_tau(&p, 4.0), 180.0, 1e-9);
	p.tank_heat_volume = 0.0;
	assert_near(tank_heat_tau(&p, 4.0), 90.0, 1e-12);
	p.tank_heat_volume = 0.5;
	p.tank_heat_tau = 0.0;   /* adiabatic at every volume */
	assert_true(tank_dtemp_heat(&p, 277.0, T_ROOM) == 0.0);
}

/* One receiver of 1.5 m3 warms with 129.80 s, not 90 s; with
 * tank.heat_volume 0 with 90 s. */
static void
test_one_receiver(void **state)
{
	const char *kv[] = { "tank.volume", "1.5 m3", NULL };
	const char *kv0[] = { "tank.volume", "1.5 m3", "tank.heat_volume",
	                      "0", NULL };
	double tau = 90.0 * cbrt(3.0);
	as_sim *s = cold(kv, 277.0), *o = cold(kv0, 277.0);
	as_sample b;

	(void)state;
	for (int k = 1; k <= 3; k++) {
		rest(s, 60.0);
		rest(o, 60.0);
		as_sim_sample(s, &b);
		assert_rel(b.t_tank, closed_t(277.0, 60.0 * k, tau), 1e-7);
		as_sim_sample(o, &b);
		assert_rel(b.t_tank, closed_t(277.0, 60.0 * k, 90.0), 1e-7);
	}
	as_sim_free(s);
	as_sim_free(o);
}

/* Two receivers apart, 0.5 and 4 m3: each with its own, 90 s and 180 s;
 * both as one: the walls' conductances m c_v / tau add, tau = 4.5 /
 * (0.5 / 90 + 4 / 180) = 162 s. */
static void
test_two_receivers(void **state)
{
	const char *kv[] = { "tank.count", "2", "tank2.volume", "4 m3", NULL };
	const char *kvb[] = { "tank.count", "2", "tank2.volume", "4 m3",
	                      "tank.selector", "both", NULL };
	as_sim *s = cold(kv, 277.0), *both = cold(kvb, 277.0);
	as_receivers r;

	(void)state;
	rest(s, 120.0);
	rest(both, 120.0);
	as_sim_receivers(s, &r);
	assert_int_equal(r.use, 1);
	assert_rel(r.temp[0], closed_t(277.0, 120.0, 90.0), 1e-7);
	assert_rel(r.temp[1], closed_t(277.0, 120.0, 180.0), 1e-7);
	as_sim_receivers(both, &r);
	assert_int_equal(r.use, 3);
	assert_rel(r.temp[0], closed_t(277.0, 120.0, 162.0), 1e-7);
	as_sim_free(s);
	as_sim_free(both);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_tau_by_hand),
		cmocka_unit_test(test_one_receiver),
		cmocka_unit_test(test_two_receivers),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
