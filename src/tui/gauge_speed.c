/*
 * gauge_speed.c - engine speed in rpm, with the marks the sequence acts
 * on: fuel-on speed (F), speed reference = fuel-on speed + ripple bound
 * (R), starter disengagement (D) and the running speed that counts as a
 * successful start (N).
 */
#include "tui/tui.h"

#include <math.h>
#include <stdio.h>

static void
speed_layout(const view_snap *sn, const view_marks *mk, int width,
             gauge_layout *g)
{
	double rpm = sn->s.speed * AS_RPM;
	double hi = view_nice(mk->gov_rpm * 1.2);

	gauge_begin(g, "SPEED", 0, hi, rpm, width);
	gauge_mark(g, mk->on_rpm, 'F');
	gauge_mark(g, mk->ref_rpm, 'R');
	gauge_mark(g, mk->disengage_rpm, 'D');
	gauge_mark(g, mk->running_rpm, 'N');
	/* a shaft at rest reads 0.0, not -0.0 from a last tiny swing back */
	snprintf(g->value, sizeof g->value, "%.1f rpm", fabs(rpm) < 0.05 ? 0.0 :
	         rpm);
	snprintf(g->note, sizeof g->note, "F%.0f R%.0f D%.0f N%.0f",
	         mk->on_rpm, mk->ref_rpm, mk->disengage_rpm, mk->running_rpm);
}

const gauge_class gauge_speed = { "speed", speed_layout };
