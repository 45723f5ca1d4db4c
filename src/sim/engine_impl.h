/*
 * engine_impl.h - the body of as_sim: everything a running simulation is.
 *
 * Two parts.  The model (sim/model.h: the catalogue, the engine's tables,
 * the pipe's constants, built once at as_sim_new and never written after)
 * is shared: every copy points at the same one, counted.  The state is
 * this struct: one plain block with no pointers into itself, and one block
 * on the heap, the event log (unbounded: a start logs a few events a
 * second, so even an hour's run holds some thousands, well under a
 * megabyte).  as_sim_dup copies the struct and the log and takes a
 * reference to the model, a whole-state copy that continues bit for bit.
 * The other pointers, the sample sinks, the checkpoint and the interrupt
 * flag, belong to the front end and sit apart in att, which copies and
 * images leave out.
 *
 * Where a new field goes: anything a command, an event or a step may
 * change (including a parameter a fault or the air plant overrides: p is
 * state) goes in struct as_sim below, and is copied, imaged and restored
 * with no more code.  Anything computed from the scenario at as_sim_new
 * and only read after (a table, a constant of the equations) goes in
 * sim_model, filled in sim_model_new; a snapshot file rebuilds it from
 * the parameters and catalogue it was built from and checks its sum.
 */
#ifndef AS_SIM_ENGINE_IMPL_H
#define AS_SIM_ENGINE_IMPL_H

#include <math.h>

#include "airstart/sim.h"
#include "model/params.h"
#include "model/catalogue.h"
#include "model/cylinder.h"
#include "model/air.h"
#include "model/actuator.h"
#include "control/sequence.h"
#include "control/governor.h"
#include "sim/integrator.h"
#include "sim/control_hook.h"
#include "sim/faults.h"
#include "sim/model.h"

/* Indices into the continuous state vector y. */
enum {
	Y_PHI = 0,   /* rad, crank angle of cylinder 1, unwrapped */
	Y_OMEGA,     /* rad/s */
	Y_MASS,      /* kg of air in the bottle */
	Y_TEMP,      /* K, bottle */
	Y_AIR,       /* kg of air used since the start */
	Y_E0         /* first of n cylinder invariants P V^kappa */
};

#define SIM_MAX_CRANK_EVENTS (4 * AS_MAX_CYLINDERS)

enum crank_kind { CK_IVC, CK_EVO, CK_COMB_START, CK_COMB_END };

typedef struct crank_event {
	double angle;        /* cylinder-1 angle in [0, 4 pi) */
	int cyl;
	int kind;            /* enum crank_kind */
} crank_event;

/* A sample callback and its own interval (as_sim_set_sink). */
typedef struct sim_sink {
	as_trace_fn fn;      /* NULL: off */
	void *ud;            /* the front end's */
	double dt, next;     /* s: interval, time of the next sample */
} sim_sink;

/* The whole-state callback at step boundaries (as_sim_set_checkpoint). */
typedef struct sim_checkpoint {
	as_checkpoint_fn fn; /* NULL: off */
	void *ud;
	double dt, next;     /* s: interval, the next mark */
} sim_checkpoint;

/* The first multiple of dt after t (a time a hair under a multiple, as
 * 2.0 reached by steps may be, counts as on it). */
static inline double
cp_next_mark(double t, double dt)
{
	return (floor(t / dt + 1e-9) + 1.0) * dt;
}

/* What the front end attached: pointers into its own world, never part of
 * the simulation's value.  as_sim_dup and the images leave them out, so a
 * copy that runs cannot write into the original's trace. */
typedef struct sim_attach {
	sim_sink sink[AS_SIM_SINKS]; /* sample sinks; slot 0 the trace */
	sim_checkpoint cp;
	const as_interrupt_flag *interrupt; /* front end's flag, or NULL */
} sim_attach;

/* The events logged and not yet handed to the modules that react to
 * them (sim_dispatch).  Plain data inside the value: a copy taken between
 * two commands has it empty.  Anything a reaction logs joins the same
 * queue, so its room bounds a cascade at one instant; an event that finds
 * it full is still logged, counted in lost, and reported as an error. */
#define SIM_PENDING_MAX 64

typedef struct sim_pending {
	int n;               /* waiting, oldest first */
	int lost;            /* logged but found the queue full */
	as_event_kind kind[SIM_PENDING_MAX];
} sim_pending;

/* What a module's step or command did, for the engine to carry out: the
 * events to log in their order and whether the derivative must be
 * recomputed.  The modules that fill one (alarms.c, crank.c, airplant.c,
 * receivers.c) never log or refresh themselves (sim_commit does). */
#define SIM_FX_NOTES 6

typedef struct sim_note {
	as_event_kind kind;
	char text[200];      /* as as_event's text */
} sim_note;

typedef struct sim_fx {
	int n;
	int lost;            /* notes that found no room (a bug: reported) */
	int refresh;         /* the model's inputs changed */
	sim_note note[SIM_FX_NOTES];
} sim_fx;

/* The alarm panel: alarms.c's own state, which only it changes. */
typedef struct sim_alarms {
	unsigned bits;       /* enum as_alarm bits standing */
	/* the records, oldest first; next_id numbers the next one raised */
	int n, next_id;
	as_alarm_info rec[AS_MAX_ALARMS];
	double p_low_air;    /* Pa gauge: the low-air alarm's level */
	int low_air_least;   /* p_low_air is the least starting pressure
	                        (as_scenario_least_start), not p_break */
	double air_clear;    /* low air clears at this times p_low_air */
} sim_alarms;

/* Values of the air system and torques at one state (observation). */
typedef struct sim_obs {
	air_out air;
	double valve;        /* release valve opening */
	double tq_piston;
	double tq_friction;  /* magnitude */
	double tq_load;      /* magnitude */
	double inertia;
	double applied;      /* starter + piston torque, N m (stuck test) */
} sim_obs;

/* The air books of invariants.c: the account since its opening (the
 * first step of a run), kept to check that the receivers lose what the
 * starter draws plus the leaks, less the compressor's air. */
/* The last accepted step's dense output of three components: the time
 * since its start (a step in crank angle; slot 0), the bottle's air
 * (slot 1) and the starter's (slot 2).  A plant reads the engine at its
 * synchronisation times from it (sim_probe), inside the step that
 * crossed them, instead of cutting the step there (plant.c).  Not valid
 * before a first step or after the state was set from outside (the
 * plant's boundary). */
typedef struct step_keep {
	int valid, in_angle;
	double t0, h;              /* s: the step's start and the time it took */
	rk_poly poly;              /* slots 0..2 used */
} step_keep;

typedef struct sim_books {
	double t0;           /* s: the account opened */
	double recv0, air0;  /* kg: receivers' air and Y_AIR then */
	double flows;        /* kg: compressor in less leaks out since */
	double slack;        /* kg: the quadrature's bound over the steps */
	double gross;        /* kg/s: leak plus compressor at the last check */
	double t, rate;      /* s, kg/s: the last check and the net rate
	                        there, the next step's left end */
	double rate_end;     /* kg/s: the net rate the step ended with, saved
	                        before an event recomputed the derivative */
	int end_saved;
} sim_books;

struct as_sim {
	/* shared and immutable (model.h): never written through a
	 * simulation; as_sim_dup takes a reference */
	sim_model *model;
	as_params p;          /* state: the air plant and faults change some */
	char scenario[64];

	/* continuous state, FSAL derivative, integrator */
	int ny;
	double t;
	double y[RK_MAX_DIM];
	double f[RK_MAX_DIM];
	double atol[RK_MAX_DIM];
	double h;            /* next step size to try, s */
	long steps, rejects;
	step_keep kept;      /* the last step's dense output, in part */
	double ext_rate;     /* kg/s into the bottle from outside the
	                        engine: in a plant the others' (the other
	                        engines' draws, the compressors'), as the
	                        plant last measured them (plant.c); 0 alone */
	air_hint air_last;   /* where the right-hand side's last air solve
	                        ended, the next one's start (air.h).  State
	                        of the solver, like h: it moves results
	                        within air_solve's tolerance only, and is
	                        carried (copies, images) so that a copy steps
	                        as its original to the bit */

	/* discrete state */
	int stuck;           /* at rest, held by stiction */
	int dir;             /* +1/-1: direction of motion while moving */
	cyl_state cyl[AS_MAX_CYLINDERS];
	unsigned misfire;    /* bit i: cylinder i+1 never ignites */
	actuator valve;      /* release valve opening */
	seq seq;
	governor gov;
	ctl_state ctl;        /* speed controller of control.mode */
	double gas;          /* unburned gas in the manifold, volume fraction */
	double phi0;         /* crank angle at the start button */
	double phi_purge;    /* absolute angle of the crank-based purge */
	double phi_gas;      /* absolute angle when the gas reached the valves */
	double omega_success;
	double p_break;      /* Pa gauge: least supply that breaks away */
	double strobe_w;     /* rad/s at the last intake-valve closing since
	                        the first combustion (decel_rpm); NAN: none */
	sim_alarms al;       /* the alarm panel (alarms.c) */

	/* crank-angle events, sorted by angle within one 4 pi cycle */
	int n_crank;
	crank_event crank[SIM_MAX_CRANK_EVENTS];
	int crank_next;      /* index of the next forward event */
	double crank_base;   /* absolute angle of that event's cycle start */

	as_metrics m;
	/* the event log, on the heap (as_sim_dup copies it); ev_seen counts
	 * every event of each kind ever logged, stored or not, so a run that
	 * waits for one compares counts, not positions in the log */
	int n_events, cap_events;
	int log_full;        /* an event could not be stored (out of memory) */
	as_event *events;
	unsigned long long ev_seen[AS_EV_COUNT];
	sim_pending pend;    /* logged, not yet dispatched (dispatch.c) */

	/* the bottle between starts: how many starts it had given before this
	 * one, and the engine room temperature it returns to (bottle.c) */
	int bottle_starts;
	int bottle_failed;   /* consecutive failed starts (interlock.c) */
	int bottle_purges;   /* blow-throughs since filled */
	int repurge;         /* a blow-through is pending: 0, or why
	                        (enum sim_repurge) */
	int turning_gear;    /* turning gear engaged */
	int shutdown;        /* a shutdown is latched: 0, or why (enum
	                        sim_shutdown); 'shutdown reset' at rest */
	double phi_blow;     /* blow-through: absolute angle at which its
	                        purge.revolutions are done */
	double t_room;       /* K */
	int air_final;       /* the start's air figures are final: the
	                        release valve has shut after the outcome */
	/* the gas watch (as_sim_gas_watch): its level, fraction of the LEL
	 * (not above 0: none); the gas admitted in this start as an
	 * assessment reads the events (gas-admitted or changeover on;
	 * success, failure or stop off); the first exhaust stroke that
	 * found the manifold at or above the level while it was (s, and
	 * the fraction; NAN: none yet) */
	double gw_level;
	int gw_on;
	double gw_t, gw_lel;

	/* the air plant (airplant.c) */
	int comp_mode;       /* enum as_compressor_mode, as switched now */
	int comp_running;    /* the compressor delivers air */
	unsigned comp_full;  /* two receivers apart: those charged to the
	                        cut-out (bit r-1 for receiver r), whose
	                        charging valve is shut until the cut-in */
	int bottle_own;      /* the bottle came carried with time run on it */
	/* two receivers: the one the starter draws on is at Y_MASS, Y_TEMP
	 * with its volume in p.tank_volume (both in parallel: one receiver
	 * of both volumes there); the other, when there is one apart, at
	 * y[yb], y[yb + 1] with vol_b */
	int recv_use;        /* 1, 2, or 3: both; 0: one receiver */
	unsigned recv_drawn; /* receivers the start has drawn on (bit r-1
	                        for receiver r; receivers.c) */
	int yb;              /* index of the other's mass; 0: none */
	double vol_b;
	double vol[2];       /* m^3: receivers 1 and 2 */

	faults_state faults;  /* instructor's faults (faults.c) */
	sim_books books;      /* invariants.c's own */

	sim_attach att;       /* last: not part of the value */
};

/* Why a blow-through is pending (s->repurge), for the interlock's
 * reason. */
enum sim_repurge { REPURGE_NONE = 0, REPURGE_IGNITION, REPURGE_GAS_TRIP };
/* Why a shutdown is latched (s->shutdown): the gas trip's protective
 * action, or the operator's emergency stop. */
enum sim_shutdown { SHUTDOWN_NONE = 0, SHUTDOWN_GAS_TRIP, SHUTDOWN_EMERGENCY };

/* bottle.c: the air mass at gauge pressure pg (Pa), temp (K) in vol
 * (m^3).  An empty receiver (pg 0) gets the mass, a few ulps from the
 * formula's, whose pressure reads back as exactly atmospheric: 0 bar, not
 * the -3e-16 bar of the division's rounding ("bottle -0.00 bar" in the
 * low-air interlock's message).  Any other pressure gets the formula's
 * mass bit for bit. */
double bottle_mass_at(const as_params *p, double pg, double temp,
                      double vol);

/* invariants.c: after each accepted step of a run (step_in_run counts
 * them from 1), the checks its header lists: 0, or -1 and a message with
 * the broken quantity, its value and the time.  sim_books_refresh: the
 * derivative is about to be recomputed at the step's end (sim_refresh
 * calls it first). */
int sim_invariants(as_sim *s, long step_in_run, char *err, size_t errlen);
void sim_books_refresh(as_sim *s);

/* step_span.c: the bottle's air and the starter's (kg: Y_MASS, Y_AIR)
 * at time t (s, the engine's clock) inside its last step or at its
 * clock: 0, or -1 when t lies outside them. */
int sim_probe(const as_sim *s, double t, double *mass, double *air);

/* stepper.c: run on until the clock reads t_stop or later, landing on
 * nothing before t_land (>= t_stop) that the run itself asks: a run by
 * time that ends at the first step's end past t_stop instead of cutting
 * a step there (as_sim_run's AS_RUN_TIME with t_land = t_stop). */
as_status sim_run_past(as_sim *s, double t_stop, double t_land, char *err,
                       size_t errlen);

/* rhs.c */
int sim_rhs(void *ctx, double t, const double *y, double *f);
/* The leak faults' flows (kg/s) out of the receiver in use and the one
 * apart (0 without one): each leak stays on the receiver that leaks. */
void sim_leaks(const as_sim *s, const double *y, double *use,
               double *apart);
void sim_observe(const as_sim *s, double t, const double *y, sim_obs *o);

/* dispatch.c: the engine's one way from an event to the modules that
 * react to one.  sim_dispatch hands every waiting event, oldest first, to
 * each reacting module in a fixed order (today the faults' ON triggers and
 * the conditions' event atoms), including events those reactions log;
 * sim_drain does that and reports a queue that overflowed: 0, or -1 and
 * why.  Every command that can log drains before it returns, and the
 * stepper after each firing, so a reaction comes at the event's instant. */
void sim_dispatch(as_sim *s);
int sim_drain(as_sim *s, char *err, size_t errlen);
/* fx: start empty; add an event to log; carry out (log each note, refresh
 * when asked) and empty it again.  sim_commit reports lost notes the way
 * an overflowing queue is reported. */
void fx_init(sim_fx *fx);
void fx_note(sim_fx *fx, as_event_kind k, const char *fmt, ...)
	__attribute__((format(printf, 3, 4)));
void sim_commit(as_sim *s, sim_fx *fx);

/* events.c: append to the log and to the pending queue; nothing else */
void sim_log(as_sim *s, as_event_kind k, const char *fmt, ...)
	__attribute__((format(printf, 3, 4)));
void sim_apply(as_sim *s, unsigned actions);
void sim_refresh(as_sim *s);
void sim_sample_at(const as_sim *s, double t, const double *y,
                   as_sample *out);

/* engine_faults.c: apply the faults due now and remove the expired,
 * logging each; 1 when anything changed */
int sim_faults_fire(as_sim *s);

/* step_events.c: the crank-based purge volume is pumped (at the start when
 * fuel.purge_factor is 0) */
void sim_purge_complete(as_sim *s);
/* step_events.c: a dual-fuel engine running on diesel past its
 * changeover delay changes over to gas if its manifold is fit for gas,
 * else waits (seq.changeover_wait) and is tried again as it clears */
void sim_changeover_try(as_sim *s);
/* The reason a dual-fuel engine may not change over to gas now, or NULL
 * when it may (step_events.c says what a real one requires). */
const char *sim_changeover_block(const as_sim *s, char *buf, size_t len);

/* engine_cmds.c: the blow-through's end, checked after every step */
void blow_check(as_sim *s);
/* interlock.c: the interlocks as_sim_start honours: all but low-air, 0 or
 * -1 and the reason; and those of mask (bits of as_interlock_id), the
 * first one's reason and the names of the others */
int sim_start_interlocks(const as_sim *s, char *err, size_t errlen);
int sim_interlocks_in(const as_sim *s, unsigned mask, char *err,
                      size_t errlen);

/* alarms.c: each takes the panel, the values it watches and the time,
 * and notes in fx the events to log; none logs, refreshes or acts.
 * alarms_check_gas: the manifold's gas as a fraction of the LEL; 1 when
 * it stands at the alarm level (the engine's gas trip acts on that).
 * alarms_check_air: the gauge pressure the next start draws on.
 * alarms_ack: acknowledge alarm id (-1: every one not yet acknowledged,
 * at most SIM_FX_NOTES a call: call again while it returns that many);
 * how many, or -1 and why. */
void alarms_init_air(sim_alarms *al, double least_pa, double p_break,
                     double deadband);
int alarms_check_gas(sim_alarms *al, const as_params *p, double t,
                     double lel, sim_fx *fx);
void alarms_check_air(sim_alarms *al, double t, double bar, sim_fx *fx);
/* The low-air alarm's next change as a root in the gauge pressure bar:
 * rises through zero as bar falls to the level (alarm off) or climbs to
 * the clearing level (alarm on); NAN when there is no level. */
double alarms_air_root(const sim_alarms *al, double bar);
int alarms_ack(sim_alarms *al, double t, int id, sim_fx *fx, char *err,
               size_t errlen);

/* engine_effects.c: the engine's side of alarms.c and crank.c: run the
 * module, log what it noted, refresh, and carry out what it asks (the
 * sequence's inputs, the gas trip). */
void sim_gas_check(as_sim *s);
void sim_air_check(as_sim *s);
void sim_crank_fire(as_sim *s);
/* and of the air plant: the compressor's switch, the switch-over */
void sim_comp_fire(as_sim *s);
void sim_switch_fire(as_sim *s);

/* airplant.c: the compressor's delivery, kg/s (0 when stopped); its
 * pressure switch as a root function of the integrator */
double airplant_inflow(const as_sim *s);
/* Two receivers apart: the compressor's mass flow into the one in use
 * and the one apart (by volume among those still charging), kg/s. */
void airplant_share(const as_sim *s, double *q_use, double *q_apart);
/* The time constants (s) of the receiver in use and of the one apart (0
 * with none apart) toward the room: tank_heat_tau of each one's volume,
 * both as one with their walls' conductances added. */
void airplant_heat_taus(const as_sim *s, double *use, double *apart);
/* The air plant (airplant.c, receivers.c) changes only its own fields
 * (comp_*, recv_use, the receivers' masses in y, their volumes) and
 * notes in fx the events to log and the refresh the engine owes. */
void airplant_init(as_sim *s, const as_bottle *b, sim_fx *fx);
int airplant_root_active(const as_sim *s);
double airplant_root_value(const as_sim *s, const double *y);
void airplant_fire(as_sim *s, sim_fx *fx);
/* compressor off|on|auto and receiver 1|2|both: 0, or -1 and why */
int airplant_mode(as_sim *s, int mode, sim_fx *fx, char *err,
                  size_t errlen);
int airplant_select(as_sim *s, int use, sim_fx *fx, char *err,
                    size_t errlen);
/* Nonzero when the plant can still change by itself (events to come). */
int airplant_busy(const as_sim *s);
/* receivers (airplant.c): set up from the bottle; the switch-over root */
void airplant_receivers_init(as_sim *s, const as_bottle *b);
int airplant_switch_active(const as_sim *s);
double airplant_switch_value(const as_sim *s, const double *y);
void airplant_switch_fire(as_sim *s, sim_fx *fx);
/* The switch-over is due at the start button (receivers.c), and the
 * pressure the next start draws on (gauge, Pa): the other receiver's
 * when it is due, the one in use's otherwise. */
int airplant_switch_due(const as_sim *s);
double airplant_draw_gauge(const as_sim *s);
double airplant_draw_gauge_at(const as_sim *s, const double *y);
/* receiver 1's and 2's gauge pressure and temperature now */
void airplant_receivers(const as_sim *s, double *p1, double *t1, double *p2,
                        double *t2);
void airplant_receivers_fill(as_sim *s);
/* The start's figures per receiver (as_metrics.recv_*): opened at the
 * start button (and a blow-through's), brought up to date with the
 * receivers as they stand (stepper.c, until the air figures are final),
 * bottle_end_bar and bottle_drop_bar with them. */
void airplant_figures_open(as_sim *s);
void airplant_figures_update(as_sim *s);

/* crank.c */
void crank_events_init(as_sim *s);
void crank_events_seek(as_sim *s, double phi);
double crank_next_angle(const as_sim *s);
/* One crank-angle event: the crank's own state (cylinders, manifold gas,
 * the event cursor) changes; what the engine must do is returned as
 * CRANK_FX_* bits, with the cylinder that fired first in *cyl. */
enum {
	CRANK_FX_GAS_CHARGE = 1u << 0, /* the first charge of gas: the
	                                  combustion monitor's clock starts */
	CRANK_FX_FIRED = 1u << 1,      /* the start's first combustion */
	CRANK_FX_GAS = 1u << 2,        /* the manifold's gas changed */
};
unsigned crank_fire(as_sim *s, int *cyl);

#endif
