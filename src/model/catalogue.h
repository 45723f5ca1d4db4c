/*
 * catalogue.h - the air starter's catalogue tables, Eqs. 4.17-4.18.
 *
 * Torque h1(omega, p) and air mass flow h2(omega, p) on the engine side of
 * the pinion, given on a full grid of engine speeds and starter supply
 * pressures and read by bilinear interpolation.  Outside the grid the value
 * is held at the nearest edge (the catalogue says nothing beyond it), except
 * that below the lowest pressure node the table is taken to fall linearly to
 * zero torque and zero flow at zero gauge pressure.
 */
#ifndef AS_MODEL_CATALOGUE_H
#define AS_MODEL_CATALOGUE_H

#define AS_CAT_MAX_NODES 64

typedef struct as_catalogue {
	int n_speed;                 /* >= 2 */
	int n_pressure;              /* >= 2 */
	double speed[AS_CAT_MAX_NODES];    /* rad/s, engine side, ascending */
	double pressure[AS_CAT_MAX_NODES]; /* Pa gauge, ascending, > 0 */
	/* row-major: [ip * n_speed + is] */
	double torque[AS_CAT_MAX_NODES * AS_CAT_MAX_NODES]; /* N m */
	double flow[AS_CAT_MAX_NODES * AS_CAT_MAX_NODES];   /* kg/s */
	/* each pressure row's free speed, rad/s, found once by cat_prepare
	 * (the free-running starter asks for it at every evaluation) */
	int prepared;
	double free_speed[AS_CAT_MAX_NODES];
	/* and the axes' reciprocals, so the pipe loop's lookups (a few
	 * thousand a start, each on its critical path) multiply where they
	 * divided: (n - 1) / span of each axis, the cell guess, and
	 * 1 / width of each cell, its weight */
	double speed_guess, pressure_guess;
	double inv_dspeed[AS_CAT_MAX_NODES], inv_dpressure[AS_CAT_MAX_NODES];
} as_catalogue;

/* Fill free_speed and the axes' reciprocals from the table; a table
 * changed afterwards must be prepared again.  An unprepared table works,
 * only slower. */
void cat_prepare(as_catalogue *c);

/* Starter torque on the crankshaft, N m, at engine speed omega (rad/s) and
 * supply pressure p (Pa gauge).  Zero for p <= 0. */
double cat_torque(const as_catalogue *c, double omega, double p);

/* Starter air mass flow, kg/s; same arguments.  Zero for p <= 0. */
double cat_flow(const as_catalogue *c, double omega, double p);

/* Both at once (one cell search). */
void cat_eval(const as_catalogue *c, double omega, double p,
              double *torque, double *flow);

/* The same with the slope of the flow in pressure, kg/(s Pa), inside the
 * cell (the one-sided slope on a node). */
void cat_eval_dp(const as_catalogue *c, double omega, double p,
                 double *torque, double *flow, double *dflow_dp);

/* The speed cell of omega, found once for evaluations at many pressures
 * (the pipe loop varies only the pressure). */
typedef struct cat_cell {
	int i;        /* cell [speed[i], speed[i+1]] */
	double w;     /* weight of speed[i+1], 0..1 */
} cat_cell;
void cat_speed_cell(const as_catalogue *c, double omega, cat_cell *cell);
/* cat_eval_dp in a speed cell found by cat_speed_cell; *dtorque_dp (may
 * be NULL) receives the torque's slope in pressure, N m/Pa. */
void cat_eval_at(const as_catalogue *c, const cat_cell *cell, double p,
                 double *torque, double *flow, double *dflow_dp,
                 double *dtorque_dp);

/* The speed a disengaged (or overrun) starter runs at with supply p (Pa
 * gauge): per pressure row, where the torque line of its last two nodes
 * with torque reaches zero (bounded by the row's first zero node; the
 * last node if the torque never falls to zero), linear in pressure
 * between rows.  *dw_dp (may be NULL) receives its slope, rad/(s Pa). */
double cat_free_speed(const as_catalogue *c, double p, double *dw_dp);

/* Air flow (kg/s) of the starter running free at supply p, at its own
 * free speed, and the flow's total slope in pressure, kg/(s Pa). */
void cat_eval_free(const as_catalogue *c, double p, double *flow,
                   double *dflow_dp);

/* The catalogue along supply pressure as one polynomial piece: over P3
 * (Pa gauge) in [lo, hi], with d = P3 - base, the flow is
 * f0 + d (f1 + d f2) kg/s and the torque t0 + d t1 N m, exactly as the
 * interpolation gives them there.  Within a pressure cell (and below the
 * first row, and above the last) the engaged starter's tables are linear
 * in pressure; the free-running one's flow is quadratic, its free speed
 * moving linearly in pressure through one speed cell.  The pipe loop
 * finds a piece once and solves on it, leaving it only if the iterate
 * does. */
typedef struct cat_piece {
	double lo, hi;      /* Pa gauge, the range the piece holds for */
	double base;        /* Pa gauge */
	double f0, f1, f2;  /* kg/s, kg/(s Pa), kg/(s Pa^2) */
	double t0, t1;      /* N m, N m/Pa */
} cat_piece;

/* The piece holding p (Pa gauge, >= 0) for the engaged starter in the
 * speed cell, and for the free-running one (torque 0). */
void cat_piece_at(const as_catalogue *c, const cat_cell *cell, double p,
                  cat_piece *pc);
void cat_piece_free(const as_catalogue *c, double p, cat_piece *pc);

/* Check a filled table: sizes, strictly ascending axes, values finite
 * and within bounds past any starter (catalogue.c, CAT_*_MAX).
 * Returns 0, or -1 with a message in err. */
int cat_validate(const as_catalogue *c, char *err, unsigned long errlen);

#endif
