/*
 * test_image_check.c - images crafted the way an adversary crafts them:
 * one member of a simulation or a scenario changed and the image written
 * by the engine's own writer, so its checksum is good.  Each must be
 * refused by the reader with the member, its value and what is allowed;
 * the image untouched still loads, and the front end's pointers never
 * come back from one.
 */
#include "testutil.h"

#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include "airstart/sim.h"
#include "sim/engine_impl.h"
#include "sim/scenario_impl.h"
#include "sim/image.h"
#include "sim/model.h"

/* A start two seconds in under the PID controller (its sampling is
 * live), with a fault in the table and events in the log. */
static as_sim *
running(void)
{
	const char *kv[] = { "control.mode", "pid", NULL };
	as_sim *s = tu_sim_kv(kv);
	char err[256];
	as_fault f;

	memset(&f, 0, sizeof f);
	f.kind = AS_FAULT_MISFIRE;
	f.cylinders = 1u << 2;
	f.trigger = AS_TRIG_AT;
	f.at = 5.0;
	assert_true(as_sim_fault_add(s, &f, err, sizeof err) > 0);
	assert_int_equal(as_sim_start(s, err, sizeof err), 0);
	assert_int_equal(as_sim_run(s, AS_RUN_TIME, 2.0, AS_EV_COUNT, err,
	                            sizeof err), AS_OK);
	assert_true(s->n_events > 0);
	assert_int_equal(s->faults.n, 1);
	assert_true(s->ctl.active);
	return s;
}

/* The image of s after edit, read back: NULL with err. */
static as_sim *
read_edited(const as_sim *s, void (*edit)(as_sim *), char *err,
            size_t errlen)
{
	as_sim *c = as_sim_dup(s), *back;
	size_t len = 0;
	void *img;

	assert_non_null(c);
	edit(c);
	img = as_sim_image(c, &len);
	assert_non_null(img);
	/* the copy's own edits may not be freeable as they stand */
	c->n_events = s->n_events;
	as_sim_free(c);
	err[0] = '\0';
	back = as_sim_from_image(img, len, err, errlen);
	free(img);
	return back;
}

static void e_crank_next(as_sim *s) { s->crank_next = 99; }
static void e_crank_cyl(as_sim *s) { s->crank[3].cyl = 40; }
static void e_crank_kind(as_sim *s) { s->crank[0].kind = 9; }
static void e_n_crank(as_sim *s) { s->n_crank = SIM_MAX_CRANK_EVENTS + 5; }
static void e_fault_kind(as_sim *s) { s->faults.slot[0].f.kind = 99; }
static void e_fault_count(as_sim *s) { s->faults.n = AS_MAX_FAULTS + 1; }
static void e_fault_state(as_sim *s) { s->faults.slot[0].state = 7; }
static void e_fault_atoms(as_sim *s)
{
	s->faults.slot[0].f.trigger = AS_TRIG_WHEN;
	s->faults.slot[0].f.when.n = 100;
}
static void e_event_kind(as_sim *s) { s->events[0].kind = 77; }
static void e_event_text(as_sim *s)
{
	memset(s->events[0].text, 'x', sizeof s->events[0].text);
}
static void e_pending(as_sim *s) { s->pend.n = SIM_PENDING_MAX + 1; }
static void e_time_nan(as_sim *s) { s->t = NAN; }
static void e_time_huge(as_sim *s) { s->t = 1e300; }
static void e_step_zero(as_sim *s) { s->h = 0.0; }
static void e_state_inf(as_sim *s) { s->y[Y_OMEGA] = INFINITY; }
static void e_ny(as_sim *s) { s->ny = RK_MAX_DIM + 8; }
static void e_yb(as_sim *s) { s->yb = 30; }
static void e_seq_state(as_sim *s) { s->seq.state = 42; }
static void e_seq_on_gas(as_sim *s) { s->seq.on_gas = 3; }
static void e_seq_changeover(as_sim *s) { s->seq.t_changeover = INFINITY; }
static void e_seq_reason(as_sim *s)
{
	memset(s->seq.reason, 'r', sizeof s->seq.reason);
}
static void e_ctl_behind(as_sim *s) { s->ctl.t_next = s->t - 1e6; }
static void e_notch(as_sim *s) { s->ctl.nf.n = NOTCH_SECTIONS + 6; }
static void e_pcv_pending(as_sim *s) { s->ctl.pcv.npend = ACT_MAX_PENDING + 1; }
static void e_alarms(as_sim *s) { s->al.n = AS_MAX_ALARMS + 1; }
static void e_alarm_kind(as_sim *s)
{
	s->al.n = 1;
	s->al.next_id = 1;
	s->al.rec[0].id = 1;
	s->al.rec[0].kind = 12;
}
static void e_recv_use(as_sim *s) { s->recv_use = 7; }
static void e_comp_mode(as_sim *s) { s->comp_mode = -3; }
static void e_shutdown(as_sim *s) { s->shutdown = 5; }
static void e_cylinders(as_sim *s) { s->p.cylinders = AS_MAX_CYLINDERS; }
static void e_param_choice(as_sim *s) { s->p.control_mode = 99; }
static void e_misfire(as_sim *s) { s->misfire = 1u << 30; }

static const struct {
	const char *name;
	void (*edit)(as_sim *);
	const char *want;   /* in the message */
} sim_cases[] = {
	{ "crank cursor", e_crank_next, "next crank event is 99 (allowed 0 .. " },
	{ "crank cylinder", e_crank_cyl, "crank-angle events differ" },
	{ "crank kind", e_crank_kind, "crank-angle events differ" },
	{ "crank count", e_n_crank, "crank events is 85 (allowed 36 .. 36)" },
	{ "fault kind", e_fault_kind, "fault slot 0: kind is 99 (allowed 0 .. " },
	{ "fault count", e_fault_count, "faults is 17 (allowed 0 .. 16)" },
	{ "fault state", e_fault_state, "fault slot's state is 7 (allowed 0 .. 2)" },
	{ "fault atoms", e_fault_atoms, "condition's atoms is 100 (allowed 0 .. 8)" },
	{ "event kind", e_event_kind, "kind of event 1 is 77 (allowed 0 .. " },
	{ "event text", e_event_text, "text of event 1 has no end" },
	{ "pending", e_pending, "events pending is 65 (allowed 0 .. 64)" },
	{ "time nan", e_time_nan, "time (s) is nan (allowed " },
	{ "time huge", e_time_huge, "time (s) is 1e+300 (allowed " },
	{ "step zero", e_step_zero, "next step (s) is 0 (allowed " },
	{ "state inf", e_state_inf, "speed (rad/s) is inf (allowed -100000 .. 100000)" },
	{ "state size", e_ny, "state size is 40 (allowed " },
	{ "receiver index", e_yb, "index of the receiver apart is 30 (allowed 0 .. 0)" },
	{ "sequence state", e_seq_state, "sequence state is 42 (allowed 0 .. 7)" },
	{ "sequence on gas", e_seq_on_gas, "sequence on gas is 3" },
	{ "sequence changeover", e_seq_changeover, "sequence changeover time" },
	{ "sequence reason", e_seq_reason, "sequence reason has no end" },
	{ "controller behind", e_ctl_behind, "controller's next sample (s) is " },
	{ "notch", e_notch, "notch sections is 9 (allowed 0 .. 3)" },
	{ "set point queue", e_pcv_pending, "set point's pending commands is 257" },
	{ "alarm count", e_alarms, "alarm records is 33 (allowed 0 .. 32)" },
	{ "alarm kind", e_alarm_kind, "kind of alarm record 0 is 12 (allowed 0 .. 2)" },
	{ "receiver", e_recv_use, "receiver in use is 7 (allowed 0 .. 0)" },
	{ "compressor", e_comp_mode, "compressor mode is -3 (allowed 0 .. 2)" },
	{ "shutdown", e_shutdown, "shutdown is 5 (allowed 0 .. 2)" },
	{ "cylinders", e_cylinders, "engine.cylinders is 20, its model's 9" },
	{ "choice", e_param_choice, "parameter control.mode is 99 (allowed 0 .. " },
	{ "misfire", e_misfire, "misfiring cylinders is 0x40000000 (allowed bits 0x1ff)" },
};

static void
test_sim_fields_refused(void **state)
{
	as_sim *s = running();
	char err[512];
	int bad = 0;

	(void)state;
	for (size_t i = 0; i < sizeof sim_cases / sizeof sim_cases[0]; i++) {
		as_sim *back = read_edited(s, sim_cases[i].edit, err, sizeof err);

		if (back != NULL) {
			as_sim_free(back);
			print_error("%s: a crafted image was accepted\n",
			            sim_cases[i].name);
			bad++;
		} else if (strncmp(err, "the simulation image: ", 22) != 0 ||
		           strstr(err, sim_cases[i].want) == NULL) {
			print_error("%s: \"%s\", not \"%s\"\n", sim_cases[i].name,
			            err, sim_cases[i].want);
			bad++;
		}
	}
	as_sim_free(s);
	assert_int_equal(bad, 0);
}

static void e_none(as_sim *s) { (void)s; }

/* The untouched image loads and continues; pointers in the attachments'
 * place are never taken from the file. */
static void
test_sim_clean_loads(void **state)
{
	as_sim *s = running(), *back;
	char err[512];
	const sim_attach zero = { 0 };
	img_head h;
	size_t len = 0;
	void *img;

	(void)state;
	back = read_edited(s, e_none, err, sizeof err);
	if (back == NULL)
		fail_msg("the image as written: %s", err);
	assert_int_equal(as_sim_run(back, AS_RUN_TIME, 0.5, AS_EV_COUNT, err,
	                            sizeof err), AS_OK);
	as_sim_free(back);
	/* bytes where the front end's pointers sit (the writer leaves
	 * zeros: a file changed after it was written), the sum made good */
	img = as_sim_image(s, &len);
	assert_non_null(img);
	memset((unsigned char *)img + sizeof h + offsetof(as_sim, att), 0x41,
	       sizeof s->att);
	memcpy(&h, img, sizeof h);
	h.sum = fnv1a_more(FNV_START, (unsigned char *)img + sizeof h,
	                   len - sizeof h);
	memcpy(img, &h, sizeof h);
	back = as_sim_from_image(img, len, err, sizeof err);
	free(img);
	if (back == NULL)
		fail_msg("the image with bytes in the attachments: %s", err);
	assert_memory_equal(&back->att, &zero, sizeof zero);
	assert_int_equal(as_sim_run(back, AS_RUN_TIME, 0.5, AS_EV_COUNT, err,
	                            sizeof err), AS_OK);
	as_sim_free(back);
	as_sim_free(s);
}

/* The scenario: a copy changed, imaged and read back. */
static void sc_nfaults(as_scenario *sc) { sc->nfaults = AS_MAX_FAULTS + 4; }
static void sc_fault_kind(as_scenario *sc)
{
	sc->nfaults = 1;
	sc->fault_id[0] = 1;
	memset(&sc->faults[0], 0, sizeof sc->faults[0]);
	sc->faults[0].kind = 31;
}
static void sc_fault_id(as_scenario *sc)
{
	sc->nfaults = 1;
	sc->fault_id[0] = -4;
	memset(&sc->faults[0], 0, sizeof sc->faults[0]);
	sc->faults[0].kind = AS_FAULT_STARTER_WEAR;
	sc->faults[0].value = 0.5;
}
static void sc_name(as_scenario *sc) { memset(sc->name, 'n', sizeof sc->name); }
static void sc_choice(as_scenario *sc) { sc->p.speed_filter = 9; }
static void sc_range(as_scenario *sc) { sc->p.rtol = 1e-30; }
static void sc_nan(as_scenario *sc) { sc->p.tank_pressure = NAN; }
static void sc_catalogue(as_scenario *sc)
{
	memset(sc->p.catalogue, 'c', sizeof sc->p.catalogue);
}

static const struct {
	const char *name;
	void (*edit)(as_scenario *);
	const char *want;
} sc_cases[] = {
	{ "fault count", sc_nfaults, "prepared faults is 20 (allowed 0 .. 16)" },
	{ "fault kind", sc_fault_kind, "prepared fault 1: kind is 31 (allowed 0 .. " },
	{ "fault id", sc_fault_id, "prepared fault's id is -4 (allowed 1 .. " },
	{ "name", sc_name, "name has no end within its 64 bytes" },
	{ "choice", sc_choice, "parameter control.filter is 9 (allowed 0 .. 2)" },
	{ "range", sc_range, "parameter solver.rtol is 1e-30 (allowed " },
	{ "nan", sc_nan, "parameter tank.pressure is nan (allowed " },
	{ "catalogue path", sc_catalogue, "starter.catalogue has no end" },
};

static void
test_scenario_fields_refused(void **state)
{
	as_scenario *base = tu_nominal();
	char err[512];
	int bad = 0;

	(void)state;
	for (size_t i = 0; i < sizeof sc_cases / sizeof sc_cases[0]; i++) {
		as_scenario *c = as_scenario_dup(base), *back;
		size_t len = 0;
		void *img;

		assert_non_null(c);
		sc_cases[i].edit(c);
		img = as_scenario_image(c, &len);
		assert_non_null(img);
		as_scenario_free(c);
		err[0] = '\0';
		back = as_scenario_from_image(img, len, err, sizeof err);
		free(img);
		if (back != NULL) {
			as_scenario_free(back);
			print_error("%s: a crafted image was accepted\n",
			            sc_cases[i].name);
			bad++;
		} else if (strncmp(err, "the scenario image: ", 20) != 0 ||
		           strstr(err, sc_cases[i].want) == NULL) {
			print_error("%s: \"%s\", not \"%s\"\n", sc_cases[i].name,
			            err, sc_cases[i].want);
			bad++;
		}
	}
	as_scenario_free(base);
	assert_int_equal(bad, 0);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_sim_fields_refused),
		cmocka_unit_test(test_sim_clean_loads),
		cmocka_unit_test(test_scenario_fields_refused),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
