/* motor_fit: double-cage circuit parameters from catalogue data (MODELS.md O4, the circuit of A2
 * in steady state, core/motor_circuit.h), after Pedra (IEEE Trans. Energy Conv. 19(2), 2004;
 * IEEE Trans. Power Syst. 23(4), 2008) and the conventions of susantoj/asm_toolkit.
 *
 * Per unit. Base voltage U_b = rated phase voltage (RMS); base current I_b = the rated input
 * current the catalogue implies, Pn / (3 U_b eff pf), so that the rated point draws 1 pu at
 * power factor pf; base impedance Z_b = U_b / I_b; reactances at rated frequency, so an
 * inductance in pu is w_n L / Z_b (= L / L_b with L_b = Z_b / w_n). Torque base 3 U_b I_b p / w_n,
 * power base 3 U_b I_b. This is the base of asm_toolkit (rated input VA), where the rated
 * output is eff * pf and the rated torque eff * pf / (1 - s).
 *
 * Targets (each residual is (circuit - catalogue) / catalogue). Every definition below is the one
 * of susantoj/asm_toolkit, which published the IEC test set: calc_pqt.m and get_torque.m (and
 * the same functions in the author's Python port, "Moto", common_calcs.py), checked line by line:
 *   pn   rated output at the rated slip, P = T (1 - s) with T the air-gap torque: no mechanical
 *        loss is taken off the shaft (calc_pqt.m: Pm = T_fl * (1 - sf));
 *   eff  rated efficiency, Pm over the input including the core branch (eff_fl = Pm / p_in);
 *   pf   rated power factor (asm_toolkit fits Q = sin(acos pf) with P_in = Pm / eff; the same
 *        three conditions);
 *   tb   breakdown torque: the LARGEST torque between the rated slip and standstill (calc_pqt.m
 *        scans s = 0.01 ... 1 and keeps the maximum). Not IEC's first maximum: a circuit whose
 *        torque dips and then rises above the catalogue value does not match a catalogue that
 *        lists that value as its maximum (the set never has T_LR > T_b; where T_LR = T_b the
 *        curve rises to standstill). With the first maximum, 46.6 % of the set would "fit",
 *        4.4 points of it through curves whose later torque exceeds the catalogue breakdown
 *        torque by several per cent (8 % for line 63 of the file);
 *   tlr  locked-rotor torque       ilr  locked-rotor current at the terminals (|i_lr + i_c|);
 *   in   rated current, only when a catalogue gives it beside Pn, eff and pf (SI files); those
 *        three already fix it, so it is a consistency target.
 * Torque ratios are to the rated torque Pn / w_rated, which is eff pf / (1 - s) in this base
 * (asm_toolkit's T_fl); current ratios are to the rated current, 1 pu.
 *
 * Losses (asm_toolkit's Rc, calc_pqt.m; Pedra's Rfe): iron and mechanical (friction, windage)
 * losses are lumped into one core-loss conductance gc across the terminals, which is NOT one of
 * A2's seven parameters. Charging mechanical losses to the shaft instead (a load torque) raises
 * the air-gap power at the rated point, hence the rotor copper loss, and leaves less of the losses
 * to Rs: on the IEC set that convention fits fewer motors (45.5 % at 1 % of Pn, 39.8 % at 3 %,
 * first-maximum reading), so it is not used. core_loss_share chooses how the rated losses that are
 * not rotor copper losses are split between Rs and gc:
 *   core_loss_share = 0   the seven parameters carry every loss, so A2's dq model, which has
 *                         no core branch, reproduces the catalogue efficiency (machine A);
 *   0 < share < 1         gc carries that share of the rated losses (fixed);
 *   share < 0 (default)   gc is fitted too, weakly pulled towards CD_MOTOR_FIT_CORE_PRIOR of
 *                         the losses (asm_toolkit fits Rc as its eighth unknown).
 *
 * Method. Seven (eight with gc) unknowns and six targets leave a family of exact circuits; the
 * fit picks the one nearest a typical circuit built from the data. Unknowns are logarithms of
 * Rs, Xs, Xm, Rw1, (Rw2/Rw1 - 1), Xw2, (Xw1/Xw2 - 1) and gc, so every circuit tried is physical
 * and its cages distinct in Pedra's sense (Rw2 > Rw1, Xw1 > Xw2: cage 1 the inner, low-resistance,
 * high-leakage one). Levenberg-Marquardt on the target residuals plus a weak Tikhonov pull
 * towards the typical circuit, then Gauss-Newton minimum-norm steps on the targets alone;
 * a fixed, deterministic list of starting circuits, stopping at the first that fits (or when two
 * starts in a row end at the same clear misfit). Where a misfit remains, NLopt's SLSQP minimises
 * the largest residual (acceptance is on the largest). When no circuit fits, the fit can be
 * repeated with each target left out in turn (diagnose): the targets whose removal lets all
 * others fit are reported as the conflicting ones, with the best fit's residuals.
 *
 * Where it fails, and why (the certificate, cd_motor_fit_tb_floor). On the IEC set 42 % of the
 * motors fit within 1 % (46.6 % with the first-maximum reading of tb); the others have no circuit
 * of A2's form at all, whatever the method: the conventions above are asm_toolkit's own, and
 * other readings (T_n = Pn / w_sync, mechanical loss at the shaft, slip or current bases) fit
 * fewer or are not what the data mean. The proof is an exact reduction. Given gc, the rated point
 * fixes the stator current (|I| = 1 at pf, minus gc) and, through the air-gap power
 * Pn / (1 - s), Rs; the locked-rotor torque and current then fix the locked-rotor stator current
 * (a linear equation) and so the input impedance at s = 1. Given also Xs and Xm, the cage
 * admittance Y(s) = sum_k s / (Rw_k + j s Xw_k) is known at the rated slip and at standstill, and
 * Y(s) / s = sum_k k_k / (sigma_k + j s) (k = 1 / Xw, sigma = Rw / Xw) turns the two cages into
 * a LINEAR 4 x 4 system for sigma_1 sigma_2, sigma_1 + sigma_2, k_1 + k_2, k_1 sigma_2 + k_2
 * sigma_1. So every circuit meeting pn, eff, pf, tlr and ilr exactly is one point of a bounded
 * three-parameter family (gc in [0, pf - Tn), Xs in (0, Im Z_lr), 1/Xm in (0, the smaller cage
 * susceptance)); tb is its one remaining condition. Scanning the family:
 *   - about 28 % of the set (most motors below 3 kW) have no point with positive parameters and
 *     distinct cages: the rated point and the locked rotor conflict before tb is considered. A
 *     linear cage network's resistance can only rise, and its leakage only fall, from the rated
 *     slip to standstill (an RL one-port; the skin effect is the only way down), and those
 *     catalogues ask for more locked-rotor current at that locked-rotor torque than the rise
 *     allows: saturation of the leakage paths (closed rotor slots of small motors) does it in the
 *     real motor and is not in A2's circuit;
 *   - about 28 % more have points, but the smallest breakdown torque among them exceeds the
 *     catalogue's by more than the tolerance (up to ~50 %). The floor sits at gc = 0, i.e. with
 *     every non-rotor loss charged to Rs, the most the efficiency allows: a lower breakdown
 *     torque needs more stator resistance than the losses contain;
 *   - of the remaining motors, those within a few per cent of the floor fit within 1 % by
 *     spreading the misfit over all six targets (the minimax refinement).
 * The fit reports, for every failure, which of the two certificates holds and names the
 * conflicting targets (pn, eff, pf, tlr, ilr; or tb against eff); --diagnose adds the
 * leave-one-out refits. The certificate is a scan (5 x 20 x 20 family members), so near the
 * floor it is good to a fraction of a percent, not to the last digit.
 *
 * Saturation (issue 21). Where the linear circuit cannot meet the catalogue (the certificate
 * above), the fit tries the circuit with saturable leakages (core/motor_saturation.h): the
 * stator leakage Xs with its share and knee, the outer cage's Xw2 likewise (four more unknowns,
 * log/logistic so that every circuit tried is physical: shares in (0, SAT_SHARE_MAX), the
 * stator knee above the rated current, so the rated point stays linear, the cage knee above
 * 0.2 pu, where closed rotor slots' bridges saturate). Starts: the typical circuits and the
 * linear best fit, each with four starting saturations, until one fits exactly or within a
 * tenth of the tolerance (the rough saturable landscape leaves starts at ~1e-3; more starts would
 * only polish that); Levenberg-Marquardt with rows that keep the cages distinct, the breakdown
 * torque's Jacobian by the envelope theorem (at the maximum's slip), the minimax refinement with
 * the distinct cages as bounds, restarted while it gains, and, when the best still misses by
 * less than twice the tolerance, the same refinement of the runner-up start (another basin).
 * The result says which model a motor needed (cd_motor_fit_result.model). The main flux stays
 * linear: the catalogue has no point above the rated flux to fit a knee to. On the IEC set:
 * 95.83 % within 1 % (42.2 % linear, 53.6 % saturable), residual median 1.6e-7 %, 95th
 * percentile 0.93 %. The shares the data ask for are large: median 0.86 of the stator leakage,
 * 90th percentile 0.96, knees near 1.2-1.9 x the rated current, so that the stator leakage at the
 * locked-rotor current is a median 0.41 of the unsaturated one (cd_motor_fit_result.ls_lr_ratio):
 * 1843 of the 2147 saturable fits fall below CD_MOTOR_FIT_LR_LEAKAGE_MIN. The catalogues of
 * small motors need much more leakage saturation than the tooth tips alone plausibly give.
 *
 * Certificates and the min-max (issue 21). A motor that still misses gets the epigraph min-max
 * min t s.t. |r_i| <= t (SLSQP; bounds: the log ranges, the cages distinct by 1.1) over the
 * family of the model reported, from its best fit, the linear best fit and the linear floor
 * circuit (lifted into the saturable family with small shares) and the best fit with more and
 * with less saturation; the best end point replaces the fit when it is lower. Its certificate
 * (cd_motor_fit_certificate) is the linear one when the model is linear and one holds, else
 * MINIMAX: the level reached, the targets at it and the bounds pressed. Only motors that miss
 * run it: every fit is unchanged.
 *
 * Threads: everything here is re-entrant; a workspace belongs to one thread at a time.
 */
#ifndef CUTDRIVE_MOTOR_FIT_H
#define CUTDRIVE_MOTOR_FIT_H

#include <stddef.h>

#include "motor_circuit.h"

typedef enum cd_motor_fit_target {
    CD_MOTOR_FIT_PN = 0,
    CD_MOTOR_FIT_EFF,
    CD_MOTOR_FIT_PF,
    CD_MOTOR_FIT_TB,
    CD_MOTOR_FIT_TLR,
    CD_MOTOR_FIT_ILR,
    CD_MOTOR_FIT_IN,
    CD_MOTOR_FIT_N_TARGETS
} cd_motor_fit_target;

/* Short name ("pn", "eff", ...; used in CSV column names) and a description; static strings. */
const char *cd_motor_fit_target_name(int target);
const char *cd_motor_fit_target_desc(int target);

/* Status: > 0 a circuit that meets every target within the tolerance, < 0 failure. */
typedef enum cd_motor_fit_status {
    CD_MOTOR_FIT_OK = 1,
    CD_MOTOR_FIT_BAD_INPUT = -1,    /* a catalogue value out of its range */
    CD_MOTOR_FIT_INCONSISTENT = -2, /* no circuit found; conflicting targets named */
    CD_MOTOR_FIT_NOT_DISTINCT = -3  /* targets met only with (nearly) equal cages */
} cd_motor_fit_status;
const char *cd_motor_fit_status_str(int status); /* "ok", "bad-input", ... */

/* Loss shares (MODELS.md A2, "Losses where they are"). The options give the iron and the
 * friction-and-windage shares of the total rated losses Pn (1/eff - 1); the stray-load loss
 * stays in Rs with the stator copper loss. Iron: gc = core_loss_share x the losses (a fixed
 * share; < 0 fits gc, as asm_toolkit does). Friction and windage: a torque T_fw,n at the shaft,
 * so the circuit's air gap must deliver Pn + P_fw: the fit meets the air-gap catalogue (eff +
 * fs (1 - eff), torques + T_fw; air_gap_catalogue in motor_fit.c); the result reports the
 * targets, values and residuals at the shaft again, as the catalogue states them.
 * cd_motor_fit_to_si gives the circuit its T_fw,n, and the circuit evaluated with it meets the
 * shaft catalogue.
 *
 * Fraction of the non-rotor-copper rated losses given to gc when it is fitted (prior only). */
#define CD_MOTOR_FIT_CORE_PRIOR 0.3
/* Cages count as distinct when Rw2/Rw1 and Xw1/Xw2 both exceed this. */
#define CD_MOTOR_FIT_MIN_CAGE_RATIO 1.05

/* Catalogue data, per unit of the rated point (the columns of iec_test_set.csv). */
typedef struct cd_motor_catalogue {
    double slip;      /* rated slip, (0, 1) */
    double eff;       /* rated efficiency, (0, 1) */
    double pf;        /* rated power factor, (0, 1] */
    double tb_ratio;  /* breakdown torque / rated torque, >= 1 */
    double tlr_ratio; /* locked-rotor torque / rated torque, > 0 */
    double ilr_ratio; /* locked-rotor current / rated current, > 0 */
    double in_ratio;  /* catalogue rated current / (Pn / (3 U eff pf)); 0 = not given */
} cd_motor_catalogue;

typedef struct cd_motor_fit_options {
    double core_loss_share; /* iron losses' share of the total rated losses, held by gc; < 0 =
                               gc fitted (default -1; see "Loss shares") */
    double friction_share;  /* friction and windage's share of the total rated losses, a torque
                               at the shaft (default 0: asm_toolkit's convention) */
    double tolerance;       /* acceptance on every |residual|, relative (default 0.01) */
    int max_iterations;     /* Levenberg-Marquardt iterations per start (default 200) */
    int diagnose;           /* on failure, refit leaving each target out (default 1) */
    int saturation;         /* 1 (default): where the linear circuit fails, fit saturable
                               leakages (see "Saturation"); 0: the linear circuit only */
    /* a saturation given, not fitted: ls_share > 0 or lw2_share > 0 makes the fit meet the
       catalogue with these laws (knees in pu of the rated current, > 1) and the seven
       parameters; all zero (default): none */
    double fixed_ls_share, fixed_ls_knee, fixed_lw2_share, fixed_lw2_knee;
    /* > 0: the magnetising reactance given (pu, e.g. from a no-load test), not fitted (default
       0). What the catalogue identifies: its six figures against seven parameters and gc leave
       every exact circuit in a three-parameter family (gc, Xs, Xm; "Where it fails"), so gc
       (core_loss_share), Xm (this) and any saturation must be given for the other six
       parameters to be fixed by the six figures (tests/test_motor_fit.c, recovery) */
    double fixed_xm;
    /* the cap of a fitted leakage's saturable share k, so that the leakage keeps at least 1 - k of
       its unsaturated value (default CD_MOTOR_FIT_MAX_SAT_SHARE; at least
       CD_MOTOR_FIT_MIN_SAT_SHARE). The coverage of the IEC set rests on it (README: 0.99 95.8 %,
       0.7 about 69 %, 0.5 about 49 %): a lower cap is the more conservative physics */
    double max_sat_share;
} cd_motor_fit_options;

#define CD_MOTOR_FIT_MAX_SAT_SHARE 0.99
#define CD_MOTOR_FIT_MIN_SAT_SHARE 0.1

/* Which circuit a fit needed. */
typedef enum cd_motor_fit_model {
    CD_MOTOR_FIT_LINEAR = 0,   /* A2's linear double cage */
    CD_MOTOR_FIT_SATURABLE = 1 /* with the stator and outer-cage leakages saturating */
} cd_motor_fit_model;
const char *cd_motor_fit_model_str(int model); /* "linear", "saturable"; static strings */

/* Fills the defaults. */
void cd_motor_fit_options_default(cd_motor_fit_options *opt);

/* Why a motor does not fit (issue 21): one certificate per failure, about the model its best fit
 * was made with.
 *   NO_FAMILY   linear: no circuit with positive parameters and distinct cages meets pn, eff, pf,
 *               tlr and ilr (the exact reduction of "Where it fails");
 *   TB_FLOOR    linear: every such circuit has a maximum torque above the catalogue's by more than
 *               the tolerance; the floor circuit itself misses by floor - 1 on tb alone, which is a
 *               worst residual any min-max must reach (cert_bound);
 *   MINIMAX     the model's own family (the saturable one where the fit needed it): the epigraph
 *               min-max min t s.t. |r_i| <= t over the circuits within the fit's bounds, from
 *               several starts, ends at cert_bound > tolerance, with the targets at that level
 *               (conflict) and the bounds it presses against (active_bounds). A numerical
 *               certificate: the smallest worst residual found, not a proof that none is lower;
 *   LOSSES      the efficiency cannot be met with the rated slip (or the loss shares asked). */
typedef enum cd_motor_fit_certificate {
    CD_MOTOR_FIT_CERT_NONE = 0,
    CD_MOTOR_FIT_CERT_NO_FAMILY,
    CD_MOTOR_FIT_CERT_TB_FLOOR,
    CD_MOTOR_FIT_CERT_MINIMAX,
    CD_MOTOR_FIT_CERT_LOSSES
} cd_motor_fit_certificate;
/* "none", "linear-no-family", "linear-tb-floor", "minimax", "losses"; static strings */
const char *cd_motor_fit_certificate_str(int cert);

/* Bounds of the fit's family that a min-max optimum can press against (active_bounds bits). */
enum {
    CD_MOTOR_FIT_BOUND_LS_SHARE = 1u << 0,  /* stator saturable share at its cap (SAT_SHARE_MAX) */
    CD_MOTOR_FIT_BOUND_LS_KNEE = 1u << 1,   /* stator knee at the rated current */
    CD_MOTOR_FIT_BOUND_LW2_SHARE = 1u << 2, /* outer-cage share at its cap */
    CD_MOTOR_FIT_BOUND_LW2_KNEE = 1u << 3,  /* outer-cage knee at its floor (0.2 pu) */
    CD_MOTOR_FIT_BOUND_RW = 1u << 4,        /* Rw2/Rw1 at the distinct-cages limit (1.1) */
    CD_MOTOR_FIT_BOUND_XW = 1u << 5,        /* Xw1/Xw2 at the distinct-cages limit (1.1) */
    CD_MOTOR_FIT_N_BOUNDS = 6
};
/* "ls_share", "ls_knee", ... (CSV cells join them with '|'); static strings */
const char *cd_motor_fit_bound_name(int bit_index);

/* Physical sense of a saturable fit: the leakage at the locked-rotor current over the unsaturated
 * leakage, L(I_lr) / L_u (the chord inductance of the saturated locked-rotor point). Below this
 * limit a fit counts as implausible (cd_motor_fit_result.implausible): more than half of a
 * leakage gone at locked rotor. The limit is a judgement, not a measured law: the tooth tips and
 * slot bridges that saturate carry a part of the leakage, the slot body and the end windings
 * (which do not saturate) the rest (Agarwal and Alger 1961; Boldea and Nasar, "The Induction
 * Machine Handbook", 2002, leakage saturation), so that a locked-rotor leakage of a few tens of
 * per cent below the unsaturated one is the expected order; half is a generous bound. With the
 * share cap SAT_SHARE_MAX = 0.99 of motor_fit.c the law itself allows down to 0.01. */
#define CD_MOTOR_FIT_LR_LEAKAGE_MIN 0.5

typedef struct cd_motor_fit_result {
    int status;                          /* cd_motor_fit_status */
    double rs, xs, xm, rw1, xw1, rw2, xw2; /* the seven parameters, pu (reactances at f_n) */
    double gc;                           /* core-loss conductance, pu (0 when share = 0) */
    int model;                           /* cd_motor_fit_model of the circuit reported */
    int sat_given;                       /* 1: the saturation was given (options), not fitted */
    double ls_sat_share, ls_sat_knee;    /* saturable share of Xs (0: linear) and its knee,
                                            RMS stator current in pu of the rated current (> 1) */
    double lw2_sat_share, lw2_sat_knee;  /* the same for the outer cage's Xw2 (its current) */
    double sat_worst;                    /* the saturable fit's worst residual where it was tried
                                            and failed (INFINITY: no circuit); else 0 */
    double friction_torque;              /* friction and windage torque at the rated speed, pu of
                                            the torque base (0 when friction_share = 0) */
    double target[CD_MOTOR_FIT_N_TARGETS]; /* catalogue values, pu (0 = inactive) */
    double value[CD_MOTOR_FIT_N_TARGETS];  /* the circuit's values, pu */
    double resid[CD_MOTOR_FIT_N_TARGETS];  /* signed relative residuals (0 = inactive) */
    unsigned active;                     /* bit t set: target t was fitted */
    unsigned conflict;                   /* bit t set: target t is among the conflicting */
    double worst;                        /* max |resid| over active targets */
    double breakdown_slip;               /* slip of the breakdown torque */
    int iterations;                      /* LM + Gauss-Newton iterations, all starts */
    int starts;                          /* starting circuits tried */
    double seconds;                      /* wall time of this fit */
    double tb_floor;                     /* on failure: cd_motor_fit_tb_floor's ratio (INFINITY:
                                            no circuit meets the five other targets); else 0 */
    int certificate;                     /* cd_motor_fit_certificate (NONE when it fits) */
    double cert_bound;                   /* TB_FLOOR: floor - 1; MINIMAX: its worst residual; else 0 */
    unsigned active_bounds;              /* MINIMAX: CD_MOTOR_FIT_BOUND_* bits at its optimum */
    double refine_worst;                 /* where the multi-start min-max ran: the worst residual
                                            the refinement had before it (else 0) */
    double minimax_worst;                /* the multi-start min-max's smallest worst residual (else 0) */
    int minimax_starts;                  /* its starts */
    double ls_lr_ratio, lw2_lr_ratio;    /* L(I_lr) / L_u of Xs and Xw2 (1: linear) */
    int implausible;                     /* 1: a locked-rotor leakage ratio below
                                            CD_MOTOR_FIT_LR_LEAKAGE_MIN */
    char message[512];                   /* one line: what went wrong, or empty */
} cd_motor_fit_result;

typedef struct cd_motor_fit_ws cd_motor_fit_ws;
cd_motor_fit_ws *cd_motor_fit_ws_create(void);
void cd_motor_fit_ws_destroy(cd_motor_fit_ws *ws); /* NULL is a no-op */

/* Fits one motor. cat, opt borrowed (opt NULL = defaults); ws is scratch owned by the caller and
 * used by this call only; res fully written. Returns res->status. */
int cd_motor_fit(const cd_motor_catalogue *cat, const cd_motor_fit_options *opt,
                 cd_motor_fit_ws *ws, cd_motor_fit_result *res);

/* Fits n motors with OpenMP (n_threads <= 0: the OpenMP default), one workspace per thread;
 * res[i] belongs to cat[i], and every result is bit-for-bit the same whatever the number of
 * threads (the fit of one motor depends on its data only). Returns 0, or -1 when out of
 * memory. cat, opt borrowed; res (n entries) written. */
int cd_motor_fit_batch(const cd_motor_catalogue *cat, size_t n, const cd_motor_fit_options *opt,
                       int n_threads, cd_motor_fit_result *res);

/* Quality figures of a batch (residuals over the active targets of each motor; a motor with
 * status < 0 still counts with its best fit's residuals). */
typedef struct cd_motor_fit_quality {
    size_t n;
    size_t n_ok;              /* status > 0 */
    double share_within_1pct; /* every target within 1 %, cages distinct */
    double share_within_01pct;
    double median_worst;      /* median of the worst-target |residual|, relative */
    double p95_worst;         /* 95th percentile of it */
    double max_seconds, total_seconds;
} cd_motor_fit_quality;
/* Returns 0, or -1 when out of memory. res borrowed. */
int cd_motor_fit_quality_of(const cd_motor_fit_result *res, size_t n, cd_motor_fit_quality *q);

/* Breakdown-torque floor of a catalogue (the certificate behind the failure message; see "Where
 * it fails" above). Scans the exact five-target family (gc in [0, gcmax), Xs and Xm over their
 * admissible ranges; cages distinct) and writes to *ratio the smallest maximum torque of its
 * circuits divided by the catalogue breakdown torque. Returns 1 (ratio written), 0 when no circuit
 * of the scan meets pn, eff, pf, tlr and ilr at all (*ratio = INFINITY), -1 on data outside the
 * ranges of cd_motor_fit. A ratio above 1 + tolerance means tb conflicts with the other targets.
 * A numerical certificate (a grid of FLOOR_GC x 20 x 20 family members refined by nothing), not
 * a proof to the last digit: near 1 it can err by a fraction of a percent either way. */
int cd_motor_fit_tb_floor(const cd_motor_catalogue *cat, double *ratio);

/* SI circuit from a per-unit result: u_rms rated phase voltage (V RMS), i_base base current (A,
 * Pn / (3 U eff pf)), f_hz rated frequency, pole pairs. res borrowed, c written. */
void cd_motor_fit_to_si(const cd_motor_fit_result *res, double u_rms, double i_base, double f_hz,
                        int pole_pairs, cd_motor_circuit *c);

#endif
