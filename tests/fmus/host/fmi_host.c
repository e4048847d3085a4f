/* A minimal FMI 2.0 and FMI 3.0 co-simulation host: loading the FMU's library and the FMI calls, nothing else.
 *
 * usage: fmi_host UNZIPPED_DIR MODEL_IDENTIFIER TOKEN STEP N_STEPS IN_VRS IN_VALUES OUT_VRS [INPUT_ROWS]
 *   TOKEN: the GUID (FMI 2.0) or instantiation token (FMI 3.0);
 *   IN_VRS, IN_VALUES, OUT_VRS: comma-separated lists (may be "-" for none), of Real (Float64) variables.
 * An FMU with the FMI 3.0 binaries of the platform the host was built for (binaries/x86_64-linux/ID.so on
 * x86_64 Linux) is run as FMI 3.0, else its FMI 2.0 ones (binaries/linux64/ID.so); host_platform.h names them.
 * Sets the inputs before every step, steps N_STEPS times, prints the outputs
 * (%.17g, comma-separated) on one line, terminates, frees, unloads, exits 0.
 * With INPUT_ROWS (a file of N_STEPS comma-separated rows), row k is set before step k and the
 * outputs are printed after every step, one line each. Before unloading, the shared libraries
 * the process has mapped are printed to stderr, one "mapped PATH" line each.
 */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "host_platform.h"

typedef void *fmiInstance;
typedef unsigned int fmiValueReference;
typedef int fmiBoolean; /* FMI 2.0's; FMI 3.0's is a bool, passed where noted */
typedef int fmiStatus;  /* 0 OK, 1 warning, 2 discard, 3 error, 4 fatal */

/* FMI 2.0 */
typedef struct {
    void (*logger)(void *, const char *, fmiStatus, const char *, const char *, ...);
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(void *, fmiStatus);
    void *componentEnvironment;
} fmi2CallbackFunctions;
typedef fmiInstance (*Instantiate2)(const char *, int, const char *, const char *, const fmi2CallbackFunctions *, fmiBoolean, fmiBoolean);
typedef fmiStatus (*SetupExperiment2)(fmiInstance, fmiBoolean, double, double, fmiBoolean, double);
typedef fmiStatus (*Reals2)(fmiInstance, const fmiValueReference *, size_t, double *);
typedef fmiStatus (*DoStep2)(fmiInstance, double, double, fmiBoolean);
/* FMI 3.0 (fmi3Boolean is C99's bool) */
typedef _Bool fmi3Boolean;
typedef void (*LogMessage3)(void *, fmiStatus, const char *, const char *);
typedef fmiInstance (*Instantiate3)(const char *, const char *, const char *, fmi3Boolean, fmi3Boolean, fmi3Boolean, fmi3Boolean, const fmiValueReference *, size_t, void *, LogMessage3, void *);
typedef fmiStatus (*EnterInitializationMode3)(fmiInstance, fmi3Boolean, double, double, fmi3Boolean, double);
typedef fmiStatus (*Float64s3)(fmiInstance, const fmiValueReference *, size_t, double *, size_t);
typedef fmiStatus (*DoStep3)(fmiInstance, double, double, fmi3Boolean, fmi3Boolean *, fmi3Boolean *, fmi3Boolean *, double *);
/* both */
typedef fmiStatus (*InstanceCall)(fmiInstance);
typedef void (*FreeInstance)(fmiInstance);

static void logger2(void *env, const char *name, fmiStatus status, const char *category, const char *message, ...)
{
    va_list args;
    va_start(args, message);
    fprintf(stderr, "[%s %d] ", name, status);
    vfprintf(stderr, message, args);
    fprintf(stderr, "\n");
    va_end(args);
}

static void logger3(void *env, fmiStatus status, const char *category, const char *message) { fprintf(stderr, "[host %d] %s\n", status, message); }

/* The FMU's calls, of either version. */
static int v3;
static host_library lib;
static fmiInstance instance;
static Reals2 set_reals2, get_reals2;
static Float64s3 set_reals3, get_reals3;
static DoStep2 do_step2;
static DoStep3 do_step3;

static void *symbol(const char *name)
{
    void *f = host_symbol(lib, name);
    if (!f) fprintf(stderr, "missing symbol %s\n", name), exit(2);
    return f;
}

static fmiStatus set_reals(const fmiValueReference *vr, size_t n, double *values) { return v3 ? set_reals3(instance, vr, n, values, n) : set_reals2(instance, vr, n, values); }
static fmiStatus get_reals(const fmiValueReference *vr, size_t n, double *values) { return v3 ? get_reals3(instance, vr, n, values, n) : get_reals2(instance, vr, n, values); }

static fmiStatus do_step(double t, double h)
{
    if (!v3) return do_step2(instance, t, h, 1);
    fmi3Boolean event, terminate, early;
    double last;
    fmiStatus status = do_step3(instance, t, h, 1, &event, &terminate, &early, &last);
    if (status <= 1 && (event || terminate || early || last != t + h)) fprintf(stderr, "fmi3DoStep at t = %g: event %d, terminate %d, early return %d, last successful time %.17g\n", t, event, terminate, early, last), status = 3;
    return status;
}

static size_t parse_list(const char *text, double *out, size_t max)
{
    if (strcmp(text, "-") == 0) return 0;
    size_t n = 0;
    char *copy = strdup(text), *save = NULL;
    for (char *tok = host_strtok(copy, ",", &save); tok && n < max; tok = host_strtok(NULL, ",", &save)) out[n++] = strtod(tok, NULL);
    free(copy);
    return n;
}

#define CHECK(call)                                                        \
    if ((status = (call)) > 1) { fprintf(stderr, "%s failed with status %d\n", #call, status); return 3; }

int main(int argc, char **argv)
{
    host_binary_stdio();
    if (argc != 9 && argc != 10) { fprintf(stderr, "usage: %s DIR ID TOKEN STEP N_STEPS IN_VRS IN_VALUES OUT_VRS [INPUT_ROWS]\n", argv[0]); return 1; }
    const char *dir = argv[1], *id = argv[2], *token = argv[3];
    double step = strtod(argv[4], NULL);
    long n_steps = strtol(argv[5], NULL, 10);
    double in_vr_d[256], in_val[256], out_vr_d[256];
    size_t n_in = parse_list(argv[6], in_vr_d, 256), n_val = parse_list(argv[7], in_val, 256), n_out = parse_list(argv[8], out_vr_d, 256);
    if (n_in != n_val) { fprintf(stderr, "IN_VRS and IN_VALUES differ in length\n"); return 1; }
    fmiValueReference in_vr[256], out_vr[256];
    for (size_t i = 0; i < n_in; i++) in_vr[i] = (fmiValueReference)in_vr_d[i];
    for (size_t i = 0; i < n_out; i++) out_vr[i] = (fmiValueReference)out_vr_d[i];

    char path[4096], resources[4096];
    int version = host_fmu_library(path, sizeof path, dir, id);
    if (!version) { fprintf(stderr, "no %s: FMI 2.0 names no folder for %s, so this host runs FMI 3.0 FMUs only\n", path, HOST_FMI3_PLATFORM); return 2; }
    v3 = version == 3;
    lib = host_load(path);
    if (!lib) { fprintf(stderr, "%s: %s\n", HOST_LOAD_CALL, host_error()); return 2; }

    fmiStatus status;
    fmi2CallbackFunctions callbacks = {logger2, calloc, free, NULL, NULL};
    if (v3) {
        host_resource_path(resources, sizeof resources, dir);
        instance = ((Instantiate3)symbol("fmi3InstantiateCoSimulation"))("host", token, resources, 0, 1, 0, 0, NULL, 0, NULL, logger3, NULL);
        if (!instance) { fprintf(stderr, "fmi3InstantiateCoSimulation failed\n"); return 3; }
        CHECK(((EnterInitializationMode3)symbol("fmi3EnterInitializationMode"))(instance, 0, 0.0, 0.0, 1, step * n_steps))
        set_reals3 = (Float64s3)symbol("fmi3SetFloat64"), get_reals3 = (Float64s3)symbol("fmi3GetFloat64"), do_step3 = (DoStep3)symbol("fmi3DoStep");
    } else {
        host_resource_uri(resources, sizeof resources, dir);
        instance = ((Instantiate2)symbol("fmi2Instantiate"))("host", 1 /* fmi2CoSimulation */, token, resources, &callbacks, 0, 1);
        if (!instance) { fprintf(stderr, "fmi2Instantiate failed\n"); return 3; }
        CHECK(((SetupExperiment2)symbol("fmi2SetupExperiment"))(instance, 0, 0.0, 0.0, 1, step * n_steps))
        CHECK(((InstanceCall)symbol("fmi2EnterInitializationMode"))(instance))
        set_reals2 = (Reals2)symbol("fmi2SetReal"), get_reals2 = (Reals2)symbol("fmi2GetReal"), do_step2 = (DoStep2)symbol("fmi2DoStep");
    }
    if (n_in) CHECK(set_reals(in_vr, n_in, in_val))
    CHECK(((InstanceCall)symbol(v3 ? "fmi3ExitInitializationMode" : "fmi2ExitInitializationMode"))(instance))
    FILE *rows = argc == 10 ? fopen(argv[9], "r") : NULL;
    if (argc == 10 && !rows) { fprintf(stderr, "cannot open %s\n", argv[9]); return 1; }
    double out[256];
    char line[65536];
    for (long k = 0; k < n_steps; k++) {
        if (rows) {
            if (!fgets(line, sizeof line, rows) || parse_list(line, in_val, 256) != n_in) { fprintf(stderr, "row %ld of %s: expected %zu values\n", k + 1, argv[9], n_in); return 1; }
        }
        if (n_in) CHECK(set_reals(in_vr, n_in, in_val))
        CHECK(do_step(k * step, step))
        if (rows && n_out) {
            CHECK(get_reals(out_vr, n_out, out))
            for (size_t i = 0; i < n_out; i++) printf(i ? ",%.17g" : "%.17g", out[i]);
            printf("\n");
        }
    }
    if (!rows) {
        if (n_out) CHECK(get_reals(out_vr, n_out, out))
        for (size_t i = 0; i < n_out; i++) printf(i ? ",%.17g" : "%.17g", out[i]);
        printf("\n");
    } else {
        fclose(rows);
    }
    fflush(stdout);
    host_print_mapped();
    CHECK(((InstanceCall)symbol(v3 ? "fmi3Terminate" : "fmi2Terminate"))(instance))
    ((FreeInstance)symbol(v3 ? "fmi3FreeInstance" : "fmi2FreeInstance"))(instance);
    host_unload(lib);
    return 0;
}
