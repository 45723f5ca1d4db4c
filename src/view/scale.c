/*
 * scale.c - the round number a scale ends on, shared by the gauges' scales
 * and the trends' time span, so a chart and a bar read alike.  Pure.
 */
#include "view/view.h"

#include <math.h>

double
view_nice(double v)
{
	static const double step[] = { 1, 2, 2.5, 5, 10 };
	double p;
	int i;

	if (!(v > 0) || !isfinite(v))
		return 1;
	p = pow(10, floor(log10(v)));
	for (i = 0; i < 5; i++)
		if (step[i] * p >= v * (1 - 1e-12))
			return step[i] * p;
	return 10 * p;
}
