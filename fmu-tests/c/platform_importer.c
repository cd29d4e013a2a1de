/* A small FMI 2.0 co-simulation importer of the platform tests (test_platforms.py), one
 * source for every platform: built with gcc against binaries/linux64/<id>.so and with
 * x86_64-w64-mingw32-gcc against binaries/win64/<id>.dll (run under Wine), so that both
 * binaries go through the same calls and their outputs can be compared.
 *
 * platform_importer LIBRARY GUID RESOURCE_URI INPUT_VR AMPLITUDE FREQUENCY_HZ OUTPUT_VR...
 *
 * Instantiates the model with the resource URI, then runs 10 s in steps of 1 ms with the
 * input AMPLITUDE*sin(2*pi*FREQUENCY_HZ*t), printing "t y1 y2 ..." (%.17g) every 10 ms. At
 * 5 s it takes the FMU state; after 10 s it sets that state back and runs 5..10 s again,
 * which must give bit-identical outputs (the state get/set round trip). Exit status 0 on
 * success; every failing call is named on stderr. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifdef _WIN32
#include <windows.h>
typedef HMODULE Library;
static Library open_library(const char *path) { return LoadLibraryA(path); }
static void *find_symbol(Library lib, const char *name) { return (void *)GetProcAddress(lib, name); }
static void close_library(Library lib) { FreeLibrary(lib); }
static const char *load_error(void) {
    static char text[64];
    snprintf(text, sizeof text, "LoadLibrary error %lu", (unsigned long)GetLastError());
    return text;
}
#else
#include <dlfcn.h>
typedef void *Library;
static Library open_library(const char *path) { return dlopen(path, RTLD_NOW | RTLD_LOCAL); }
static void *find_symbol(Library lib, const char *name) { return dlsym(lib, name); }
static void close_library(Library lib) { dlclose(lib); }
static const char *load_error(void) { return dlerror(); }
#endif

typedef void *Component;
typedef unsigned int ValueReference;
typedef struct {
    void (*logger)(void *, const char *, int, const char *, const char *, ...);
    void *(*allocate_memory)(size_t, size_t);
    void (*free_memory)(void *);
    void (*step_finished)(void *, int);
    void *environment;
} Callbacks;

typedef Component (*InstantiateFn)(const char *, int, const char *, const char *, const Callbacks *, int, int);
typedef void (*FreeInstanceFn)(Component);
typedef int (*SetupExperimentFn)(Component, int, double, double, int, double);
typedef int (*ModeFn)(Component);
typedef int (*SetRealFn)(Component, const ValueReference *, size_t, const double *);
typedef int (*GetRealFn)(Component, const ValueReference *, size_t, double *);
typedef int (*DoStepFn)(Component, double, double, int);
typedef int (*GetStateFn)(Component, void **);
typedef int (*SetStateFn)(Component, void *);
typedef int (*FreeStateFn)(Component, void **);

enum { STEPS = 10000, HALF = 5000, PRINT_EVERY = 10, MAX_OUTPUTS = 64 };
static const double STEP_S = 1e-3;
static const double PI = 3.14159265358979323846;

static void logger(void *env, const char *name, int status, const char *category, const char *message, ...) {
    char text[2048];
    va_list args;
    va_start(args, message);
    vsnprintf(text, sizeof text, message, args);
    va_end(args);
    (void)env;
    if (status >= 2) fprintf(stderr, "[%s %s status %d] %s\n", name, category, status, text);
}

#define LOAD(type, name)                                                   \
    type name = (type)find_symbol(lib, "fmi2" #name);                      \
    if (!name) {                                                           \
        fprintf(stderr, "the library does not export fmi2" #name "\n");    \
        return 2;                                                          \
    }
#define CHECK(call)                                                                   \
    do {                                                                              \
        int status_ = (call);                                                         \
        if (status_ != 0) {                                                           \
            fprintf(stderr, "%s returned %d (line %d)\n", #call, status_, __LINE__);  \
            return 3;                                                                 \
        }                                                                             \
    } while (0)

int main(int argc, char **argv) {
    if (argc < 8 || argc - 7 > MAX_OUTPUTS) {
        fprintf(stderr, "usage: %s LIBRARY GUID RESOURCE_URI INPUT_VR AMPLITUDE FREQUENCY_HZ OUTPUT_VR...\n", argv[0]);
        return 1;
    }
    Library lib = open_library(argv[1]);
    if (!lib) {
        fprintf(stderr, "cannot load %s: %s\n", argv[1], load_error());
        return 2;
    }
    LOAD(InstantiateFn, Instantiate) LOAD(FreeInstanceFn, FreeInstance) LOAD(SetupExperimentFn, SetupExperiment)
    LOAD(ModeFn, EnterInitializationMode) LOAD(ModeFn, ExitInitializationMode) LOAD(ModeFn, Terminate)
    LOAD(SetRealFn, SetReal) LOAD(GetRealFn, GetReal) LOAD(DoStepFn, DoStep)
    LOAD(GetStateFn, GetFMUstate) LOAD(SetStateFn, SetFMUstate) LOAD(FreeStateFn, FreeFMUstate)

    ValueReference input = (ValueReference)strtoul(argv[4], NULL, 10);
    double amplitude = atof(argv[5]), frequency_hz = atof(argv[6]);
    size_t n = (size_t)(argc - 7);
    ValueReference outputs[MAX_OUTPUTS];
    for (size_t i = 0; i < n; i++) outputs[i] = (ValueReference)strtoul(argv[7 + i], NULL, 10);

    Callbacks callbacks = {logger, calloc, free, NULL, NULL};
    Component c = Instantiate("platform", 1, argv[2], argv[3], &callbacks, 0, 0);
    if (!c) {
        fprintf(stderr, "fmi2Instantiate failed (GUID %s, resources %s)\n", argv[2], argv[3]);
        return 4;
    }
    CHECK(SetupExperiment(c, 0, 0.0, 0.0, 1, STEPS * STEP_S));
    CHECK(EnterInitializationMode(c));
    CHECK(ExitInitializationMode(c));

    void *state = NULL;
    double y[MAX_OUTPUTS], first_pass_end[MAX_OUTPUTS];
    for (int pass = 0; pass < 2; pass++) {
        for (int k = pass == 0 ? 0 : HALF; k < STEPS; k++) {
            double t = k * STEP_S;
            if (pass == 0 && k == HALF) CHECK(GetFMUstate(c, &state));
            double u = amplitude * sin(2.0 * PI * frequency_hz * t);
            CHECK(SetReal(c, &input, 1, &u));
            CHECK(DoStep(c, t, STEP_S, 1));
            if (pass == 0 && (k + 1) % PRINT_EVERY == 0) {
                CHECK(GetReal(c, outputs, n, y));
                printf("%.17g", (k + 1) * STEP_S);
                for (size_t i = 0; i < n; i++) printf(" %.17g", y[i]);
                printf("\n");
            }
        }
        CHECK(GetReal(c, outputs, n, pass == 0 ? first_pass_end : y));
        if (pass == 0) CHECK(SetFMUstate(c, state));
    }
    for (size_t i = 0; i < n; i++) {
        if (y[i] != first_pass_end[i]) {
            fprintf(stderr, "state round trip: output %u is %.17g after set state, %.17g before\n", outputs[i], y[i],
                    first_pass_end[i]);
            return 5;
        }
    }
    CHECK(FreeFMUstate(c, &state));
    CHECK(Terminate(c));
    FreeInstance(c);
    close_library(lib);
    fprintf(stderr, "state round trip: equal\n");
    return 0;
}
