/*
 * report-html-plant.c - the report page's plant section (`plant FILE'
 * loaded): the plant's file and clock, its engines with their roles,
 * scenarios, fuel and controller modes, the receivers as filled and as
 * they stand, the compressors, the plant's air books and how closely they
 * close, and a row per engine of its outcome; then the studies' answers
 * (answers.h), whatever the session's table holds.  Every figure is read
 * from the plant or the table, none is kept here.
 */
#include "cli/report-html.h"

#include <math.h>
#include <string.h>

#include "airstart/plant.h"
#include "cli/html.h"

/* Whether engine i's button has been pressed in the plant. */
static int
rh_pressed(const as_sim *s)
{
	return as_sim_metrics(s)->started;
}

int
rh_have_plant(const cmd_ctx *ctx)
{
	const as_plant *p = ctx->ses.plant;

	if (p == NULL)
		return 0;
	for (int i = 0; i < as_plant_desc_engines(as_plant_desc_of(p)); i++)
		if (rh_pressed(as_plant_sim(p, i)))
			return 1;
	return 0;
}

int
rh_have_answers(const cmd_ctx *ctx)
{
	return ctx->ses.answers.n > 0;
}

/* A scenario parameter of engine i as `show' gives it, or "?". */
static void
rh_engine_param(const as_plant_desc *d, int i, const char *name, char *buf,
                size_t len)
{
	if (as_scenario_show(as_plant_desc_scenario(d, i), name, buf, len) != 0)
		snprintf(buf, len, "?");
}

/* The receivers in mask, by name ("R1 R2"). */
static void
rh_receiver_list(const as_plant_desc *d, unsigned mask, char *buf,
                 size_t len)
{
	size_t o = 0;

	buf[0] = '\0';
	for (int r = 0; r < as_plant_desc_receivers(d) && o < len; r++)
		if (mask & (1u << r))
			o += (size_t)snprintf(buf + o, len - o, "%s%s", o ? " " : "",
			                      as_plant_desc_receiver(d, r)->name);
}

static void
rh_plant_engines(FILE *fp, const as_plant_desc *d)
{
	const char *hdr[] = { "engine", "role", "scenario", "fuel",
	                      "controller mode", "fuel logic", "draws on" };
	char fuel[64], mode[64], logic[64], draws[160];

	fputs("<h3>Engines</h3>\n<table class=\"plant-engines\">\n", fp);
	html_row(fp, 1, 7, hdr);
	for (int i = 0; i < as_plant_desc_engines(d); i++) {
		const as_plant_engine *e = as_plant_desc_engine(d, i);
		const char *cells[7];

		rh_engine_param(d, i, "engine.fuel", fuel, sizeof fuel);
		rh_engine_param(d, i, "control.mode", mode, sizeof mode);
		rh_engine_param(d, i, "fuel.logic", logic, sizeof logic);
		rh_receiver_list(d, e->draws, draws, sizeof draws);
		cells[0] = e->name;
		cells[1] = as_plant_role_name(e->role);
		cells[2] = e->scenario;
		cells[3] = fuel;
		cells[4] = mode;
		cells[5] = logic;
		cells[6] = draws;
		html_row(fp, 0, 7, cells);
	}
	fputs("</table>\n", fp);
}

/* A number cell with prec decimals; -1: six significant digits; -2: in
 * powers of ten (a difference that should be nought). */
static void
rh_num(FILE *fp, int prec, double v)
{
	fputs("<td class=\"num\">", fp);
	if (isfinite(v) && prec >= 0)
		fprintf(fp, "%.*f", prec, v);
	else if (isfinite(v) && prec == -2)
		fprintf(fp, "%.3e", v);
	else if (isfinite(v))
		fprintf(fp, "%.6g", v);
	else
		fputs("-", fp);
	fputs("</td>", fp);
}

static void
rh_plant_receivers(FILE *fp, const as_plant *p)
{
	const as_plant_desc *d = as_plant_desc_of(p);
	const char *hdr[] = { "receiver", "volume (m3)", "filled (bar)",
	                      "filled (K)", "now (bar)", "now (K)", "now (kg)" };

	fputs("<h3>Receivers</h3>\n<table class=\"plant-receivers\">\n", fp);
	html_row(fp, 1, 7, hdr);
	for (int r = 0; r < as_plant_desc_receivers(d); r++) {
		const as_plant_receiver *rc = as_plant_desc_receiver(d, r);
		double pg, t, m;

		as_plant_receiver_state(p, r, &pg, &t, &m);
		fputs("<tr><td>", fp);
		html_text(fp, rc->name);
		fputs("</td>", fp);
		rh_num(fp, 3, rc->volume);
		rh_num(fp, 2, rc->pressure / 1e5);
		rh_num(fp, 1, rc->temperature);
		rh_num(fp, 2, pg / 1e5);
		rh_num(fp, 1, t);
		rh_num(fp, 3, m);
		fputs("</tr>\n", fp);
	}
	fputs("</table>\n", fp);
}

static void
rh_plant_compressors(FILE *fp, const as_plant *p)
{
	const as_plant_desc *d = as_plant_desc_of(p);
	const char *hdr[] = { "compressor", "rate (m3/h of free air)",
	                      "cut-in (bar)", "cut-out (bar)", "charges",
	                      "now" };
	char list[160];

	if (as_plant_desc_compressors(d) == 0) {
		fputs("<p>The plant has no compressor.</p>\n", fp);
		return;
	}
	fputs("<h3>Compressors</h3>\n<table class=\"plant-compressors\">\n", fp);
	html_row(fp, 1, 6, hdr);
	for (int c = 0; c < as_plant_desc_compressors(d); c++) {
		const as_plant_compressor *cp = as_plant_desc_compressor(d, c);

		fputs("<tr><td>", fp);
		html_text(fp, cp->name);
		fputs("</td>", fp);
		rh_num(fp, 1, cp->rate * 3600.0);
		rh_num(fp, 2, cp->cut_in / 1e5);
		rh_num(fp, 2, cp->cut_out / 1e5);
		rh_receiver_list(d, cp->charges, list, sizeof list);
		fputs("<td>", fp);
		html_text(fp, list);
		fprintf(fp, "</td><td>%s</td></tr>\n",
		        as_plant_compressor_running(p, c) ? "running" : "stopped");
	}
	fputs("</table>\n", fp);
}

static void
rh_book_row(FILE *fp, const char *what, int prec, double kg)
{
	fputs("<tr><td>", fp);
	html_text(fp, what);
	fputs("</td>", fp);
	rh_num(fp, prec, kg);
	fputs("<td>kg</td></tr>\n", fp);
}

/* The kg the receivers held as filled: a plant made afresh from the same
 * description holds them (the fill's mass is the plant's to compute). */
static double
rh_filled_kg(const as_plant *p)
{
	char err[400];
	as_plant *fresh = as_plant_new(as_plant_desc_of(p), err, sizeof err);
	double kg = 0.0;

	if (fresh == NULL)
		return NAN;
	for (int r = 0; r < as_plant_desc_receivers(as_plant_desc_of(p)); r++) {
		double pg, t, m;

		as_plant_receiver_state(fresh, r, &pg, &t, &m);
		kg += m;
	}
	as_plant_free(fresh);
	return kg;
}

/*
 * The books close twice: every kilogram out of the receivers reached a
 * starter or a leak, and the receivers hold what they were filled with
 * less what left them plus what the compressors put in.  Both
 * differences are printed as measured, so a reader sees how closely.
 */
static void
rh_plant_books(FILE *fp, const as_plant *p)
{
	const as_plant_desc *d = as_plant_desc_of(p);
	const char *hdr[] = { "air book", "mass", "unit" };
	as_plant_books b;
	double now = 0.0, filled;

	fputs("<h3>Air books</h3>\n", fp);
	if (as_plant_desc_engines(d) == 1) {
		fputs("<p>A plant of one engine runs that engine's own air plant: "
		      "its books are the start's (air used, in the start's "
		      "section).</p>\n", fp);
		return;
	}
	as_plant_books_get(p, &b);
	for (int r = 0; r < as_plant_desc_receivers(d); r++) {
		double pg, t, m;

		as_plant_receiver_state(p, r, &pg, &t, &m);
		now += m;
	}
	filled = rh_filled_kg(p);
	fputs("<table class=\"plant-books\">\n", fp);
	html_row(fp, 1, 3, hdr);
	rh_book_row(fp, "held in the receivers as filled", 6, filled);
	rh_book_row(fp, "out of the receivers", 6, b.receivers_lost);
	rh_book_row(fp, "compressed into the receivers", 6, b.compressed);
	rh_book_row(fp, "to the starters", 6, b.starters);
	rh_book_row(fp, "leaked", 6, b.leaks);
	rh_book_row(fp, "held in the receivers now", 6, now);
	fputs("</table>\n<table class=\"plant-closing\">\n", fp);
	html_row(fp, 1, 3, (const char *const[]){ "closing", "difference",
	                                          "unit" });
	rh_book_row(fp, "out of the receivers - to the starters - leaked",
	            -2, b.receivers_lost - b.starters - b.leaks);
	rh_book_row(fp, "held now - (as filled - out + compressed)",
	            -2, now - (filled - b.receivers_lost + b.compressed));
	fputs("</table>\n", fp);
}

/* Engine i's outcome: its state, whether it ran, when, on what air. */
static void
rh_plant_outcome_row(FILE *fp, const as_plant *p, int i)
{
	const as_sim *s = as_plant_sim(p, i);
	const as_metrics *m = as_sim_metrics(s);
	const char *ran = !m->started ? "not started" : !m->ended ?
	                  "under way" : m->success ? "yes" : "no";

	fputs("<tr><td>", fp);
	html_text(fp, as_plant_desc_engine(as_plant_desc_of(p), i)->name);
	fputs("</td><td>", fp);
	html_text(fp, as_seq_state_name(as_sim_state(s)));
	fputs("</td><td>", fp);
	html_text(fp, ran);
	fputs("</td>", fp);
	rh_num(fp, 3, m->started && m->ended && m->success ? m->t_end_s :
	       NAN);
	rh_num(fp, 3, m->started ? m->air_used_kg : NAN);
	fputs("<td>", fp);
	html_text(fp, m->started && m->ended ? m->reason : "");
	fputs("</td></tr>\n", fp);
}

static void
rh_plant_outcomes(FILE *fp, const as_plant *p)
{
	const char *hdr[] = { "engine", "state", "ran", "time to run (s)",
	                      "air used (kg)", "outcome" };
	const as_plant_desc *d = as_plant_desc_of(p);

	fputs("<h3>Outcome per engine</h3>\n<table class=\"plant-outcomes\">\n",
	      fp);
	html_row(fp, 1, 6, hdr);
	for (int i = 0; i < as_plant_desc_engines(d); i++)
		rh_plant_outcome_row(fp, p, i);
	fputs("</table>\n", fp);
}

void
rh_plant(FILE *fp, const cmd_ctx *ctx)
{
	const as_plant *p = ctx->ses.plant;
	const as_plant_desc *d = as_plant_desc_of(p);

	fputs("<section id=\"plant\">\n<h2>Plant ", fp);
	html_text(fp, as_plant_desc_name(d));
	fputs("</h2>\n<p>", fp);
	html_textf(fp, "Plant file %s: %d engines, %d receivers, %d "
	           "compressors, on one clock synchronised every %g ms; the "
	           "plant's clock reads %.3f s; the engine addressed is %s.",
	           as_plant_desc_path(d), as_plant_desc_engines(d),
	           as_plant_desc_receivers(d), as_plant_desc_compressors(d),
	           as_plant_desc_sync(d) * 1e3, as_plant_time(p),
	           as_plant_desc_engine(d, (int)ctx->ses.plant_sel)->name);
	fputs("</p>\n", fp);
	rh_plant_engines(fp, d);
	rh_plant_receivers(fp, p);
	rh_plant_compressors(fp, p);
	rh_plant_books(fp, p);
	rh_plant_outcomes(fp, p);
	fputs("</section>\n", fp);
}

void
rh_answer_row(FILE *fp, const ses_answer *a)
{
	fputs("<tr><td>", fp);
	html_text(fp, a->name);
	fputs("</td>", fp);
	if (isnan(a->value))
		fputs("<td class=\"num\">not reached</td>", fp);
	else
		rh_num(fp, -1, a->value);
	fputs("<td>", fp);
	html_text(fp, a->unit);
	fputs("</td></tr>\n", fp);
}

/* The studies' answers as the session's table holds them, in its order
 * (the order the studies stored them). */
void
rh_answers(FILE *fp, const cmd_ctx *ctx)
{
	const char *hdr[] = { "answer", "value", "unit" };
	const ses_answers *t = &ctx->ses.answers;

	fputs("<section id=\"answers\">\n<h2>Every answer, by the name "
	      "expect reads</h2>\n<table class=\"answers\">\n", fp);
	html_row(fp, 1, 3, hdr);
	for (int64_t i = 0; i < t->n && i < ANSWERS_MAX; i++)
		rh_answer_row(fp, &t->a[i]);
	fputs("</table>\n</section>\n", fp);
}
