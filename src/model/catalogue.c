/*
 * catalogue.c - bilinear interpolation in the starter catalogue tables.
 *
 * Between nodes the tables are bilinear; exact at nodes.  Speeds outside
 * the grid are held at the edge value (the motor is not run backwards and
 * its governor caps it above the last node).  Pressures above the grid are
 * held; below the first node both torque and flow fall linearly to zero at
 * zero gauge pressure, where an air motor delivers nothing.
 */
#include "model/catalogue.h"

#include <math.h>
#include <stdio.h>

/* Index i of the cell [x[i], x[i+1]] holding v, and the weight of x[i+1];
 * the weight is clamped to [0, 1] outside the axis.  guess is (n - 1) over
 * the axis's span and inv each cell's reciprocal width, as cat_prepare
 * keeps them (NULL: divide). */
static void
locate_by(const double *x, int n, double v, double guess, const double *inv,
          int *i, double *w)
{
	int lo;

	if (!(v > x[0])) {   /* NaN too: the guess below would be undefined */
		*i = 0;
		*w = 0.0;
		return;
	}
	if (v >= x[n - 1]) {
		*i = n - 2;
		*w = 1.0;
		return;
	}
	/* catalogues are tabulated on (near) even steps: guess the cell from
	 * the axis's span, then walk to it; exact for any ascending axis, one
	 * step for an even one (the hot path of the pipe loop) */
	lo = (int)((v - x[0]) * guess);
	if (lo > n - 2)
		lo = n - 2;
	while (lo > 0 && x[lo] > v)
		lo--;
	while (lo < n - 2 && x[lo + 1] <= v)
		lo++;
	*i = lo;
	if (inv == NULL) {
		*w = (v - x[lo]) / (x[lo + 1] - x[lo]);
		return;
	}
	*w = (v - x[lo]) * inv[lo];
	if (*w > 1.0)
		*w = 1.0;   /* the reciprocal's rounding, at most an ulp */
}

static void
locate(const double *x, int n, double v, int *i, double *w)
{
	locate_by(x, n, v, (n - 1) / (x[n - 1] - x[0]), NULL, i, w);
}

void
cat_speed_cell(const as_catalogue *c, double omega, cat_cell *cell)
{
	if (c->prepared)
		locate_by(c->speed, c->n_speed, omega, c->speed_guess,
		          c->inv_dspeed, &cell->i, &cell->w);
	else
		locate(c->speed, c->n_speed, omega, &cell->i, &cell->w);
}

/* The value at pressure weight wp of a table column pair lo, hi (the
 * speed cell's interpolation at the cell's two pressure rows), faded to
 * zero below the first row, and its slope in pressure. */
static double
along_pressure(const as_catalogue *c, int ip, double wp, double fade,
               double p, double lo, double hi, double *slope)
{
	if (fade < 1.0)
		*slope = lo / c->pressure[0];
	else if (p >= c->pressure[c->n_pressure - 1])
		*slope = 0.0;
	else
		*slope = (hi - lo) / (c->pressure[ip + 1] - c->pressure[ip]);
	return fade * (lo * (1.0 - wp) + hi * wp);
}

void
cat_eval_at(const as_catalogue *c, const cat_cell *cell, double p,
            double *torque, double *flow, double *dflow_dp,
            double *dtorque_dp)
{
	int is = cell->i, ip, n = c->n_speed;
	double ws = cell->w, wp, fade = 1.0, dt;
	const double *f = c->flow, *t = c->torque;

	if (!(p > 0.0)) {
		*torque = 0.0;
		*flow = 0.0;
		*dflow_dp = 0.0;
		if (dtorque_dp != NULL)
			*dtorque_dp = 0.0;
		return;
	}
	if (p < c->pressure[0]) {
		fade = p / c->pressure[0];
		p = c->pressure[0];
	}
	locate(c->pressure, c->n_pressure, p, &ip, &wp);
	*torque = along_pressure(c, ip, wp, fade, p,
	                         t[ip * n + is] * (1.0 - ws) +
	                         t[ip * n + is + 1] * ws,
	                         t[(ip + 1) * n + is] * (1.0 - ws) +
	                         t[(ip + 1) * n + is + 1] * ws, &dt);
	*flow = along_pressure(c, ip, wp, fade, p,
	                       f[ip * n + is] * (1.0 - ws) +
	                       f[ip * n + is + 1] * ws,
	                       f[(ip + 1) * n + is] * (1.0 - ws) +
	                       f[(ip + 1) * n + is + 1] * ws, dflow_dp);
	if (dtorque_dp != NULL)
		*dtorque_dp = dt;
}

void
cat_eval_dp(const as_catalogue *c, double omega, double p, double *torque,
            double *flow, double *dflow_dp)
{
	cat_cell cell;

	cat_speed_cell(c, omega, &cell);
	cat_eval_at(c, &cell, p, torque, flow, dflow_dp, NULL);
}

void
cat_eval(const as_catalogue *c, double omega, double p,
         double *torque, double *flow)
{
	double d;

	cat_eval_dp(c, omega, p, torque, flow, &d);
}

double
cat_torque(const as_catalogue *c, double omega, double p)
{
	double t, f;

	cat_eval(c, omega, p, &t, &f);
	return t;
}

double
cat_flow(const as_catalogue *c, double omega, double p)
{
	double t, f;

	cat_eval(c, omega, p, &t, &f);
	return f;
}

/* Free speed of pressure row r: where the torque line, falling linearly
 * in speed as Figure 2.3 draws it, reaches zero.  The line is the last
 * cell with torque at both ends, extended; the table's zero node only
 * bounds it (a bilinear cell that holds the zero mixes the line with the
 * clamp at zero, and would put every free speed on a speed node). */
static double
row_free_speed(const as_catalogue *c, int r)
{
	const double *t = c->torque + r * c->n_speed, *w = c->speed;
	int n = c->n_speed;

	for (int i = 0; i < n; i++) {
		double x;
		if (t[i] > 0.0)
			continue;
		if (i == 0)
			return w[0];
		if (i == 1 || !(t[i - 2] > t[i - 1]))
			return w[i];
		x = w[i - 1] + t[i - 1] * (w[i - 1] - w[i - 2]) /
		    (t[i - 2] - t[i - 1]);
		return x < w[i] ? x : w[i];
	}
	return w[n - 1];
}

void
cat_prepare(as_catalogue *c)
{
	int ns = c->n_speed, np = c->n_pressure;

	for (int r = 0; r < np; r++)
		c->free_speed[r] = row_free_speed(c, r);
	c->speed_guess = (ns - 1) / (c->speed[ns - 1] - c->speed[0]);
	c->pressure_guess = (np - 1) / (c->pressure[np - 1] - c->pressure[0]);
	for (int i = 0; i + 1 < ns; i++)
		c->inv_dspeed[i] = 1.0 / (c->speed[i + 1] - c->speed[i]);
	for (int i = 0; i + 1 < np; i++)
		c->inv_dpressure[i] = 1.0 / (c->pressure[i + 1] - c->pressure[i]);
	c->prepared = 1;
}

static double
free_speed_of(const as_catalogue *c, int r)
{
	return c->prepared ? c->free_speed[r] : row_free_speed(c, r);
}

/* Linear in pressure between the rows' free speeds: continuous in p, so
 * the pipe loop's root and the integrator's right-hand side stay smooth
 * while the bottle empties. */
double
cat_free_speed(const as_catalogue *c, double p, double *dw_dp)
{
	int ip;
	double wp, lo, hi;

	if (dw_dp)
		*dw_dp = 0.0;
	locate(c->pressure, c->n_pressure, p, &ip, &wp);
	lo = free_speed_of(c, ip);
	hi = free_speed_of(c, ip + 1);
	if (dw_dp && p > c->pressure[0] && p < c->pressure[c->n_pressure - 1])
		*dw_dp = (hi - lo) / (c->pressure[ip + 1] - c->pressure[ip]);
	return lo * (1.0 - wp) + hi * wp;
}

/* One pressure cell and one speed cell: the free speed from the two rows,
 * the flow there, and the flow's total slope in pressure, the partial
 * slope plus the slope in speed times the free speed's slope (the speed
 * cell below a node, where the free speed's torque line lies). */
void
cat_eval_free(const as_catalogue *c, double p, double *flow,
              double *dflow_dp)
{
	int ip, is, n = c->n_speed;
	double wp, ws, fade = 1.0, w, w_lo, w_hi, dw_dp = 0.0, span, dfw;
	const double *fa, *fb;

	if (!(p > 0.0)) {
		*flow = 0.0;
		*dflow_dp = 0.0;
		return;
	}
	if (p < c->pressure[0]) {
		fade = p / c->pressure[0];
		p = c->pressure[0];
	}
	locate(c->pressure, c->n_pressure, p, &ip, &wp);
	w_lo = free_speed_of(c, ip);
	w_hi = free_speed_of(c, ip + 1);
	w = w_lo * (1.0 - wp) + w_hi * wp;
	span = c->pressure[ip + 1] - c->pressure[ip];
	if (fade == 1.0 && p > c->pressure[0] &&
	    p < c->pressure[c->n_pressure - 1])
		dw_dp = (w_hi - w_lo) / span;
	locate(c->speed, n, w, &is, &ws);
	if (ws == 0.0 && is > 0) {
		is--;
		ws = 1.0;
	}
	fa = c->flow + ip * n;
	fb = c->flow + (ip + 1) * n;
	{
		double lo = fa[is] * (1.0 - ws) + fa[is + 1] * ws;
		double hi = fb[is] * (1.0 - ws) + fb[is + 1] * ws;
		double dpart;

		*flow = fade * (lo * (1.0 - wp) + hi * wp);
		if (fade < 1.0)
			dpart = lo * (1.0 - wp) / c->pressure[0] +
			        hi * wp / c->pressure[0];
		else if (p >= c->pressure[c->n_pressure - 1])
			dpart = 0.0;
		else
			dpart = (hi - lo) / span;
		dfw = fade * ((1.0 - wp) * (fa[is + 1] - fa[is]) +
		              wp * (fb[is + 1] - fb[is])) /
		      (c->speed[is + 1] - c->speed[is]);
		*dflow_dp = dpart + dfw * dw_dp;
	}
}

/* The pressure cell i, pr[i] <= p < pr[i + 1], of a p inside the axis:
 * guessed from an even step (right at once for an even axis), then
 * walked to. */
static int
pressure_cell(const as_catalogue *c, double p)
{
	const double *pr = c->pressure;
	int n = c->n_pressure;
	int i = c->prepared ? (int)((p - pr[0]) * c->pressure_guess) :
	        (int)((p - pr[0]) / (pr[n - 1] - pr[0]) * (n - 1));

	if (i > n - 2)
		i = n - 2;
	if (i < 0)
		i = 0;
	while (i > 0 && pr[i] > p)
		i--;
	while (i < n - 2 && pr[i + 1] <= p)
		i++;
	return i;
}

void
cat_piece_at(const as_catalogue *c, const cat_cell *cell, double p,
             cat_piece *pc)
{
	const double *pr = c->pressure, *f = c->flow + cell->i;
	const double *t = c->torque + cell->i;
	int last = c->n_pressure - 1, n = c->n_speed, ip;
	double ws = cell->w, us = 1.0 - ws, inv;

	pc->f2 = 0.0;
	if (p < pr[0]) {
		/* fading linearly to nothing at zero gauge */
		pc->lo = -INFINITY;
		pc->hi = pr[0];
		pc->base = 0.0;
		pc->f0 = 0.0;
		pc->t0 = 0.0;
		pc->f1 = (f[0] * us + f[1] * ws) / pr[0];
		pc->t1 = (t[0] * us + t[1] * ws) / pr[0];
		return;
	}
	if (p >= pr[last]) {
		/* held above the last row */
		f += last * n;
		t += last * n;
		pc->lo = pr[last];
		pc->hi = INFINITY;
		pc->base = pr[last];
		pc->f0 = f[0] * us + f[1] * ws;
		pc->t0 = t[0] * us + t[1] * ws;
		pc->f1 = 0.0;
		pc->t1 = 0.0;
		return;
	}
	ip = pressure_cell(c, p);
	f += ip * n;
	t += ip * n;
	inv = c->prepared ? c->inv_dpressure[ip] : 1.0 / (pr[ip + 1] - pr[ip]);
	pc->lo = pr[ip];
	pc->hi = pr[ip + 1];
	pc->base = pr[ip];
	pc->f0 = f[0] * us + f[1] * ws;
	pc->t0 = t[0] * us + t[1] * ws;
	pc->f1 = (f[n] * us + f[n + 1] * ws - pc->f0) * inv;
	pc->t1 = (t[n] * us + t[n + 1] * ws - pc->t0) * inv;
}

/* The speed cell of free speed w as cat_eval_free takes it (the cell
 * below a node), its weight's constant and slope in w (0 slope where the
 * speed is held at an edge), and the range of w it holds for. */
static void
free_speed_cell(const as_catalogue *c, double w, int *is, double *ws0,
                double *ws_per_w, double *wa, double *wb)
{
	const double *s = c->speed;
	int n = c->n_speed, i;
	double inv;

	if (!(w > s[0])) {
		*is = 0;
		*ws0 = 0.0;
		*ws_per_w = 0.0;
		*wa = -INFINITY;
		*wb = s[0];
		return;
	}
	if (w >= s[n - 1]) {
		*is = n - 2;
		*ws0 = 1.0;
		*ws_per_w = 0.0;
		*wa = s[n - 1];
		*wb = INFINITY;
		return;
	}
	/* s[i] < w <= s[i + 1]: on a node, the cell below */
	i = c->prepared ? (int)((w - s[0]) * c->speed_guess) :
	    (int)((w - s[0]) / (s[n - 1] - s[0]) * (n - 1));
	if (i > n - 2)
		i = n - 2;
	while (i > 0 && !(s[i] < w))
		i--;
	while (i < n - 2 && s[i + 1] < w)
		i++;
	inv = c->prepared ? c->inv_dspeed[i] : 1.0 / (s[i + 1] - s[i]);
	*is = i;
	*ws_per_w = inv;
	*ws0 = -s[i] * inv;
	*wa = s[i];
	*wb = s[i + 1];
}

void
cat_piece_free(const as_catalogue *c, double p, cat_piece *pc)
{
	const double *pr = c->pressure;
	int last = c->n_pressure - 1, n = c->n_speed, ip, is;
	double wp, span, inv_span, w_lo, w_hi, kw, ws0, ws_w, wa, wb;
	double a0, da, b0, db;
	const double *fa, *fb;

	pc->t0 = 0.0;
	pc->t1 = 0.0;
	if (p < pr[0] || p >= pr[last]) {
		/* below the first row the flow at the first row's free speed,
		 * faded; above the last, held at the last row's */
		int r = p < pr[0] ? 0 : last;
		double w = free_speed_of(c, r), f;

		free_speed_cell(c, w, &is, &ws0, &ws_w, &wa, &wb);
		fa = c->flow + r * n;
		ws0 += ws_w * w;
		f = fa[is] * (1.0 - ws0) + fa[is + 1] * ws0;
		pc->f2 = 0.0;
		if (r == 0) {
			pc->lo = -INFINITY;
			pc->hi = pr[0];
			pc->base = 0.0;
			pc->f0 = 0.0;
			pc->f1 = f / pr[0];
		} else {
			pc->lo = pr[last];
			pc->hi = INFINITY;
			pc->base = pr[last];
			pc->f0 = f;
			pc->f1 = 0.0;
		}
		return;
	}
	ip = pressure_cell(c, p);
	span = pr[ip + 1] - pr[ip];
	inv_span = c->prepared ? c->inv_dpressure[ip] : 1.0 / span;
	wp = (p - pr[ip]) * inv_span;
	w_lo = free_speed_of(c, ip);
	w_hi = free_speed_of(c, ip + 1);
	kw = (w_hi - w_lo) * inv_span;  /* free speed's slope in pressure */
	free_speed_cell(c, w_lo * (1.0 - wp) + w_hi * wp, &is, &ws0, &ws_w,
	                &wa, &wb);
	/* the speed weight along d = p - pr[ip]: ws0 + ws_w (w_lo + kw d) */
	ws0 += ws_w * w_lo;
	ws_w *= kw;
	pc->lo = pr[ip];
	pc->hi = pr[ip + 1];
	if (kw != 0.0) {
		/* where the free speed leaves the speed cell */
		double inv_kw = 1.0 / kw;
		double pa = pr[ip] + (wa - w_lo) * inv_kw;
		double pb = pr[ip] + (wb - w_lo) * inv_kw;
		if (kw < 0.0) {
			double sw = pa;
			pa = pb;
			pb = sw;
		}
		if (pa > pc->lo)
			pc->lo = pa;
		if (pb < pc->hi)
			pc->hi = pb;
	}
	pc->base = pr[ip];
	/* flow = (a0 + da ws)(1 - d/span) + (b0 + db ws) d/span, bilinear,
	 * with ws linear in d: a quadratic in d */
	fa = c->flow + ip * n;
	fb = fa + n;
	a0 = fa[is];
	da = fa[is + 1] - fa[is];
	b0 = fb[is];
	db = fb[is + 1] - fb[is];
	{
		double lo = a0 + da * ws0, hi = b0 + db * ws0;

		pc->f0 = lo;
		pc->f1 = (hi - lo) * inv_span + da * ws_w;
		pc->f2 = (db - da) * ws_w * inv_span;
	}
}

/* Bounds past any starter, tabulated or scaled (a thousand times the
 * largest one's torque and air flow, speeds a hundred times an engine's,
 * 10,000 bar): finite is not enough, a node of 1e42 N m drove a trial
 * start's crank angle past what the crank table's index holds. */
#define CAT_TORQUE_MAX 1e7      /* N m */
#define CAT_FLOW_MAX 1e3        /* kg/s */
#define CAT_SPEED_MAX 1e5       /* rad/s */
#define CAT_PRESSURE_MAX 1e9    /* Pa */

static int
ascending(const double *x, int n)
{
	for (int i = 0; i < n; i++) {
		if (!isfinite(x[i]) || (i > 0 && !(x[i] > x[i - 1])))
			return 0;
	}
	return 1;
}

int
cat_validate(const as_catalogue *c, char *err, unsigned long errlen)
{
	int cells = c->n_speed * c->n_pressure;

	if (c->n_speed < 2 || c->n_pressure < 2 ||
	    c->n_speed > AS_CAT_MAX_NODES || c->n_pressure > AS_CAT_MAX_NODES) {
		snprintf(err, errlen, "catalogue grid is %d x %d; allowed 2 .. %d "
		         "speeds by 2 .. %d pressures", c->n_speed, c->n_pressure,
		         AS_CAT_MAX_NODES, AS_CAT_MAX_NODES);
		return -1;
	}
	if (!ascending(c->speed, c->n_speed) || c->speed[0] < 0.0 ||
	    c->speed[c->n_speed - 1] > CAT_SPEED_MAX) {
		snprintf(err, errlen, "catalogue speeds must be >= 0, at most %g "
		         "rpm and strictly ascending", CAT_SPEED_MAX * 30.0 / M_PI);
		return -1;
	}
	if (!ascending(c->pressure, c->n_pressure) || !(c->pressure[0] > 0.0) ||
	    c->pressure[c->n_pressure - 1] > CAT_PRESSURE_MAX) {
		snprintf(err, errlen, "catalogue pressures must be > 0 bar (gauge), "
		         "at most %g bar and strictly ascending",
		         CAT_PRESSURE_MAX / 1e5);
		return -1;
	}
	for (int k = 0; k < cells; k++) {
		if (!(c->torque[k] >= 0.0 && c->torque[k] <= CAT_TORQUE_MAX) ||
		    !(c->flow[k] >= 0.0 && c->flow[k] <= CAT_FLOW_MAX)) {
			snprintf(err, errlen, "catalogue torque and air flow must be "
			         "finite, >= 0 and at most %g N m and %g kg/s "
			         "(node %d)", CAT_TORQUE_MAX, CAT_FLOW_MAX, k + 1);
			return -1;
		}
	}
	return 0;
}
