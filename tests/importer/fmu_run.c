/*
 * fmu_run: a minimal FMI 2.0 co-simulation importer, for the platform tests.
 *
 * The same source is compiled natively (gcc, dlopen) and for Windows (MinGW, LoadLibrary,
 * run under Wine), so that one FMU's linux64 and win64 binaries are driven by the same
 * calls in the same order and their answers can be compared line for line. It declares
 * the few FMI 2.0 types it needs itself (from the standard's text) instead of including
 * the standard's headers, and it is never shipped.
 *
 * Usage:
 *   fmu_run LIBRARY GUID RESOURCE_URI TRANSCRIPT run STOP STEP CSV OUT_VRS [IN_VRS [SET...]]
 *   fmu_run LIBRARY GUID RESOURCE_URI TRANSCRIPT wrong-guid
 *   fmu_run LIBRARY GUID RESOURCE_URI TRANSCRIPT nan-step
 *
 * nan-step also asks for an unknown log category whose name holds printf directives.
 *
 * OUT_VRS and IN_VRS are comma-separated value references (IN_VRS may be empty). Each SET
 * is TYPE VR=VALUE with TYPE r, i or b (Real, Integer or Boolean), e.g. i100=2: a value
 * set after fmi2Instantiate, before initialization. In `run`, input i (0-based)
 * is set before each step to sin((i + 1) * t) / (i + 1), the outputs are read after it,
 * and CSV gets "time,<vr>,<vr>,..." then one row per communication point, every number
 * as %.17g. The transcript gets one line per call ("call NAME -> STATUS") and one per
 * logger message ("log STATUS CATEGORY | MESSAGE"), in the order they happen.
 */

#define __USE_MINGW_ANSI_STDIO 1 /* C99 printf on Windows: %.17g and %a print exactly */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifdef _WIN32
#include <windows.h>
typedef HMODULE library_t;
static library_t open_library(const char *path) { return LoadLibraryA(path); }
static void *symbol(library_t lib, const char *name) {
    return (void *)GetProcAddress(lib, name);
}
static const char *library_error(void) {
    static char text[64];
    snprintf(text, sizeof text, "Windows error %lu", (unsigned long)GetLastError());
    return text;
}
#else
#include <dlfcn.h>
typedef void *library_t;
static library_t open_library(const char *path) { return dlopen(path, RTLD_NOW | RTLD_LOCAL); }
static void *symbol(library_t lib, const char *name) { return dlsym(lib, name); }
static const char *library_error(void) { return dlerror(); }
#endif

/* FMI 2.0 types (fmi2TypesPlatform.h, fmi2FunctionTypes.h) */
typedef void *fmi2Component;
typedef void *fmi2ComponentEnvironment;
typedef const char *fmi2String;
typedef int fmi2Boolean;
typedef double fmi2Real;
typedef unsigned int fmi2ValueReference;
typedef int fmi2Status; /* fmi2OK .. fmi2Pending */
enum { fmi2ModelExchange = 0, fmi2CoSimulation = 1 };

typedef void (*fmi2CallbackLogger)(fmi2ComponentEnvironment, fmi2String, fmi2Status,
                                   fmi2String, fmi2String, ...);
typedef struct {
    fmi2CallbackLogger logger;
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(fmi2ComponentEnvironment, fmi2Status);
    fmi2ComponentEnvironment componentEnvironment;
} fmi2CallbackFunctions;

typedef fmi2Component (*Instantiate)(fmi2String, int, fmi2String, fmi2String,
                                     const fmi2CallbackFunctions *, fmi2Boolean, fmi2Boolean);
typedef void (*FreeInstance)(fmi2Component);
typedef fmi2Status (*SetupExperiment)(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real,
                                      fmi2Boolean, fmi2Real);
typedef fmi2Status (*ComponentCall)(fmi2Component);
typedef fmi2Status (*DoStep)(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean);
typedef fmi2Status (*RealAccess)(fmi2Component, const fmi2ValueReference *, size_t,
                                 fmi2Real *);
typedef fmi2Status (*SetReal)(fmi2Component, const fmi2ValueReference *, size_t,
                              const fmi2Real *);
typedef fmi2Status (*SetInteger)(fmi2Component, const fmi2ValueReference *, size_t,
                                 const int *);
typedef const char *(*TextCall)(void);
typedef fmi2Status (*SetDebugLogging)(fmi2Component, fmi2Boolean, size_t, const fmi2String *);

static FILE *transcript;

/* The logger is variadic: the message is a printf format, formatted here as every
 * importer must. */
static void logger(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    char text[8192];
    va_list args;
    (void)env;
    (void)instance;
    va_start(args, message);
    vsnprintf(text, sizeof text, message ? message : "(null)", args);
    va_end(args);
    fprintf(transcript, "log %d %s | %s\n", status, category ? category : "(null)", text);
}

static void *allocate(size_t count, size_t size) { return calloc(count, size); }

static const fmi2CallbackFunctions callbacks = {logger, allocate, free, NULL, NULL};

static library_t library;

static void *need(const char *name) {
    void *f = symbol(library, name);
    if (!f) {
        fprintf(stderr, "fmu_run: the library does not export %s\n", name);
        exit(3);
    }
    return f;
}

static void call(const char *name, fmi2Status status) {
    fprintf(transcript, "call %s -> %d\n", name, status);
}

/* Parses "1,2,3" into vrs (at most max); returns the count. */
static size_t parse_vrs(const char *text, fmi2ValueReference *vrs, size_t max) {
    size_t n = 0;
    while (text && *text && n < max) {
        char *end;
        unsigned long v = strtoul(text, &end, 10);
        if (end == text) {
            fprintf(stderr, "fmu_run: bad value reference list at \"%s\"\n", text);
            exit(2);
        }
        vrs[n++] = (fmi2ValueReference)v;
        text = *end == ',' ? end + 1 : end;
    }
    return n;
}

int main(int argc, char **argv) {
    if (argc < 6) {
        fprintf(stderr, "usage: fmu_run LIBRARY GUID RESOURCE_URI TRANSCRIPT "
                        "run STOP STEP CSV OUT_VRS [IN_VRS] | wrong-guid | nan-step\n");
        return 2;
    }
    const char *path = argv[1], *guid = argv[2], *resources = argv[3], *mode = argv[5];
    transcript = fopen(argv[4], "wb");
    if (!transcript) {
        perror(argv[4]);
        return 2;
    }
    library = open_library(path);
    if (!library) {
        fprintf(stderr, "fmu_run: cannot load %s: %s\n", path, library_error());
        return 3;
    }
    /* Every function of the standard must resolve, not only those this run calls. */
    static const char *const all[] = {
        "fmi2GetTypesPlatform", "fmi2GetVersion", "fmi2SetDebugLogging", "fmi2Instantiate",
        "fmi2FreeInstance", "fmi2SetupExperiment", "fmi2EnterInitializationMode",
        "fmi2ExitInitializationMode", "fmi2Terminate", "fmi2Reset", "fmi2GetReal",
        "fmi2GetInteger", "fmi2GetBoolean", "fmi2GetString", "fmi2SetReal", "fmi2SetInteger",
        "fmi2SetBoolean", "fmi2SetString", "fmi2GetFMUstate", "fmi2SetFMUstate",
        "fmi2FreeFMUstate", "fmi2SerializedFMUstateSize", "fmi2SerializeFMUstate",
        "fmi2DeSerializeFMUstate", "fmi2GetDirectionalDerivative", "fmi2EnterEventMode",
        "fmi2NewDiscreteStates", "fmi2EnterContinuousTimeMode", "fmi2CompletedIntegratorStep",
        "fmi2SetTime", "fmi2SetContinuousStates", "fmi2GetDerivatives",
        "fmi2GetEventIndicators", "fmi2GetContinuousStates", "fmi2GetNominalsOfContinuousStates",
        "fmi2SetRealInputDerivatives", "fmi2GetRealOutputDerivatives", "fmi2DoStep",
        "fmi2CancelStep", "fmi2GetStatus", "fmi2GetRealStatus", "fmi2GetIntegerStatus",
        "fmi2GetBooleanStatus", "fmi2GetStringStatus"};
    for (size_t i = 0; i < sizeof all / sizeof all[0]; i++) need(all[i]);

    fprintf(transcript, "platform %s version %s\n",
            ((TextCall)need("fmi2GetTypesPlatform"))(), ((TextCall)need("fmi2GetVersion"))());
    Instantiate instantiate = (Instantiate)need("fmi2Instantiate");
    FreeInstance free_instance = (FreeInstance)need("fmi2FreeInstance");
    SetupExperiment setup = (SetupExperiment)need("fmi2SetupExperiment");
    ComponentCall enter_init = (ComponentCall)need("fmi2EnterInitializationMode");
    ComponentCall exit_init = (ComponentCall)need("fmi2ExitInitializationMode");
    ComponentCall terminate = (ComponentCall)need("fmi2Terminate");
    DoStep do_step = (DoStep)need("fmi2DoStep");
    RealAccess get_real = (RealAccess)need("fmi2GetReal");
    SetReal set_real = (SetReal)need("fmi2SetReal");

    if (strcmp(mode, "wrong-guid") == 0) {
        fmi2Component c = instantiate("fmu_run", fmi2CoSimulation, "{00000000-0000-0000-0000-000000000000}",
                                      resources, &callbacks, 0, 1);
        fprintf(transcript, "call fmi2Instantiate -> %s\n", c ? "instance" : "NULL");
        if (c) free_instance(c);
        fclose(transcript);
        return 0;
    }

    fmi2Component c = instantiate("fmu_run", fmi2CoSimulation, guid, resources, &callbacks, 0, 1);
    fprintf(transcript, "call fmi2Instantiate -> %s\n", c ? "instance" : "NULL");
    if (!c) {
        fclose(transcript);
        return 4;
    }

    if (strcmp(mode, "nan-step") == 0) {
        /* A message that quotes a '%' must arrive as written, whatever the logger's
         * printf does with it. */
        const fmi2String category[] = {"no%dsuch%s%%category"};
        call("fmi2SetDebugLogging(unknown category)",
             ((SetDebugLogging)need("fmi2SetDebugLogging"))(c, 1, 1, category));
        call("fmi2SetupExperiment", setup(c, 0, 0.0, 0.0, 1, 1.0));
        call("fmi2EnterInitializationMode", enter_init(c));
        call("fmi2ExitInitializationMode", exit_init(c));
        call("fmi2DoStep(NaN step)", do_step(c, 0.0, NAN, 1));
        call("fmi2DoStep(negative step)", do_step(c, 0.0, -1e-3, 1));
        call("fmi2DoStep(wrong time)", do_step(c, 0.5, 1e-3, 1));
        /* The refused calls changed nothing: a good step still works and reads a time. */
        call("fmi2DoStep", do_step(c, 0.0, 1e-3, 1));
        call("fmi2Terminate", terminate(c));
        free_instance(c);
        fclose(transcript);
        return 0;
    }

    if (strcmp(mode, "run") != 0 || argc < 10) {
        fprintf(stderr, "fmu_run: unknown mode or missing arguments for \"%s\"\n", mode);
        return 2;
    }
    double stop = strtod(argv[6], NULL), step = strtod(argv[7], NULL);
    FILE *csv = fopen(argv[8], "wb");
    if (!csv) {
        perror(argv[8]);
        return 2;
    }
    fmi2ValueReference outs[256], ins[64];
    size_t n_out = parse_vrs(argv[9], outs, 256);
    size_t n_in = argc > 10 ? parse_vrs(argv[10], ins, 64) : 0;
    double values[256], inputs[64];

    fprintf(csv, "time");
    for (size_t i = 0; i < n_out; i++) fprintf(csv, ",%u", outs[i]);
    fprintf(csv, "\n");

    int failed = 0;
    fmi2Status s;
#define CHECK(name, expr)                                                                  \
    do {                                                                                   \
        s = (expr);                                                                        \
        if (s > 1) {                                                                       \
            call(name, s);                                                                 \
            failed = 1;                                                                    \
            goto done;                                                                     \
        }                                                                                  \
    } while (0)
    for (int a = 11; a < argc; a++) {
        char type = argv[a][0], *end;
        fmi2ValueReference vr = (fmi2ValueReference)strtoul(argv[a] + 1, &end, 10);
        if (*end != '=' || (type != 'r' && type != 'i' && type != 'b')) {
            fprintf(stderr, "fmu_run: \"%s\" is not TYPE VR=VALUE (TYPE r, i or b)\n", argv[a]);
            return 2;
        }
        if (type == 'r') {
            double v = strtod(end + 1, NULL);
            CHECK("fmi2SetReal", set_real(c, &vr, 1, &v));
        } else {
            /* fmi2Boolean is an int too: one setter type fits both. */
            int v = (int)strtol(end + 1, NULL, 10);
            CHECK(type == 'i' ? "fmi2SetInteger" : "fmi2SetBoolean",
                  ((SetInteger)need(type == 'i' ? "fmi2SetInteger" : "fmi2SetBoolean"))(c, &vr, 1, &v));
        }
    }
    CHECK("fmi2SetupExperiment", setup(c, 0, 0.0, 0.0, 1, stop));
    CHECK("fmi2EnterInitializationMode", enter_init(c));
    CHECK("fmi2ExitInitializationMode", exit_init(c));
    long steps = lround(stop / step);
    for (long k = 0; k <= steps; k++) {
        double t = k * step; /* t = k·h: the master's clock never drifts */
        for (size_t i = 0; i < n_in; i++) inputs[i] = sin((double)(i + 1) * t) / (double)(i + 1);
        if (n_in) CHECK("fmi2SetReal", set_real(c, ins, n_in, inputs));
        CHECK("fmi2GetReal", get_real(c, outs, n_out, values));
        fprintf(csv, "%.17g", t);
        for (size_t i = 0; i < n_out; i++) fprintf(csv, ",%.17g", values[i]);
        fprintf(csv, "\n");
        if (k < steps) CHECK("fmi2DoStep", do_step(c, t, step, 1));
    }
    call("fmi2Terminate", terminate(c));
done:
    free_instance(c);
    fclose(csv);
    fclose(transcript);
    return failed ? 5 : 0;
}
