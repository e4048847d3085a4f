/* The FMI 3.0 Co-Simulation API of every native FMU: a thin wrapper over the model layer (msk_fmu.h),
 * one call of it per function.
 *
 * Co-Simulation only, without event mode, clocks, intermediate update or early return: the
 * variables are the FMI 2.0 build's, scalars with its names and value references (Real as Float64,
 * Integer as Int32), and the independent variable time after them. The functions FMI 3.0 defines
 * for what this FMU does not do (Model Exchange, Scheduled Execution, event mode, clocks,
 * configuration mode, derivatives, the other variable types) return fmi3Error with one message
 * naming the function; a get or set of no variable of another type is fmi3OK.
 */
#include <stdlib.h>

#include "fmi3Functions.h"
#include "msk_fmu.h"

typedef struct {
    fmi3InstanceEnvironment environment;
    fmi3LogMessageCallback log_message;
} callbacks;

static void log_message(const msk_host *host, msk_status status, const char *category, const char *message)
{
    const callbacks *f = host->callbacks;
    if (f->log_message) f->log_message(f->environment, (fmi3Status)status, category, message);
}

static const msk_api API = {"Float64", "Int32", "instantiationToken", "fmi3DoStep", 1, log_message};

#define INSTANCE(instance) ((msk_instance *)(instance))
/* The body of a function that does not apply to this FMU: fmi3Error, logged with the function's name. */
#define REFUSE(instance, why) return (fmi3Status)msk_refuse_call(INSTANCE(instance), __func__, why)

#define CO_SIMULATION_ONLY "this FMU implements Co-Simulation only"
#define NO_EVENT_MODE "this FMU has no event mode (hasEventMode is false)"
#define NO_CLOCKS "this FMU has no clocks"

/* The model's instance, its messages to `log`; or NULL after logging `refusal`, when given. */
static fmi3Instance instantiate(fmi3String name, fmi3String token, fmi3String resources, fmi3Boolean logging, fmi3InstanceEnvironment environment, fmi3LogMessageCallback log, const char *refusal)
{
    callbacks f = {environment, log};
    msk_host host;
    msk_host_init(&host, &API, name, logging, &f, sizeof f);
    return msk_instantiate(&host, refusal, token, resources);
}

fmi3Instance fmi3InstantiateCoSimulation(fmi3String name, fmi3String token, fmi3String resources, fmi3Boolean visible, fmi3Boolean logging, fmi3Boolean event_mode_used, fmi3Boolean early_return_allowed,
                                         const fmi3ValueReference required_intermediate[], size_t n_required_intermediate, fmi3InstanceEnvironment environment, fmi3LogMessageCallback log,
                                         fmi3IntermediateUpdateCallback intermediate_update)
{
    /* never returns early and never calls back for intermediate updates: those arguments are unused */
    (void)visible, (void)early_return_allowed, (void)required_intermediate, (void)n_required_intermediate, (void)intermediate_update;
    return instantiate(name, token, resources, logging, environment, log, event_mode_used ? NO_EVENT_MODE ": instantiate it with eventModeUsed = false" : NULL);
}

fmi3Instance fmi3InstantiateModelExchange(fmi3String name, fmi3String token, fmi3String resources, fmi3Boolean visible, fmi3Boolean logging, fmi3InstanceEnvironment environment, fmi3LogMessageCallback log)
{
    (void)visible;
    return instantiate(name, token, resources, logging, environment, log, "fmi3InstantiateModelExchange: " CO_SIMULATION_ONLY);
}

fmi3Instance fmi3InstantiateScheduledExecution(fmi3String name, fmi3String token, fmi3String resources, fmi3Boolean visible, fmi3Boolean logging, fmi3InstanceEnvironment environment, fmi3LogMessageCallback log,
                                               fmi3ClockUpdateCallback clock_update, fmi3LockPreemptionCallback lock, fmi3UnlockPreemptionCallback unlock)
{
    (void)visible, (void)clock_update, (void)lock, (void)unlock;
    return instantiate(name, token, resources, logging, environment, log, "fmi3InstantiateScheduledExecution: " CO_SIMULATION_ONLY);
}

void fmi3FreeInstance(fmi3Instance instance) { msk_free(instance); }

const char *fmi3GetVersion(void) { return fmi3Version; }

fmi3Status fmi3SetDebugLogging(fmi3Instance instance, fmi3Boolean on, size_t n, const fmi3String categories[])
{
    (void)n, (void)categories;
    return (fmi3Status)msk_set_logging(instance, on);
}

fmi3Status fmi3EnterInitializationMode(fmi3Instance instance, fmi3Boolean tolerance_defined, fmi3Float64 tolerance, fmi3Float64 start, fmi3Boolean stop_defined, fmi3Float64 stop)
{
    (void)tolerance_defined, (void)tolerance, (void)stop_defined, (void)stop;
    msk_setup_experiment(instance, start);
    return (fmi3Status)msk_enter_initialisation(instance);
}

fmi3Status fmi3ExitInitializationMode(fmi3Instance instance) { return (fmi3Status)msk_exit_initialisation(instance); }
fmi3Status fmi3Terminate(fmi3Instance instance) { return (fmi3Status)msk_terminate(instance); }
fmi3Status fmi3Reset(fmi3Instance instance) { return (fmi3Status)msk_reset(instance); }

fmi3Status fmi3DoStep(fmi3Instance instance, fmi3Float64 t, fmi3Float64 h, fmi3Boolean no_set_prior, fmi3Boolean *event_handling_needed, fmi3Boolean *terminate, fmi3Boolean *early_return,
                      fmi3Float64 *last_successful_time)
{
    (void)no_set_prior;
    msk_status status = msk_do_step(instance, t, h);
    *event_handling_needed = fmi3False, *early_return = fmi3False;
    *terminate = status >= MSK_DISCARD; /* a refused step leaves the instance failed: it cannot go on */
    *last_successful_time = status == MSK_OK ? t + h : t;
    return (fmi3Status)status;
}

/* -- variables: Float64 and Int32 scalars ---------------------------------------------------------- */

/* Whether a get or set names as many values as variables (every variable is a scalar); else logged. */
static int scalars(fmi3Instance instance, size_t n, size_t n_values)
{
    if (n == n_values) return 1;
    msk_log(&INSTANCE(instance)->host, MSK_ERROR, "%zu values for %zu value references: every variable of this FMU is a scalar", n_values, n);
    return 0;
}

fmi3Status fmi3GetFloat64(fmi3Instance i, const fmi3ValueReference vr[], size_t n, fmi3Float64 values[], size_t nv) { return scalars(i, n, nv) ? (fmi3Status)msk_get_reals(i, vr, n, values) : fmi3Error; }
fmi3Status fmi3SetFloat64(fmi3Instance i, const fmi3ValueReference vr[], size_t n, const fmi3Float64 values[], size_t nv) { return scalars(i, n, nv) ? (fmi3Status)msk_set_reals(i, vr, n, values) : fmi3Error; }
fmi3Status fmi3GetInt32(fmi3Instance i, const fmi3ValueReference vr[], size_t n, fmi3Int32 values[], size_t nv) { return scalars(i, n, nv) ? (fmi3Status)msk_get_integers(i, vr, n, values) : fmi3Error; }
fmi3Status fmi3SetInt32(fmi3Instance i, const fmi3ValueReference vr[], size_t n, const fmi3Int32 values[], size_t nv) { return scalars(i, n, nv) ? (fmi3Status)msk_set_integers(i, vr, n, values) : fmi3Error; }

/* The getter and setter of a type this FMU has no variables of. */
#define NO_VARIABLES(type)                                                                                                                                                                                     \
    fmi3Status fmi3Get##type(fmi3Instance i, const fmi3ValueReference vr[], size_t n, fmi3##type values[], size_t nv) { return (void)vr, (void)values, (void)nv, (fmi3Status)msk_none_of(i, n, #type); }      \
    fmi3Status fmi3Set##type(fmi3Instance i, const fmi3ValueReference vr[], size_t n, const fmi3##type values[], size_t nv) { return (void)vr, (void)values, (void)nv, (fmi3Status)msk_none_of(i, n, #type); }

NO_VARIABLES(Float32)
NO_VARIABLES(Int8)
NO_VARIABLES(UInt8)
NO_VARIABLES(Int16)
NO_VARIABLES(UInt16)
NO_VARIABLES(UInt32)
NO_VARIABLES(Int64)
NO_VARIABLES(UInt64)
NO_VARIABLES(Boolean)
NO_VARIABLES(String)

fmi3Status fmi3GetBinary(fmi3Instance i, const fmi3ValueReference vr[], size_t n, size_t sizes[], fmi3Binary values[], size_t nv) { return (void)vr, (void)sizes, (void)values, (void)nv, (fmi3Status)msk_none_of(i, n, "Binary"); }
fmi3Status fmi3SetBinary(fmi3Instance i, const fmi3ValueReference vr[], size_t n, const size_t sizes[], const fmi3Binary values[], size_t nv) { return (void)vr, (void)sizes, (void)values, (void)nv, (fmi3Status)msk_none_of(i, n, "Binary"); }
fmi3Status fmi3GetClock(fmi3Instance i, const fmi3ValueReference vr[], size_t n, fmi3Clock values[]) { return (void)vr, (void)values, (fmi3Status)msk_none_of(i, n, "Clock"); }
fmi3Status fmi3SetClock(fmi3Instance i, const fmi3ValueReference vr[], size_t n, const fmi3Clock values[]) { return (void)vr, (void)values, (fmi3Status)msk_none_of(i, n, "Clock"); }

/* -- FMU state ------------------------------------------------------------------------------------ */

fmi3Status fmi3GetFMUState(fmi3Instance i, fmi3FMUState *state) { return (fmi3Status)msk_get_state(i, state); }
fmi3Status fmi3SetFMUState(fmi3Instance i, fmi3FMUState state) { return (fmi3Status)msk_set_state(i, state); }
fmi3Status fmi3FreeFMUState(fmi3Instance i, fmi3FMUState *state) { return (void)i, (fmi3Status)msk_free_state(state); }

fmi3Status fmi3SerializedFMUStateSize(fmi3Instance i, fmi3FMUState state, size_t *size)
{
    (void)state;
    *size = msk_serialised_size(i);
    return fmi3OK;
}

fmi3Status fmi3SerializeFMUState(fmi3Instance i, fmi3FMUState state, fmi3Byte bytes[], size_t size) { return (fmi3Status)msk_serialise_state(i, state, bytes, size); }
fmi3Status fmi3DeserializeFMUState(fmi3Instance i, const fmi3Byte bytes[], size_t size, fmi3FMUState *state) { return (fmi3Status)msk_deserialise_state(i, bytes, size, state); }

/* -- what this FMU does not do: fmi3Error, logged ---------------------------------------------------- */

fmi3Status fmi3GetNumberOfVariableDependencies(fmi3Instance i, fmi3ValueReference vr, size_t *n) { REFUSE(i, "dependencies are in the model description's ModelStructure only (providesPerElementDependencies is false)"); }
fmi3Status fmi3GetVariableDependencies(fmi3Instance i, fmi3ValueReference dependent, size_t element_of_dependent[], fmi3ValueReference independents[], size_t elements_of_independents[], fmi3DependencyKind kinds[], size_t n)
{
    REFUSE(i, "dependencies are in the model description's ModelStructure only (providesPerElementDependencies is false)");
}
fmi3Status fmi3GetDirectionalDerivative(fmi3Instance i, const fmi3ValueReference unknowns[], size_t n_unknowns, const fmi3ValueReference knowns[], size_t n_knowns, const fmi3Float64 seed[], size_t n_seed, fmi3Float64 sensitivity[], size_t n_sensitivity)
{
    REFUSE(i, "directional derivatives are not provided (providesDirectionalDerivatives is false)");
}
fmi3Status fmi3GetAdjointDerivative(fmi3Instance i, const fmi3ValueReference unknowns[], size_t n_unknowns, const fmi3ValueReference knowns[], size_t n_knowns, const fmi3Float64 seed[], size_t n_seed, fmi3Float64 sensitivity[], size_t n_sensitivity)
{
    REFUSE(i, "adjoint derivatives are not provided (providesAdjointDerivatives is false)");
}
fmi3Status fmi3GetOutputDerivatives(fmi3Instance i, const fmi3ValueReference vr[], size_t n, const fmi3Int32 orders[], fmi3Float64 values[], size_t nv) { REFUSE(i, "output derivatives are not provided (maxOutputDerivativeOrder is 0)"); }
fmi3Status fmi3EnterConfigurationMode(fmi3Instance i) { REFUSE(i, "this FMU has no structural parameters"); }
fmi3Status fmi3ExitConfigurationMode(fmi3Instance i) { REFUSE(i, "this FMU has no structural parameters"); }

fmi3Status fmi3EnterEventMode(fmi3Instance i) { REFUSE(i, NO_EVENT_MODE); }
fmi3Status fmi3EnterStepMode(fmi3Instance i) { REFUSE(i, NO_EVENT_MODE ": it is in step mode from the end of initialisation on"); }
fmi3Status fmi3EvaluateDiscreteStates(fmi3Instance i) { REFUSE(i, NO_EVENT_MODE); }
fmi3Status fmi3UpdateDiscreteStates(fmi3Instance i, fmi3Boolean *update, fmi3Boolean *terminate, fmi3Boolean *nominals_changed, fmi3Boolean *values_changed, fmi3Boolean *next_defined, fmi3Float64 *next) { REFUSE(i, NO_EVENT_MODE); }

fmi3Status fmi3GetIntervalDecimal(fmi3Instance i, const fmi3ValueReference vr[], size_t n, fmi3Float64 intervals[], fmi3IntervalQualifier qualifiers[]) { REFUSE(i, NO_CLOCKS); }
fmi3Status fmi3GetIntervalFraction(fmi3Instance i, const fmi3ValueReference vr[], size_t n, fmi3UInt64 counters[], fmi3UInt64 resolutions[], fmi3IntervalQualifier qualifiers[]) { REFUSE(i, NO_CLOCKS); }
fmi3Status fmi3GetShiftDecimal(fmi3Instance i, const fmi3ValueReference vr[], size_t n, fmi3Float64 shifts[]) { REFUSE(i, NO_CLOCKS); }
fmi3Status fmi3GetShiftFraction(fmi3Instance i, const fmi3ValueReference vr[], size_t n, fmi3UInt64 counters[], fmi3UInt64 resolutions[]) { REFUSE(i, NO_CLOCKS); }
fmi3Status fmi3SetIntervalDecimal(fmi3Instance i, const fmi3ValueReference vr[], size_t n, const fmi3Float64 intervals[]) { REFUSE(i, NO_CLOCKS); }
fmi3Status fmi3SetIntervalFraction(fmi3Instance i, const fmi3ValueReference vr[], size_t n, const fmi3UInt64 counters[], const fmi3UInt64 resolutions[]) { REFUSE(i, NO_CLOCKS); }
fmi3Status fmi3SetShiftDecimal(fmi3Instance i, const fmi3ValueReference vr[], size_t n, const fmi3Float64 shifts[]) { REFUSE(i, NO_CLOCKS); }
fmi3Status fmi3SetShiftFraction(fmi3Instance i, const fmi3ValueReference vr[], size_t n, const fmi3UInt64 counters[], const fmi3UInt64 resolutions[]) { REFUSE(i, NO_CLOCKS); }
fmi3Status fmi3ActivateModelPartition(fmi3Instance i, fmi3ValueReference clock, fmi3Float64 time) { REFUSE(i, CO_SIMULATION_ONLY); }

fmi3Status fmi3EnterContinuousTimeMode(fmi3Instance i) { REFUSE(i, CO_SIMULATION_ONLY); }
fmi3Status fmi3CompletedIntegratorStep(fmi3Instance i, fmi3Boolean no_set_prior, fmi3Boolean *enter_event_mode, fmi3Boolean *terminate) { REFUSE(i, CO_SIMULATION_ONLY); }
fmi3Status fmi3SetTime(fmi3Instance i, fmi3Float64 time) { REFUSE(i, CO_SIMULATION_ONLY); }
fmi3Status fmi3SetContinuousStates(fmi3Instance i, const fmi3Float64 x[], size_t n) { REFUSE(i, CO_SIMULATION_ONLY); }
fmi3Status fmi3GetContinuousStateDerivatives(fmi3Instance i, fmi3Float64 dx[], size_t n) { REFUSE(i, CO_SIMULATION_ONLY); }
fmi3Status fmi3GetEventIndicators(fmi3Instance i, fmi3Float64 z[], size_t n) { REFUSE(i, CO_SIMULATION_ONLY); }
fmi3Status fmi3GetContinuousStates(fmi3Instance i, fmi3Float64 x[], size_t n) { REFUSE(i, CO_SIMULATION_ONLY); }
fmi3Status fmi3GetNominalsOfContinuousStates(fmi3Instance i, fmi3Float64 nominals[], size_t n) { REFUSE(i, CO_SIMULATION_ONLY); }
fmi3Status fmi3GetNumberOfEventIndicators(fmi3Instance i, size_t *n) { REFUSE(i, CO_SIMULATION_ONLY); }
fmi3Status fmi3GetNumberOfContinuousStates(fmi3Instance i, size_t *n) { REFUSE(i, CO_SIMULATION_ONLY); }
