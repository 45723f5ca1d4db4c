/*
 * trend.c - trend history in time bins and its raster: each series is
 * drawn as a line of dots, each bin as the vertical run from its least to
 * its greatest value, joined to the previous bin, so that a fast rise
 * shows as a line and not as scattered dots.
 */
#include "view/trend.h"

#include <math.h>
#include <string.h>

static int
clampi(int v, int lo, int hi)
{
	return v < lo ? lo : v > hi ? hi : v;
}

/* The bin of time t at width w; the small offset keeps a sample at an
 * exact multiple of w (10 ms steps in binary) in its own bin.  Clamped
 * before the conversion: a time far past any session's (or a width of
 * nothing) must not overflow a long. */
static long
bin_of(double t, double w)
{
	double b = floor(t / w + 1e-6);

	return !(b > -1e15) ? -1000000000000000L : b > 1e15 ?
	       1000000000000000L : (long)b;
}

/* The bins of tb a reader may walk: its count, within the arrays (a
 * buffer that came over a socket is checked before, this is the last
 * word). */
static int
bins_of(const view_trend *tb)
{
	return clampi(tb->n, 0, VIEW_TREND_CAP);
}

/* The dot column of time t on a chart W dots wide over 0..t1, clamped
 * in double before it becomes an int. */
static int
col_of(double t, double t1, int W)
{
	double x = floor(t / t1 * W);

	return !(x > 0) ? 0 : x > W - 1 ? W - 1 : (int)x;
}

void
view_trend_clear(view_trend *tb)
{
	tb->n = 0;
	tb->bin = VIEW_TREND_BIN0;
	tb->samples = 0;
	tb->t_first = NAN;
}

/* Twice the width: neighbours merge, keeping the extremes of both. */
static void
view_trend_merge(view_trend *tb)
{
	int i, k = 0, v;

	tb->bin *= 2.0;
	for (i = 0; i < tb->n; i++) {
		if (k > 0 && bin_of(tb->t[i], tb->bin) ==
		    bin_of(tb->t[k - 1], tb->bin)) {
			for (v = 0; v < VIEW_TREND_VARS; v++) {
				tb->lo[v][k - 1] = fminf(tb->lo[v][k - 1], tb->lo[v][i]);
				tb->hi[v][k - 1] = fmaxf(tb->hi[v][k - 1], tb->hi[v][i]);
			}
			tb->t[k - 1] = tb->t[i];
			continue;
		}
		tb->t[k] = tb->t[i];
		for (v = 0; v < VIEW_TREND_VARS; v++) {
			tb->lo[v][k] = tb->lo[v][i];
			tb->hi[v][k] = tb->hi[v][i];
		}
		k++;
	}
	tb->n = k;
}

void
view_trend_push(view_trend *tb, const as_sample *s)
{
	float val[VIEW_TREND_VARS];
	int i, v;

	if (!(tb->bin > 0) || tb->n != bins_of(tb) ||
	    (tb->n > 0 && s->t < tb->t[tb->n - 1]))
		view_trend_clear(tb);
	val[VIEW_TREND_SPEED] = (float)(s->speed * AS_RPM);
	val[VIEW_TREND_BOTTLE] = (float)(s->p_tank * VIEW_BAR);
	val[VIEW_TREND_VALVE] = (float)(s->valve * 100.0);
	if (tb->samples++ == 0)
		tb->t_first = s->t;
	if (tb->n > 0 && bin_of(s->t, tb->bin) ==
	    bin_of(tb->t[tb->n - 1], tb->bin)) {
		i = tb->n - 1;
		tb->t[i] = s->t;
		for (v = 0; v < VIEW_TREND_VARS; v++) {
			tb->lo[v][i] = fminf(tb->lo[v][i], val[v]);
			tb->hi[v][i] = fmaxf(tb->hi[v][i], val[v]);
		}
		return;
	}
	while (tb->n == VIEW_TREND_CAP)
		view_trend_merge(tb);
	i = tb->n++;
	tb->t[i] = s->t;
	for (v = 0; v < VIEW_TREND_VARS; v++)
		tb->lo[v][i] = tb->hi[v][i] = val[v];
}

double
view_trend_span(const view_trend *const *bufs, int nbuf)
{
	double t = 5.0;
	int i;

	for (i = 0; i < nbuf; i++)
		if (bins_of(bufs[i]) > 0 && bufs[i]->t[bins_of(bufs[i]) - 1] > t)
			t = bufs[i]->t[bins_of(bufs[i]) - 1];
	return view_nice(t);
}

/* Dot (x, y), y counted from the top, into its cell's bit. */
static void
dot(view_trend_raster *r, int x, int y, int series)
{
	int c = x / r->dx, row = y / r->dy, sub = y % r->dy, i;

	i = row * r->cols + c;
	r->bits[i] |= (unsigned char)(1u << ((x % r->dx) * r->dy + sub));
	r->who[i] = (unsigned char)series;
}

/* The dot row of value v on a chart of H rows (top 0); -1 if not finite. */
static int
row_of(double v, double lo, double hi, int H)
{
	double f = (v - lo) / (hi - lo);

	if (!isfinite(f))
		return -1;
	/* in double first: a value far off the scale is its edge */
	f = f < 0 ? 0 : f > 1 ? 1 : f;
	return clampi(H - 1 - (int)floor(f * (H - 1) + 0.5), 0, H - 1);
}

void
view_trend_rasterize(view_trend_raster *r, const view_trend *const *bufs, int nbuf,
                int var, double t1, double lo, double hi)
{
	int W = r->cols * r->dx, H = r->rows * r->dy, b, i;

	memset(r->bits, 0, (size_t)(r->cols * r->rows));
	memset(r->who, 0, (size_t)(r->cols * r->rows));
	if (W <= 0 || H <= 0 || !(t1 > 0) || !(hi > lo))
		return;
	for (b = 0; b < nbuf; b++) {
		const view_trend *tb = bufs[b];
		int pa = -1, pz = -1, n = bins_of(tb);

		for (i = 0; i < n; i++) {
			int x = col_of(tb->t[i], t1, W);
			int ya = row_of(tb->hi[var][i], lo, hi, H);
			int yz = row_of(tb->lo[var][i], lo, hi, H);

			if (ya < 0 || yz < 0)
				continue;
			/* join the last bin's run: reach over the gap to it */
			if (pa >= 0 && pz < ya)
				ya = pz + 1 < ya ? pz + 1 : ya;
			if (pa >= 0 && pa > yz)
				yz = pa - 1 > yz ? pa - 1 : yz;
			pa = row_of(tb->hi[var][i], lo, hi, H);
			pz = row_of(tb->lo[var][i], lo, hi, H);
			for (; ya <= yz; ya++)
				dot(r, x, ya, b);
		}
	}
}
