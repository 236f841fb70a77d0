/* Small FMI 2.0 co-simulation FMUs for the master's tests, written directly against the fmi2
 * headers (not the project's export layer) so that the master is tested on FMUs of a shape it
 * was not written alongside. One source, five models chosen at compile time:
 *   TEST_FMU_FEEDTHROUGH  Real/Integer/Boolean/String inputs fed straight to outputs, plus a
 *                         closed-form "integrator" x = x0 + k*(t - t0) with no feedthrough
 *   TEST_FMU_STAIRS       counter output; returns fmi2Discard + fmi2Terminated at t = stop_at
 *                         (inside a step, or at its end when stop_at is a communication point)
 *   TEST_FMU_FAILING      y = t; returns fmi2Error from the step that would pass fail_at
 *   TEST_FMU_CRASHING     y = t; dereferences a null pointer in the step that would pass crash_at
 *   TEST_FMU_HANGING      y = t; loops forever in the step that would pass hang_at
 *   TEST_FMU_GAIN         y = a*u + b + bt*t, direct feedthrough (the algebraic-loop tests)
 *   TEST_FMU_LAG          first-order lag x' = (k*u + c - x)/tau from x(t0) = x0, or the integrator
 *                         x' = k*u + c when tau = 0, integrated exactly over each step with u
 *                         held; no feedthrough (multirate and variable-step tests)
 * GAIN and LAG save and restore their whole instance as FMU state (canGetAndSetFMUstate) and
 * take steps of any size. Every instance owns its data (no globals), so two components may share one FMU. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2/fmi2Functions.h"

#ifndef TEST_FMU_GUID
#error "TEST_FMU_GUID must be defined"
#endif

enum { S_INSTANTIATED, S_INIT, S_STEP_COMPLETE, S_STEP_FAILED, S_TERMINATED, S_ERROR };

typedef struct {
    char name[128];
    fmi2CallbackFunctions cb; /* copied: the struct itself is only valid during Instantiate */
    int state;
    int logging;
    double t0, time;
    /* Real vr 0.. */
    double r[8];
    int i[4];
    int b[4];
    char s[2][256];
    int terminated;
} Inst;

/* Value references per type. */
#if defined(TEST_FMU_FEEDTHROUGH)
enum { R_U = 0, R_Y = 1, R_K = 2, R_X0 = 3, R_X = 4, R_TIME = 5, NR = 6 };
enum { I_N = 0, I_M = 1, NI = 2 };
enum { B_B = 0, B_NB = 1, NB = 2 };
enum { S_LABEL = 0, S_TAG = 1, NS = 2 };
#elif defined(TEST_FMU_STAIRS)
enum { R_STOP_AT = 0, NR = 1 };
enum { I_COUNTER = 0, NI = 1 };
enum { NB = 0 };
enum { NS = 0 };
#elif defined(TEST_FMU_FAILING)
enum { R_Y = 0, R_FAIL_AT = 1, NR = 2 };
enum { NI = 0 };
enum { NB = 0 };
enum { NS = 0 };
#elif defined(TEST_FMU_CRASHING)
enum { R_Y = 0, R_CRASH_AT = 1, NR = 2 };
enum { NI = 0 };
enum { NB = 0 };
enum { NS = 0 };
#elif defined(TEST_FMU_HANGING)
enum { R_Y = 0, R_HANG_AT = 1, NR = 2 };
enum { NI = 0 };
enum { NB = 0 };
enum { NS = 0 };
#elif defined(TEST_FMU_GAIN)
enum { R_U = 0, R_Y = 1, R_A = 2, R_B = 3, R_BT = 4, NR = 5 };
enum { NI = 0 };
enum { NB = 0 };
enum { NS = 0 };
#define TEST_FMU_HAS_STATE 1
#elif defined(TEST_FMU_LAG)
enum { R_U = 0, R_X = 1, R_TAU = 2, R_K = 3, R_C = 4, R_X0 = 5, NR = 6 };
enum { NI = 0 };
enum { NB = 0 };
enum { NS = 0 };
#define TEST_FMU_HAS_STATE 1
#else
#error "define one of TEST_FMU_FEEDTHROUGH, TEST_FMU_STAIRS, TEST_FMU_FAILING, TEST_FMU_CRASHING, TEST_FMU_HANGING"
#endif

static void logf_(Inst* c, fmi2Status st, const char* cat, const char* fmt, ...) {
    char buf[512];
    va_list ap;
    if (!c->cb.logger) return;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    c->cb.logger(c->cb.componentEnvironment, c->name, st, cat, "%s", buf);
}

static void compute(Inst* c) {
#if defined(TEST_FMU_FEEDTHROUGH)
    c->r[R_Y] = c->r[R_U];
    c->r[R_X] = c->r[R_X0] + c->r[R_K] * (c->time - c->t0);
    c->r[R_TIME] = c->time;
    c->i[I_M] = 2 * c->i[I_N];
    c->b[B_NB] = !c->b[B_B];
    snprintf(c->s[S_TAG], sizeof c->s[S_TAG], "%.200s@%d", c->s[S_LABEL], c->i[I_N]);
#elif defined(TEST_FMU_STAIRS)
    c->i[I_COUNTER] = (int)floor(c->time + 1e-9);
#elif defined(TEST_FMU_FAILING) || defined(TEST_FMU_CRASHING) || defined(TEST_FMU_HANGING)
    c->r[R_Y] = c->time;
#elif defined(TEST_FMU_GAIN)
    c->r[R_Y] = c->r[R_A] * c->r[R_U] + c->r[R_B] + c->r[R_BT] * c->time;
#elif defined(TEST_FMU_LAG)
    if (c->state == S_INIT) c->r[R_X] = c->r[R_X0]; /* the state itself changes only in fmi2DoStep */
#endif
}

static fmi2Status bad_state(Inst* c, const char* fn) {
    logf_(c, fmi2Error, "logStatusError", "%s not allowed in state %d", fn, c->state);
    c->state = S_ERROR;
    return fmi2Error;
}

const char* fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char* fmi2GetVersion(void) { return fmi2Version; }

fmi2Component fmi2Instantiate(fmi2String name, fmi2Type type, fmi2String guid, fmi2String resources,
                              const fmi2CallbackFunctions* cb, fmi2Boolean visible, fmi2Boolean loggingOn) {
    Inst* c;
    (void)visible;
    if (!cb || !cb->logger) return NULL;
    if (type != fmi2CoSimulation || !guid || strcmp(guid, TEST_FMU_GUID) != 0) {
        cb->logger(cb->componentEnvironment, name, fmi2Error, "logStatusError", "wrong type or GUID");
        return NULL;
    }
    /* The resource location must be a file URI to an absolute path (file:///...). */
    if (!resources || strncmp(resources, "file:///", 8) != 0) {
        cb->logger(cb->componentEnvironment, name, fmi2Error, "logStatusError", "bad resource URI %s",
                   resources ? resources : "(null)");
        return NULL;
    }
    c = (Inst*)calloc(1, sizeof *c);
    if (!c) return NULL;
    strncpy(c->name, name ? name : "?", sizeof c->name - 1);
    memcpy(&c->cb, cb, sizeof c->cb);
    c->logging = loggingOn;
    c->state = S_INSTANTIATED;
#if defined(TEST_FMU_FEEDTHROUGH)
    c->r[R_K] = 1.0;
    strcpy(c->s[S_LABEL], "hello");
#elif defined(TEST_FMU_STAIRS)
    c->r[R_STOP_AT] = 0.55;
#elif defined(TEST_FMU_FAILING)
    c->r[R_FAIL_AT] = 0.5;
#elif defined(TEST_FMU_CRASHING)
    c->r[R_CRASH_AT] = 0.5;
#elif defined(TEST_FMU_HANGING)
    c->r[R_HANG_AT] = 0.5;
#elif defined(TEST_FMU_GAIN)
    c->r[R_A] = 0.5;
    c->r[R_B] = 1.0;
#elif defined(TEST_FMU_LAG)
    c->r[R_TAU] = 1.0;
    c->r[R_K] = 1.0;
#endif
    if (c->logging) logf_(c, fmi2OK, "logAll", "instantiated with resources %s", resources);
    return c;
}

void fmi2FreeInstance(fmi2Component c) { free(c); }

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean on, size_t n, const fmi2String cats[]) {
    (void)n;
    (void)cats;
    ((Inst*)c)->logging = on;
    return fmi2OK;
}

fmi2Status fmi2SetupExperiment(fmi2Component cc, fmi2Boolean tolDef, fmi2Real tol, fmi2Real start,
                               fmi2Boolean stopDef, fmi2Real stop) {
    Inst* c = (Inst*)cc;
    (void)tolDef;
    (void)tol;
    (void)stopDef;
    (void)stop;
    if (c->state != S_INSTANTIATED) return bad_state(c, "fmi2SetupExperiment");
    c->t0 = c->time = start;
    return fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component cc) {
    Inst* c = (Inst*)cc;
    if (c->state != S_INSTANTIATED) return bad_state(c, "fmi2EnterInitializationMode");
    c->state = S_INIT;
    return fmi2OK;
}

fmi2Status fmi2ExitInitializationMode(fmi2Component cc) {
    Inst* c = (Inst*)cc;
    if (c->state != S_INIT) return bad_state(c, "fmi2ExitInitializationMode");
    compute(c);
    c->state = S_STEP_COMPLETE;
    return fmi2OK;
}

fmi2Status fmi2Terminate(fmi2Component cc) {
    Inst* c = (Inst*)cc;
    if (c->state != S_STEP_COMPLETE && c->state != S_STEP_FAILED) return bad_state(c, "fmi2Terminate");
    c->state = S_TERMINATED;
    return fmi2OK;
}

fmi2Status fmi2Reset(fmi2Component cc) {
    Inst* c = (Inst*)cc;
    c->state = S_INSTANTIATED;
    c->time = c->t0 = 0;
    return fmi2OK;
}

/* A function, not a comparison in the macro: with n == 0 the comparison would be constant. */
static int vr_out_of_range(fmi2ValueReference vr, long n) { return (long)vr >= n; }
#define CHECK_VR(vr, n)                                                           \
    do {                                                                          \
        if (vr_out_of_range((vr), (n))) {                                         \
            logf_(c, fmi2Error, "logStatusError", "unknown value reference %u", (vr)); \
            return fmi2Error;                                                     \
        }                                                                         \
    } while (0)

fmi2Status fmi2GetReal(fmi2Component cc, const fmi2ValueReference vr[], size_t n, fmi2Real v[]) {
    Inst* c = (Inst*)cc;
    size_t k;
    if (c->state == S_INIT) compute(c);
    for (k = 0; k < n; ++k) {
        CHECK_VR(vr[k], NR);
        v[k] = c->r[vr[k]];
    }
    return fmi2OK;
}
fmi2Status fmi2GetInteger(fmi2Component cc, const fmi2ValueReference vr[], size_t n, fmi2Integer v[]) {
    Inst* c = (Inst*)cc;
    size_t k;
    if (c->state == S_INIT) compute(c);
    for (k = 0; k < n; ++k) {
        CHECK_VR(vr[k], NI);
        v[k] = c->i[vr[k]];
    }
    return fmi2OK;
}
fmi2Status fmi2GetBoolean(fmi2Component cc, const fmi2ValueReference vr[], size_t n, fmi2Boolean v[]) {
    Inst* c = (Inst*)cc;
    size_t k;
    if (c->state == S_INIT) compute(c);
    for (k = 0; k < n; ++k) {
        CHECK_VR(vr[k], NB);
        v[k] = c->b[vr[k]];
    }
    return fmi2OK;
}
fmi2Status fmi2GetString(fmi2Component cc, const fmi2ValueReference vr[], size_t n, fmi2String v[]) {
    Inst* c = (Inst*)cc;
    size_t k;
    if (c->state == S_INIT) compute(c);
    for (k = 0; k < n; ++k) {
        CHECK_VR(vr[k], NS);
#if defined(TEST_FMU_FEEDTHROUGH)
        v[k] = c->s[vr[k]];
#else
        v[k] = "";
#endif
    }
    return fmi2OK;
}
fmi2Status fmi2SetReal(fmi2Component cc, const fmi2ValueReference vr[], size_t n, const fmi2Real v[]) {
    Inst* c = (Inst*)cc;
    size_t k;
    for (k = 0; k < n; ++k) {
        CHECK_VR(vr[k], NR);
        c->r[vr[k]] = v[k];
    }
    return fmi2OK;
}
fmi2Status fmi2SetInteger(fmi2Component cc, const fmi2ValueReference vr[], size_t n, const fmi2Integer v[]) {
    Inst* c = (Inst*)cc;
    size_t k;
    for (k = 0; k < n; ++k) {
        CHECK_VR(vr[k], NI);
        c->i[vr[k]] = v[k];
    }
    return fmi2OK;
}
fmi2Status fmi2SetBoolean(fmi2Component cc, const fmi2ValueReference vr[], size_t n, const fmi2Boolean v[]) {
    Inst* c = (Inst*)cc;
    size_t k;
    for (k = 0; k < n; ++k) {
        CHECK_VR(vr[k], NB);
        c->b[vr[k]] = v[k] ? 1 : 0;
    }
    return fmi2OK;
}
fmi2Status fmi2SetString(fmi2Component cc, const fmi2ValueReference vr[], size_t n, const fmi2String v[]) {
    Inst* c = (Inst*)cc;
    size_t k;
    for (k = 0; k < n; ++k) {
        CHECK_VR(vr[k], NS);
#if defined(TEST_FMU_FEEDTHROUGH)
        strncpy(c->s[vr[k]], v[k] ? v[k] : "", sizeof c->s[0] - 1);
#else
        (void)v;
#endif
    }
    return fmi2OK;
}

fmi2Status fmi2DoStep(fmi2Component cc, fmi2Real t, fmi2Real h, fmi2Boolean noSetPrior) {
    Inst* c = (Inst*)cc;
    (void)noSetPrior;
    if (c->state != S_STEP_COMPLETE) return bad_state(c, "fmi2DoStep");
    /* A master that accumulates time drifts away from the FMU's own clock: refuse it. */
    if (fabs(t - c->time) > 1e-12 * (1.0 + fabs(t)) || !(h > 0)) {
        logf_(c, fmi2Error, "logStatusError", "invalid currentCommunicationPoint %.17g (FMU time %.17g) or h %g", t,
              c->time, h);
        c->state = S_ERROR;
        return fmi2Error;
    }
#if defined(TEST_FMU_STAIRS)
    /* A step that reaches stop_at ends the simulation there: inside the step (lastSuccessfulTime
     * < t + h), or exactly at its end, which completes the step (the Reference FMU Stair at t = 9). */
    if (t + h > c->r[R_STOP_AT] - 1e-12) {
        c->time = (t + h < c->r[R_STOP_AT]) ? t + h : c->r[R_STOP_AT];
        compute(c);
        c->terminated = 1;
        c->state = S_STEP_FAILED;
        logf_(c, fmi2Discard, "logStatusDiscard", "end of the stairs at t=%g", c->time);
        return fmi2Discard;
    }
#elif defined(TEST_FMU_FAILING)
    if (t + h > c->r[R_FAIL_AT] + 1e-12) {
        logf_(c, fmi2Error, "logStatusError", "deliberate failure in the step from t=%g", t);
        c->state = S_ERROR;
        return fmi2Error;
    }
#elif defined(TEST_FMU_CRASHING)
    if (t + h > c->r[R_CRASH_AT] + 1e-12) {
        /* Volatile pointer to volatile: the compiler can neither prove it null nor drop the load. */
        volatile int* volatile nowhere = NULL;
        c->r[R_Y] = *nowhere;
    }
#elif defined(TEST_FMU_HANGING)
    if (t + h > c->r[R_HANG_AT] + 1e-12) {
        /* A volatile counter: an empty side-effect-free loop could be assumed to terminate. */
        volatile unsigned long spin = 0;
        for (;;) ++spin;
    }
#elif defined(TEST_FMU_LAG)
    {
        /* Exact solution with u held over the step. */
        double target = c->r[R_K] * c->r[R_U] + c->r[R_C];
        if (c->r[R_TAU] > 0)
            c->r[R_X] = target + (c->r[R_X] - target) * exp(-h / c->r[R_TAU]);
        else
            c->r[R_X] += h * target;
    }
#endif
    c->time = t + h;
    compute(c);
    return fmi2OK;
}

/* TEST_FMU_CRASH_ON_LOAD builds a library whose static initializer crashes (dlopen never returns). */
#ifdef TEST_FMU_CRASH_ON_LOAD
__attribute__((constructor)) static void crash_on_load(void) {
    volatile int* volatile nowhere = NULL;
    *nowhere = 1;
}
#endif

/* TEST_FMU_OMIT_CANCELSTEP builds a broken library for the missing-symbol test. */
#ifndef TEST_FMU_OMIT_CANCELSTEP
fmi2Status fmi2CancelStep(fmi2Component c) { return bad_state((Inst*)c, "fmi2CancelStep"); }
#endif

fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind s, fmi2Status* v) {
    (void)c;
    (void)s;
    (void)v;
    return fmi2Discard;
}
fmi2Status fmi2GetRealStatus(fmi2Component cc, const fmi2StatusKind s, fmi2Real* v) {
    Inst* c = (Inst*)cc;
    if (s != fmi2LastSuccessfulTime) return fmi2Discard;
    *v = c->time;
    return fmi2OK;
}
fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind s, fmi2Integer* v) {
    (void)c;
    (void)s;
    (void)v;
    return fmi2Discard;
}
fmi2Status fmi2GetBooleanStatus(fmi2Component cc, const fmi2StatusKind s, fmi2Boolean* v) {
    Inst* c = (Inst*)cc;
    if (s != fmi2Terminated) return fmi2Discard;
    *v = c->terminated;
    return fmi2OK;
}
fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind s, fmi2String* v) {
    (void)c;
    (void)s;
    (void)v;
    return fmi2Discard;
}

/* Unsupported capabilities (the XML says so) still exist, as the standard requires. */
static fmi2Status unsupported(fmi2Component c, const char* fn) {
    logf_((Inst*)c, fmi2Error, "logStatusError", "%s is not supported", fn);
    return fmi2Error;
}
#ifdef TEST_FMU_HAS_STATE
/* The whole instance is the state: time, variables, the lag's x (and the copied callbacks). */
fmi2Status fmi2GetFMUstate(fmi2Component cc, fmi2FMUstate* s) {
    Inst* c = (Inst*)cc;
    if (!*s) *s = malloc(sizeof(Inst));
    if (!*s) return fmi2Error;
    memcpy(*s, c, sizeof(Inst));
    return fmi2OK;
}
fmi2Status fmi2SetFMUstate(fmi2Component cc, fmi2FMUstate s) {
    Inst* c = (Inst*)cc;
    if (!s) return bad_state(c, "fmi2SetFMUstate(NULL)");
    memcpy(c, s, sizeof(Inst));
    return fmi2OK;
}
fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate* s) {
    (void)c;
    free(*s);
    *s = NULL;
    return fmi2OK;
}
#else
fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate* s) {
    (void)s;
    return unsupported(c, "fmi2GetFMUstate");
}
fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate s) {
    (void)s;
    return unsupported(c, "fmi2SetFMUstate");
}
fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate* s) {
    (void)s;
    return unsupported(c, "fmi2FreeFMUstate");
}
#endif
fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate s, size_t* n) {
    (void)s;
    (void)n;
    return unsupported(c, "fmi2SerializedFMUstateSize");
}
fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate s, fmi2Byte b[], size_t n) {
    (void)s;
    (void)b;
    (void)n;
    return unsupported(c, "fmi2SerializeFMUstate");
}
fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte b[], size_t n, fmi2FMUstate* s) {
    (void)s;
    (void)b;
    (void)n;
    return unsupported(c, "fmi2DeSerializeFMUstate");
}
fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference u[], size_t nu,
                                        const fmi2ValueReference k[], size_t nk, const fmi2Real dk[], fmi2Real du[]) {
    (void)u;
    (void)nu;
    (void)k;
    (void)nk;
    (void)dk;
    (void)du;
    return unsupported(c, "fmi2GetDirectionalDerivative");
}
fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                       const fmi2Integer o[], const fmi2Real v[]) {
    (void)vr;
    (void)n;
    (void)o;
    (void)v;
    return unsupported(c, "fmi2SetRealInputDerivatives");
}
fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                        const fmi2Integer o[], fmi2Real v[]) {
    (void)vr;
    (void)n;
    (void)o;
    (void)v;
    return unsupported(c, "fmi2GetRealOutputDerivatives");
}
