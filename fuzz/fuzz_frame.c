/*
 * fuzz_frame.c - the trainee's end of a shared session: the input is the
 * byte stream an instructor's session sends (a hello, frames, answers,
 * news, a last word; seeds recorded from a real session by gen-frames),
 * cut into messages and checked by the client's own decoder
 * (share_client_from_bytes, share_client_next).  Each frame it accepts
 * then goes through what the trainee's panel computes from it without a
 * terminal: the trends' span, their rasters, the time axis with its
 * marks, the lamps' words and the event list's lines.  An accepted frame
 * that breaks a bound the decoder promises aborts (a finding).
 */
#include "fuzz.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli/share_client.h"
#include "cli/share_proto.h"
#include "view/trend.h"

#define FZ_COLS 60                /* a chart's cells across, braille */
#define FZ_ROWS 6

/* What the decoder promises of a frame it hands out. */
static void
fz_promise(const share_frame *f)
{
	const view_trend *tb = &f->trend;

	if (f->snap.nev < 0 || f->snap.nev > VIEW_EVENTS ||
	    f->snap.nmark < 0 || f->snap.nmark > VIEW_MARKS ||
	    tb->n < 0 || tb->n > VIEW_TREND_CAP || !(tb->bin > 0) ||
	    memchr(f->scenario, '\0', sizeof f->scenario) == NULL ||
	    memchr(f->mk.mode, '\0', sizeof f->mk.mode) == NULL)
		abort();
	for (int i = 0; i < f->snap.nev; i++)
		if ((int)f->snap.ev[i].kind < 0 ||
		    (int)f->snap.ev[i].kind >= AS_EV_COUNT ||
		    memchr(f->snap.ev[i].text, '\0', sizeof f->snap.ev[i].text)
		    == NULL)
			abort();
}

/* The panel's computations on one frame, as dash_view.c and
 * trend_draw.c make them. */
static void
fz_panel(const share_frame *f)
{
	static unsigned char bits[FZ_COLS * FZ_ROWS], who[FZ_COLS * FZ_ROWS];
	static char row[FZ_COLS + 1], line[512];
	static unsigned char is_mark[FZ_COLS];
	const view_trend *bufs[1] = { &f->trend };
	view_trend_raster r = { FZ_COLS, FZ_ROWS, 2, 4, bits, who };
	double hi[VIEW_TREND_VARS] = {
		view_nice(f->mk.gov_rpm * 1.2), view_nice(f->mk.bottle_bar), 100
	};
	double t1 = view_trend_span(bufs, 1);

	for (int v = 0; v < VIEW_TREND_VARS; v++)
		view_trend_rasterize(&r, bufs, 1, v, t1, 0, hi[v]);
	view_trend_axis_layout(row, is_mark, FZ_COLS, 2, t1, f->snap.mark_t,
	                       f->snap.mark_tag, f->snap.nmark);
	view_lamps_text(f->snap.lamps, line, sizeof line);
	for (int i = 0; i < f->snap.nev; i++)
		snprintf(line, sizeof line, "%8.3f s  %-14s  %s", f->snap.ev[i].t,
		         as_event_name(f->snap.ev[i].kind), f->snap.ev[i].text);
	snprintf(line, sizeof line, "%s %s %s %d", f->scenario, f->mk.mode,
	         f->snap.m.reason, f->snap.s.state);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	share_client *c = share_client_from_bytes(data, size);
	char err[512], text[SHARE_TEXT_MAX + 1];
	const void *p;
	size_t len;
	int t;

	if (c == NULL)
		return 0;
	while ((t = share_client_next(c, &p, &len, err, sizeof err)) > 0) {
		if (t == SHARE_FRAME) {
			fz_promise(p);
			fz_panel(p);
		} else if (t == SHARE_TEXT || t == SHARE_NEWS) {
			if (len > SHARE_TEXT_MAX)
				abort();
			memcpy(text, p, len);
			text[len] = '\0';
		}
	}
	/* an end always says why */
	if (t < 0 && err[0] == '\0')
		abort();
	if (getenv("FUZZ_SHOW") != NULL)
		printf("%s\n", t < 0 ? err : "(more to come)");
	share_client_free(c);
	return 0;
}
