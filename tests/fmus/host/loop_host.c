/* A multi-rate FMI 2.0 co-simulation master in C: dlopen and the FMI calls, nothing else; no Python.
 *
 * usage: loop_host PLAN
 * PLAN is a text file, one item per line (written by tests/fmus/test_native_loops.py from this project's
 * master, so that both step the same loop):
 *   tick SECONDS | ticks N | every K
 *   component NAME DIR MODEL_IDENTIFIER GUID STEP PERIOD FEEDTHROUGH   (in the master's stepping order)
 *   parameter COMPONENT R|I VR VALUE                                     (in the order the master sets them)
 *   input COMPONENT VR SOURCE SOURCE_VR
 *   record COMPONENT R|I VR
 * It steps the loop as the project's master does under Gauss-Seidel: initialisation of the components
 * without direct feedthrough first, each taking its inputs from the outputs known so far; then every
 * tick k (t = k tick) the components with direct feedthrough whose period divides k, in order, from the
 * newest outputs, the recording (every K ticks and at the end), then the others. Prints the time and the
 * recorded values (%.17g, comma-separated) one line per recorded tick on stdout, then the shared libraries
 * the process has mapped on stderr ("mapped PATH"), and exits 0.
 */
#include <dlfcn.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef void *fmi2Component;
typedef unsigned int fmi2ValueReference;
typedef int fmi2Status;
typedef struct {
    void (*logger)(void *, const char *, fmi2Status, const char *, const char *, ...);
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(void *, fmi2Status);
    void *componentEnvironment;
} fmi2CallbackFunctions;

typedef fmi2Component (*Instantiate)(const char *, int, const char *, const char *, const fmi2CallbackFunctions *, int, int);
typedef fmi2Status (*SetupExperiment)(fmi2Component, int, double, double, int, double);
typedef fmi2Status (*ComponentCall)(fmi2Component);
typedef fmi2Status (*SetReal)(fmi2Component, const fmi2ValueReference *, size_t, const double *);
typedef fmi2Status (*GetReal)(fmi2Component, const fmi2ValueReference *, size_t, double *);
typedef fmi2Status (*SetInteger)(fmi2Component, const fmi2ValueReference *, size_t, const int *);
typedef fmi2Status (*GetInteger)(fmi2Component, const fmi2ValueReference *, size_t, int *);
typedef fmi2Status (*DoStep)(fmi2Component, double, double, int);
typedef void (*FreeInstance)(fmi2Component);

#define MAX 64
#define MAX_VARS 4096

typedef struct {
    char name[64];
    void *lib;
    fmi2Component c;
    double step;
    long period;
    int feedthrough;
    Instantiate instantiate;
    SetupExperiment setup;
    ComponentCall enter, exit_, terminate;
    SetReal set_real;
    GetReal get_real;
    SetInteger set_integer;
    GetInteger get_integer;
    DoStep do_step;
    FreeInstance free_instance;
    /* inputs: value references and where each comes from (component, index among its outputs) */
    int n_in;
    fmi2ValueReference in_vr[MAX_VARS];
    int in_source[MAX_VARS], in_index[MAX_VARS];
    double in_value[MAX_VARS];
    /* outputs read after every step: Real ones, then Integer ones */
    int n_out, n_int;
    fmi2ValueReference out_vr[MAX_VARS], int_vr[MAX_VARS];
    double out[MAX_VARS], snapshot[MAX_VARS];
    int ints[MAX_VARS];
} component;

static component comps[MAX];
static int n_comps;

static void logger(void *env, const char *name, fmi2Status status, const char *category, const char *message, ...)
{
    (void)env, (void)category;
    va_list args;
    va_start(args, message);
    fprintf(stderr, "[%s %d] ", name, status);
    vfprintf(stderr, message, args);
    fprintf(stderr, "\n");
    va_end(args);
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
static int output_index(component *c, fmi2ValueReference vr)
{
    for (int k = 0; k < c->n_out; k++)
        if (c->out_vr[k] == vr) return k;
    c->out_vr[c->n_out] = vr;
    return c->n_out++;
}

#define SYMBOL(c, field, type, symbol)                                            \
    if (!((c)->field = (type)dlsym((c)->lib, symbol))) fail("missing symbol %s in %s", symbol, (c)->name)
#define CHECK(c, call, what)                                                      \
    do {                                                                          \
        fmi2Status s_ = (call);                                                   \
        if (s_ > 1) fail("%s: %s failed with status %d", (c)->name, what, s_);    \
    } while (0)

static void read_outputs(component *c)
{
    if (c->n_out) CHECK(c, c->get_real(c->c, c->out_vr, c->n_out, c->out), "fmi2GetReal");
    if (c->n_int) CHECK(c, c->get_integer(c->c, c->int_vr, c->n_int, c->ints), "fmi2GetInteger");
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
    if (argc != 2) return fprintf(stderr, "usage: %s PLAN\n", argv[0]), 1;
    FILE *plan = fopen(argv[1], "r");
    if (!plan) return fprintf(stderr, "cannot open %s\n", argv[1]), 1;
    double tick = 0.0;
    long n_ticks = 0, every = 1;
    char line[8192], dirs[MAX][4096], ids[MAX][256], guids[MAX][128];
    /* parameters, kept to set in order; records */
    static int p_comp[MAX_VARS], p_int[MAX_VARS];
    static fmi2ValueReference p_vr[MAX_VARS];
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

    fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};
    for (int i = 0; i < n_comps; i++) {
        component *c = &comps[i];
        char path[8192], uri[8192];
        snprintf(path, sizeof path, "%s/binaries/linux64/%s.so", dirs[i], ids[i]);
        snprintf(uri, sizeof uri, "file://%s/resources", dirs[i]);
        if (!(c->lib = dlopen(path, RTLD_NOW | RTLD_LOCAL))) fail("dlopen: %s", dlerror());
        SYMBOL(c, instantiate, Instantiate, "fmi2Instantiate");
        SYMBOL(c, setup, SetupExperiment, "fmi2SetupExperiment");
        SYMBOL(c, enter, ComponentCall, "fmi2EnterInitializationMode");
        SYMBOL(c, exit_, ComponentCall, "fmi2ExitInitializationMode");
        SYMBOL(c, terminate, ComponentCall, "fmi2Terminate");
        SYMBOL(c, set_real, SetReal, "fmi2SetReal");
        SYMBOL(c, get_real, GetReal, "fmi2GetReal");
        SYMBOL(c, set_integer, SetInteger, "fmi2SetInteger");
        SYMBOL(c, get_integer, GetInteger, "fmi2GetInteger");
        SYMBOL(c, do_step, DoStep, "fmi2DoStep");
        SYMBOL(c, free_instance, FreeInstance, "fmi2FreeInstance");
        if (!(c->c = c->instantiate(c->name, 1 /* fmi2CoSimulation */, guids[i], uri, &callbacks, 0, 0))) fail("%s: fmi2Instantiate failed", c->name);
    }
    /* initialisation: the components without direct feedthrough first, then the others, each in order */
    for (int pass = 0; pass < 2; pass++)
        for (int i = 0; i < n_comps; i++) {
            component *c = &comps[i];
            if (c->feedthrough != pass) continue;
            CHECK(c, c->setup(c->c, 0, 0.0, 0.0, 1, n_ticks * tick), "fmi2SetupExperiment");
            CHECK(c, c->enter(c->c), "fmi2EnterInitializationMode");
            for (int k = 0; k < n_params; k++) {
                if (p_comp[k] != i) continue;
                int v = (int)p_value[k];
                if (p_int[k]) CHECK(c, c->set_integer(c->c, &p_vr[k], 1, &v), "fmi2SetInteger");
                else CHECK(c, c->set_real(c->c, &p_vr[k], 1, &p_value[k]), "fmi2SetReal");
            }
            take_inputs(c, 0);
            if (c->n_in) CHECK(c, c->set_real(c->c, c->in_vr, c->n_in, c->in_value), "fmi2SetReal");
            CHECK(c, c->exit_(c->c), "fmi2ExitInitializationMode");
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
                    if (c->n_in) CHECK(c, c->set_real(c->c, c->in_vr, c->n_in, c->in_value), "fmi2SetReal");
                    CHECK(c, c->do_step(c->c, t, c->step, 1), "fmi2DoStep");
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
    FILE *maps = fopen("/proc/self/maps", "r");
    while (maps && fgets(line, sizeof line, maps)) {
        char *so = strstr(line, "/");
        if (so && strstr(so, ".so")) fprintf(stderr, "mapped %s", so);
    }
    if (maps) fclose(maps);
    for (int i = 0; i < n_comps; i++) {
        CHECK(&comps[i], comps[i].terminate(comps[i].c), "fmi2Terminate");
        comps[i].free_instance(comps[i].c);
    }
    return 0;
}
