/* The native FMUs' model layer (see msk_fmu.h). */
#include "msk_fmu.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void msk_host_init(msk_host *host, const msk_api *api, const char *name, int logging, const void *callbacks, size_t size)
{
    const char *given = name ? name : "instance";
    host->api = api;
    host->callbacks = memcpy(malloc(size), callbacks, size);
    host->name = strcpy(malloc(strlen(given) + 1), given);
    host->logging = logging;
    host->quiet = 0;
}

void msk_host_free(msk_host *host)
{
    free(host->callbacks);
    free(host->name);
}

void msk_log(const msk_host *host, msk_status status, const char *format, ...)
{
    if (host->quiet || (status == MSK_OK && !host->logging)) return;
    char message[1024];
    va_list args;
    va_start(args, format);
    vsnprintf(message, sizeof message, format, args);
    va_end(args);
    const char *category = status == MSK_OK ? "logAll" : status == MSK_WARNING ? "logStatusWarning" : status == MSK_DISCARD ? "logStatusDiscard" : status == MSK_ERROR ? "logStatusError" : "logStatusFatal";
    host->api->log(host, status, category, message);
}

/* -- for the models ------------------------------------------------------------------------------ */

int msk_refuse_token(const msk_host *host, const char *token, const char *expected)
{
    if (token && strcmp(token, expected) == 0) return 0;
    msk_log(host, MSK_ERROR, "%s %s does not match this FMU's %s", host->api->token, token ? token : "(null)", expected);
    return 1;
}

void msk_instance_setup(msk_instance *c, const msk_host *host, const char *token, const msk_variable *table, int nvars, void *state, size_t state_size, int *mode, int *stale, double *now, double *values)
{
    c->host = *host;
    c->token = token, c->table = table, c->nvars = nvars, c->state = state, c->state_size = state_size;
    c->mode = mode, c->stale = stale, c->now = now, c->values = values;
    for (int k = 0; k < nvars; k++) values[k] = table[k].start;
    *stale = 1;
}

int msk_read_checked(const msk_instance *c, int role, double *out, msk_status status)
{
    for (int k = 0; k < c->nvars; k++) {
        const msk_variable *v = &c->table[k];
        if (v->role != role) continue;
        if (!msk_in_range(v, c->values[k])) return msk_log(&c->host, status, "%s must be %s, got %.17g", v->label, v->allowed, c->values[k]), 1;
        out[v->a] = c->values[k];
    }
    return 0;
}

double msk_role_value(const msk_instance *c, int role, int a)
{
    for (int k = 0; k < c->nvars; k++)
        if (c->table[k].role == role && c->table[k].a == a) return c->values[k];
    return 0.0;
}

msk_status msk_restore_state(msk_instance *c, const void *state, int ready, const double *values)
{
    if (ready) {
        memcpy(c->values, values, c->nvars * sizeof(double));
        if (msk_model_start(c)) return MSK_ERROR;
    }
    memcpy(c->state, state, c->state_size);
    return MSK_OK;
}

int msk_refuse_nonfinite_inputs(msk_instance *c, double t, const char *what)
{
    char bad[600] = "";
    for (int k = 0; k < c->nvars; k++)
        if (c->table[k].causality == MSK_INPUT && !isfinite(c->values[k])) snprintf(bad + strlen(bad), sizeof bad - strlen(bad), "%s%s = %g", bad[0] ? ", " : "", c->table[k].name, c->values[k]);
    if (!bad[0]) return 0;
    msk_log(&c->host, MSK_DISCARD, "%s: step at t = %g s refused: non-finite %s %s", c->host.name, t, what, bad);
    *c->mode = MSK_FAILED;
    return 1;
}

int msk_in_range(const msk_variable *v, double x)
{
    if (!isfinite(x)) return 0;
    int above = v->low_closed ? x >= v->low : x > v->low;
    int below = v->high_closed ? x <= v->high : x < v->high;
    return above && below;
}

char *msk_resource_path(const char *folder, const char *file)
{
    const char *p = folder ? folder : "";
    size_t n = strlen(p);
    char *out = malloc(n + strlen(file) + 2);
    strcpy(out, p);
    if (n > 0 && out[n - 1] != '/' && out[n - 1] != '\\') strcat(out, "/"); /* FMI 3.0 on Windows: C:\path\ */
    return strcat(out, file);
}

/* -- for the FMI wrappers ------------------------------------------------------------------------- */

/* The model started from the variables' values, silently when `quiet`: 0, or 1. */
static int start(msk_instance *c, int quiet)
{
    int was = c->host.quiet;
    c->host.quiet = was || quiet;
    int failed = msk_model_start(c);
    c->host.quiet = was;
    return failed;
}

msk_instance *msk_instantiate(msk_host *host, const char *refusal, const char *token, const char *resources)
{
    msk_instance *c = NULL;
    if (refusal) msk_log(host, MSK_ERROR, "%s", refusal);
    else c = msk_model_instantiate(host, token, resources);
    if (!c) msk_host_free(host);
    return c;
}

void msk_free(msk_instance *c)
{
    if (!c) return;
    msk_model_free(c);
    msk_host_free(&c->host);
    free(c);
}

msk_status msk_set_logging(msk_instance *c, int on)
{
    c->host.logging = on;
    return MSK_OK;
}

void msk_setup_experiment(msk_instance *c, double start_time)
{
    *c->now = start_time;
    if (c->start_time) *c->start_time = start_time;
}

msk_status msk_enter_initialisation(msk_instance *c)
{
    *c->mode = MSK_INITIALISING;
    *c->stale = 1;
    return MSK_OK;
}

msk_status msk_exit_initialisation(msk_instance *c)
{
    if (start(c, 0)) {
        *c->mode = MSK_FAILED;
        msk_log(&c->host, MSK_ERROR, "%s: initialisation failed (see the message before)", c->host.name);
        return MSK_ERROR;
    }
    *c->mode = MSK_STEPPING;
    return MSK_OK;
}

msk_status msk_do_step(msk_instance *c, double t, double h)
{
    if (*c->mode != MSK_STEPPING) return msk_log(&c->host, MSK_ERROR, "%s called %s", c->host.api->do_step, *c->mode == MSK_FAILED ? "after a failure" : "outside step mode"), MSK_ERROR;
    msk_status status = msk_model_step(c, t, h);
    if (status == MSK_OK) *c->now = t + h;
    return status;
}

msk_status msk_terminate(msk_instance *c)
{
    *c->mode = MSK_TERMINATED;
    return MSK_OK;
}

msk_status msk_reset(msk_instance *c)
{
    memset(c->state, 0, c->state_size);
    for (int k = 0; k < c->nvars; k++) c->values[k] = c->table[k].start;
    *c->stale = 1;
    return MSK_OK;
}

/* Whether `vr` is the independent variable time (value reference: the table's size) of an API that declares it. */
static int is_time(const msk_instance *c, unsigned vr) { return c->host.api->time_variable && vr == (unsigned)c->nvars; }

/* MSK_ERROR (logged) unless every reference exists, has the type asked for, and, when setting, is
 * an input, a tunable parameter, or a parameter before initialisation ends. */
static msk_status check_refs(const msk_instance *c, const unsigned vr[], size_t n, int integer, int setting)
{
    const msk_api *api = c->host.api;
    int initialising = *c->mode == MSK_INSTANTIATED || *c->mode == MSK_INITIALISING;
    for (size_t i = 0; i < n; i++) {
        if (is_time(c, vr[i])) {
            if (integer) return msk_log(&c->host, MSK_ERROR, "time is %s, not %s", api->real, api->integer), MSK_ERROR;
            if (setting) return msk_log(&c->host, MSK_ERROR, "time is the independent variable: it cannot be set"), MSK_ERROR;
            continue;
        }
        if (vr[i] >= (unsigned)c->nvars) return msk_log(&c->host, MSK_ERROR, "valueReference %u out of range (0..%d)", vr[i], c->nvars - 1 + api->time_variable), MSK_ERROR;
        const msk_variable *v = &c->table[vr[i]];
        if (v->integer != integer) return msk_log(&c->host, MSK_ERROR, "%s is %s, not %s", v->name, v->integer ? api->integer : api->real, integer ? api->integer : api->real), MSK_ERROR;
        if (!setting) continue;
        if (v->causality == MSK_OUTPUT) return msk_log(&c->host, MSK_ERROR, "%s is an output: only inputs and parameters can be set", v->name), MSK_ERROR;
        if (v->causality == MSK_PARAMETER && !v->tunable && !initialising)
            return msk_log(&c->host, MSK_ERROR, "%s is a fixed parameter: it can be set before initialisation ends, not after", v->name), MSK_ERROR;
    }
    return MSK_OK;
}

msk_status msk_get_reals(msk_instance *c, const unsigned vr[], size_t n, double value[])
{
    if (check_refs(c, vr, n, 0, 0)) return MSK_ERROR;
    if (*c->mode == MSK_INITIALISING && *c->stale) { /* outputs follow the values set so far (FMI 2.0, 4.2.4) */
        *c->stale = 0;
        start(c, 1);
    }
    for (size_t i = 0; i < n; i++) value[i] = is_time(c, vr[i]) ? *c->now : c->values[vr[i]];
    return MSK_OK;
}

msk_status msk_get_integers(msk_instance *c, const unsigned vr[], size_t n, int value[])
{
    if (check_refs(c, vr, n, 1, 0)) return MSK_ERROR;
    for (size_t i = 0; i < n; i++) value[i] = (int)c->values[vr[i]];
    return MSK_OK;
}

msk_status msk_set_reals(msk_instance *c, const unsigned vr[], size_t n, const double value[])
{
    if (check_refs(c, vr, n, 0, 1)) return MSK_ERROR;
    for (size_t i = 0; i < n; i++) c->values[vr[i]] = value[i];
    *c->stale = 1;
    return MSK_OK;
}

msk_status msk_set_integers(msk_instance *c, const unsigned vr[], size_t n, const int value[])
{
    if (check_refs(c, vr, n, 1, 1)) return MSK_ERROR;
    for (size_t i = 0; i < n; i++) c->values[vr[i]] = value[i];
    *c->stale = 1;
    return MSK_OK;
}

msk_status msk_none_of(msk_instance *c, size_t n, const char *type)
{
    if (n) return msk_log(&c->host, MSK_ERROR, "this FMU has no %s variables", type), MSK_ERROR;
    return MSK_OK;
}

msk_status msk_refuse_call(msk_instance *c, const char *function, const char *why) { return msk_log(&c->host, MSK_ERROR, "%s: %s", function, why), MSK_ERROR; }

/* -- FMU states ------------------------------------------------------------------------------------ */

#define STATE_MAGIC 0x534b534dU /* "MSKS" */

typedef struct {
    unsigned magic;
    unsigned size;
    char token[64];
} state_header;

msk_status msk_get_state(msk_instance *c, void **state)
{
    if (!*state) *state = malloc(c->state_size);
    memcpy(*state, c->state, c->state_size);
    return MSK_OK;
}

msk_status msk_set_state(msk_instance *c, const void *state) { return msk_model_restore(c, state); }

msk_status msk_free_state(void **state)
{
    free(*state);
    *state = NULL;
    return MSK_OK;
}

size_t msk_serialised_size(const msk_instance *c) { return sizeof(state_header) + c->state_size; }

msk_status msk_serialise_state(msk_instance *c, const void *state, unsigned char bytes[], size_t size)
{
    size_t needed = msk_serialised_size(c);
    if (size < needed) return msk_log(&c->host, MSK_ERROR, "a serialised state needs %zu bytes, got %zu", needed, size), MSK_ERROR;
    state_header header = {STATE_MAGIC, (unsigned)needed, ""};
    strncpy(header.token, c->token, sizeof header.token - 1);
    memcpy(bytes, &header, sizeof header);
    memcpy(bytes + sizeof header, state, c->state_size);
    return MSK_OK;
}

msk_status msk_deserialise_state(msk_instance *c, const unsigned char bytes[], size_t size, void **state)
{
    state_header header;
    if (size != msk_serialised_size(c)) return msk_log(&c->host, MSK_ERROR, "not a state of this FMU: %zu bytes, expected %zu", size, msk_serialised_size(c)), MSK_ERROR;
    memcpy(&header, bytes, sizeof header);
    if (header.magic != STATE_MAGIC || strncmp(header.token, c->token, sizeof header.token) != 0) return msk_log(&c->host, MSK_ERROR, "not a state of this FMU (another FMU's or another rig's)"), MSK_ERROR;
    if (!*state) *state = malloc(c->state_size);
    memcpy(*state, bytes + sizeof header, c->state_size);
    return MSK_OK;
}
