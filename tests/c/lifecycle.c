/* The whole FMI 2.0 Co-Simulation life cycle with FMU states, for valgrind (tests/fmu/valgrind.rs):
 * dlopen the FMU's shared library, instantiate, set parameters and inputs, initialise, step,
 * get/serialize/deserialize/set/free FMU states (two are left for fmi2FreeInstance to free),
 * an illegal call and a refused value, terminate, reset, step again, free.
 * Usage: lifecycle <library.so> <resource URI> <GUID>; exit status 0 when every call returned
 * the expected status. */
#include <dlfcn.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef void *fmi2Component;
typedef void *fmi2FMUstate;
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Integer;
typedef int fmi2Boolean;
typedef char fmi2Byte;
typedef const char *fmi2String;
typedef enum { fmi2OK, fmi2Warning, fmi2Discard, fmi2Error, fmi2Fatal, fmi2Pending } fmi2Status;
typedef struct {
    void (*logger)(void *, fmi2String, fmi2Status, fmi2String, fmi2String, ...);
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(void *, fmi2Status);
    void *componentEnvironment;
} fmi2CallbackFunctions;

static int messages = 0;

static void logger(void *env, fmi2String name, fmi2Status status, fmi2String category,
                   fmi2String message, ...) {
    (void)env;
    char text[2048];
    va_list ap;
    va_start(ap, message);
    vsnprintf(text, sizeof text, message, ap);
    va_end(ap);
    messages++;
    fprintf(stderr, "[%s] %s (%d): %s\n", name, category, (int)status, text);
}

static void *library;
static void *symbol(const char *name) {
    void *f = dlsym(library, name);
    if (!f) {
        fprintf(stderr, "missing symbol %s\n", name);
        exit(2);
    }
    return f;
}

static int failures = 0;
static void expect(const char *what, fmi2Status got, fmi2Status wanted) {
    if (got != wanted) {
        fprintf(stderr, "FAILED: %s returned %d, expected %d\n", what, (int)got, (int)wanted);
        failures++;
    }
}

int main(int argc, char **argv) {
    if (argc != 4) {
        fprintf(stderr, "usage: %s library.so resource-uri guid\n", argv[0]);
        return 2;
    }
    library = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!library) {
        fprintf(stderr, "dlopen: %s\n", dlerror());
        return 2;
    }
    fmi2Component (*instantiate)(fmi2String, int, fmi2String, fmi2String, const fmi2CallbackFunctions *,
                                 fmi2Boolean, fmi2Boolean) = symbol("fmi2Instantiate");
    void (*free_instance)(fmi2Component) = symbol("fmi2FreeInstance");
    fmi2Status (*setup)(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean, fmi2Real) =
        symbol("fmi2SetupExperiment");
    fmi2Status (*enter)(fmi2Component) = symbol("fmi2EnterInitializationMode");
    fmi2Status (*exit_init)(fmi2Component) = symbol("fmi2ExitInitializationMode");
    fmi2Status (*terminate)(fmi2Component) = symbol("fmi2Terminate");
    fmi2Status (*reset)(fmi2Component) = symbol("fmi2Reset");
    fmi2Status (*set_real)(fmi2Component, const fmi2ValueReference *, size_t, const fmi2Real *) =
        symbol("fmi2SetReal");
    fmi2Status (*get_real)(fmi2Component, const fmi2ValueReference *, size_t, fmi2Real *) =
        symbol("fmi2GetReal");
    fmi2Status (*do_step)(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean) = symbol("fmi2DoStep");
    fmi2Status (*get_state)(fmi2Component, fmi2FMUstate *) = symbol("fmi2GetFMUstate");
    fmi2Status (*set_state)(fmi2Component, fmi2FMUstate) = symbol("fmi2SetFMUstate");
    fmi2Status (*free_state)(fmi2Component, fmi2FMUstate *) = symbol("fmi2FreeFMUstate");
    fmi2Status (*size_state)(fmi2Component, fmi2FMUstate, size_t *) = symbol("fmi2SerializedFMUstateSize");
    fmi2Status (*serialize)(fmi2Component, fmi2FMUstate, fmi2Byte *, size_t) = symbol("fmi2SerializeFMUstate");
    fmi2Status (*deserialize)(fmi2Component, const fmi2Byte *, size_t, fmi2FMUstate *) =
        symbol("fmi2DeSerializeFMUstate");
    fmi2Status (*set_derivatives)(fmi2Component, const fmi2ValueReference *, size_t, const fmi2Integer *,
                                  const fmi2Real *) = symbol("fmi2SetRealInputDerivatives");

    fmi2CallbackFunctions callbacks = {logger, NULL, NULL, NULL, NULL};
    for (int round = 0; round < 2; round++) {
        fmi2Component c = instantiate("valgrind", 1, argv[3], argv[2], &callbacks, 0, 0);
        if (!c) {
            fprintf(stderr, "fmi2Instantiate returned NULL\n");
            return 1;
        }
        fmi2ValueReference torques[2] = {0, 1};
        fmi2Real values[2];
        expect("GetReal before initialization", get_real(c, torques, 2, values), fmi2Error);
        expect("SetupExperiment", setup(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        expect("EnterInitializationMode", enter(c), fmi2OK);
        expect("GetReal", get_real(c, torques, 2, values), fmi2OK);
        fmi2Real bad = 0.0 / 0.0;
        expect("SetReal NaN", set_real(c, torques, 1, &bad), fmi2Error);
        expect("ExitInitializationMode", exit_init(c), fmi2OK);
        fmi2Real t = 0.0, h = 2e-4;
        fmi2FMUstate kept = NULL, left = NULL, restored = NULL;
        for (int k = 0; k < 6; k++) {
            if (k == 2) {
                expect("GetFMUstate", get_state(c, &kept), fmi2OK);
                expect("GetFMUstate (left)", get_state(c, &left), fmi2OK);
            }
            if (k == 3) {
                fmi2Integer order = 1;
                fmi2Real rate = 1e4;
                expect("SetRealInputDerivatives", set_derivatives(c, torques, 1, &order, &rate), fmi2OK);
            }
            expect("DoStep", do_step(c, t, h, 1), fmi2OK);
            t += h;
        }
        size_t size = 0;
        expect("SerializedFMUstateSize", size_state(c, kept, &size), fmi2OK);
        fmi2Byte *bytes = malloc(size);
        expect("SerializeFMUstate", serialize(c, kept, bytes, size), fmi2OK);
        expect("DeSerializeFMUstate", deserialize(c, bytes, size, &restored), fmi2OK);
        bytes[size / 2] ^= 0x55;
        fmi2FMUstate broken = NULL;
        expect("DeSerializeFMUstate (corrupted)", deserialize(c, bytes, size, &broken), fmi2Error);
        free(bytes);
        expect("SetFMUstate", set_state(c, restored), fmi2OK);
        expect("SetFMUstate (garbage)", set_state(c, (fmi2FMUstate)0x1234), fmi2Error);
        t = 2 * h;
        expect("DoStep after restore", do_step(c, t, h, 1), fmi2OK);
        expect("FreeFMUstate", free_state(c, &kept), fmi2OK);
        expect("FreeFMUstate (again, NULL)", free_state(c, &kept), fmi2OK);
        expect("Terminate", terminate(c), fmi2OK);
        if (round == 0) {
            expect("Reset", reset(c), fmi2OK);
            expect("EnterInitializationMode after reset", enter(c), fmi2OK);
            expect("ExitInitializationMode after reset", exit_init(c), fmi2OK);
            expect("DoStep after reset", do_step(c, 0.0, h, 1), fmi2OK);
        }
        /* `left` and `restored` are still live: fmi2FreeInstance frees them. */
        (void)left;
        free_instance(c);
    }
    dlclose(library);
    fprintf(stderr, "%d messages logged, %d failures\n", messages, failures);
    return failures ? 1 : 0;
}
