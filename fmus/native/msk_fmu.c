/* What the native FMUs share (see msk_fmu.h). */
#include "msk_fmu.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void msk_host_init(msk_host *host, const char *name, const fmi2CallbackFunctions *callbacks, int logging)
{
    const char *given = name ? name : "instance";
    host->callbacks = *callbacks;
    host->name = strcpy(malloc(strlen(given) + 1), given);
    host->logging = logging;
}

void msk_host_free(msk_host *host) { free(host->name); }

int msk_refuse_instantiation(fmi2String name, fmi2Type type, fmi2String guid, const char *expected, const fmi2CallbackFunctions *callbacks, int logging)
{
    msk_host probe = {*callbacks, (char *)name, logging};
    if (type != fmi2CoSimulation) return msk_log(&probe, fmi2Error, "this FMU implements Co-Simulation only"), 1;
    if (!guid || strcmp(guid, expected) != 0) return msk_log(&probe, fmi2Error, "GUID %s does not match this FMU's %s", guid ? guid : "(null)", expected), 1;
    return 0;
}

void msk_instance_setup(msk_instance *c, fmi2String name, const fmi2CallbackFunctions *callbacks, int logging, const msk_variable *table, int nvars, void *state, size_t state_size, int *mode, int *stale,
                        double *values, int (*start)(msk_instance *, int), const char *guid)
{
    msk_host_init(&c->host, name, callbacks, logging);
    c->table = table, c->nvars = nvars, c->state = state, c->state_size = state_size;
    c->mode = mode, c->stale = stale, c->values = values, c->start = start, c->guid = guid;
    for (int k = 0; k < nvars; k++) values[k] = table[k].start;
    *stale = 1;
}

fmi2Status msk_check_stepping(const msk_instance *c)
{
    if (*c->mode == MSK_STEPPING) return fmi2OK;
    return msk_log(&c->host, fmi2Error, "fmi2DoStep called %s", *c->mode == MSK_FAILED ? "after a failure" : "outside step mode"), fmi2Error;
}

double msk_role_value(const msk_instance *c, int role, int a)
{
    for (int k = 0; k < c->nvars; k++)
        if (c->table[k].role == role && c->table[k].a == a) return c->values[k];
    return 0.0;
}

fmi2Status msk_restore_state(msk_instance *c, const void *state, int ready, const double *values)
{
    if (ready) {
        memcpy(c->values, values, c->nvars * sizeof(double));
        if (c->start(c, 0)) return fmi2Error;
    }
    memcpy(c->state, state, c->state_size);
    return fmi2OK;
}

int msk_refuse_nonfinite_inputs(msk_instance *c, double t, const char *what)
{
    char bad[600] = "";
    for (int k = 0; k < c->nvars; k++)
        if (c->table[k].causality == MSK_INPUT && !isfinite(c->values[k])) snprintf(bad + strlen(bad), sizeof bad - strlen(bad), "%s%s = %g", bad[0] ? ", " : "", c->table[k].name, c->values[k]);
    if (!bad[0]) return 0;
    msk_log(&c->host, fmi2Discard, "%s: step at t = %g s refused: non-finite %s %s", c->host.name, t, what, bad);
    *c->mode = MSK_FAILED;
    return 1;
}

void msk_log(const msk_host *host, fmi2Status status, const char *format, ...)
{
    if (!host->callbacks.logger || (status == fmi2OK && !host->logging)) return;
    char message[1024];
    va_list args;
    va_start(args, format);
    vsnprintf(message, sizeof message, format, args);
    va_end(args);
    const char *category = status == fmi2OK ? "logAll" : status == fmi2Warning ? "logStatusWarning" : status == fmi2Discard ? "logStatusDiscard" : status == fmi2Error ? "logStatusError" : "logStatusFatal";
    host->callbacks.logger(host->callbacks.componentEnvironment, host->name, status, category, "%s", message);
}

int msk_in_range(const msk_variable *v, double x)
{
    if (!isfinite(x)) return 0;
    int above = v->low_closed ? x >= v->low : x > v->low;
    int below = v->high_closed ? x <= v->high : x < v->high;
    return above && below;
}

/* -- the FMI functions every native FMU has alike --------------------------------------------- */

#define HEAD(component) ((msk_instance *)(component))
#define MODE(component) (*HEAD(component)->mode)

/* fmi2Error (logged) unless every reference exists, has the type asked for, and, when setting, is
 * an input, a tunable parameter, or a parameter before initialisation ends. */
static fmi2Status check_refs(const msk_instance *c, const fmi2ValueReference vr[], size_t n, int integer, int setting)
{
    int initialising = *c->mode == MSK_INSTANTIATED || *c->mode == MSK_INITIALISING;
    for (size_t i = 0; i < n; i++) {
        if (vr[i] >= (fmi2ValueReference)c->nvars) return msk_log(&c->host, fmi2Error, "valueReference %u out of range (0..%d)", vr[i], c->nvars - 1), fmi2Error;
        const msk_variable *v = &c->table[vr[i]];
        if (v->integer != integer) return msk_log(&c->host, fmi2Error, "%s is %s, not %s", v->name, v->integer ? "Integer" : "Real", integer ? "Integer" : "Real"), fmi2Error;
        if (!setting) continue;
        if (v->causality == MSK_OUTPUT) return msk_log(&c->host, fmi2Error, "%s is an output: only inputs and parameters can be set", v->name), fmi2Error;
        if (v->causality == MSK_PARAMETER && !v->tunable && !initialising)
            return msk_log(&c->host, fmi2Error, "%s is a fixed parameter: it can be set before initialisation ends, not after", v->name), fmi2Error;
    }
    return fmi2OK;
}

const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char *fmi2GetVersion(void) { return fmi2Version; }

fmi2Status fmi2SetDebugLogging(fmi2Component component, fmi2Boolean on, size_t n, const fmi2String categories[])
{
    (void)n, (void)categories;
    HEAD(component)->host.logging = on;
    return fmi2OK;
}

fmi2Status fmi2SetupExperiment(fmi2Component component, fmi2Boolean tolerance_defined, fmi2Real tolerance, fmi2Real start, fmi2Boolean stop_defined, fmi2Real stop)
{
    (void)tolerance_defined, (void)tolerance, (void)stop_defined, (void)stop;
    if (HEAD(component)->start_time) *HEAD(component)->start_time = start;
    return fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component component)
{
    MODE(component) = MSK_INITIALISING;
    *HEAD(component)->stale = 1;
    return fmi2OK;
}

fmi2Status fmi2ExitInitializationMode(fmi2Component component)
{
    msk_instance *c = HEAD(component);
    if (c->start(c, 0)) {
        *c->mode = MSK_FAILED;
        msk_log(&c->host, fmi2Error, "%s: initialisation failed (see the message before)", c->host.name);
        return fmi2Error;
    }
    *c->mode = MSK_STEPPING;
    return fmi2OK;
}

fmi2Status fmi2Terminate(fmi2Component component)
{
    MODE(component) = MSK_TERMINATED;
    return fmi2OK;
}

fmi2Status fmi2Reset(fmi2Component component)
{
    msk_instance *c = HEAD(component);
    memset(c->state, 0, c->state_size);
    for (int k = 0; k < c->nvars; k++) c->values[k] = c->table[k].start;
    *c->stale = 1;
    return fmi2OK;
}

fmi2Status fmi2GetReal(fmi2Component component, const fmi2ValueReference vr[], size_t n, fmi2Real value[])
{
    msk_instance *c = HEAD(component);
    if (check_refs(c, vr, n, 0, 0)) return fmi2Error;
    if (*c->mode == MSK_INITIALISING && *c->stale) { /* outputs follow the values set so far (FMI 2.0, 4.2.4) */
        *c->stale = 0;
        c->start(c, 1);
    }
    for (size_t i = 0; i < n; i++) value[i] = c->values[vr[i]];
    return fmi2OK;
}

fmi2Status fmi2GetInteger(fmi2Component component, const fmi2ValueReference vr[], size_t n, fmi2Integer value[])
{
    msk_instance *c = HEAD(component);
    if (check_refs(c, vr, n, 1, 0)) return fmi2Error;
    for (size_t i = 0; i < n; i++) value[i] = (fmi2Integer)c->values[vr[i]];
    return fmi2OK;
}

fmi2Status fmi2SetReal(fmi2Component component, const fmi2ValueReference vr[], size_t n, const fmi2Real value[])
{
    msk_instance *c = HEAD(component);
    if (check_refs(c, vr, n, 0, 1)) return fmi2Error;
    for (size_t i = 0; i < n; i++) c->values[vr[i]] = value[i];
    *c->stale = 1;
    return fmi2OK;
}

fmi2Status fmi2SetInteger(fmi2Component component, const fmi2ValueReference vr[], size_t n, const fmi2Integer value[])
{
    msk_instance *c = HEAD(component);
    if (check_refs(c, vr, n, 1, 1)) return fmi2Error;
    for (size_t i = 0; i < n; i++) c->values[vr[i]] = value[i];
    *c->stale = 1;
    return fmi2OK;
}

static fmi2Status none_of(fmi2Component component, size_t n, const char *kind)
{
    if (n) return msk_log(&HEAD(component)->host, fmi2Error, "this FMU has no %s variables", kind), fmi2Error;
    return fmi2OK;
}

fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Boolean value[]) { return (void)vr, (void)value, none_of(c, n, "Boolean"); }
fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2String value[]) { return (void)vr, (void)value, none_of(c, n, "String"); }
fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Boolean value[]) { return (void)vr, (void)value, none_of(c, n, "Boolean"); }
fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2String value[]) { return (void)vr, (void)value, none_of(c, n, "String"); }

fmi2Status fmi2CancelStep(fmi2Component component) { return msk_log(&HEAD(component)->host, fmi2Error, "fmi2CancelStep: steps are never asynchronous here"), fmi2Error; }

fmi2Status fmi2SetRealInputDerivatives(fmi2Component component, const fmi2ValueReference vr[], size_t n, const fmi2Integer order[], const fmi2Real value[])
{
    (void)vr, (void)n, (void)order, (void)value;
    return msk_log(&HEAD(component)->host, fmi2Error, "input derivatives are not supported (canInterpolateInputs is false)"), fmi2Error;
}

fmi2Status fmi2GetRealOutputDerivatives(fmi2Component component, const fmi2ValueReference vr[], size_t n, const fmi2Integer order[], fmi2Real value[])
{
    (void)vr, (void)n, (void)order, (void)value;
    return msk_log(&HEAD(component)->host, fmi2Error, "output derivatives are not supported (maxOutputDerivativeOrder is 0)"), fmi2Error;
}

fmi2Status fmi2GetDirectionalDerivative(fmi2Component component, const fmi2ValueReference u[], size_t nu, const fmi2ValueReference z[], size_t nz, const fmi2Real du[], fmi2Real dz[])
{
    (void)u, (void)nu, (void)z, (void)nz, (void)du, (void)dz;
    return msk_log(&HEAD(component)->host, fmi2Error, "directional derivatives are not provided"), fmi2Error;
}

fmi2Status fmi2GetStatus(fmi2Component component, const fmi2StatusKind kind, fmi2Status *value)
{
    (void)component, (void)kind;
    *value = fmi2OK;
    return fmi2OK;
}

fmi2Status fmi2GetRealStatus(fmi2Component component, const fmi2StatusKind kind, fmi2Real *value)
{
    if (kind != fmi2LastSuccessfulTime || !HEAD(component)->time) return fmi2Discard;
    *value = *HEAD(component)->time;
    return fmi2OK;
}

fmi2Status fmi2GetIntegerStatus(fmi2Component component, const fmi2StatusKind kind, fmi2Integer *value)
{
    (void)component, (void)kind, (void)value;
    return fmi2Discard;
}

fmi2Status fmi2GetBooleanStatus(fmi2Component component, const fmi2StatusKind kind, fmi2Boolean *value)
{
    if (kind != fmi2Terminated) return fmi2Discard;
    *value = MODE(component) == MSK_FAILED; /* after a refused step the simulation cannot go on */
    return fmi2OK;
}

fmi2Status fmi2GetStringStatus(fmi2Component component, const fmi2StatusKind kind, fmi2String *value)
{
    (void)component, (void)kind, (void)value;
    return fmi2Discard;
}

/* -- FMU states: a copy of the instance's state record; serialised behind a header with the GUID */

#define STATE_MAGIC 0x534b534dU /* "MSKS" */

typedef struct {
    unsigned magic;
    unsigned size;
    char guid[64];
} state_header;

fmi2Status fmi2GetFMUstate(fmi2Component component, fmi2FMUstate *state)
{
    msk_instance *c = HEAD(component);
    if (!*state) *state = malloc(c->state_size);
    memcpy(*state, c->state, c->state_size);
    return fmi2OK;
}

fmi2Status fmi2FreeFMUstate(fmi2Component component, fmi2FMUstate *state)
{
    (void)component;
    free(*state);
    *state = NULL;
    return fmi2OK;
}

fmi2Status fmi2SerializedFMUstateSize(fmi2Component component, fmi2FMUstate state, size_t *size)
{
    (void)state;
    *size = sizeof(state_header) + HEAD(component)->state_size;
    return fmi2OK;
}

fmi2Status fmi2SerializeFMUstate(fmi2Component component, fmi2FMUstate state, fmi2Byte bytes[], size_t size)
{
    msk_instance *c = HEAD(component);
    size_t needed = sizeof(state_header) + c->state_size;
    if (size < needed) return msk_log(&c->host, fmi2Error, "a serialised state needs %zu bytes, got %zu", needed, size), fmi2Error;
    state_header header = {STATE_MAGIC, (unsigned)needed, ""};
    strncpy(header.guid, c->guid, sizeof header.guid - 1);
    memcpy(bytes, &header, sizeof header);
    memcpy(bytes + sizeof header, state, c->state_size);
    return fmi2OK;
}

fmi2Status fmi2DeSerializeFMUstate(fmi2Component component, const fmi2Byte bytes[], size_t size, fmi2FMUstate *state)
{
    msk_instance *c = HEAD(component);
    state_header header;
    if (size != sizeof header + c->state_size) return msk_log(&c->host, fmi2Error, "not a state of this FMU: %zu bytes, expected %zu", size, sizeof header + c->state_size), fmi2Error;
    memcpy(&header, bytes, sizeof header);
    if (header.magic != STATE_MAGIC || strncmp(header.guid, c->guid, sizeof header.guid) != 0) return msk_log(&c->host, fmi2Error, "not a state of this FMU (another FMU's or another rig's)"), fmi2Error;
    if (!*state) *state = malloc(c->state_size);
    memcpy(*state, bytes + sizeof header, c->state_size);
    return fmi2OK;
}
