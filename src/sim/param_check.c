/*
 * param_check.c - checks between parameters (see param_check.h).
 *
 * One today: the pressure-control valve's set point is a delayed
 * actuator, and every controller sample puts a command on its way; the
 * actuator holds ACT_MAX_PENDING commands, so valve.delay must be fewer
 * control samples than that (a full queue would drop commands and the
 * valve would act on stale ones).  The check is made in every mode, since
 * compare, campaign and sweep run controlled modes from any scenario.
 */
#include "sim/param_check.h"

#include <math.h>
#include <stdio.h>

#include "model/actuator.h"
#include "sim/param_table.h"
#include "sim/units.h"

/* "0.255 s": si in pi's display unit to 4 significant digits, rounded
 * towards the allowed side (dir -1 down for an upper bound, +1 up for a
 * lower one), so any value beyond the shown one is allowed. */
static void shown(const as_param_info *pi, double si, int dir, char *buf,
                  size_t len)
{
	double x = si, scale;

	as_unit_from_si(pi->qty, pi->unit, si, &x);
	if (dir != 0 && x > 0.0) {
		scale = pow(10.0, 3.0 - floor(log10(x)));
		x = (dir < 0 ? floor(x * scale * (1 + 1e-12)) :
		     ceil(x * scale * (1 - 1e-12))) / scale;
	}
	unit_locale l;
	unit_locale_push(&l);
	snprintf(buf, len, "%.4g%s%s", x, pi->unit[0] && pi->unit[0] != '-' ?
	         " " : "", pi->unit[0] != '-' ? pi->unit : "");
	unit_locale_pop(&l);
}

static int check_valve_queue(const as_params *p,
                             const as_param_info *names[], char *err,
                             size_t errlen)
{
	const as_param_info *pd = as_param_find("valve.delay");
	const as_param_info *pt = as_param_find("control.sample_time");
	const double most = ACT_MAX_PENDING - 1;   /* samples, exclusive */
	char d[40], t[40], dmax[40], tmin[40];

	if (p->valve_delay / p->sample_time < most)
		return 0;
	shown(pd, p->valve_delay, 0, d, sizeof d);
	shown(pt, p->sample_time, 0, t, sizeof t);
	shown(pd, most * p->sample_time, -1, dmax, sizeof dmax);
	shown(pt, p->valve_delay / most, 1, tmin, sizeof tmin);
	snprintf(err, errlen, "valve.delay %s is %.0f samples of "
	         "control.sample_time %s; the control valve's command queue "
	         "allows fewer than %.0f: allowed valve.delay below %s at this "
	         "sample time, or control.sample_time above %s at this delay",
	         d, p->valve_delay / p->sample_time, t, most, dmax, tmin);
	names[0] = pd;
	names[1] = pt;
	names[2] = NULL;
	return -1;
}

/* The compressor's pressure switch needs a differential: with the cut-in
 * at or above the cut-out, auto would start and stop it at once. */
static int check_compressor(const as_params *p,
                            const as_param_info *names[], char *err,
                            size_t errlen)
{
	const as_param_info *pi = as_param_find("compressor.cut_in");
	const as_param_info *po = as_param_find("compressor.cut_out");
	char in[40], out[40];

	if (p->comp_cut_in < p->comp_cut_out)
		return 0;
	shown(pi, p->comp_cut_in, 0, in, sizeof in);
	shown(po, p->comp_cut_out, 0, out, sizeof out);
	snprintf(err, errlen, "compressor.cut_in %s is not below "
	         "compressor.cut_out %s: allowed a cut-in below the cut-out "
	         "(the switch's differential)", in, out);
	names[0] = pi;
	names[1] = po;
	names[2] = NULL;
	return -1;
}

int params_check(const as_params *p,
                 const as_param_info *names[PARAM_CHECK_NAMES + 1],
                 char *err, size_t errlen)
{
	names[0] = NULL;
	if (check_valve_queue(p, names, err, errlen) < 0)
		return -1;
	if (check_compressor(p, names, err, errlen) < 0)
		return -1;
	return 0;
}
