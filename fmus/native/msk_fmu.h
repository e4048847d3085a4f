/* The native FMUs' model layer, FMI-agnostic: their variable tables' rows, the link to the host and its
 * logger, the checks of a get or set, an instance's life (initialisation, steps, termination, reset)
 * and its FMU states. Two thin wrappers give it an FMI: msk_fmi2.c FMI 2.0's, msk_fmi3.c FMI 3.0's, as
 * the Reference FMUs' FMI2.c and FMI3.c over their model.c. An FMU's binary is one model
 * (plant_model.c, central_model.c, muscle_model.c or reference_model.c), this layer and one wrapper.
 *
 * Each native FMU's table (plant_layout.h, muscle_layout.h, ...) is written by the build
 * (fmus/native.py) from the Python FMU's variables for the rig, so that both have the same
 * variables, value references, units and start values.
 */
#ifndef MSK_FMU_H
#define MSK_FMU_H

#include <stddef.h>

/* A call's outcome, in the order and with the values of fmi2Status and fmi3Status. */
typedef enum { MSK_OK, MSK_WARNING, MSK_DISCARD, MSK_ERROR, MSK_FATAL } msk_status;

enum msk_causality { MSK_PARAMETER, MSK_INPUT, MSK_OUTPUT };

typedef struct {
    const char *name;    /* the FMI name */
    const char *label;   /* the parameter as error messages name it ("K of a", "o[1,*]") */
    int causality, tunable, role, a, b; /* role, a, b: what it means, per FMU (plant_fmu.h, muscle_fmu.h) */
    int integer;
    double start;
    int checked;         /* whether [low, high] applies */
    double low, high;
    int low_closed, high_closed;
    const char *allowed; /* "> 0 N/m": the range as messages state it */
} msk_variable;

struct msk_host;

/* What the FMI wrapper an instance was made through tells the model layer: the words of its
 * messages and how one reaches the host. */
typedef struct {
    const char *real, *integer; /* the variables' types: "Real", "Integer" (FMI 2.0); "Float64", "Int32" (FMI 3.0) */
    const char *token;          /* what instantiation checks: "GUID"; "instantiationToken" */
    const char *do_step;        /* "fmi2DoStep"; "fmi3DoStep" */
    int time_variable;          /* whether the independent variable `time` follows the table (its value reference: the table's size) */
    void (*log)(const struct msk_host *host, msk_status status, const char *category, const char *message);
} msk_api;

/* An instance's link to its host. */
typedef struct msk_host {
    const msk_api *api;
    void *callbacks; /* the wrapper's copy of what its logger needs (freed with the host) */
    char *name;
    int logging;
    int quiet; /* no messages at all (while initialisation mode computes outputs for a get) */
} msk_host;

/* A host for `api`: a copy of its `size` bytes of `callbacks`, of the instance name (NULL: "instance"). */
void msk_host_init(msk_host *host, const msk_api *api, const char *name, int logging, const void *callbacks, size_t size);
void msk_host_free(msk_host *host);
/* One message to the host's logger (MSK_OK messages only with debug logging on). */
void msk_log(const msk_host *host, msk_status status, const char *format, ...);

/* Where an instance is in its life (the FMI's states, and FAILED after a refused step or a failed
 * initialisation, from which it cannot go on). */
enum msk_mode { MSK_INSTANTIATED, MSK_INITIALISING, MSK_STEPPING, MSK_TERMINATED, MSK_FAILED };

/* The head of every native FMU instance: what this layer works on. The instance's state (what an
 * FMU state saves) is one record holding its mode, its stale flag, its communication time and its
 * variables' values. */
typedef struct msk_instance {
    msk_host host;
    const msk_variable *table;
    int nvars;
    void *state;
    size_t state_size;
    int *mode, *stale;
    double *now;        /* the current communication point (s): the start time, then t + h after each step */
    double *values;
    const char *token;  /* the FMU's GUID or instantiation token */
    const double *time; /* the model's own clock (the Plant's: from 0 at initialisation; FMI 2.0's lastSuccessfulTime), or NULL */
    double *start_time; /* where the experiment's start time goes, or NULL */
} msk_instance;

/* -- what each model defines (plant_model.c, central_model.c, muscle_model.c, reference_model.c) --- */

/* A new instance for `host` (copied into it) once `token` is the FMU's, its resources in the folder
 * `resources`; NULL after logging why. */
msk_instance *msk_model_instantiate(const msk_host *host, const char *token, const char *resources);
/* What the model holds besides the instance (msk_free frees the instance and its host). */
void msk_model_free(msk_instance *c);
/* Initialise the model from the variables' values and publish its outputs: 0, or 1 after logging why. */
int msk_model_start(msk_instance *c);
/* One communication step from t by h (the instance stepping): MSK_OK, or MSK_DISCARD after logging why
 * with the instance FAILED. */
msk_status msk_model_step(msk_instance *c, double t, double h);
/* Put back a state record saved by msk_get_state: MSK_OK, or MSK_ERROR after logging why. */
msk_status msk_model_restore(msk_instance *c, const void *state);

/* -- for the models ------------------------------------------------------------------------------ */

/* Whether instantiation must refuse `token` (1, logged): another FMU's. */
int msk_refuse_token(const msk_host *host, const char *token, const char *expected);
/* A new instance's head: its host, token, variable table and state record (mode, stale flag, time and
 * values inside it); every value at its start value, stale. */
void msk_instance_setup(msk_instance *c, const msk_host *host, const char *token, const msk_variable *table, int nvars, void *state, size_t state_size, int *mode, int *stale, double *now, double *values);
/* The value of the first variable of role `role` and index `a` (0 when the table has none). */
double msk_role_value(const msk_instance *c, int role, int a);
/* The values of the variables of role `role` into out[a], each checked against its range; 0, or 1 after
 * logging with `status` the first one outside ("K_d must be > 0 1/s, got -1"). */
int msk_read_checked(const msk_instance *c, int role, double *out, msk_status status);
/* Put back a saved state record: when it was initialised (`ready`), the model is started again from its
 * saved values (its parameters) first; then the whole record is copied. MSK_ERROR when the start fails. */
msk_status msk_restore_state(msk_instance *c, const void *state, int ready, const double *values);
/* 1 after refusing the step at t (MSK_DISCARD logged, the instance FAILED) when an input is not finite,
 * naming each ("non-finite <what> v[2] = nan"), else 0. */
int msk_refuse_nonfinite_inputs(msk_instance *c, double t, const char *what);
/* Whether x is finite and within the variable's range. */
int msk_in_range(const msk_variable *v, double x);
/* The path of `file` in the folder `folder` (NULL: the working folder); malloc'ed. */
char *msk_resource_path(const char *folder, const char *file);

/* -- for the FMI wrappers: one function per call both FMI versions make ---------------------------- */

/* msk_model_instantiate, or NULL when `refusal` is given (logged, as an error); the host is freed when
 * there is no instance. */
msk_instance *msk_instantiate(msk_host *host, const char *refusal, const char *token, const char *resources);
void msk_free(msk_instance *c);
msk_status msk_set_logging(msk_instance *c, int on);
void msk_setup_experiment(msk_instance *c, double start_time);
msk_status msk_enter_initialisation(msk_instance *c);
msk_status msk_exit_initialisation(msk_instance *c);
/* One communication step (MSK_ERROR, logged, unless stepping): the model's, then the time t + h. */
msk_status msk_do_step(msk_instance *c, double t, double h);
msk_status msk_terminate(msk_instance *c);
msk_status msk_reset(msk_instance *c);
msk_status msk_get_reals(msk_instance *c, const unsigned vr[], size_t n, double value[]);
msk_status msk_get_integers(msk_instance *c, const unsigned vr[], size_t n, int value[]);
msk_status msk_set_reals(msk_instance *c, const unsigned vr[], size_t n, const double value[]);
msk_status msk_set_integers(msk_instance *c, const unsigned vr[], size_t n, const int value[]);
/* A get or set of `n` variables of a type the FMU has none of: MSK_OK for none, else MSK_ERROR (logged). */
msk_status msk_none_of(msk_instance *c, size_t n, const char *type);
/* A call this FMU does not serve: MSK_ERROR, logged as "<function>: <why>". */
msk_status msk_refuse_call(msk_instance *c, const char *function, const char *why);
/* FMU states: copies of the instance's state record; serialised behind a header with the token. */
msk_status msk_get_state(msk_instance *c, void **state);
msk_status msk_set_state(msk_instance *c, const void *state);
msk_status msk_free_state(void **state);
size_t msk_serialised_size(const msk_instance *c);
msk_status msk_serialise_state(msk_instance *c, const void *state, unsigned char bytes[], size_t size);
msk_status msk_deserialise_state(msk_instance *c, const unsigned char bytes[], size_t size, void **state);

#endif
