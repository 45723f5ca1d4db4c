/*
 * params.h - the model's parameter record, every value in SI units.
 *
 * This is the struct behind the one parameter table (src/sim/param_table.c):
 * the table names each field, gives its unit, range, default and help; the
 * model reads the fields directly.  Conventions that hold for every field:
 *   - pressures are gauge (Pa above atmosphere) unless the name ends in _abs;
 *     the thesis's bar figures (30, 24.9, 14.9, 14.2, 4.5 bar) are read as
 *     gauge readings, as a control-room gauge and a starter catalogue give
 *     them, and the model adds p_atm_abs where physics needs absolute values;
 *   - angles are radians, crank angles measured from the firing top dead
 *     centre of cylinder 1 over the 4*pi four-stroke cycle (see README,
 *     "Model decisions");
 *   - speeds are rad/s of the crankshaft unless the name says otherwise.
 */
#ifndef AS_MODEL_PARAMS_H
#define AS_MODEL_PARAMS_H

#define AS_PATH_MAX 512
#define AS_MAX_CYLINDERS 20

enum as_fuel_logic { AS_FUEL_TIME = 0, AS_FUEL_CRANK = 1 };
/* engine.fuel; order is the parameter's choices.  A gas engine purges its
 * exhaust manifold before gas (Section 2.1.3); a diesel takes its fuel at
 * the fuel-on speed and has no gas to purge or detect; a dual-fuel engine
 * starts as a diesel and changes over to gas once it runs (sequence.c). */
enum as_engine_fuel { AS_ENGINE_GAS = 0, AS_ENGINE_DIESEL, AS_ENGINE_DUAL };
/* compressor.mode; order is the parameter's choices */
enum as_compressor_mode { AS_COMP_OFF = 0, AS_COMP_ON, AS_COMP_AUTO };

/* Controller modes; this issue implements onoff and fixed, the others are
 * reserved names the control issue fills in. */
enum as_control_mode {
	AS_MODE_ONOFF = 0,
	AS_MODE_FIXED,
	AS_MODE_DUAL,
	AS_MODE_PID,
	AS_MODE_PID_AW,
	AS_MODE_SMC,
	AS_MODE_COUNT
};

/* Filter on the measured speed before a controller sees it (Section 6.5). */
enum as_speed_filter { AS_FILTER_NONE = 0, AS_FILTER_NOTCH, AS_FILTER_KALMAN };

/* The unit the PID's speed error is taken in (NOTES item 6). */
enum as_pid_unit { AS_PID_RAD_S = 0, AS_PID_RPM };

typedef struct as_params {
	/* [engine] crank train and cylinders (Table B.3) */
	int cylinders;            /* n, 1..AS_MAX_CYLINDERS */
	double bore;              /* m */
	double stroke;            /* m, 2r */
	double compression_ratio; /* -, (Vc+Vd)/Vc */
	double rod_ratio;         /* lambda = r/l, - */
	double piston_mass;       /* kg, reciprocating mass per cylinder */
	double inertia;           /* kg m^2, whole shaft line */
	double crank_angle;       /* rad, initial angle of cylinder 1 */
	double ivc;               /* rad, air (intake) valve closes */
	double evo;               /* rad, exhaust valve opens */
	int engine_fuel;          /* enum as_engine_fuel */
	double changeover_delay;  /* s, dual-fuel: the start's success to the
	                             changeover to gas, at the least */

	/* [combustion] Wiebe heat release (Table B.4) */
	double comb_start;        /* rad, start of combustion */
	double comb_duration;     /* rad */
	double wiebe_a;           /* - */
	double wiebe_m;           /* - */
	double comb_efficiency;   /* eta_c, - */
	double ignition_delay;    /* s, fuel-on to a live ignition (0: live
	                             with fuel-on; the ignition-delay fault) */
	double slip;              /* fraction of a charge's gas that leaves
	                             unburned in the first cycles with gas */
	double slip_cycles;       /* engine cycles (4 pi) slip lasts */

	/* [fuel] admission and start logic (Table B.5, Eqs. 2.1, 6.2) */
	double heating_value;     /* J/kg */
	double fuel_k;            /* kg/s per unit of rack, Eq. 3.23 */
	double rack_max;          /* rack units, upper stop of z */
	double rack_delay;        /* s, t_d,f: fuel-on to gas at the valves */
	double on_speed;          /* rad/s, omega_fo */
	double purge_time;        /* s, t_p of the time-based logic */
	double purge_factor;      /* a of Eq. 6.2: manifold volumes to purge */
	int fuel_logic;           /* enum as_fuel_logic */
	double gas_density;       /* kg/m^3 of the fuel gas at manifold state */
	double lel;               /* lower explosive limit, volume fraction */

	/* [governor] engine speed governor driving the rack after fuel-on */
	double gov_speed;         /* rad/s, start idle speed */
	double gov_kp;            /* rack units per rad/s */
	double gov_ki;            /* rack units per rad */

	/* [friction] Bo & Pavelescu, Eq. 3.42 (Table B.1), scale per term */
	double f_static;          /* tau_s, N m (break-away) */
	double f_coulomb;         /* tau_c, N m */
	double f_viscous;         /* f_v, N m s/rad */
	double f_stribeck;        /* omega_s, rad/s */
	double f_delta;           /* delta, - */
	double f_scale;           /* multiplies the whole friction torque */
	double f_static_scale;
	double f_coulomb_scale;
	double f_viscous_scale;
	double f_stribeck_scale;

	/* [load] water brake of the validation runs, Eq. 5.1 */
	double load_torque;       /* N m, opposes motion while turning */

	/* [tank] starting-air bottle (Eqs. 4.1-4.3, Table B.6) */
	double tank_volume;       /* m^3 */
	double tank_pressure;     /* Pa gauge, initial */
	double tank_temperature;  /* K, initial */
	/* a second receiver (airplant.c); tank.* is receiver 1 */
	int tank_count;           /* 1 or 2 */
	double tank2_volume;      /* m^3 */
	double tank2_pressure;    /* Pa gauge, initial */
	int tank_selector;        /* 0: receiver 1, 1: receiver 2, 2: both */
	double tank_switch_over;  /* Pa gauge: the one in use below this
	                             hands over to the other */
	double tank_heat_tau;     /* s: time constant of each receiver's
	                             heat exchange with the room at constant
	                             mass; 0: adiabatic (tank_dtemp_heat) */
	double tank_heat_volume;  /* m^3: the volume tank_heat_tau holds
	                             for; others scale as V^(1/3) (the same
	                             shape; tank_heat_tau()); 0: no scaling */

	/* [pipe] equivalent straight pipe (Eqs. 4.9, 4.12) */
	double pipe_diameter;     /* m */
	double pipe_length;       /* m, equivalent length L_e */
	double pipe_roughness;    /* m, absolute roughness */

	/* [valve] release valve and pressure-control valve (4.13, 4.16) */
	double valve_delay;       /* s, command to motion */
	double valve_open_time;   /* s, full stroke closed -> open */
	double valve_close_time;  /* s, full stroke open -> closed */

	/* [control] */
	int control_mode;         /* enum as_control_mode */
	double setpoint;          /* Pa gauge, fixed set point */
	double setpoint_rate;     /* Pa/s, set-point slew limit of the PCV */
	double ripple;            /* rad/s, A_w,max of Eq. 6.17: the speed
	                             reference is on_speed + ripple */
	/* controllers of Chapter 6 (src/control, src/sim/control_hook.c) */
	double sample_time;       /* s, controller and speed-sensor sample */
	int speed_filter;         /* enum as_speed_filter */
	double sensor_noise;      /* rad/s, standard deviation of the sensor */
	int seed;                 /* seed of the sensor noise */
	double kalman_bandwidth;  /* rad/s, speed Kalman filter bandwidth */
	double notch_zn;          /* -, numerator damping of each notch */
	double notch_zd_mid;      /* -, denominator damping, middle centre */
	double notch_zd_outer;    /* -, denominator damping, outer centres */
	double allocation_q;      /* q of Eq. 7.1, allocation error factor */
	double setpoint_high;     /* Pa gauge, dual: until the reference */
	double setpoint_low;      /* Pa gauge, dual: after the reference */
	int pid_error_unit;       /* enum as_pid_unit: unit of e in Eq. 6.31 */
	double pid_kp;            /* N m per error unit, Eq. 6.31 */
	double pid_kd;            /* N m s per error unit */
	double pid_ki;            /* N m per error unit and second */
	double pid_alpha;         /* s, derivative limit of Eq. 6.31 */
	double smc_k;             /* rad/s^2, K of Eq. 6.35 */
	double smc_l;             /* 1/s, L of Eq. 6.35 */
	double smc_eps1;          /* -, eps1 of Eq. 6.45 */
	double smc_eps2;          /* rad/s, eps2 of Eq. 6.45 */
	double smc_inertia;       /* kg m^2, the controller's estimate I^ */
	double smc_piston_amp;    /* N m, tau_p,a of Eq. 6.13 */
	double smc_comb_amp;      /* N m, tau_c,a of Eq. 6.13 */

	/* [starter] air starter on the flywheel (Eqs. 4.17-4.18) */
	double gear_ratio;        /* -, flywheel teeth / pinion teeth */
	double disengage_speed;   /* rad/s, omega_d */
	char catalogue[AS_PATH_MAX]; /* CSV file, resolved against the scenario */

	/* [exhaust] manifold between cylinders and turbocharger */
	double exhaust_volume;    /* m^3, V_ex */
	double exhaust_gas;       /* initial unburned gas, fraction of LEL */
	double gas_warning;       /* gas warning level, fraction of LEL */
	double gas_alarm;         /* gas alarm level, fraction of LEL */
	int gas_trip;             /* 1: the gas alarm shuts the gas off and
	                             aborts a start (exhaust.gas_trip) */

	/* [alarm] the analogue alarms' deadbands (alarms.c) */
	double gas_deadband;      /* fraction of its level: a gas level
	                             clears below (1 - this) x the level */
	double low_air_deadband;  /* fraction of its level: low air clears
	                             at (1 + this) x the level */

	/* [air] properties (Table B.7) */
	double p_atm_abs;         /* Pa absolute */
	double kappa;             /* - */
	double gas_constant;      /* J/(kg K) */
	double viscosity;         /* Pa s */
	double density_atm;       /* kg/m^3, for air volumes in m^3 */
	int starts_required;      /* consecutive starts the class rules ask
	                             of the receivers (starts_left.c) */

	/* [sequence] outcome rules */
	double time_limit;        /* s, a start that has not ended fails */
	double fuel_on_timeout;   /* s, fuel-on must come within this */
	double success_fraction;  /* success: speed >= this * gov_speed */
	double ignition_timeout;  /* s, first charge of gas at its ignition
	                             point to first combustion, at most
	                             (failed-ignition rule) */

	/* [interlock] start interlocks (interlock.c); 1 on, 0 off */
	int il_low_air;           /* bottle below least start + margin */
	double il_low_air_margin; /* Pa above the least starting pressure */
	int il_turning_gear;      /* turning gear engaged */
	int il_repurge;           /* blow-through pending after a failure */
	int il_shutdown;          /* a latched shutdown not yet reset */
	int il_max_attempts;      /* consecutive failed starts; 0: off */

	/* [purge] the blow-through (`purge') */
	double purge_revs;        /* rad of crank travel on air, at least */
	double purge_until_lel;   /* and the manifold below this, of LEL */

	/* [compressor] the air plant's compressor (airplant.c) */
	int comp_mode;            /* enum as_compressor_mode at creation */
	double comp_rate;         /* m^3/s of free air (at air.density) */
	double comp_cut_in;       /* Pa gauge: auto starts it below this */
	double comp_cut_out;      /* Pa gauge: it stops at this */

	/* [solver] */
	double rtol;              /* relative tolerance of the integrator */
	double max_step_angle;    /* rad of crank travel per step, at most */
} as_params;

#endif
