/* What the native FMUs share: their variable tables' rows, logging, the checks of a get or set, and
 * the FMI functions that do not depend on the model (msk_fmu.c defines every one but fmi2Instantiate,
 * fmi2FreeInstance, fmi2DoStep and fmi2SetFMUstate, which each FMU's wrapper defines).
 *
 * Each native FMU's table (plant_layout.h, muscle_layout.h) is written by the build
 * (fmus/native.py) from the Python FMU's variables for the rig, so that both have the same
 * variables, value references, units and start values.
 */
#ifndef MSK_FMU_H
#define MSK_FMU_H

#include <stddef.h>

#include "fmi2Functions.h"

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

/* An instance's link to its host. */
typedef struct {
    fmi2CallbackFunctions callbacks;
    char *name;
    int logging;
} msk_host;

/* Where an instance is in its life (FMI 2.0's states, and FAILED after a refused step or a failed
 * initialisation, from which it cannot go on). */
enum msk_mode { MSK_INSTANTIATED, MSK_INITIALISING, MSK_STEPPING, MSK_TERMINATED, MSK_FAILED };

/* The head of every native FMU instance: what the FMI functions of msk_fmu.c work on. The
 * instance's state (what an FMU state saves) is one record holding its mode, its stale flag and
 * its variables' values; `start` initialises the model from the values and publishes its outputs
 * (0, or 1 after logging why, unless quiet). */
typedef struct msk_instance {
    msk_host host;
    const msk_variable *table;
    int nvars;
    void *state;
    size_t state_size;
    int *mode, *stale;
    double *values;
    const char *guid;
    const double *time; /* the last successful communication point, or NULL */
    double *start_time; /* where fmi2SetupExperiment puts the start time, or NULL */
    int (*start)(struct msk_instance *instance, int quiet);
} msk_instance;

void msk_host_init(msk_host *host, const char *name, const fmi2CallbackFunctions *callbacks, int logging);

/* Whether fmi2Instantiate must refuse (1, logged): not Co-Simulation, or another FMU's GUID. */
int msk_refuse_instantiation(fmi2String name, fmi2Type type, fmi2String guid, const char *expected, const fmi2CallbackFunctions *callbacks, int logging);
/* A new instance's head: its host, its variable table, its state record (mode, stale flag and values
 * inside it) and its start function; every value at its start value, stale. */
void msk_instance_setup(msk_instance *c, fmi2String name, const fmi2CallbackFunctions *callbacks, int logging, const msk_variable *table, int nvars, void *state, size_t state_size, int *mode, int *stale,
                        double *values, int (*start)(msk_instance *, int), const char *guid);
/* fmi2Error (logged) unless the instance is in step mode, else fmi2OK. */
fmi2Status msk_check_stepping(const msk_instance *c);
/* The value of the first variable of role `role` and index `a` (0 when the table has none). */
double msk_role_value(const msk_instance *c, int role, int a);
/* Put back a saved state record: when it was initialised (`ready`), the model is started again from its
 * saved values (its parameters) first; then the whole record is copied. fmi2Error when the start fails. */
fmi2Status msk_restore_state(msk_instance *c, const void *state, int ready, const double *values);
/* 1 after refusing the step at t (fmi2Discard logged, the instance FAILED) when an input is not finite,
 * naming each ("non-finite <what> v[2] = nan"), else 0. */
int msk_refuse_nonfinite_inputs(msk_instance *c, double t, const char *what);
void msk_host_free(msk_host *host);
/* One message to the host's logger (fmi2OK messages only with debug logging on). */
void msk_log(const msk_host *host, fmi2Status status, const char *format, ...);
/* Whether x is finite and within the variable's range. */
int msk_in_range(const msk_variable *v, double x);

#endif
