/*
 * test_model.c - the immutable model shared, the state copied: a copy of a
 * simulation points at its original's model (and is under 30 KB where the
 * whole value was 147 KB), outlives the original and continues bit for
 * bit; copies taken and freed in threads at once leave the count right;
 * a start on the same scenario shares the last one's model, and a changed
 * scenario builds its own; a catalogue packs to its cells in use and back;
 * an image carries what rebuilds the model and is refused when the model
 * rebuilt is not the one saved, or when the layout is another build's.
 */
#include "testutil.h"

#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#include "airstart/sim.h"
#include "sim/engine_impl.h"
#include "sim/image.h"
#include "sim/scenario_impl.h"

static as_sim *
started(const as_scenario *sc)
{
	char err[256];
	as_sim *s = as_sim_new(sc, err, sizeof err);

	if (s == NULL || as_sim_start(s, err, sizeof err) != 0)
		fail_msg("%s", err);
	if (as_sim_run(s, AS_RUN_TIME, 2.0, AS_EV_COUNT, err, sizeof err) !=
	    AS_OK)
		fail_msg("%s", err);
	return s;
}

static void
run_to_end(as_sim *s)
{
	char err[256];
	as_status st = as_sim_run(s, AS_RUN_END, 0, AS_EV_COUNT, err,
	                          sizeof err);

	if (st != AS_OK && st != AS_STOPPED)
		fail_msg("run: %s", err);
}

static void
assert_same_run(const as_sim *a, const as_sim *b)
{
	assert_true(a->t == b->t);
	assert_int_equal(a->steps, b->steps);
	assert_memory_equal(a->y, b->y, sizeof a->y);
	assert_memory_equal(&a->m, &b->m, sizeof a->m);
	assert_int_equal(as_sim_event_count(a), as_sim_event_count(b));
	for (int i = 0; i < as_sim_event_count(a); i++)
		assert_memory_equal(as_sim_event_at(a, i), as_sim_event_at(b, i),
		                    sizeof(as_event));
}

/* The copy shares the model and holds only the state: the struct and the
 * log, under 30 KB at the start button (the whole value was 147 KB). */
static void
test_copy_shares_the_model(void **state)
{
	as_scenario *sc = tu_nominal();
	char err[256];
	as_sim *s = as_sim_new(sc, err, sizeof err), *d, *e;

	(void)state;
	assert_non_null(s);
	d = as_sim_dup(s);
	assert_non_null(d);
	assert_ptr_equal(d->model, s->model);
	assert_int_equal(atomic_load(&s->model->refs), 2);
	assert_true(sizeof *d + (size_t)d->n_events * sizeof(as_event) <
	            30 * 1024);
	/* the model is no part of the state a copy carries */
	assert_true(sizeof(sim_model) > 100 * 1024);
	as_sim_free(d);
	assert_int_equal(atomic_load(&s->model->refs), 1);

	/* a copy outlives its original and goes on as the original would */
	as_sim_free(s);
	s = started(sc);
	d = as_sim_dup(s);
	e = as_sim_dup(s);
	as_sim_free(s);
	run_to_end(d);
	run_to_end(e);
	assert_same_run(d, e);
	as_sim_free(d);
	as_sim_free(e);
	as_scenario_free(sc);
}

typedef struct dup_job {
	const as_sim *s;
	int rounds;
} dup_job;

static void *
dup_free_loop(void *ud)
{
	const dup_job *j = ud;

	for (int i = 0; i < j->rounds; i++) {
		as_sim *d = as_sim_dup(j->s);

		if (d == NULL)
			return (void *)1;
		as_sim_free(d);
	}
	return NULL;
}

/* Threads that copy and free one simulation at once (a sweep's workers)
 * leave its model counted right: back at the one reference. */
static void
test_threads_count_right(void **state)
{
	as_scenario *sc = tu_nominal();
	char err[256];
	as_sim *s = as_sim_new(sc, err, sizeof err);
	pthread_t th[4];
	dup_job j = { s, 2000 };
	void *r;

	(void)state;
	assert_non_null(s);
	for (int i = 0; i < 4; i++)
		assert_int_equal(pthread_create(&th[i], NULL, dup_free_loop, &j), 0);
	for (int i = 0; i < 4; i++) {
		assert_int_equal(pthread_join(th[i], &r), 0);
		assert_null(r);
	}
	assert_int_equal(atomic_load(&s->model->refs), 1);
	as_sim_free(s);
	as_scenario_free(sc);
}

/* A start on the same scenario shares the last one's model and runs the
 * same as one that built its own; a scenario set otherwise builds its
 * own. */
static void
test_new_like_shares(void **state)
{
	as_scenario *sc = tu_nominal();
	char err[256];
	as_sim *a = started(sc), *b, *c;

	(void)state;
	b = as_sim_new_like(sc, NULL, a, err, sizeof err);
	c = as_sim_new(sc, err, sizeof err);
	assert_non_null(b);
	assert_non_null(c);
	assert_ptr_equal(b->model, a->model);
	assert_ptr_not_equal(c->model, a->model);
	assert_true(b->model->sum == c->model->sum);
	assert_int_equal(as_sim_start(b, err, sizeof err), 0);
	assert_int_equal(as_sim_start(c, err, sizeof err), 0);
	run_to_end(b);
	run_to_end(c);
	assert_same_run(b, c);
	as_sim_free(b);
	as_sim_free(c);

	assert_int_equal(as_scenario_set(sc, "engine.inertia", "1500", err,
	                                 sizeof err), 0);
	b = as_sim_new_like(sc, NULL, a, err, sizeof err);
	assert_non_null(b);
	assert_ptr_not_equal(b->model, a->model);
	assert_true(b->model->em.i_base != a->model->em.i_base);
	as_sim_free(b);
	as_sim_free(a);
	as_scenario_free(sc);
}

/* The packed catalogue is its cells in use (the nominal starter's are a
 * small part of the 64 x 64 table) and reads back the same table. */
static void
test_catalogue_packs(void **state)
{
	as_scenario *sc = tu_nominal();
	const as_catalogue *c = &sc->cat;
	size_t n = cat_pack_size(c);
	size_t cells = (size_t)c->n_speed * (size_t)c->n_pressure;
	unsigned char *buf = malloc(n);
	as_catalogue *back = malloc(sizeof *back);
	char err[160];

	(void)state;
	assert_non_null(buf);
	assert_non_null(back);
	/* three counts; doubles: the two tables, the two axes, the free
	 * speed of each pressure row, the two guesses and the axes'
	 * reciprocals */
	assert_int_equal(n, 12 + 8 * (2 * cells + 2 * (size_t)c->n_speed +
	                              3 * (size_t)c->n_pressure + 2));
	assert_true(n < sizeof *c / 4);
	cat_pack(c, buf);
	assert_int_equal(cat_unpack(buf, n, back, err, sizeof err), 0);
	assert_true(cat_same_data(c, back));
	assert_int_equal(back->prepared, c->prepared);
	assert_memory_equal(back->free_speed, c->free_speed,
	                    (size_t)c->n_pressure * sizeof(double));
	assert_true(back->speed_guess == c->speed_guess);
	assert_int_equal(cat_unpack(buf, n - 1, back, err, sizeof err), -1);
	assert_non_null(strstr(err, "bytes where"));
	free(buf);
	free(back);
	as_scenario_free(sc);
}

/* The image's header sum made right again after a change on purpose, so
 * that only the check under test can refuse it. */
static void
reseal(unsigned char *img, size_t len)
{
	img_head h;

	memcpy(&h, img, sizeof h);
	h.sum = fnv1a_more(FNV_START, img + sizeof h, len - sizeof h);
	memcpy(img, &h, sizeof h);
}

/* The image rebuilds the model from what it was built from, leaves the
 * starter table out when the scenario given has it, and is refused when
 * the model rebuilt is not the one saved or the layout is another's. */
static void
test_image_rebuilds_and_checks(void **state)
{
	as_scenario *sc = tu_nominal();
	as_sim *s = started(sc), *r;
	size_t len, blen;
	unsigned char *img = as_sim_image(s, &len);
	unsigned char *based = as_sim_image_on(s, sc, &blen);
	img_head h;
	img_model im;
	size_t at = sizeof h + sizeof *s;
	char err[300];

	(void)state;
	assert_non_null(img);
	assert_non_null(based);
	assert_int_equal(len - blen, cat_pack_size(&sc->cat));
	assert_true(blen < 40 * 1024);

	r = as_sim_from_image_on(based, blen, sc, err, sizeof err);
	if (r == NULL)
		fail_msg("%s", err);
	assert_true(r->model->sum == s->model->sum);
	assert_ptr_not_equal(r->model, s->model);
	assert_null(as_sim_from_image(based, blen, err, sizeof err));
	assert_non_null(strstr(err, "shares its starter catalogue"));
	run_to_end(r);
	run_to_end(s);
	assert_same_run(r, s);
	as_sim_free(r);

	/* a model saved otherwise than it rebuilds: refused by its sum */
	memcpy(&im, img + at, sizeof im);
	im.p.inertia *= 1.01;
	memcpy(img + at, &im, sizeof im);
	reseal(img, len);
	assert_null(as_sim_from_image(img, len, err, sizeof err));
	assert_non_null(strstr(err, "differs from the one saved"));

	/* parameters no simulation is made with: refused before any table
	 * is built from them */
	im.p.cylinders = AS_MAX_CYLINDERS + 1000;
	memcpy(img + at, &im, sizeof im);
	reseal(img, len);
	assert_null(as_sim_from_image(img, len, err, sizeof err));
	assert_non_null(strstr(err, "no simulation is made with"));

	/* another build's layout, the struct's size the same */
	memcpy(&h, img, sizeof h);
	h.layout ^= 1;
	memcpy(img, &h, sizeof h);
	assert_null(as_sim_from_image(img, len, err, sizeof err));
	assert_non_null(strstr(err, "another build"));

	free(img);
	free(based);
	as_sim_free(s);
	as_scenario_free(sc);
}

/* A scenario image leaves its 68 KB table out: its cells in use follow,
 * or nothing when the base given has the same table. */
static void
test_scenario_image_small(void **state)
{
	as_scenario *sc = tu_nominal(), *r;
	size_t len, blen;
	void *img = as_scenario_image(sc, &len);
	void *based = as_scenario_image_on(sc, sc, &blen);
	char err[300];

	(void)state;
	assert_non_null(img);
	assert_non_null(based);
	assert_int_equal(len, sizeof(img_head) + sizeof *sc -
	                 sizeof(as_catalogue) + cat_pack_size(&sc->cat));
	assert_int_equal(blen, len - cat_pack_size(&sc->cat));
	r = as_scenario_from_image(img, len, err, sizeof err);
	if (r == NULL)
		fail_msg("%s", err);
	assert_true(cat_same_data(&r->cat, &sc->cat));
	assert_memory_equal(&r->p, &sc->p, sizeof sc->p);
	as_scenario_free(r);
	r = as_scenario_from_image_on(based, blen, sc, err, sizeof err);
	if (r == NULL)
		fail_msg("%s", err);
	assert_memory_equal(&r->cat, &sc->cat, sizeof sc->cat);
	as_scenario_free(r);
	assert_null(as_scenario_from_image(based, blen, err, sizeof err));
	free(img);
	free(based);
	as_scenario_free(sc);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_copy_shares_the_model),
		cmocka_unit_test(test_threads_count_right),
		cmocka_unit_test(test_new_like_shares),
		cmocka_unit_test(test_catalogue_packs),
		cmocka_unit_test(test_image_rebuilds_and_checks),
		cmocka_unit_test(test_scenario_image_small),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
