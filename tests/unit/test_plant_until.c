/*
 * test_plant_until.c - a plant's runs that stop on one engine's condition
 * (pms.h: as_plant_seq_run_revs, as_plant_seq_run_event) stop where the
 * condition is met, not at the plant's next synchronisation: the chosen
 * engine's crank angle lands on the revolutions asked (to 1e-8 rev), a
 * plain run of the same plant to a microsecond before that time leaves
 * it short of them and one to that time lands it there too, every
 * engine's clock is the plant's, the engines' order in the file changes
 * nothing, a plant of one stops as exactly, an event stop comes within
 * microseconds of the event's own time, and an engine that nothing turns
 * is refused.  Run from the project root.
 */
#include "testutil.h"
#include "plant_testutil.h"

#include <math.h>
#include <string.h>

#include "airstart/plant.h"
#include "airstart/pms.h"
#include "airstart/sim.h"
#include "sim/plant_impl.h"

static int
setup(void **state)
{
	(void)state;
	return plant_tmp_setup("until");
}

static int
teardown(void **state)
{
	(void)state;
	return plant_tmp_teardown();
}

static double
revs(const as_plant *p, int i)
{
	as_sample smp;

	as_sim_sample(as_plant_sim(p, i), &smp);
	return smp.crank_angle / (2.0 * M_PI);
}

static void
press(as_plant *p, int i)
{
	char err[800];

	if (as_plant_seq_press(p, i, err, sizeof err) != 0)
		fail_msg("%s", err);
}

static void
run_to(as_plant *p, double t)
{
	char err[800];

	if (as_plant_seq_run(p, t, 0, err, sizeof err) != AS_OK)
		fail_msg("%s", err);
}

/* Every engine's clock (from its last press) on the plant's. */
static void
one_clock(const as_plant *p)
{
	for (int i = 0; i < p->d->ne; i++) {
		as_sample smp;
		as_sim_sample(p->sim[i], &smp);
		assert_near(p->t0[i] + smp.t, p->t, 1e-9);
	}
}

/* The plant of n C26 sets on two 2 m3 receivers at 30 bar, listed in
 * file order order[] (names G1..Gn). */
static as_plant_desc *
sets_plant(int n, const int *order)
{
	char text[8 * (PATH_MAX + 160) + 512], path[128], err[800];
	int len;
	as_plant_desc *d;

	len = snprintf(text, sizeof text, "[plant]\nname = u\nsync = 50 ms\n\n"
	               "[receiver R1]\nvolume = 2 m3\npressure = 30 bar\n"
	               "temperature = 318 K\n\n[receiver R2]\nvolume = 2 m3\n"
	               "pressure = 30 bar\ntemperature = 318 K\n\n");
	for (int k = 0; k < n; k++)
		len += snprintf(text + len, sizeof text - (size_t)len,
		                "[engine G%d]\nscenario = %s\nrole = genset\n"
		                "draws = R1 R2\n\n", order[k] + 1, c26);
	snprintf(path, sizeof path, "%s/u.ini", tmpdir);
	if ((d = as_plant_desc_parse(text, path, err, sizeof err)) == NULL)
		fail_msg("%s", err);
	return d;
}

/* G1 pressed, G2 0.37 s later (so the two are not in step), and G1 run
 * 3 revolutions from 0.61 s: the stop where G1 has turned them. */
static void
revs_stop_exact(void **state)
{
	as_plant_desc *d = load_ok(GENSETS);
	as_plant *p = new_ok(d), *before, *plain;
	char err[800];
	double r0, turned, t_stop;
	(void)state;

	press(p, 0);
	run_to(p, 0.37);
	press(p, 1);
	run_to(p, 0.61);
	before = as_plant_dup(p);
	r0 = revs(p, 0);
	assert_int_equal(as_plant_seq_run_revs(p, 0, 3.0, &turned, err,
	                                       sizeof err), 0);
	t_stop = as_plant_time(p);
	/* on main the plant stopped at its 50 ms grid, well past them */
	assert_near(turned, 3.0, 1e-8);
	assert_near(revs(p, 0) - r0, 3.0, 1e-8);
	assert_true(fabs(remainder(t_stop, 0.05)) > 1e-6);
	one_clock(p);
	/* a plain run to a millisecond before: short of them; to the stop:
	 * there, and the receivers as the stop left them.  Not to the bit:
	 * a plain run lets the engines run past the synchronisations where
	 * the search lands them at each (plant.c), and the two ways agree to
	 * the coupling's error (2e-5 rev here, 1e-5 s), not to 1e-8 */
	plain = as_plant_dup(before);
	run_to(plain, t_stop - 1e-3);
	assert_true(revs(plain, 0) - r0 < 3.0 - 5e-4);
	as_plant_free(plain);
	plain = as_plant_dup(before);
	run_to(plain, t_stop);
	assert_near(revs(plain, 0) - r0, 3.0, 1e-4);
	for (int r = 0; r < 2; r++) {
		double m1, m2;
		as_plant_receiver_state(p, r, NULL, NULL, &m1);
		as_plant_receiver_state(plain, r, NULL, NULL, &m2);
		assert_near(m1, m2, 1e-6 * m2);
	}
	as_plant_free(plain);
	as_plant_free(before);
	as_plant_free(p);
	as_plant_desc_free(d);
}

/* The engines listed the other way round: the same stop, to the bit. */
static void
revs_stop_order_free(void **state)
{
	static const int fwd[] = { 0, 1, 2 }, back[] = { 2, 1, 0 };
	as_plant_desc *da = sets_plant(3, fwd), *db = sets_plant(3, back);
	as_plant *a = new_ok(da), *b = new_ok(db);
	char err[800];
	double ta, tb;
	(void)state;

	/* G1 and G3 pressed, G2 0.2 s later; G2 (index 1 in both) run */
	press(a, 0);
	press(a, 2);
	press(b, 2);
	press(b, 0);
	run_to(a, 0.2);
	run_to(b, 0.2);
	press(a, 1);
	press(b, 1);
	assert_int_equal(as_plant_seq_run_revs(a, 1, 2.5, &ta, err,
	                                       sizeof err), 0);
	assert_int_equal(as_plant_seq_run_revs(b, 1, 2.5, &tb, err,
	                                       sizeof err), 0);
	assert_true(as_plant_time(a) == as_plant_time(b));
	assert_true(ta == tb);
	assert_true(revs(a, 0) == revs(b, 2));
	one_clock(a);
	one_clock(b);
	as_plant_free(a);
	as_plant_free(b);
	as_plant_desc_free(da);
	as_plant_desc_free(db);
}

/* A plant of one (its engine on its own air plant, not cut at the
 * synchronisation): as exact. */
static void
revs_stop_one(void **state)
{
	static const int one[] = { 0 };
	as_plant_desc *d = sets_plant(1, one);
	as_plant *p = new_ok(d);
	char err[800];
	double turned;
	(void)state;

	press(p, 0);
	run_to(p, 0.3);
	assert_int_equal(as_plant_seq_run_revs(p, 0, 1.25, &turned, err,
	                                       sizeof err), 0);
	assert_near(turned, 1.25, 1e-8);
	assert_true(fabs(remainder(as_plant_time(p), 0.05)) > 1e-6);
	one_clock(p);
	as_plant_free(p);
	as_plant_desc_free(d);
}

/* run until fuel-on: the stop within microseconds after the event's own
 * time (main stopped at the next 50 ms), the event final in the record,
 * G1 there and every clock on the plant's. */
static void
event_stop(void **state)
{
	as_plant_desc *d = load_ok(GENSETS);
	as_plant *p = new_ok(d);
	const as_pms_event *ev;
	char err[800];
	double t_ev = NAN;
	int n;
	(void)state;

	press(p, 0);
	run_to(p, 0.5);
	press(p, 2);
	assert_int_equal(as_plant_seq_run_event(p, AS_EV_FUEL_ON, err,
	                                        sizeof err), 1);
	n = as_plant_seq_events(p, &ev);
	for (int k = 0; k < n; k++)
		if (ev[k].kind == AS_EV_FUEL_ON) {
			assert_int_equal(ev[k].engine, 0);
			t_ev = ev[k].t;
		}
	assert_false(isnan(t_ev));
	assert_true(as_plant_time(p) > t_ev);
	assert_true(as_plant_time(p) - t_ev < 1e-5);
	assert_int_equal(as_sim_state(as_plant_sim(p, 0)), AS_SEQ_FUEL_ON);
	one_clock(p);
	as_plant_free(p);
	as_plant_desc_free(d);
}

/* An engine that nothing turns is refused, the plant left as it was. */
static void
revs_refused_at_rest(void **state)
{
	as_plant_desc *d = load_ok(GENSETS);
	as_plant *p = new_ok(d);
	char err[800] = "";
	double turned = -1.0;
	(void)state;

	press(p, 0);
	run_to(p, 0.2);
	assert_int_equal(as_plant_seq_run_revs(p, 1, 1.0, &turned, err,
	                                       sizeof err), 2);
	assert_string_equal(err, "G2 stands still");
	assert_near(as_plant_time(p), 0.2, 1e-12);
	assert_int_equal(as_plant_seq_run_revs(p, 0, -1.0, &turned, err,
	                                       sizeof err), -1);
	assert_int_equal(as_plant_seq_run_revs(p, 7, 1.0, &turned, err,
	                                       sizeof err), -1);
	as_plant_free(p);
	as_plant_desc_free(d);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(revs_stop_exact),
		cmocka_unit_test(revs_stop_order_free),
		cmocka_unit_test(revs_stop_one),
		cmocka_unit_test(event_stop),
		cmocka_unit_test(revs_refused_at_rest),
	};

	return cmocka_run_group_tests(tests, setup, teardown);
}
