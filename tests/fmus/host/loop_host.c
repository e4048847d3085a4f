/* A multi-rate FMI 2.0 and FMI 3.0 co-simulation master in C: loading the FMUs' libraries and the FMI calls,
 * nothing else; no Python.
 *
 * usage: loop_host PLAN
 * PLAN is a text file, one item per line (written by tests/fmus/host/plan.py from this project's master, so
 * that both step the same loop):
 *   tick SECONDS | ticks N | every K
 *   component NAME DIR MODEL_IDENTIFIER GUID STEP PERIOD FEEDTHROUGH   (in the master's stepping order)
 *   parameter COMPONENT R|I VR VALUE                                     (in the order the master sets them)
 *   input COMPONENT VR SOURCE SOURCE_VR
 *   record COMPONENT R|I VR
 * (R: Real, FMI 3.0's Float64; I: Integer, FMI 3.0's Int32; GUID: FMI 3.0's instantiation token.) A component
 * whose unzipped FMU in DIR has the FMI 3.0 binaries of the platform the host was built for is run as FMI 3.0,
 * else as FMI 2.0 (host_platform.h names the folders). It steps the loop as the project's master does under
 * Gauss-Seidel: initialisation of the components without direct feedthrough first, each taking its inputs
 * from the outputs known so far; then every tick k (t = k tick) the components with direct feedthrough whose
 * period divides k, in order, from the newest outputs, the recording (every K ticks and at the end), then the
 * others. Prints the time and the recorded values (%.17g, comma-separated) one line per recorded tick on
 * stdout, then the shared libraries the process has mapped on stderr ("mapped PATH"), and exits 0.
 */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "host_platform.h"

typedef void *fmiInstance;
typedef unsigned int fmiValueReference;
typedef int fmiStatus; /* 0 OK, 1 warning, 2 discard, 3 error, 4 fatal */

/* FMI 2.0 */
typedef struct {
    void (*logger)(void *, const char *, fmiStatus, const char *, const char *, ...);
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(void *, fmiStatus);
    void *componentEnvironment;
} fmi2CallbackFunctions;
typedef fmiInstance (*Instantiate2)(const char *, int, const char *, const char *, const fmi2CallbackFunctions *, int, int);
typedef fmiStatus (*SetupExperiment2)(fmiInstance, int, double, double, int, double);
typedef fmiStatus (*SetReal2)(fmiInstance, const fmiValueReference *, size_t, const double *);
typedef fmiStatus (*GetReal2)(fmiInstance, const fmiValueReference *, size_t, double *);
typedef fmiStatus (*SetInteger2)(fmiInstance, const fmiValueReference *, size_t, const int *);
typedef fmiStatus (*GetInteger2)(fmiInstance, const fmiValueReference *, size_t, int *);
typedef fmiStatus (*DoStep2)(fmiInstance, double, double, int);
/* FMI 3.0 (fmi3Boolean is C99's bool, fmi3Int32 an int here) */
typedef _Bool fmi3Boolean;
typedef void (*LogMessage3)(void *, fmiStatus, const char *, const char *);
typedef fmiInstance (*Instantiate3)(const char *, const char *, const char *, fmi3Boolean, fmi3Boolean, fmi3Boolean, fmi3Boolean, const fmiValueReference *, size_t, void *, LogMessage3, void *);
typedef fmiStatus (*EnterInitializationMode3)(fmiInstance, fmi3Boolean, double, double, fmi3Boolean, double);
typedef fmiStatus (*SetFloat643)(fmiInstance, const fmiValueReference *, size_t, const double *, size_t);
typedef fmiStatus (*GetFloat643)(fmiInstance, const fmiValueReference *, size_t, double *, size_t);
typedef fmiStatus (*SetInt323)(fmiInstance, const fmiValueReference *, size_t, const int *, size_t);
typedef fmiStatus (*GetInt323)(fmiInstance, const fmiValueReference *, size_t, int *, size_t);
typedef fmiStatus (*DoStep3)(fmiInstance, double, double, fmi3Boolean, fmi3Boolean *, fmi3Boolean *, fmi3Boolean *, double *);
/* both */
typedef fmiStatus (*InstanceCall)(fmiInstance);
typedef void (*FreeInstance)(fmiInstance);

#define MAX 64
#define MAX_VARS 4096

typedef struct {
    char name[64];
    host_library lib;
    fmiInstance c;
    int v3; /* run as FMI 3.0, else FMI 2.0 */
    double step;
    long period;
    int feedthrough;
    /* the FMU's calls: those of its version, called through the version-independent wrappers below */
    Instantiate2 instantiate2;
    SetupExperiment2 setup2;
    InstanceCall enter2;
    SetReal2 set_real2;
    GetReal2 get_real2;
    SetInteger2 set_integer2;
    GetInteger2 get_integer2;
    DoStep2 do_step2;
    Instantiate3 instantiate3;
    EnterInitializationMode3 enter3;
    SetFloat643 set_real3;
    GetFloat643 get_real3;
    SetInt323 set_integer3;
    GetInt323 get_integer3;
    DoStep3 do_step3;
    InstanceCall exit_, terminate;
    FreeInstance free_instance;
    /* inputs: value references and where each comes from (component, index among its outputs) */
    int n_in;
    fmiValueReference in_vr[MAX_VARS];
    int in_source[MAX_VARS], in_index[MAX_VARS];
    double in_value[MAX_VARS];
    /* outputs read after every step: Real ones, then Integer ones */
    int n_out, n_int;
    fmiValueReference out_vr[MAX_VARS], int_vr[MAX_VARS];
    double out[MAX_VARS], snapshot[MAX_VARS];
    int ints[MAX_VARS];
} component;

static component comps[MAX];
static int n_comps;

static void logger2(void *env, const char *name, fmiStatus status, const char *category, const char *message, ...)
{
    (void)env, (void)category;
    va_list args;
    va_start(args, message);
    fprintf(stderr, "[%s %d] ", name, status);
    vfprintf(stderr, message, args);
    fprintf(stderr, "\n");
    va_end(args);
}

static void logger3(void *env, fmiStatus status, const char *category, const char *message)
{
    (void)category;
    fprintf(stderr, "[%s %d] %s\n", ((component *)env)->name, status, message);
}

static int fail(const char *format, ...)
{
    va_list args;
    va_start(args, format);
    vfprintf(stderr, format, args);
    va_end(args);
    fprintf(stderr, "\n");
    exit(3);
}

static int find(const char *name)
{
    for (int i = 0; i < n_comps; i++)
        if (strcmp(comps[i].name, name) == 0) return i;
    return fail("no component %s in the plan", name);
}

/* the index among component c's outputs of a Real output vr, added when new */
static int output_index(component *c, fmiValueReference vr)
{
    for (int k = 0; k < c->n_out; k++)
        if (c->out_vr[k] == vr) return k;
    c->out_vr[c->n_out] = vr;
    return c->n_out++;
}

static void *symbol(component *c, const char *name)
{
    void *f = host_symbol(c->lib, name);
    if (!f) fail("missing symbol %s in %s", name, c->name);
    return f;
}

#define CHECK(c, call, what)                                                      \
    do {                                                                          \
        fmiStatus s_ = (call);                                                    \
        if (s_ > 1) fail("%s: %s failed with status %d", (c)->name, what, s_);    \
    } while (0)
/* the FMI function of c's version, by its name in FMI 3.0 and in FMI 2.0 */
#define NAME(c, name3, name2) ((c)->v3 ? name3 : name2)

/* Loads the FMU unzipped in dir (FMI 3.0 where it has this platform's FMI 3.0 binaries, else FMI 2.0),
 * finds its calls and instantiates it as co-simulation, neither visible nor logging. */
static void instantiate(component *c, const char *dir, const char *id, const char *guid)
{
    char path[8192], resources[8192];
    int version = host_fmu_library(path, sizeof path, dir, id);
    if (!version) fail("%s: no %s: FMI 2.0 names no folder for %s, so this host runs FMI 3.0 FMUs only", c->name, path, HOST_FMI3_PLATFORM);
    c->v3 = version == 3;
    if (!(c->lib = host_load(path))) fail("%s: %s", HOST_LOAD_CALL, host_error());
    if (c->v3) {
        c->instantiate3 = (Instantiate3)symbol(c, "fmi3InstantiateCoSimulation");
        c->enter3 = (EnterInitializationMode3)symbol(c, "fmi3EnterInitializationMode");
        c->exit_ = (InstanceCall)symbol(c, "fmi3ExitInitializationMode");
        c->terminate = (InstanceCall)symbol(c, "fmi3Terminate");
        c->set_real3 = (SetFloat643)symbol(c, "fmi3SetFloat64");
        c->get_real3 = (GetFloat643)symbol(c, "fmi3GetFloat64");
        c->set_integer3 = (SetInt323)symbol(c, "fmi3SetInt32");
        c->get_integer3 = (GetInt323)symbol(c, "fmi3GetInt32");
        c->do_step3 = (DoStep3)symbol(c, "fmi3DoStep");
        c->free_instance = (FreeInstance)symbol(c, "fmi3FreeInstance");
        host_resource_path(resources, sizeof resources, dir);
        /* no event mode, no early return: each fmi3DoStep reaches its communication point */
        c->c = c->instantiate3(c->name, guid, resources, 0, 0, 0, 0, NULL, 0, c, logger3, NULL);
    } else {
        static fmi2CallbackFunctions callbacks = {logger2, calloc, free, NULL, NULL};
        c->instantiate2 = (Instantiate2)symbol(c, "fmi2Instantiate");
        c->setup2 = (SetupExperiment2)symbol(c, "fmi2SetupExperiment");
        c->enter2 = (InstanceCall)symbol(c, "fmi2EnterInitializationMode");
        c->exit_ = (InstanceCall)symbol(c, "fmi2ExitInitializationMode");
        c->terminate = (InstanceCall)symbol(c, "fmi2Terminate");
        c->set_real2 = (SetReal2)symbol(c, "fmi2SetReal");
        c->get_real2 = (GetReal2)symbol(c, "fmi2GetReal");
        c->set_integer2 = (SetInteger2)symbol(c, "fmi2SetInteger");
        c->get_integer2 = (GetInteger2)symbol(c, "fmi2GetInteger");
        c->do_step2 = (DoStep2)symbol(c, "fmi2DoStep");
        c->free_instance = (FreeInstance)symbol(c, "fmi2FreeInstance");
        host_resource_uri(resources, sizeof resources, dir);
        c->c = c->instantiate2(c->name, 1 /* fmi2CoSimulation */, guid, resources, &callbacks, 0, 0);
    }
    if (!c->c) fail("%s: %s failed", c->name, NAME(c, "fmi3InstantiateCoSimulation", "fmi2Instantiate"));
}

/* The experiment from 0 to stop_time, no tolerance, and initialisation mode entered. */
static void enter_initialization(component *c, double stop_time)
{
    if (c->v3) {
        CHECK(c, c->enter3(c->c, 0, 0.0, 0.0, 1, stop_time), "fmi3EnterInitializationMode");
    } else {
        CHECK(c, c->setup2(c->c, 0, 0.0, 0.0, 1, stop_time), "fmi2SetupExperiment");
        CHECK(c, c->enter2(c->c), "fmi2EnterInitializationMode");
    }
}

static void set_reals(component *c, const fmiValueReference *vr, size_t n, const double *values)
{
    CHECK(c, c->v3 ? c->set_real3(c->c, vr, n, values, n) : c->set_real2(c->c, vr, n, values), NAME(c, "fmi3SetFloat64", "fmi2SetReal"));
}

static void get_reals(component *c, const fmiValueReference *vr, size_t n, double *values)
{
    CHECK(c, c->v3 ? c->get_real3(c->c, vr, n, values, n) : c->get_real2(c->c, vr, n, values), NAME(c, "fmi3GetFloat64", "fmi2GetReal"));
}

static void set_integers(component *c, const fmiValueReference *vr, size_t n, const int *values)
{
    CHECK(c, c->v3 ? c->set_integer3(c->c, vr, n, values, n) : c->set_integer2(c->c, vr, n, values), NAME(c, "fmi3SetInt32", "fmi2SetInteger"));
}

static void get_integers(component *c, const fmiValueReference *vr, size_t n, int *values)
{
    CHECK(c, c->v3 ? c->get_integer3(c->c, vr, n, values, n) : c->get_integer2(c->c, vr, n, values), NAME(c, "fmi3GetInt32", "fmi2GetInteger"));
}

/* One communication step from t; FMI 3.0's step must end at t + h with no event, termination or early return. */
static void do_step(component *c, double t, double h)
{
    if (!c->v3) {
        CHECK(c, c->do_step2(c->c, t, h, 1), "fmi2DoStep");
        return;
    }
    fmi3Boolean event, terminate, early;
    double last;
    CHECK(c, c->do_step3(c->c, t, h, 1, &event, &terminate, &early, &last), "fmi3DoStep");
    if (event || terminate || early || last != t + h) fail("%s: fmi3DoStep at t = %g: event %d, terminate %d, early return %d, last successful time %.17g", c->name, t, event, terminate, early, last);
}

static void read_outputs(component *c)
{
    if (c->n_out) get_reals(c, c->out_vr, c->n_out, c->out);
    if (c->n_int) get_integers(c, c->int_vr, c->n_int, c->ints);
}

static void take_inputs(component *c, int snapshot)
{
    for (int k = 0; k < c->n_in; k++) {
        component *s = &comps[c->in_source[k]];
        c->in_value[k] = snapshot && !s->feedthrough ? s->snapshot[c->in_index[k]] : s->out[c->in_index[k]];
    }
}

int main(int argc, char **argv)
{
    host_binary_stdio();
    if (argc != 2) return fprintf(stderr, "usage: %s PLAN\n", argv[0]), 1;
    FILE *plan = fopen(argv[1], "r");
    if (!plan) return fprintf(stderr, "cannot open %s\n", argv[1]), 1;
    double tick = 0.0;
    long n_ticks = 0, every = 1;
    char line[8192], dirs[MAX][4096], ids[MAX][256], guids[MAX][128];
    /* parameters, kept to set in order; records */
    static int p_comp[MAX_VARS], p_int[MAX_VARS];
    static fmiValueReference p_vr[MAX_VARS];
    static double p_value[MAX_VARS];
    static int r_comp[MAX_VARS], r_int[MAX_VARS], r_index[MAX_VARS];
    int n_params = 0, n_records = 0;
    while (fgets(line, sizeof line, plan)) {
        char kind[32], a[4096], b[4096], c3[256], d[256];
        if (sscanf(line, "%31s", kind) != 1) continue;
        if (strcmp(kind, "tick") == 0) sscanf(line, "%*s %lf", &tick);
        else if (strcmp(kind, "ticks") == 0) sscanf(line, "%*s %ld", &n_ticks);
        else if (strcmp(kind, "every") == 0) sscanf(line, "%*s %ld", &every);
        else if (strcmp(kind, "component") == 0) {
            component *c = &comps[n_comps];
            if (sscanf(line, "%*s %63s %4095s %255s %127s %lf %ld %d", c->name, dirs[n_comps], ids[n_comps], guids[n_comps], &c->step, &c->period, &c->feedthrough) != 7) fail("bad line: %s", line);
            n_comps++;
        } else if (strcmp(kind, "parameter") == 0) {
            if (sscanf(line, "%*s %4095s %4095s %u %lf", a, b, &p_vr[n_params], &p_value[n_params]) != 4) fail("bad line: %s", line);
            p_comp[n_params] = find(a), p_int[n_params] = b[0] == 'I', n_params++;
        } else if (strcmp(kind, "input") == 0) {
            unsigned vr, src_vr;
            if (sscanf(line, "%*s %4095s %u %255s %u", a, &vr, c3, &src_vr) != 4) fail("bad line: %s", line);
            component *c = &comps[find(a)];
            int s = find(c3);
            c->in_vr[c->n_in] = vr, c->in_source[c->n_in] = s, c->in_index[c->n_in] = output_index(&comps[s], src_vr), c->n_in++;
        } else if (strcmp(kind, "record") == 0) {
            unsigned vr;
            if (sscanf(line, "%*s %4095s %255s %u", a, d, &vr) != 3) fail("bad line: %s", line);
            int k = find(a);
            component *c = &comps[k];
            r_comp[n_records] = k, r_int[n_records] = d[0] == 'I';
            if (d[0] == 'I') c->int_vr[c->n_int] = vr, r_index[n_records] = c->n_int++;
            else r_index[n_records] = output_index(c, vr);
            n_records++;
        }
    }
    fclose(plan);

    for (int i = 0; i < n_comps; i++) instantiate(&comps[i], dirs[i], ids[i], guids[i]);
    /* initialisation: the components without direct feedthrough first, then the others, each in order */
    for (int pass = 0; pass < 2; pass++)
        for (int i = 0; i < n_comps; i++) {
            component *c = &comps[i];
            if (c->feedthrough != pass) continue;
            enter_initialization(c, n_ticks * tick);
            for (int k = 0; k < n_params; k++) {
                if (p_comp[k] != i) continue;
                int v = (int)p_value[k];
                if (p_int[k]) set_integers(c, &p_vr[k], 1, &v);
                else set_reals(c, &p_vr[k], 1, &p_value[k]);
            }
            take_inputs(c, 0);
            if (c->n_in) set_reals(c, c->in_vr, c->n_in, c->in_value);
            CHECK(c, c->exit_(c->c), NAME(c, "fmi3ExitInitializationMode", "fmi2ExitInitializationMode"));
            read_outputs(c);
        }
    /* the loop */
    for (long k = 0; k <= n_ticks; k++) {
        double t = k * tick;
        for (int i = 0; i < n_comps; i++) memcpy(comps[i].snapshot, comps[i].out, comps[i].n_out * sizeof(double));
        for (int pass = 1; pass >= 0; pass--) {
            if (k < n_ticks)
                for (int i = 0; i < n_comps; i++) {
                    component *c = &comps[i];
                    if (c->feedthrough != pass || k % c->period) continue;
                    take_inputs(c, 1);
                    if (c->n_in) set_reals(c, c->in_vr, c->n_in, c->in_value);
                    do_step(c, t, c->step);
                    read_outputs(c);
                }
            if (pass == 1 && (k % every == 0 || k == n_ticks)) { /* after the controllers, before the others */
                printf("%.17g", t);
                for (int r = 0; r < n_records; r++) {
                    component *c = &comps[r_comp[r]];
                    double v = r_int[r] ? (double)c->ints[r_index[r]] : (c->feedthrough ? c->out : c->snapshot)[r_index[r]];
                    printf(",%.17g", v);
                }
                printf("\n");
            }
        }
    }
    fflush(stdout);
    host_print_mapped();
    for (int i = 0; i < n_comps; i++) {
        CHECK(&comps[i], comps[i].terminate(comps[i].c), NAME(&comps[i], "fmi3Terminate", "fmi2Terminate"));
        comps[i].free_instance(comps[i].c);
    }
    return 0;
}
