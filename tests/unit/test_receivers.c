/*
 * test_receivers.c - the two receivers (tank.count 2) against hand
 * calculations: selecting both mixes them to the volume-weighted absolute
 * pressure (same temperature: p = (p1 V1 + p2 V2) / (V1 + V2), absolute);
 * the switch-over comes at the isentropic instant a constant leak brings
 * the one in use to tank.switch_over; a leak stays on the receiver that
 * leaks, whichever the starter draws on after a selection or a
 * switch-over; the compressor
 * charges both, their masses together gaining rate x density x time.
 */
#include "testutil.h"

#include <string.h>

#define BAR 1e5
#define P_ATM 101325.0
#define R_AIR 287.058
#define KAPPA 1.4
#define Q (30.0 / 3600.0 * 1.2)

static as_sim *
two(const char *p1, const char *p2, const char *v2)
{
	/* adiabatic (tank.heat_tau 0): the isentropic instants below hold
	 * in that limit; the exchange is test_heat_apart's */
	const char *kv[] = { "tank.count", "2", "tank.pressure", p1,
	                     "tank2.pressure", p2, "tank2.volume", v2,
	                     "tank.heat_tau", "0", NULL };

	return tu_sim_kv(kv);
}

static const as_event *
find_event(const as_sim *s, as_event_kind k)
{
	for (int i = 0; i < as_sim_event_count(s); i++)
		if (as_sim_event_at(s, i)->kind == k)
			return as_sim_event_at(s, i);
	return NULL;
}

static void
test_both_equalises(void **state)
{
	char err[256];
	as_sim *s = two("10 bar", "20 bar", "1 m3");
	as_receivers r;
	as_sample smp;
	double pa = ((10 * BAR + P_ATM) * 0.5 + (20 * BAR + P_ATM) * 1.0) / 1.5;

	(void)state;
	as_sim_receivers(s, &r);
	assert_int_equal(r.count, 2);
	assert_int_equal(r.use, 1);
	assert_near(r.p[0], 10 * BAR, 1e-6);
	assert_near(r.p[1], 20 * BAR, 1e-6);
	as_sim_sample(s, &smp);
	assert_near(smp.p_tank, 10 * BAR, 1e-6);    /* the one in use */
	assert_int_equal(as_sim_select_receiver(s, 3, err, sizeof err), 0);
	as_sim_receivers(s, &r);
	assert_near(r.p[0], pa - P_ATM, 1e-6);
	assert_near(r.p[1], pa - P_ATM, 1e-6);
	assert_near(r.temp[0], 318.0, 1e-9);
	as_sim_sample(s, &smp);
	assert_near(smp.p_tank, pa - P_ATM, 1e-6);
	/* and apart again: both at that pressure */
	assert_int_equal(as_sim_select_receiver(s, 2, err, sizeof err), 0);
	as_sim_receivers(s, &r);
	assert_int_equal(r.use, 2);
	assert_near(r.p[0], pa - P_ATM, 1e-6);
	assert_near(r.p[1], pa - P_ATM, 1e-6);
	assert_int_equal(as_sim_select_receiver(s, 4, err, sizeof err), -1);
	as_sim_free(s);
	s = tu_sim_with(NULL, NULL);
	assert_int_equal(as_sim_select_receiver(s, 2, err, sizeof err), -1);
	assert_non_null(strstr(err, "tank.count 2"));
	as_sim_free(s);
}

static void
test_switch_over(void **state)
{
	char err[256];
	as_sim *s = two("16 bar", "24.9 bar", "0.5 m3");
	const as_event *ev;
	as_receivers r;
	as_fault f;
	double L = 0.05, m0 = (16 * BAR + P_ATM) * 0.5 / (R_AIR * 318.0);
	double t_sw = m0 * (1.0 - pow((15 * BAR + P_ATM) / (16 * BAR + P_ATM),
	                              1.0 / KAPPA)) / L;

	(void)state;
	assert_int_equal(as_fault_parse("leak 0.05 kg/s", 9, 0.0, &f, err,
	                                sizeof err), 0);
	assert_true(as_sim_fault_add(s, &f, err, sizeof err) > 0);
	assert_int_equal(as_sim_run(s, AS_RUN_TIME, t_sw + 1.0, 0, err,
	                            sizeof err), AS_OK);
	ev = find_event(s, AS_EV_RECEIVER_SWITCH);
	assert_non_null(ev);
	assert_near(ev->t, t_sw, 1e-6);
	as_sim_receivers(s, &r);
	assert_int_equal(r.use, 2);
	/* the leak stays on receiver 1, which drains on below the level;
	 * receiver 2 keeps its air */
	assert_rel(r.p[0], (16 * BAR + P_ATM) * pow(1.0 - L * (t_sw + 1.0) /
	           m0, KAPPA) - P_ATM, 1e-6);
	assert_true(r.p[0] < 15 * BAR);
	assert_near(r.p[1], 24.9 * BAR, 1e-6);
	as_sim_free(s);
}

static int
count_events(const as_sim *s, as_event_kind k)
{
	int n = 0;

	for (int i = 0; i < as_sim_event_count(s); i++)
		n += as_sim_event_at(s, i)->kind == k;
	return n;
}

/* A leak stays on the receiver that leaks: given while receiver 1 is in
 * use, it drains receiver 1 after 'receiver 2' selects the other, and
 * after a switch-over hands the starter to receiver 2, at the isentropic
 * rate (adiabatic: tank.heat_tau 0); receiver 2 keeps its air. */
static void
test_leak_stays(void **state)
{
	char err[256];
	as_sim *s = two("16 bar", "24.9 bar", "0.5 m3");
	as_receivers r0, r;
	as_fault f;
	double L = 0.05, m0 = (16 * BAR + P_ATM) * 0.5 / (R_AIR * 318.0);
	double m1, p_want;

	(void)state;
	assert_int_equal(as_fault_parse("leak 0.05 kg/s", 9, 0.0, &f, err,
	                                sizeof err), 0);
	assert_true(as_sim_fault_add(s, &f, err, sizeof err) > 0);
	assert_int_equal(as_sim_select_receiver(s, 2, err, sizeof err), 0);
	as_sim_receivers(s, &r0);
	assert_int_equal(r0.use, 2);
	assert_int_equal(as_sim_run(s, AS_RUN_TIME, 5.0, 0, err, sizeof err),
	                 AS_OK);
	as_sim_receivers(s, &r);
	assert_true(r.p[1] == r0.p[1]);    /* the selected one: untouched */
	m1 = m0 - L * 5.0;
	p_want = (16 * BAR + P_ATM) * pow(m1 / m0, KAPPA) - P_ATM;
	assert_rel(r.p[0], p_want, 1e-6);  /* the leaking one drains */
	as_sim_free(s);

	/* across a switch-over: receiver 1 falls through 15 bar, receiver 2
	 * takes the starter, and the leak drains receiver 1 on */
	s = two("16 bar", "24.9 bar", "0.5 m3");
	assert_true(as_sim_fault_add(s, &f, err, sizeof err) > 0);
	assert_int_equal(as_sim_run(s, AS_RUN_TIME, 20.0, 0, err, sizeof err),
	                 AS_OK);
	assert_non_null(find_event(s, AS_EV_RECEIVER_SWITCH));
	as_sim_receivers(s, &r);
	assert_int_equal(r.use, 2);
	assert_near(r.p[1], 24.9 * BAR, 1e-6);
	m1 = m0 - L * 20.0;
	p_want = (16 * BAR + P_ATM) * pow(m1 / m0, KAPPA) - P_ATM;
	assert_rel(r.p[0], p_want, 1e-6);
	as_sim_free(s);
}

/* A leak's receiver is in its words: "leak 0.05 kg/s receiver 2" reads
 * back as it was written (term 2), a leak without one keeps the old
 * words, and the words alone (as a saved lesson holds them) drain
 * receiver 2 while receiver 1, in use, keeps its air, at the isentropic
 * rate of the closed form. */
static void
test_leak_words(void **state)
{
	char err[256], text[128];
	as_sim *s = two("16 bar", "24.9 bar", "0.5 m3");
	as_receivers r0, r;
	as_fault f, g;
	double m0 = (24.9 * BAR + P_ATM) * 0.5 / (R_AIR * 318.0), m1, p_want;

	(void)state;
	assert_int_equal(as_fault_parse("leak 0.05 kg/s receiver 2 at 1 s", 9,
	                                0.0, &f, err, sizeof err), 0);
	assert_int_equal(f.term, 2);
	assert_near(f.at, 1.0, 1e-12);
	as_fault_format(&f, text, sizeof text);
	assert_string_equal(text, "leak 0.05 kg/s receiver 2 at 1 s");
	assert_int_equal(as_fault_parse(text, 9, 0.0, &g, err, sizeof err), 0);
	assert_int_equal(g.term, 2);
	assert_true(g.value == f.value);
	assert_int_equal(as_fault_parse("leak 0.05 kg/s", 9, 0.0, &g, err,
	                                sizeof err), 0);
	assert_int_equal(g.term, 0);
	as_fault_format(&g, text, sizeof text);
	assert_string_equal(text, "leak 0.05 kg/s");
	assert_int_not_equal(as_fault_parse("leak 0.05 kg/s receiver 3", 9,
	                                    0.0, &g, err, sizeof err), 0);
	assert_non_null(strstr(err, "receiver 1 or 2"));

	assert_int_equal(as_fault_parse("leak 0.05 kg/s receiver 2", 9, 0.0,
	                                &f, err, sizeof err), 0);
	assert_true(as_sim_fault_add(s, &f, err, sizeof err) > 0);
	as_sim_receivers(s, &r0);
	assert_int_equal(r0.use, 1);
	assert_int_equal(as_sim_run(s, AS_RUN_TIME, 5.0, 0, err, sizeof err),
	                 AS_OK);
	as_sim_receivers(s, &r);
	assert_true(r.p[0] == r0.p[0]);
	m1 = m0 - 0.05 * 5.0;
	p_want = (24.9 * BAR + P_ATM) * pow(m1 / m0, KAPPA) - P_ATM;
	assert_rel(r.p[1], p_want, 1e-6);
	as_sim_free(s);
}

/* A start across a switch-over: its figures are per receiver (each one's
 * pressure at the button and at the end, as the receivers read), and its
 * drop is the sum of the two receivers' drops, the air it took from both:
 * the receivers' mass loss (from their pressures and temperatures) is
 * the start's air_used_kg.  One receiver has no per-receiver figures. */
static void
test_start_figures(void **state)
{
	char err[256];
	as_sim *s = two("16 bar", "24.9 bar", "0.5 m3");
	as_receivers a, b;
	const as_metrics *m;
	double lost = 0.0;

	(void)state;
	as_sim_receivers(s, &a);
	assert_int_equal(as_sim_start(s, err, sizeof err), 0);
	assert_int_equal(as_sim_run(s, AS_RUN_OUTCOME, 0, 0, err, sizeof err),
	                 AS_STOPPED);
	assert_non_null(find_event(s, AS_EV_RECEIVER_SWITCH));
	as_sim_receivers(s, &b);
	m = as_sim_metrics(s);
	assert_true(m->success);
	for (int r = 0; r < 2; r++) {
		assert_near(m->recv_start_bar[r] * BAR, a.p[r], 1e-6);
		assert_near(m->recv_end_bar[r] * BAR, b.p[r], 1e-6);
		lost += ((a.p[r] + P_ATM) / a.temp[r] - (b.p[r] + P_ATM) /
		         b.temp[r]) * 0.5 / R_AIR;
	}
	assert_near(m->bottle_start_bar, 16.0, 1e-9);
	assert_near(m->bottle_end_bar * BAR, b.p[1], 1e-6);   /* in use */
	assert_near(m->bottle_drop_bar, m->recv_start_bar[0] -
	            m->recv_end_bar[0] + m->recv_start_bar[1] -
	            m->recv_end_bar[1], 1e-12);
	assert_true(m->bottle_drop_bar > 9.0);   /* not 16 - 15.4 */
	assert_rel(lost, m->air_used_kg, 1e-6);
	/* the metric table reads them by name (report, expect, CSV) */
	for (int r = 0; r < 2; r++) {
		char name[32];
		const char *text;
		double v = NAN;

		snprintf(name, sizeof name, "receiver%d_start_bar", r + 1);
		assert_int_equal(as_metric_get(m, name, &v, &text), 1);
		assert_near(v * BAR, a.p[r], 1e-6);
		snprintf(name, sizeof name, "receiver%d_end_bar", r + 1);
		assert_int_equal(as_metric_get(m, name, &v, &text), 1);
		assert_near(v * BAR, b.p[r], 1e-6);
	}
	assert_true(as_metrics_per_receiver(m));
	assert_true(as_metric_shown(m, as_metric_count_all() - 1));
	as_sim_free(s);
	s = tu_sim_with(NULL, NULL);
	assert_int_equal(as_sim_start(s, err, sizeof err), 0);
	assert_true(isnan(as_sim_metrics(s)->recv_start_bar[0]));
	/* one receiver: listed nowhere, the common metrics still are */
	assert_false(as_metric_shown(as_sim_metrics(s), as_metric_count()));
	assert_true(as_metric_shown(as_sim_metrics(s), as_metric_count() - 1));
	as_sim_free(s);
}

/* A receiver left at the switch-over is not taken back: once the second
 * has drained to it too, the one in use stays and time goes on (two
 * receivers at the level, each within the root's tolerance of it, once
 * handed over to each other at every step with time standing still).
 * And one standing only 50 Pa above the level is not taken at all. */
static void
test_switch_over_once(void **state)
{
	char err[256];
	as_sim *s = two("16 bar", "15.5 bar", "0.05 m3");
	as_receivers r;
	as_fault f;

	(void)state;
	assert_int_equal(as_fault_parse("leak 0.05 kg/s", 9, 0.0, &f, err,
	                                sizeof err), 0);
	assert_true(as_sim_fault_add(s, &f, err, sizeof err) > 0);
	/* receiver 1 reaches 15 bar at about 7.8 s (as test_switch_over
	 * works out) and drains on (its leak stays on it); a second leak
	 * given at 9 s acts on receiver 2 (0.05 m3), in use then, which
	 * reaches its 15 bar some 0.4 s later; by 12 s it is well below */
	assert_int_equal(as_sim_run(s, AS_RUN_TIME, 9.0, 0, err, sizeof err),
	                 AS_OK);
	assert_true(as_sim_fault_add(s, &f, err, sizeof err) > 0);
	assert_int_equal(as_sim_run(s, AS_RUN_TIME, 3.0, 0, err, sizeof err),
	                 AS_OK);
	assert_int_equal(count_events(s, AS_EV_RECEIVER_SWITCH), 1);
	as_sim_receivers(s, &r);
	assert_int_equal(r.use, 2);
	assert_true(r.p[1] < 14 * BAR);   /* the one in use drained on */
	assert_true(r.p[0] < 15 * BAR);
	as_sim_free(s);

	s = two("16 bar", "15.0005 bar", "0.5 m3");
	assert_true(as_sim_fault_add(s, &f, err, sizeof err) > 0);
	assert_int_equal(as_sim_run(s, AS_RUN_TIME, 12.0, 0, err, sizeof err),
	                 AS_OK);
	assert_int_equal(count_events(s, AS_EV_RECEIVER_SWITCH), 0);
	as_sim_receivers(s, &r);
	assert_int_equal(r.use, 1);
	assert_true(r.p[0] < 15 * BAR);
	as_sim_free(s);
}

static void
test_compressor_charges_both(void **state)
{
	char err[256];
	const char *kv[] = { "tank.count", "2", "tank.pressure", "10 bar",
	                     "tank2.pressure", "12 bar", "tank2.volume", "1 m3",
	                     "compressor.mode", "on", "tank.heat_tau", "0",
	                     NULL };
	as_sim *s = tu_sim_kv(kv);
	as_receivers a, b;
	double m0, m1;

	(void)state;
	as_sim_receivers(s, &a);
	assert_int_equal(as_sim_run(s, AS_RUN_TIME, 100.0, 0, err, sizeof err),
	                 AS_OK);
	as_sim_receivers(s, &b);
	m0 = ((a.p[0] + P_ATM) * 0.5 / a.temp[0] + (a.p[1] + P_ATM) * 1.0 /
	      a.temp[1]) / R_AIR;
	m1 = ((b.p[0] + P_ATM) * 0.5 / b.temp[0] + (b.p[1] + P_ATM) * 1.0 /
	      b.temp[1]) / R_AIR;
	assert_rel(m1 - m0, Q * 100.0, 1e-9);
	/* shared by volume: each rises by kappa R T q_i t / V_i, the same */
	assert_rel(b.p[0] - a.p[0], KAPPA * R_AIR * 318.0 * Q * 100.0 / 1.5,
	           1e-9);
	assert_rel(b.p[1] - a.p[1], KAPPA * R_AIR * 318.0 * Q * 100.0 / 1.5,
	           1e-9);
	as_sim_free(s);
}

/* Each receiver's own charging valve: receiver 2 (1 m3) at 24 bar reaches
 * the 25 bar cut-out first and is shut off; the compressor runs on into
 * receiver 1 alone until it too is charged, and only then stops.  By hand
 * (dp_i/dt = kappa R T_in q_i / V_i): together at kappa R T Q / 1.5 until
 * receiver 2 gains 1 bar (receiver 1 then at 11 bar), then receiver 1
 * alone at kappa R T Q / 0.5 for its last 14 bar. */
static void
test_compressor_charges_each(void **state)
{
	char err[256];
	const char *kv[] = { "tank.count", "2", "tank.pressure", "10 bar",
	                     "tank2.pressure", "24 bar", "tank2.volume", "1 m3",
	                     "compressor.mode", "on", "tank.heat_tau", "0",
	                     NULL };
	as_sim *s = tu_sim_kv(kv);
	const as_event *off;
	as_receivers r;
	double rate = KAPPA * R_AIR * 318.0 * Q;
	double t1 = 1.0 * BAR / (rate / 1.5), t2 = 14.0 * BAR / (rate / 0.5);

	(void)state;
	assert_int_equal(as_sim_run(s, AS_RUN_TIME, 2000.0, 0, err, sizeof err),
	                 AS_OK);
	off = find_event(s, AS_EV_COMPRESSOR_OFF);
	assert_non_null(off);
	assert_rel(off->t, t1 + t2, 1e-4);
	as_sim_receivers(s, &r);
	assert_near(r.p[0], 25.0 * BAR, 10.0);
	assert_near(r.p[1], 25.0 * BAR, 10.0);
	as_sim_free(s);
}

/* A start from a receiver drained at rest below the switch-over hands
 * over at the button to the other, above it; the low-air alarm and
 * interlock look at the receiver the start will draw on. */
static void
test_switch_at_button(void **state)
{
	char err[256];
	as_sim *s = two("10 bar", "24.9 bar", "0.5 m3");
	as_interlock il[AS_IL_COUNT];
	as_receivers r;

	(void)state;
	as_sim_interlocks(s, il, AS_IL_COUNT);
	assert_false(il[AS_IL_LOW_AIR].active);
	assert_near(il[AS_IL_LOW_AIR].value, 24.9, 1e-9);
	assert_int_equal(as_sim_alarms(s) & AS_ALARM_LOW_AIR, 0);
	assert_int_equal(as_sim_start(s, err, sizeof err), 0);
	assert_non_null(find_event(s, AS_EV_RECEIVER_SWITCH));
	as_sim_receivers(s, &r);
	assert_int_equal(r.use, 2);
	assert_near(as_sim_metrics(s)->bottle_start_bar, 24.9, 1e-9);
	as_sim_free(s);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_both_equalises),
		cmocka_unit_test(test_switch_over),
		cmocka_unit_test(test_switch_over_once),
		cmocka_unit_test(test_leak_stays),
		cmocka_unit_test(test_leak_words),
		cmocka_unit_test(test_start_figures),
		cmocka_unit_test(test_compressor_charges_both),
		cmocka_unit_test(test_compressor_charges_each),
		cmocka_unit_test(test_switch_at_button),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
