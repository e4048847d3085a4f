/* The FMI 2.0 Co-Simulation API of every native FMU: a thin wrapper over the model layer (msk_fmu.h),
 * one call of it per function. */
#include <ctype.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2Functions.h"
#include "msk_fmu.h"

static void log_message(const msk_host *host, msk_status status, const char *category, const char *message)
{
    const fmi2CallbackFunctions *callbacks = host->callbacks;
    if (callbacks->logger) callbacks->logger(callbacks->componentEnvironment, host->name, (fmi2Status)status, category, "%s", message);
}

static const msk_api API = {"Real", "Integer", "GUID", "fmi2DoStep", 0, log_message};

#define INSTANCE(component) ((msk_instance *)(component))

/* The folder of fmi2Instantiate's resource location (file:///path or file:/path, percent-escapes decoded; on
 * Windows file:///C:/path is C:/path); malloc'ed. */
static char *resource_folder(const char *location)
{
    const char *p = location ? location : "";
    if (strncmp(p, "file://", 7) == 0) p += 7;
    else if (strncmp(p, "file:", 5) == 0) p += 5;
    if (strncmp(p, "localhost/", 10) == 0) p += 9;
    if (p[0] == '/' && isalpha((unsigned char)p[1]) && p[2] == ':') p++; /* a drive letter: /C:/path */
    size_t n = strlen(p);
    char *out = malloc(n + 1), *q = out;
    for (size_t i = 0; i < n; i++) {
        if (p[i] == '%' && i + 2 < n) {
            char hex[3] = {p[i + 1], p[i + 2], 0};
            *q++ = (char)strtol(hex, NULL, 16), i += 2;
        } else {
            *q++ = p[i];
        }
    }
    *q = 0;
    return out;
}

fmi2Component fmi2Instantiate(fmi2String name, fmi2Type type, fmi2String guid, fmi2String location, const fmi2CallbackFunctions *callbacks, fmi2Boolean visible, fmi2Boolean logging)
{
    (void)visible;
    msk_host host;
    msk_host_init(&host, &API, name, logging, callbacks, sizeof *callbacks);
    char *resources = resource_folder(location);
    msk_instance *c = msk_instantiate(&host, type != fmi2CoSimulation ? "this FMU implements Co-Simulation only" : NULL, guid, resources);
    free(resources);
    return c;
}

void fmi2FreeInstance(fmi2Component component) { msk_free(component); }

const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char *fmi2GetVersion(void) { return fmi2Version; }

fmi2Status fmi2SetDebugLogging(fmi2Component component, fmi2Boolean on, size_t n, const fmi2String categories[])
{
    (void)n, (void)categories;
    return (fmi2Status)msk_set_logging(component, on);
}

fmi2Status fmi2SetupExperiment(fmi2Component component, fmi2Boolean tolerance_defined, fmi2Real tolerance, fmi2Real start, fmi2Boolean stop_defined, fmi2Real stop)
{
    (void)tolerance_defined, (void)tolerance, (void)stop_defined, (void)stop;
    msk_setup_experiment(component, start);
    return fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component component) { return (fmi2Status)msk_enter_initialisation(component); }
fmi2Status fmi2ExitInitializationMode(fmi2Component component) { return (fmi2Status)msk_exit_initialisation(component); }
fmi2Status fmi2Terminate(fmi2Component component) { return (fmi2Status)msk_terminate(component); }
fmi2Status fmi2Reset(fmi2Component component) { return (fmi2Status)msk_reset(component); }

fmi2Status fmi2DoStep(fmi2Component component, fmi2Real t, fmi2Real h, fmi2Boolean no_set_prior)
{
    (void)no_set_prior;
    return (fmi2Status)msk_do_step(component, t, h);
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Real value[]) { return (fmi2Status)msk_get_reals(c, vr, n, value); }
fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Integer value[]) { return (fmi2Status)msk_get_integers(c, vr, n, value); }
fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Real value[]) { return (fmi2Status)msk_set_reals(c, vr, n, value); }
fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Integer value[]) { return (fmi2Status)msk_set_integers(c, vr, n, value); }
fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Boolean value[]) { return (void)vr, (void)value, (fmi2Status)msk_none_of(c, n, "Boolean"); }
fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2String value[]) { return (void)vr, (void)value, (fmi2Status)msk_none_of(c, n, "String"); }
fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Boolean value[]) { return (void)vr, (void)value, (fmi2Status)msk_none_of(c, n, "Boolean"); }
fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2String value[]) { return (void)vr, (void)value, (fmi2Status)msk_none_of(c, n, "String"); }

fmi2Status fmi2CancelStep(fmi2Component component) { return msk_log(&INSTANCE(component)->host, MSK_ERROR, "fmi2CancelStep: steps are never asynchronous here"), fmi2Error; }

fmi2Status fmi2SetRealInputDerivatives(fmi2Component component, const fmi2ValueReference vr[], size_t n, const fmi2Integer order[], const fmi2Real value[])
{
    (void)vr, (void)n, (void)order, (void)value;
    return msk_log(&INSTANCE(component)->host, MSK_ERROR, "input derivatives are not supported (canInterpolateInputs is false)"), fmi2Error;
}

fmi2Status fmi2GetRealOutputDerivatives(fmi2Component component, const fmi2ValueReference vr[], size_t n, const fmi2Integer order[], fmi2Real value[])
{
    (void)vr, (void)n, (void)order, (void)value;
    return msk_log(&INSTANCE(component)->host, MSK_ERROR, "output derivatives are not supported (maxOutputDerivativeOrder is 0)"), fmi2Error;
}

fmi2Status fmi2GetDirectionalDerivative(fmi2Component component, const fmi2ValueReference u[], size_t nu, const fmi2ValueReference z[], size_t nz, const fmi2Real du[], fmi2Real dz[])
{
    (void)u, (void)nu, (void)z, (void)nz, (void)du, (void)dz;
    return msk_log(&INSTANCE(component)->host, MSK_ERROR, "directional derivatives are not provided"), fmi2Error;
}

fmi2Status fmi2GetStatus(fmi2Component component, const fmi2StatusKind kind, fmi2Status *value)
{
    (void)component, (void)kind;
    *value = fmi2OK;
    return fmi2OK;
}

fmi2Status fmi2GetRealStatus(fmi2Component component, const fmi2StatusKind kind, fmi2Real *value)
{
    if (kind != fmi2LastSuccessfulTime || !INSTANCE(component)->time) return fmi2Discard;
    *value = *INSTANCE(component)->time;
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
    *value = *INSTANCE(component)->mode == MSK_FAILED; /* after a refused step the simulation cannot go on */
    return fmi2OK;
}

fmi2Status fmi2GetStringStatus(fmi2Component component, const fmi2StatusKind kind, fmi2String *value)
{
    (void)component, (void)kind, (void)value;
    return fmi2Discard;
}

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *state) { return (fmi2Status)msk_get_state(c, state); }
fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate state) { return (fmi2Status)msk_set_state(c, state); }
fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *state) { return (void)c, (fmi2Status)msk_free_state(state); }

fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate state, size_t *size)
{
    (void)state;
    *size = msk_serialised_size(c);
    return fmi2OK;
}

fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate state, fmi2Byte bytes[], size_t size) { return (fmi2Status)msk_serialise_state(c, state, (unsigned char *)bytes, size); }
fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte bytes[], size_t size, fmi2FMUstate *state) { return (fmi2Status)msk_deserialise_state(c, (const unsigned char *)bytes, size, state); }
