/*
 * A minimal C importer of an FMI 3.0 Co-Simulation FMU of this project: the sequence a C master
 * runs, on the shipped library (linux64 natively and under valgrind, win64 under wine).
 *
 *   fmi3_loader <path/to/library> <resource-path> <instantiationToken> <vr_altitude>
 *
 * It dlopens the library, resolves every function of FMI 3.0's fmi3Functions.h (a missing one
 * is a failure), instantiates with a logger that prints, initializes, steps 1 s,
 * saves and restores the FMU state and checks that the restored run repeats the first bit for
 * bit, terminates and frees. Exit status 0 only if everything succeeded.
 *
 * The types below are written from the FMI 3.0 standard (Modelica Association, "Functional
 * Mock-up Interface Specification", version 3.0, 2022: fmi3FunctionTypes.h).
 *
 * Build: cc -std=c11 -Wall -Wextra -Werror tests/c/fmi3_loader.c -ldl -o fmi3_loader
 */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef enum { fmi3OK, fmi3Warning, fmi3Discard, fmi3Error, fmi3Fatal } fmi3Status;
typedef void *fmi3Instance;
typedef void *fmi3FMUState;
typedef uint32_t fmi3ValueReference;
typedef void (*LogT)(void *, fmi3Status, const char *, const char *);
typedef fmi3Instance (*InstantiateT)(const char *, const char *, const char *, bool, bool, bool,
                                     bool, const fmi3ValueReference *, size_t, void *, LogT,
                                     void *);
typedef fmi3Status (*EnterInitT)(fmi3Instance, bool, double, double, bool, double);
typedef fmi3Status (*InstanceT)(fmi3Instance);
typedef void (*FreeT)(fmi3Instance);
typedef fmi3Status (*GetFloat64T)(fmi3Instance, const fmi3ValueReference *, size_t, double *,
                                  size_t);
typedef fmi3Status (*DoStepT)(fmi3Instance, double, double, bool, bool *, bool *, bool *,
                              double *);
typedef fmi3Status (*StateT)(fmi3Instance, fmi3FMUState *);
typedef fmi3Status (*SetStateT)(fmi3Instance, fmi3FMUState);

/* fmi3Functions.h: the common functions and those of Co-Simulation. */
static const char *const NAMES[] = {
    "fmi3GetVersion", "fmi3SetDebugLogging", "fmi3InstantiateModelExchange",
    "fmi3InstantiateCoSimulation", "fmi3InstantiateScheduledExecution", "fmi3FreeInstance",
    "fmi3EnterInitializationMode", "fmi3ExitInitializationMode", "fmi3EnterEventMode",
    "fmi3Terminate", "fmi3Reset", "fmi3GetFloat32", "fmi3GetFloat64", "fmi3GetInt8",
    "fmi3GetUInt8", "fmi3GetInt16", "fmi3GetUInt16", "fmi3GetInt32", "fmi3GetUInt32",
    "fmi3GetInt64", "fmi3GetUInt64", "fmi3GetBoolean", "fmi3GetString", "fmi3GetBinary",
    "fmi3GetClock", "fmi3SetFloat32", "fmi3SetFloat64", "fmi3SetInt8", "fmi3SetUInt8",
    "fmi3SetInt16", "fmi3SetUInt16", "fmi3SetInt32", "fmi3SetUInt32", "fmi3SetInt64",
    "fmi3SetUInt64", "fmi3SetBoolean", "fmi3SetString", "fmi3SetBinary", "fmi3SetClock",
    "fmi3GetNumberOfVariableDependencies", "fmi3GetVariableDependencies", "fmi3GetFMUState",
    "fmi3SetFMUState", "fmi3FreeFMUState", "fmi3SerializedFMUStateSize",
    "fmi3SerializeFMUState", "fmi3DeserializeFMUState", "fmi3GetDirectionalDerivative",
    "fmi3GetAdjointDerivative", "fmi3EnterConfigurationMode", "fmi3ExitConfigurationMode",
    "fmi3GetIntervalDecimal", "fmi3GetIntervalFraction", "fmi3GetShiftDecimal",
    "fmi3GetShiftFraction", "fmi3SetIntervalDecimal", "fmi3SetIntervalFraction",
    "fmi3SetShiftDecimal", "fmi3SetShiftFraction", "fmi3EvaluateDiscreteStates",
    "fmi3UpdateDiscreteStates", "fmi3EnterStepMode", "fmi3GetOutputDerivatives", "fmi3DoStep",
    /* Model Exchange's and Scheduled Execution's, which importers resolve too (they answer
     * fmi3Error: not provided). */
    "fmi3EnterContinuousTimeMode", "fmi3CompletedIntegratorStep", "fmi3SetTime",
    "fmi3SetContinuousStates", "fmi3GetContinuousStateDerivatives", "fmi3GetEventIndicators",
    "fmi3GetContinuousStates", "fmi3GetNominalsOfContinuousStates",
    "fmi3GetNumberOfEventIndicators", "fmi3GetNumberOfContinuousStates",
    "fmi3ActivateModelPartition",
};

/* The function `name` of the library as a function pointer of type T (POSIX idiom, valid in
 * ISO C with -pedantic). */
#define FN(T, name) (*(T *)fn_slot(lib, name))
static void *fn_slots[64];
static int fn_count = 0;
static void *fn_slot(void *lib, const char *name) {
    void **slot = &fn_slots[fn_count++ % 64];
    *slot = dlsym(lib, name);
    return slot;
}

static void logger(void *env, fmi3Status status, const char *category, const char *message) {
    (void)env;
    fprintf(stderr, "[%d %s] %s\n", (int)status, category ? category : "", message ? message : "");
}

static int fail(const char *what) {
    fprintf(stderr, "fmi3 loader: FAILED: %s\n", what);
    return 1;
}

static bool step(void *lib, fmi3Instance c, double *t, int n, double h) {
    DoStepT do_step = FN(DoStepT, "fmi3DoStep");
    for (int k = 0; k < n; k++) {
        bool event, terminate, early;
        double last;
        if (do_step(c, *t, h, false, &event, &terminate, &early, &last) != fmi3OK || event ||
            terminate || early || last != *t + h)
            return false;
        *t = last;
    }
    return true;
}

int main(int argc, char **argv) {
    if (argc != 5) return fail("usage: fmi3_loader <library> <resources> <token> <vr_altitude>");
    void *lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!lib) return fail(dlerror());
    size_t n = sizeof NAMES / sizeof NAMES[0];
    for (size_t i = 0; i < n; i++)
        if (!dlsym(lib, NAMES[i])) return fail(NAMES[i]);
    printf("resolved %zu fmi3 functions\n", n);
    fmi3ValueReference vr = (fmi3ValueReference)strtoul(argv[4], NULL, 10);
    fmi3Instance c = FN(InstantiateT, "fmi3InstantiateCoSimulation")(
        "loader", argv[3], argv[2], false, false, false, false, NULL, 0, NULL, logger, NULL);
    if (!c) return fail("fmi3InstantiateCoSimulation");
    if (FN(EnterInitT, "fmi3EnterInitializationMode")(c, false, 0, 0, false, 0) != fmi3OK ||
        FN(InstanceT, "fmi3ExitInitializationMode")(c) != fmi3OK)
        return fail("initialization");
    double t = 0, a0, a1, a2;
    GetFloat64T get = FN(GetFloat64T, "fmi3GetFloat64");
    if (get(c, &vr, 1, &a0, 1) != fmi3OK || !step(lib, c, &t, 50, 0.01)) return fail("first steps");
    fmi3FMUState s = NULL;
    if (FN(StateT, "fmi3GetFMUState")(c, &s) != fmi3OK) return fail("fmi3GetFMUState");
    double t_saved = t;
    if (!step(lib, c, &t, 50, 0.01) || get(c, &vr, 1, &a1, 1) != fmi3OK) return fail("steps");
    if (FN(SetStateT, "fmi3SetFMUState")(c, s) != fmi3OK) return fail("fmi3SetFMUState");
    t = t_saved;
    if (!step(lib, c, &t, 50, 0.01) || get(c, &vr, 1, &a2, 1) != fmi3OK) return fail("replay");
    if (memcmp(&a1, &a2, sizeof a1) != 0) return fail("the restored run differs");
    if (FN(StateT, "fmi3FreeFMUState")(c, &s) != fmi3OK || s != NULL)
        return fail("fmi3FreeFMUState");
    if (FN(InstanceT, "fmi3Terminate")(c) != fmi3OK) return fail("fmi3Terminate");
    FN(FreeT, "fmi3FreeInstance")(c);
    printf("altitude %.6f m at t = 0, %.6f m at t = %.2f s\n", a0, a2, t);
    printf("fmi3 loader: OK\n");
    dlclose(lib);
    return 0;
}
