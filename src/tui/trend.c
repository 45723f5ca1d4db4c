/*
 * trend.c - trend history and its raster: each series is drawn as a line
 * of dots, consecutive points joined vertically so that a fast rise shows
 * as a line and not as scattered dots.
 */
#include "tui/trend.h"

#include <math.h>
#include <string.h>

static int
clampi(int v, int lo, int hi)
{
	return v < lo ? lo : v > hi ? hi : v;
}

void
trend_clear(trend_buf *tb)
{
	tb->n = 0;
}

void
trend_push(trend_buf *tb, const as_sample *s)
{
	int i;

	if (tb->n > 0 && s->t < tb->t[tb->n - 1])
		tb->n = 0;
	if (tb->n > 0 && s->t == tb->t[tb->n - 1])
		tb->n--;              /* same instant: keep the newest */
	if (tb->n == TREND_CAP) {
		int k;

		for (i = 0, k = 0; i < TREND_CAP; i += 2, k++) {
			tb->t[k] = tb->t[i];
			tb->v[TREND_SPEED][k] = tb->v[TREND_SPEED][i];
			tb->v[TREND_BOTTLE][k] = tb->v[TREND_BOTTLE][i];
			tb->v[TREND_VALVE][k] = tb->v[TREND_VALVE][i];
		}
		tb->n = k;
	}
	i = tb->n++;
	tb->t[i] = s->t;
	tb->v[TREND_SPEED][i] = (float)(s->speed * TUI_RPM);
	tb->v[TREND_BOTTLE][i] = (float)(s->p_tank * TUI_BAR);
	tb->v[TREND_VALVE][i] = (float)(s->valve * 100.0);
}

double
trend_span(const trend_buf *const *bufs, int nbuf)
{
	double t = 5.0;
	int i;

	for (i = 0; i < nbuf; i++)
		if (bufs[i]->n > 0 && bufs[i]->t[bufs[i]->n - 1] > t)
			t = bufs[i]->t[bufs[i]->n - 1];
	return gauge_nice(t);
}

/* Dot (x, y), y counted from the top, into its cell's bit. */
static void
dot(trend_raster *r, int x, int y, int series)
{
	int c = x / r->dx, row = y / r->dy, sub = y % r->dy, i;

	i = row * r->cols + c;
	r->bits[i] |= (unsigned char)(1u << ((x % r->dx) * r->dy + sub));
	r->who[i] = (unsigned char)series;
}

void
trend_rasterize(trend_raster *r, const trend_buf *const *bufs, int nbuf,
                int var, double t1, double lo, double hi)
{
	int W = r->cols * r->dx, H = r->rows * r->dy, b, i, y, py;

	memset(r->bits, 0, (size_t)(r->cols * r->rows));
	memset(r->who, 0, (size_t)(r->cols * r->rows));
	if (W <= 0 || H <= 0 || !(t1 > 0) || !(hi > lo))
		return;
	for (b = 0; b < nbuf; b++) {
		const trend_buf *tb = bufs[b];
		int px = -1;

		py = -1;
		for (i = 0; i < tb->n; i++) {
			double f = (tb->v[var][i] - lo) / (hi - lo);
			int x = clampi((int)floor(tb->t[i] / t1 * W), 0, W - 1);

			if (!isfinite(f))
				continue;
			y = clampi(H - 1 - (int)floor(f * (H - 1) + 0.5), 0, H - 1);
			if (px == x && py >= 0) {
				int a = py < y ? py : y, z = py < y ? y : py;

				for (; a <= z; a++)
					dot(r, x, a, b);
			} else if (py >= 0) {
				/* join the step from the last column */
				int a = py < y ? py + 1 : y, z = py < y ? y : py - 1;

				dot(r, x, y, b);
				for (; a <= z; a++)
					dot(r, x, a, b);
			} else {
				dot(r, x, y, b);
			}
			px = x;
			py = y;
		}
	}
}
