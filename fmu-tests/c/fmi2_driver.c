/* An FMI 2.0 co-simulation importer in plain C, for running a packaged FMU binary under
 * valgrind memcheck without an interpreter around it (fmu-tests/test_valgrind.py).
 *
 *   fmi2_driver BINARY.so SPEC
 *
 * SPEC is a text file written by the test from the FMU's modelDescription.xml:
 *   guid <GUID>
 *   resources <fmuResourceLocation URI>
 *   steps <number of communication steps>
 *   step <communication step size in s>
 *   <kind> <valueReference> <causality> <variability> <start> [<amplitude>]
 *     kind: R (Real), I (Integer or Enumeration), B (Boolean), S (String: the start value
 *     is the rest of the line after the variability)
 *     amplitude: of the sine driving a Real input around its start value
 *
 * It loads the binary with dlopen and runs the whole API on one model: instantiate with
 * the resource URI, set every parameter of every kind, setup/enter/exit initialization,
 * get every variable of every kind, doStep with input derivatives, FMU state
 * get/set/serialize/deserialize (the replay from a restored state must give the same
 * outputs bit for bit), tunable parameters between steps, calls that must be refused,
 * terminate, reset, a second life cycle, two instances at once, free. Any deviation exits
 * non-zero with the line of the check; "driver done" on stdout means every check passed.
 */
#include <dlfcn.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef void *Component;
typedef struct {
    void (*logger)(void *, const char *, int, const char *, const char *, ...);
    void *(*allocate)(size_t, size_t);
    void (*free_)(void *);
    void *step_finished, *environment;
} Callbacks;

enum { OK = 0, WARNING = 1, DISCARD = 2, ERROR = 3, FATAL = 4 };

/* ---- the variables of the model, read from SPEC ---- */

#define MAX_VARIABLES 512
typedef struct {
    char kind;                 /* R, I, B, S */
    unsigned vr;
    char causality[24], variability[16];
    double start, amplitude;   /* R, I, B (as number) */
    char text[512];            /* S start value */
} Variable;

static Variable variables[MAX_VARIABLES];
static int variable_count;
static char guid[128], resources[4096];
static int steps = 1000;
static double step_size = 1e-3;

static int logged_errors;

static void logger(void *environment, const char *name, int status, const char *category, const char *format, ...) {
    char message[4096];
    va_list arguments;
    va_start(arguments, format);
    vsnprintf(message, sizeof message, format, arguments);
    va_end(arguments);
    (void)environment;
    if (status >= ERROR) {
        logged_errors++;
        fprintf(stderr, "[%s %s] %s\n", name ? name : "?", category ? category : "?", message);
    }
}

static int read_spec(const char *path) {
    FILE *file = fopen(path, "r");
    if (!file) { perror(path); return 0; }
    char line[8192];
    while (fgets(line, sizeof line, file)) {
        line[strcspn(line, "\n")] = 0;
        if (sscanf(line, "guid %127s", guid) == 1) continue;
        if (sscanf(line, "resources %4095s", resources) == 1) continue;
        if (sscanf(line, "steps %d", &steps) == 1) continue;
        if (sscanf(line, "step %lf", &step_size) == 1) continue;
        if (variable_count == MAX_VARIABLES) { fprintf(stderr, "more than %d variables\n", MAX_VARIABLES); return 0; }
        Variable *v = &variables[variable_count];
        int used = 0;
        if (sscanf(line, "%c %u %23s %15s %n", &v->kind, &v->vr, v->causality, v->variability, &used) < 4) {
            fprintf(stderr, "cannot read spec line: %s\n", line);
            return 0;
        }
        if (v->kind == 'S') {
            snprintf(v->text, sizeof v->text, "%s", line + used);
        } else if (sscanf(line + used, "%lf %lf", &v->start, &v->amplitude) < 1) {
            fprintf(stderr, "no start value: %s\n", line);
            return 0;
        }
        variable_count++;
    }
    fclose(file);
    return guid[0] && resources[0] && variable_count > 0;
}

static int is(const Variable *v, const char *causality) { return strcmp(v->causality, causality) == 0; }
static int settable_before_init(const Variable *v) {
    return (is(v, "parameter") || is(v, "input")) && strcmp(v->variability, "constant") != 0;
}

/* value references of one kind, optionally of one causality */
static size_t select_vrs(char kind, const char *causality, unsigned *vrs, const Variable **chosen) {
    size_t n = 0;
    for (int i = 0; i < variable_count; i++) {
        const Variable *v = &variables[i];
        if (v->kind == kind && (!causality || is(v, causality))) {
            if (chosen) chosen[n] = v;
            vrs[n++] = v->vr;
        }
    }
    return n;
}

/* ---- the FMI functions ---- */

typedef struct {
    const char *(*GetTypesPlatform)(void);
    const char *(*GetVersion)(void);
    Component (*Instantiate)(const char *, int, const char *, const char *, const Callbacks *, int, int);
    void (*FreeInstance)(Component);
    int (*SetDebugLogging)(Component, int, size_t, const char *const *);
    int (*SetupExperiment)(Component, int, double, double, int, double);
    int (*EnterInitializationMode)(Component);
    int (*ExitInitializationMode)(Component);
    int (*Terminate)(Component);
    int (*Reset)(Component);
    int (*GetReal)(Component, const unsigned *, size_t, double *);
    int (*GetInteger)(Component, const unsigned *, size_t, int *);
    int (*GetBoolean)(Component, const unsigned *, size_t, int *);
    int (*GetString)(Component, const unsigned *, size_t, const char **);
    int (*SetReal)(Component, const unsigned *, size_t, const double *);
    int (*SetInteger)(Component, const unsigned *, size_t, const int *);
    int (*SetBoolean)(Component, const unsigned *, size_t, const int *);
    int (*SetString)(Component, const unsigned *, size_t, const char *const *);
    int (*GetFMUstate)(Component, void **);
    int (*SetFMUstate)(Component, void *);
    int (*FreeFMUstate)(Component, void **);
    int (*SerializedFMUstateSize)(Component, void *, size_t *);
    int (*SerializeFMUstate)(Component, void *, char *, size_t);
    int (*DeSerializeFMUstate)(Component, const char *, size_t, void **);
    int (*GetDirectionalDerivative)(Component, const unsigned *, size_t, const unsigned *, size_t, const double *, double *);
    int (*SetRealInputDerivatives)(Component, const unsigned *, size_t, const int *, const double *);
    int (*GetRealOutputDerivatives)(Component, const unsigned *, size_t, const int *, double *);
    int (*DoStep)(Component, double, double, int);
    int (*CancelStep)(Component);
    int (*GetStatus)(Component, int, int *);
    int (*GetRealStatus)(Component, int, double *);
} Api;

static Api fmi;

#define FAIL(...) do { fprintf(stderr, "check failed (line %d): ", __LINE__); fprintf(stderr, __VA_ARGS__); fputc('\n', stderr); return 0; } while (0)
#define EXPECT_OK(call) do { int status_ = (call); if (status_ != OK) FAIL("%s returned %d", #call, status_); } while (0)
/* a call the FMU must refuse (fmi2Error or fmi2Discard); afterwards the instance is put
 * back into the state `restore` (an FMU state saved while stepping) */
#define EXPECT_REFUSED(c, restore, call) do { \
        int status_ = (call); \
        if (status_ != ERROR && status_ != DISCARD) FAIL("%s was not refused (returned %d)", #call, status_); \
        EXPECT_OK(fmi.SetFMUstate(c, restore)); \
    } while (0)

static int load(void *library) {
    struct { const char *name; void **slot; } table[] = {
#define ENTRY(name) { "fmi2" #name, (void **)&fmi.name }
        ENTRY(GetTypesPlatform), ENTRY(GetVersion), ENTRY(Instantiate), ENTRY(FreeInstance), ENTRY(SetDebugLogging),
        ENTRY(SetupExperiment), ENTRY(EnterInitializationMode), ENTRY(ExitInitializationMode), ENTRY(Terminate),
        ENTRY(Reset), ENTRY(GetReal), ENTRY(GetInteger), ENTRY(GetBoolean), ENTRY(GetString), ENTRY(SetReal),
        ENTRY(SetInteger), ENTRY(SetBoolean), ENTRY(SetString), ENTRY(GetFMUstate), ENTRY(SetFMUstate),
        ENTRY(FreeFMUstate), ENTRY(SerializedFMUstateSize), ENTRY(SerializeFMUstate), ENTRY(DeSerializeFMUstate),
        ENTRY(GetDirectionalDerivative), ENTRY(SetRealInputDerivatives), ENTRY(GetRealOutputDerivatives),
        ENTRY(DoStep), ENTRY(CancelStep), ENTRY(GetStatus), ENTRY(GetRealStatus),
#undef ENTRY
    };
    for (size_t i = 0; i < sizeof table / sizeof table[0]; i++) {
        *table[i].slot = dlsym(library, table[i].name);
        if (!*table[i].slot) { fprintf(stderr, "the binary does not export %s\n", table[i].name); return 0; }
    }
    return 1;
}

/* ---- the checks ---- */

static unsigned vrs[MAX_VARIABLES];
static const Variable *chosen[MAX_VARIABLES];

/* set every parameter (and input) of every kind to its start value, one call per kind (a
 * change of tunable parameters rebuilds the model once per call) */
static int set_start_values(Component c, int only_tunable) {
    static unsigned set_vrs[4][MAX_VARIABLES];
    static double reals[MAX_VARIABLES];
    static int integers[MAX_VARIABLES], booleans[MAX_VARIABLES];
    static const char *strings[MAX_VARIABLES];
    size_t n[4] = {0, 0, 0, 0};
    for (int i = 0; i < variable_count; i++) {
        const Variable *v = &variables[i];
        if (!settable_before_init(v)) continue;
        if (only_tunable && strcmp(v->variability, "tunable") != 0) continue;
        switch (v->kind) {
        case 'R': reals[n[0]] = v->start; set_vrs[0][n[0]++] = v->vr; break;
        case 'I': integers[n[1]] = (int)v->start; set_vrs[1][n[1]++] = v->vr; break;
        case 'B': booleans[n[2]] = (int)v->start; set_vrs[2][n[2]++] = v->vr; break;
        case 'S': strings[n[3]] = v->text; set_vrs[3][n[3]++] = v->vr; break;
        }
    }
    EXPECT_OK(fmi.SetReal(c, set_vrs[0], n[0], reals));
    EXPECT_OK(fmi.SetInteger(c, set_vrs[1], n[1], integers));
    EXPECT_OK(fmi.SetBoolean(c, set_vrs[2], n[2], booleans));
    EXPECT_OK(fmi.SetString(c, set_vrs[3], n[3], strings));
    return 1;
}

/* get every variable of every kind; Reals must be finite, parameters read back as set */
static int get_all(Component c) {
    static double reals[MAX_VARIABLES];
    static int integers[MAX_VARIABLES], booleans[MAX_VARIABLES];
    static const char *strings[MAX_VARIABLES];
    size_t n = select_vrs('R', NULL, vrs, chosen);
    EXPECT_OK(fmi.GetReal(c, vrs, n, reals));
    for (size_t i = 0; i < n; i++)
        if (!isfinite(reals[i])) FAIL("Real %u is %g", vrs[i], reals[i]);
    n = select_vrs('I', NULL, vrs, chosen);
    EXPECT_OK(fmi.GetInteger(c, vrs, n, integers));
    for (size_t i = 0; i < n; i++)
        if (is(chosen[i], "parameter") && integers[i] != (int)chosen[i]->start)
            FAIL("Integer %u reads %d, was set to %d", vrs[i], integers[i], (int)chosen[i]->start);
    n = select_vrs('B', NULL, vrs, chosen);
    EXPECT_OK(fmi.GetBoolean(c, vrs, n, booleans));
    n = select_vrs('S', NULL, vrs, chosen);
    EXPECT_OK(fmi.GetString(c, vrs, n, strings));
    for (size_t i = 0; i < n; i++)
        if (!strings[i]) FAIL("String %u reads NULL", vrs[i]);
    return 1;
}

static double input_at(const Variable *v, double t) { return v->start + v->amplitude * sin(2 * M_PI * 3.0 * t); }
static double input_rate_at(const Variable *v, double t) { return v->amplitude * 2 * M_PI * 3.0 * cos(2 * M_PI * 3.0 * t); }

/* steps first..last-1 with sine inputs and their derivatives; the Real outputs after the
 * last step in `outputs` */
static int simulate(Component c, int first, int last, double *outputs) {
    static unsigned inputs[MAX_VARIABLES], output_vrs[MAX_VARIABLES];
    static const Variable *input_variables[MAX_VARIABLES];
    static double u[MAX_VARIABLES], du[MAX_VARIABLES];
    static int orders[MAX_VARIABLES];
    size_t n_in = select_vrs('R', "input", inputs, input_variables);
    size_t n_out = select_vrs('R', "output", output_vrs, NULL);
    for (int k = first; k < last; k++) {
        double t = k * step_size;
        for (size_t i = 0; i < n_in; i++) {
            u[i] = input_at(input_variables[i], t);
            du[i] = input_rate_at(input_variables[i], t);
            orders[i] = 1;
        }
        EXPECT_OK(fmi.SetReal(c, inputs, n_in, u));
        if (k % 2 == 0) EXPECT_OK(fmi.SetRealInputDerivatives(c, inputs, n_in, orders, du));
        EXPECT_OK(fmi.DoStep(c, t, step_size, 1));
        EXPECT_OK(fmi.GetReal(c, output_vrs, n_out, outputs));
        for (size_t i = 0; i < n_out; i++)
            if (!isfinite(outputs[i])) FAIL("output %u is %g after step %d", output_vrs[i], outputs[i], k);
        if (k % 250 == 0 && !get_all(c)) return 0;
    }
    return 1;
}

static int initialize(Component c) {
    if (!set_start_values(c, 0)) return 0;
    EXPECT_OK(fmi.SetupExperiment(c, 1, 1e-6, 0.0, 1, steps * step_size));
    EXPECT_OK(fmi.EnterInitializationMode(c));
    if (!get_all(c)) return 0;
    EXPECT_OK(fmi.ExitInitializationMode(c));
    return get_all(c);
}

/* serialize `state`, deserialize it; truncated and corrupted bytes must not crash */
static int serialize_round_trip(Component c, void *state, void **copy) {
    size_t size = 0;
    EXPECT_OK(fmi.SerializedFMUstateSize(c, state, &size));
    if (size == 0) FAIL("serialized FMU state of 0 bytes");
    char *bytes = malloc(size);
    EXPECT_OK(fmi.SerializeFMUstate(c, state, bytes, size));
    EXPECT_OK(fmi.DeSerializeFMUstate(c, bytes, size, copy));
    void *refused = NULL;
    if (fmi.DeSerializeFMUstate(c, bytes, size / 2, &refused) == OK) FAIL("truncated FMU state accepted");
    if (fmi.SerializeFMUstate(c, state, bytes, size - 1) == OK) FAIL("serialization into a short buffer accepted");
    bytes[size / 2] ^= 0x5a; /* corrupted: refused or accepted, never a crash */
    void *corrupted = NULL;
    if (fmi.DeSerializeFMUstate(c, bytes, size, &corrupted) == OK) EXPECT_OK(fmi.FreeFMUstate(c, &corrupted));
    free(bytes);
    return 1;
}

/* calls the standard forbids or whose arguments are wrong; `restore` brings the instance
 * back to a stepping state after each */
static int refused_calls(Component c, void *restore) {
    unsigned unknown = 0x7fffff00u;
    double x = 0.0, nan = NAN;
    int integer = 0;
    size_t n_real = select_vrs('R', NULL, vrs, chosen);
    EXPECT_REFUSED(c, restore, fmi.GetReal(c, &unknown, 1, &x));
    EXPECT_REFUSED(c, restore, fmi.GetReal(c, NULL, 1, &x));
    EXPECT_REFUSED(c, restore, fmi.GetReal(c, vrs, 1, NULL));
    EXPECT_REFUSED(c, restore, fmi.GetInteger(c, vrs, 1, &integer)); /* a Real read as Integer */
    EXPECT_REFUSED(c, restore, fmi.DoStep(c, 0.0, -1.0, 1));
    EXPECT_REFUSED(c, restore, fmi.DoStep(c, 0.0, nan, 1));
    EXPECT_REFUSED(c, restore, fmi.EnterInitializationMode(c));
    EXPECT_REFUSED(c, restore, fmi.SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0));
    EXPECT_REFUSED(c, restore, fmi.CancelStep(c));
    EXPECT_REFUSED(c, restore, fmi.GetDirectionalDerivative(c, vrs, 1, vrs, 1, &x, &x));
    EXPECT_REFUSED(c, restore, fmi.SetFMUstate(c, NULL));
    EXPECT_REFUSED(c, restore, fmi.SetFMUstate(c, (void *)&x)); /* not a state of this library */
    /* the first input, output and fixed parameter (each restore rebuilds the model) */
    int input_done = 0, output_done = 0, fixed_done = 0;
    for (size_t i = 0; i < n_real; i++) {
        const Variable *v = chosen[i];
        if (is(v, "input") && !input_done++) EXPECT_REFUSED(c, restore, fmi.SetReal(c, &v->vr, 1, &nan));
        else if (is(v, "output") && !output_done++) EXPECT_REFUSED(c, restore, fmi.SetReal(c, &v->vr, 1, &x));
        else if (is(v, "parameter") && strcmp(v->variability, "fixed") == 0 && !fixed_done++)
            EXPECT_REFUSED(c, restore, fmi.SetReal(c, &v->vr, 1, &v->start));
    }
    if (fmi.GetReal(NULL, vrs, 1, &x) == OK) FAIL("GetReal on a NULL instance accepted");
    return 1;
}

/* one whole life cycle on a fresh instance */
static int life_cycle(const char *name, int logging_on) {
    static double at_end[MAX_VARIABLES], replayed[MAX_VARIABLES];
    Callbacks callbacks = { logger, calloc, free, NULL, NULL };
    Component c = fmi.Instantiate(name, 1, guid, resources, &callbacks, 0, logging_on);
    if (!c) FAIL("fmi2Instantiate(%s) returned NULL", resources);
    EXPECT_OK(fmi.SetDebugLogging(c, logging_on, 0, NULL));
    if (fmi.DoStep(c, 0.0, step_size, 1) == OK) FAIL("doStep before initialization accepted");
    EXPECT_OK(fmi.Reset(c));
    if (!initialize(c)) return 0;

    void *half = NULL, *copy = NULL;
    int middle = steps / 2;
    if (!simulate(c, 0, middle, at_end)) return 0;
    EXPECT_OK(fmi.GetFMUstate(c, &half));
    if (!set_start_values(c, 1)) return 0; /* tunable parameters between steps */
    if (!simulate(c, middle, steps, at_end)) return 0;
    int status = -1;
    EXPECT_OK(fmi.GetStatus(c, 0 /* fmi2DoStepStatus */, &status));

    if (!serialize_round_trip(c, half, &copy)) return 0;
    EXPECT_OK(fmi.SetFMUstate(c, copy));
    if (!set_start_values(c, 1)) return 0;
    if (!simulate(c, middle, steps, replayed)) return 0;
    size_t n_out = select_vrs('R', "output", vrs, NULL);
    if (memcmp(at_end, replayed, n_out * sizeof(double)) != 0) FAIL("replay from the deserialized state differs");

    if (!refused_calls(c, half)) return 0;
    EXPECT_OK(fmi.Terminate(c));
    if (!get_all(c)) return 0;
    EXPECT_OK(fmi.Reset(c));
    if (!initialize(c) || !simulate(c, 0, 10, at_end)) return 0;
    EXPECT_OK(fmi.FreeFMUstate(c, &half));
    EXPECT_OK(fmi.FreeFMUstate(c, &copy));
    if (half || copy) FAIL("fmi2FreeFMUstate left the pointer set");
    EXPECT_OK(fmi.Terminate(c));
    fmi.FreeInstance(c);
    return 1;
}

static int refused_instantiations(void) {
    Callbacks callbacks = { logger, calloc, free, NULL, NULL };
    if (fmi.Instantiate("bad guid", 1, "{00000000-0000-0000-0000-000000000000}", resources, &callbacks, 0, 0))
        FAIL("unknown GUID accepted");
    if (fmi.Instantiate(NULL, 1, guid, resources, &callbacks, 0, 0)) FAIL("NULL instance name accepted");
    if (fmi.Instantiate("model exchange", 0, guid, resources, &callbacks, 0, 0)) FAIL("model exchange accepted");
    return 1;
}

/* two instances stepped in turn, freed in the order they were created */
static int two_instances(void) {
    static double outputs[MAX_VARIABLES];
    Callbacks callbacks = { logger, calloc, free, NULL, NULL };
    Component a = fmi.Instantiate("a", 1, guid, resources, &callbacks, 0, 0);
    Component b = fmi.Instantiate("b", 1, guid, resources, &callbacks, 0, 0);
    if (!a || !b) FAIL("second instance refused");
    if (!initialize(a) || !initialize(b)) return 0;
    for (int k = 0; k < 20; k += 10)
        if (!simulate(a, k, k + 10, outputs) || !simulate(b, k, k + 10, outputs)) return 0;
    fmi.FreeInstance(a);
    fmi.FreeInstance(b);
    return 1;
}

int main(int argc, char **argv) {
    if (argc != 3) { fprintf(stderr, "usage: %s BINARY.so SPEC\n", argv[0]); return 1; }
    if (!read_spec(argv[2])) { fprintf(stderr, "unusable spec %s\n", argv[2]); return 1; }
    void *library = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!library) { fprintf(stderr, "%s\n", dlerror()); return 2; }
    if (!load(library)) return 2;
    if (strcmp(fmi.GetVersion(), "2.0") != 0 || strcmp(fmi.GetTypesPlatform(), "default") != 0) {
        fprintf(stderr, "version %s, types platform %s\n", fmi.GetVersion(), fmi.GetTypesPlatform());
        return 3;
    }
    if (!life_cycle("logging", 1) || !life_cycle("quiet", 0) || !refused_instantiations() || !two_instances()) return 4;
    if (dlclose(library) != 0) { fprintf(stderr, "dlclose: %s\n", dlerror()); return 5; }
    printf("driver done: %d variables, %d steps, %d refusals logged\n", variable_count, steps, logged_errors);
    return 0;
}
