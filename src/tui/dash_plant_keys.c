/*
 * dash_plant_keys.c - the plant view's keys (dash_plant.c draws the
 * view): one table, pv_keys, that plant_view_key dispatches from, that
 * refuses any key not in it, and that the `?' page is drawn from, so the
 * page names every key the view takes.  Each key acts through the REPL's
 * command table (journaled): `engine NAME' to choose, `start', `stop',
 * `step', `ack all', `blackout --live', and the fault menu's clears,
 * `clear ID' for each of the chosen engine's faults (c) or `clear all'
 * (C).
 */
#include "tui/dash_impl.h"

#include <curses.h>
#include <stdio.h>

#include "airstart/plant.h"
#include "airstart/plant_faults.h"
#include "cli/cmd.h"
#include "tui/draw.h"

/* The session's `engine NAME' (journaled): the one choice the REPL and
 * the panel share. */
static void
pv_choose(dash *d, int i)
{
	char line[64];

	if (i < 0 || i >= d->pl.ne)
		return;
	snprintf(line, sizeof line, "engine %s", d->pl.eng[i].name);
	dash_command(d, line);
}

/* The plant view's keys, each an action of the chosen engine or of the
 * plant; 1 when handled. */
static int
pv_digit(dash *d, int ch)
{
	if (ch - '1' >= d->pl.ne) {
		dash_message(d, 1, "no engine %c: the plant has %d", ch, d->pl.ne);
		return 1;
	}
	pv_choose(d, ch - '1');
	d->pl_panel = 1;
	return 1;
}

static int
pv_move(dash *d, int ch)
{
	int i = plant_view_sel(d);

	if (ch == KEY_UP)
		pv_choose(d, i > 0 ? i - 1 : i);
	else
		pv_choose(d, i + 1 < d->pl.ne ? i + 1 : i);
	return 1;
}

static int
pv_enter(dash *d, int ch)
{
	(void)ch;
	d->pl_panel = 1;
	return 1;
}

static int
pv_back(dash *d, int ch)
{
	d->pl_panel = ch == 'v' ? !d->pl_panel : 0;
	dash_message(d, 0, d->pl_panel ? "%s's panel (v: the plant)" :
	             "the plant (1-9 or Enter: an engine's panel)",
	             d->pl.eng[plant_view_sel(d)].name);
	return 1;
}

/* The power management's sequence begun (the REPL's command,
 * journaled); the clock unfolds it at the view's speed. */
static int
pv_blackout(dash *d, int ch)
{
	(void)ch;
	dash_command(d, "blackout --live");
	return 1;
}

/* The single engine's keys on the engine chosen, through the commands
 * (journaled) that act on it with a plant loaded. */
static int
pv_ack(dash *d, int ch)
{
	(void)ch;
	dash_command(d, "ack all");
	return 1;
}

static int
pv_stop(dash *d, int ch)
{
	(void)ch;
	dash_command(d, "stop");
	return 1;
}

/* Paused after the step: `step' carries the plant's clock and leaves it
 * running, as `run' does. */
static int
pv_step(dash *d, int ch)
{
	(void)ch;
	if (dash_command(d, "step") == CMD_OK)
		dash_message(d, 0, "%s: one revolution; paused",
		             d->pl.eng[plant_view_sel(d)].name);
	d->ctx->frozen = 1;
	return 1;
}

/* The fault menu: its `inject' lands in the engine chosen, its c clears
 * that engine's faults (plant_view_clear_faults), its C the plant's. */
static int
pv_faults(dash *d, int ch)
{
	(void)ch;
	d->menu = 1;
	d->menu_cyl = 0;
	return 1;
}

static int
pv_overlay(dash *d, int ch)
{
	(void)ch;
	dash_overlay_next(d);
	return 1;
}

/* Engine i's first fault in the plant's table with an id above after:
 * its id, or 0 (as_plant_fault_at gives the id, -1 out of range). */
static int
pv_engine_fault(const dash *d, int i, int after)
{
	const as_plant *p = d->ctx->ses.plant;
	as_plant_fault_info fi;

	for (int k = 0; k < as_plant_fault_count(p); k++)
		if (as_plant_fault_at(p, k, &fi) >= 0 && fi.id > after &&
		    fi.pf.part == AS_PP_ENGINE && fi.pf.index == i)
			return fi.id;
	return 0;
}

void
plant_view_clear_faults(dash *d, int all)
{
	const char *name = d->pl.eng[plant_view_sel(d)].name;
	char line[64];
	int n = 0, id = 0;

	if (all) {
		/* the REPL's own, journaled: the engines' and the plant's */
		if (dash_command(d, "clear all") == CMD_OK)
			dash_message(d, 0, "every fault of the plant cleared "
			             "(its engines', receivers' and compressors')");
		return;
	}
	/* one `clear ID' a fault of the chosen engine, as the REPL would
	 * type them (the plant's table has no clear by engine); ids rise,
	 * so a refusal does not loop */
	while ((id = pv_engine_fault(d, plant_view_sel(d), id)) > 0) {
		snprintf(line, sizeof line, "clear %d", id);
		if (dash_command(d, line) != CMD_OK)
			return;              /* its error on the message line */
		n++;
	}
	if (n == 0)
		dash_message(d, 0, "%s: no fault to clear (f C clears the "
		             "plant's)", name);
	else
		dash_message(d, 0, "%s: %d fault%s cleared; the other engines' "
		             "and the plant's kept (f C clears them)", name, n,
		             n == 1 ? "" : "s");
}

#define PV_DIGITS (-2)           /* key[0]: '1' to '9' */

/* Every key the plant view takes, and the page `?' shows from it: a key
 * not here is refused, so the page cannot miss one.  act NULL: the
 * dashboard's own key (dash_keys.c), which acts on the plant as it
 * stands; no keys: a key of the fault menu, listed for the page. */
static const struct pv_key {
	int key[4];                  /* 0 ends */
	const char *name;            /* as the page names them */
	const char *what;
	int (*act)(dash *d, int ch);
} pv_keys[] = {
	{ { PV_DIGITS }, "1-9", "that engine's full panel", pv_digit },
	{ { KEY_UP, KEY_DOWN }, "Up Down", "choose the engine", pv_move },
	{ { '\n', '\r', KEY_ENTER }, "Enter", "the chosen engine's panel",
	  pv_enter },
	{ { 'v' }, "v", "the plant / the engine's panel", pv_back },
	{ { 27, KEY_BACKSPACE, 127 }, "Esc Bksp", "back to the plant",
	  pv_back },
	{ { 's' }, "s", "start the chosen engine", NULL },
	{ { 'a' }, "a", "stop the chosen engine", pv_stop },
	{ { 'n', '.' }, "n .", "its one revolution, paused", pv_step },
	{ { 'k' }, "k", "acknowledge its alarms", pv_ack },
	{ { 'f' }, "f", "its faults: 1-9 cyl, m d f w l", pv_faults },
	{ { 0 }, "f c", "clear its faults, no other's", NULL },
	{ { 0 }, "f C", "clear every fault of the plant", NULL },
	{ { 'o' }, "o", "lay its finished start over", pv_overlay },
	{ { 'b' }, "b", "blackout: PMS starts standby", pv_blackout },
	{ { 'p', ' ' }, "p Space", "pause / run the plant's clock", NULL },
	{ { '+', '=', '>' }, "+ = >", "time faster (up to 10x, max)", NULL },
	{ { '-', '<' }, "- <", "time slower (down to 0.1x)", NULL },
	{ { 'r' }, "r", "reset the plant", NULL },
	{ { 'i' }, "i", "the instructor panel on / off", NULL },
	{ { ':' }, ":", "a REPL command", NULL },
	{ { '?', 'h' }, "? h", "this page (any key closes)", NULL },
	{ { 'q' }, "q", "back to the REPL", NULL },
};

#define PV_NKEYS ((int)(sizeof pv_keys / sizeof pv_keys[0]))

static int
pv_key_is(const struct pv_key *k, int ch)
{
	if (k->key[0] == PV_DIGITS)
		return ch >= '1' && ch <= '9';
	for (int j = 0; j < 4 && k->key[j] != 0; j++)
		if (k->key[j] == ch)
			return 1;
	return 0;
}

int
plant_view_key(dash *d, int ch)
{
	for (int k = 0; k < PV_NKEYS; k++)
		if (pv_key_is(&pv_keys[k], ch))
			return pv_keys[k].act != NULL ? pv_keys[k].act(d, ch) : 0;
	if (ch > 0x20 && ch < 0x7f)
		dash_message(d, 1, "%c: not a key of the plant view (? lists "
		             "them)", ch);
	return 1;
}

int
plant_view_drawn(const dash *d)
{
	return dash_plant_on(d) && (!d->pl_panel || d->pl_help);
}

/* The key page (`?'), from pv_keys: two columns from 80 columns, one
 * below; the title, the keys, then the message line and the footer. */
void
plant_view_help_draw(dash *d, int w, int h)
{
	int cols = w >= 80 ? 2 : 1, cw = w / cols, rows;
	char buf[160];

	rows = (PV_NKEYS + cols - 1) / cols;
	snprintf(buf, sizeof buf, " AIRSTART PLANT %s  the keys of the plant "
	         "view and its engines' panels", d->pl.name);
	attrset(term_attr(&d->caps, TR_TITLE));
	mvhline(0, 0, ' ', w);
	mvaddnstr(0, 0, buf, w);
	attrset(A_NORMAL);
	for (int k = 0; k < PV_NKEYS; k++) {
		int y = 2 + k % rows, x = k / rows * cw;
		if (y >= h - 2)
			continue;
		snprintf(buf, sizeof buf, "%-8s %s", pv_keys[k].name,
		         pv_keys[k].what);
		draw_text(y, x, cw, A_NORMAL, buf);
	}
	if (2 + rows < h - 3)
		draw_text(2 + rows + 1, 0, w, A_BOLD, "f c and f C: the fault "
		          "menu's clears; Up Down also scroll an answer's pane");
}
