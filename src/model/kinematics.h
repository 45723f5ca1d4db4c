/*
 * kinematics.h - crank and connecting-rod geometry, Eqs. 3.5-3.8, 3.15-3.17.
 *
 * Angles are crank angles of one cylinder from its top dead centre.  All
 * functions take sin and cos of the angle, so that a caller evaluating n
 * cylinders computes one sin/cos pair and rotates it by fixed offsets.
 */
#ifndef AS_MODEL_KINEMATICS_H
#define AS_MODEL_KINEMATICS_H

#include "model/params.h"

typedef struct crank_geom {
	double r;        /* crank radius, m (stroke / 2) */
	double lambda;   /* r / l */
	double inv_lambda;   /* l / r, for the hot path */
	double area;     /* piston area A_p, m^2 */
	double vd;       /* swept volume of one cylinder, m^3 */
	double vc;       /* clearance volume, m^3, Vd / (cr - 1) */
} crank_geom;

typedef struct crank_point {
	double x;        /* piston travel from TDC, m: f1, Eq. 3.5 */
	double f2;       /* dx/dphi, m: Eq. 3.6 (also torque per force, 3.8) */
	double f3;       /* d2x/dphi2, m: Eq. 3.7 */
	double volume;   /* cylinder volume, m^3: Eq. 3.16 */
} crank_point;

void crank_geom_init(crank_geom *g, const as_params *p);

/* Geometry at the angle whose sine and cosine are s and c. */
void crank_eval(const crank_geom *g, double s, double c, crank_point *out);

/* The third and fourth derivatives of the piston travel, d3x/dphi3 and
 * d4x/dphi4 (m), at the angle whose sine and cosine are s and c: the
 * slopes and curvatures the crank-angle tables store (crank_table.h). */
void crank_eval_higher(const crank_geom *g, double s, double c, double *f4,
                       double *f5);

/* Convenience for one angle (tests, set-up). */
void crank_eval_angle(const crank_geom *g, double phi, crank_point *out);

/* Mean over a revolution of f2^2 (m^2): m_p times this is the mean
 * reciprocating inertia of one cylinder, kg m^2. */
double crank_mean_f2_squared(const crank_geom *g);

#endif
