/*
 * test_plant_share.c - what a plant shares and what a reset costs: the
 * four generator sets of gensets-4.ini share one prepared scenario and one
 * model; a copy of a plant and a plant at rest again (as_plant_at_rest,
 * the REPL's `reset') share the plant's base and its engines' models; and
 * none of it moves a number: a plant at rest again, after a start and
 * time run on it, starts to the same bits as one made afresh, and so does
 * one read back from an image.  Engines in step (one scenario, pressed
 * together) are stepped once an interval and copied to the others, to
 * the same bits as each stepped on its own; engines out of step (another
 * crank angle, a later button) are each stepped.  Run from the project
 * root.
 */
#include "testutil.h"
#include "plant_testutil.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "airstart/plant.h"
#include "sim/engine_impl.h"
#include "sim/plant_impl.h"

#define FERRY "scenarios/plants/ferry.ini"

/* a and b to the bit: the clock, the receivers, the books, and every
 * engine's figures and events */
static void
assert_same_plant(const as_plant *a, const as_plant *b)
{
	const as_plant_desc *d = as_plant_desc_of(a);
	as_plant_books ba, bb;

	assert_memory_equal(&a->t, &b->t, sizeof a->t);
	assert_memory_equal(a->r, b->r, sizeof a->r);
	as_plant_books_get(a, &ba);
	as_plant_books_get(b, &bb);
	assert_memory_equal(&ba, &bb, sizeof ba);
	for (int i = 0; i < as_plant_desc_engines(d); i++) {
		const as_sim *x = as_plant_sim(a, i), *y = as_plant_sim(b, i);
		assert_memory_equal(as_sim_metrics(x), as_sim_metrics(y),
		                    sizeof(as_metrics));
		assert_int_equal(as_sim_event_count(x), as_sim_event_count(y));
		for (int k = 0; k < as_sim_event_count(x); k++)
			assert_memory_equal(as_sim_event_at(x, k),
			                    as_sim_event_at(y, k), sizeof(as_event));
		assert_memory_equal(x->y, y->y, sizeof x->y);
	}
}

static void
equal_engines_share_one_model(void **state)
{
	as_plant_desc *d = load_ok(GENSETS);
	as_plant *p = new_ok(d);
	(void)state;

	for (int i = 1; i < 4; i++) {
		assert_ptr_equal(p->sim[i]->model, p->sim[0]->model);
		assert_ptr_equal(p->base->prep[i], p->base->prep[0]);
		assert_ptr_equal(p->base->rest[i]->model, p->sim[0]->model);
		assert_null(p->base->own[i]);
	}
	/* the engines at rest kept, the plant's four copies of them, and
	 * nothing else hold the model */
	assert_int_equal(atomic_load(&p->sim[0]->model->refs), 8);
	as_plant_free(p);
	as_plant_desc_free(d);
}

static void
other_scenarios_do_not_share(void **state)
{
	as_plant_desc *d = load_ok(FERRY);
	as_plant *p = new_ok(d);
	(void)state;

	/* P1 and P2 (six and eight cylinders) and the generator sets: three
	 * models; the three generator sets one */
	assert_true(p->sim[0]->model != p->sim[1]->model);
	assert_true(p->sim[0]->model != p->sim[2]->model);
	assert_true(p->sim[1]->model != p->sim[2]->model);
	assert_ptr_equal(p->sim[3]->model, p->sim[2]->model);
	assert_ptr_equal(p->sim[4]->model, p->sim[2]->model);
	assert_true(p->base->prep[0] != p->base->prep[1]);
	assert_ptr_equal(p->base->prep[4], p->base->prep[2]);
	as_plant_free(p);
	as_plant_desc_free(d);
}

static void
copy_and_reset_share_the_base(void **state)
{
	as_plant_desc *d = load_ok(GENSETS);
	as_plant *p = new_ok(d), *c, *q;
	char err[800];
	(void)state;

	c = as_plant_dup(p);
	assert_non_null(c);
	q = as_plant_at_rest(c, err, sizeof err);
	assert_non_null(q);
	assert_ptr_equal(c->base, p->base);
	assert_ptr_equal(q->base, p->base);
	assert_ptr_equal(as_plant_desc_of(q), as_plant_desc_of(p));
	assert_int_equal(atomic_load(&p->base->refs), 3);
	for (int i = 0; i < 4; i++)
		assert_ptr_equal(q->sim[i]->model, p->sim[0]->model);
	as_plant_free(p);
	as_plant_free(c);
	/* the last plant holds the base alone, and it still starts */
	assert_int_equal(atomic_load(&q->base->refs), 1);
	start_all(q);
	as_plant_free(q);
	as_plant_desc_free(d);
}

/* After starts and time run, the plant at rest again is the plant made
 * afresh: the same start to the bit. */
static void
reset_starts_as_made_afresh(void **state)
{
	const char *files[] = { GENSETS, FERRY };
	char err[800];
	(void)state;

	for (int k = 0; k < 2; k++) {
		as_plant_desc *d = load_ok(files[k]);
		as_plant *fresh = new_ok(d), *used = new_ok(d), *q;

		start_all(fresh);
		start_all(used);
		assert_int_equal(as_plant_run(used, 30.0, err, sizeof err), AS_OK);
		q = as_plant_at_rest(used, err, sizeof err);
		assert_non_null(q);
		assert_true(as_plant_time(q) == 0.0);
		start_all(q);
		assert_same_plant(q, fresh);
		as_plant_free(q);
		as_plant_free(used);
		as_plant_free(fresh);
		as_plant_desc_free(d);
	}
}

/* A plant read from an image keeps no engines at rest: its reset makes
 * them, as as_plant_new does, and starts to the same bits. */
static void
reset_after_an_image(void **state)
{
	as_plant_desc *d = load_ok(GENSETS);
	as_plant *p = new_ok(d), *fresh = new_ok(d), *back, *q, *q2;
	char err[800];
	size_t len;
	void *img;
	(void)state;

	start_all(p);
	img = as_plant_image(p, &len);
	assert_non_null(img);
	back = as_plant_from_image(d, img, len, err, sizeof err);
	if (back == NULL)
		fail_msg("%s", err);
	free(img);
	assert_null(back->base->rest[0]);
	q = as_plant_at_rest(back, err, sizeof err);
	assert_non_null(q);
	assert_non_null(q->base->rest[0]);
	q2 = as_plant_at_rest(q, err, sizeof err);
	assert_non_null(q2);
	assert_ptr_equal(q2->base, q->base);
	start_all(q2);
	start_all(fresh);
	assert_same_plant(q2, fresh);
	as_plant_free(q2);
	as_plant_free(q);
	as_plant_free(back);
	as_plant_free(fresh);
	as_plant_free(p);
	as_plant_desc_free(d);
}

static void
no_sample(void *ud, const as_sample *smp)
{
	(void)ud;
	(void)smp;
}

/* Every engine stepped on its own: a trace attached to each (which never
 * changes the numbers) keeps it out of step with the others. */
static void
each_on_its_own(as_plant *p)
{
	for (int i = 0; i < as_plant_desc_engines(as_plant_desc_of(p)); i++)
		as_sim_set_trace(p->sim[i], no_sample, NULL, 1.0);
}

static void
engines_in_step_are_stepped_once(void **state)
{
	as_plant_desc *d = load_ok(GENSETS);
	as_plant *shared = new_ok(d), *own = new_ok(d);
	char err[800];
	(void)state;

	start_all(shared);
	/* one engine stepped an interval, three copied */
	assert_true(shared->stepped > 100);
	assert_int_equal(shared->copied, 3 * shared->stepped);
	for (int i = 0; i < 4; i++)
		assert_int_equal(as_plant_start(own, i, err, sizeof err), 0);
	each_on_its_own(own);
	assert_int_equal(as_plant_run_outcome(own, err, sizeof err), AS_OK);
	assert_int_equal(own->copied, 0);
	assert_int_equal(own->stepped, shared->copied + shared->stepped);
	assert_same_plant(shared, own);
	as_plant_free(shared);
	as_plant_free(own);
	as_plant_desc_free(d);
}

/* G1 and G2 pressed at once, G3 and G4 two seconds later: two pairs in
 * step, each stepped once, to the same bits as all four on their own. */
static void
later_buttons_make_other_pairs(void **state)
{
	as_plant_desc *d = load_ok(GENSETS);
	as_plant *p[2] = { new_ok(d), new_ok(d) };
	char err[800];
	(void)state;

	for (int k = 0; k < 2; k++) {
		long stepped;
		for (int i = 0; i < 2; i++)
			assert_int_equal(as_plant_start(p[k], i, err, sizeof err), 0);
		if (k == 1)
			each_on_its_own(p[k]);
		assert_int_equal(as_plant_run(p[k], 2.0, err, sizeof err), AS_OK);
		stepped = p[k]->stepped;
		for (int i = 2; i < 4; i++)
			assert_int_equal(as_plant_start(p[k], i, err, sizeof err), 0);
		if (k == 1)
			each_on_its_own(p[k]);
		assert_int_equal(as_plant_run_outcome(p[k], err, sizeof err),
		                 AS_OK);
		if (k == 0) {
			/* before the second press: G1 stepped, G2 copied; G3 and
			 * G4 at rest in step with each other, and not with G1 */
			assert_int_equal(stepped, 2 * 40);
			assert_int_equal(p[k]->copied, p[k]->stepped);
		}
	}
	assert_int_equal(p[1]->copied, 0);
	assert_same_plant(p[0], p[1]);
	as_plant_free(p[0]);
	as_plant_free(p[1]);
	as_plant_desc_free(d);
}

/* Four generator sets each at its own crank angle: nothing in step. */
static void
other_crank_angles_are_each_stepped(void **state)
{
	char path[] = "/tmp/as-plant-share-XXXXXX", file[64], text[2048];
	size_t at = 0;
	FILE *fp;
	(void)state;

	assert_non_null(mkdtemp(path));
	snprintf(file, sizeof file, "%s/angles.ini", path);
	at += (size_t)snprintf(text + at, sizeof text - at,
	        "[receiver R1]\nvolume = 2 m3\npressure = 30 bar\n"
	        "temperature = 318 K\n");
	for (int i = 0; i < 4; i++)
		at += (size_t)snprintf(text + at, sizeof text - at,
		        "[engine G%d]\nscenario = %s/scenarios/c26-33l9.ini\n"
		        "role = genset\ndraws = R1\n"
		        "set = engine.crank_angle %d deg\n", i + 1,
		        getenv("PWD") ? getenv("PWD") : ".", 40 * i);
	fp = fopen(file, "w");
	assert_non_null(fp);
	fputs(text, fp);
	fclose(fp);
	as_plant_desc *d = load_ok(file);
	as_plant *p = new_ok(d);
	/* one scenario file, four sets of parameters: four prepared
	 * scenarios (a model is built from the parameters, so four) */
	assert_true(p->base->prep[3] != p->base->prep[0]);
	assert_true(p->sim[3]->model != p->sim[0]->model);
	start_all(p);
	assert_int_equal(p->copied, 0);
	as_plant_free(p);
	as_plant_desc_free(d);
	remove(file);
	remove(path);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(equal_engines_share_one_model),
		cmocka_unit_test(other_scenarios_do_not_share),
		cmocka_unit_test(copy_and_reset_share_the_base),
		cmocka_unit_test(reset_starts_as_made_afresh),
		cmocka_unit_test(reset_after_an_image),
		cmocka_unit_test(engines_in_step_are_stepped_once),
		cmocka_unit_test(later_buttons_make_other_pairs),
		cmocka_unit_test(other_crank_angles_are_each_stepped),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
