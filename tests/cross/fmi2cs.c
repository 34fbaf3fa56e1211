/*
 * fmi2cs: a small, strict FMI 2.0 Co-Simulation master in plain C.
 *
 *   fmi2cs FMU_DIR INPUTS.csv OUTPUTS.csv H STOP
 *
 * FMU_DIR is an unzipped FMU. The master reads its modelDescription.xml
 * (GUID, modelIdentifier, the Real inputs and the Real and Boolean
 * outputs), loads binaries/win64/<id>.dll on Windows and
 * binaries/linux64/<id>.so elsewhere (an aarch64 Linux FMU keeps the
 * linux64 folder name, as FMI 2.0 names no ARM platform), and runs
 * instantiate, setup, initialization, steps and free. INPUTS.csv has a
 * `time` column and one column per input, named as in the XML (a
 * Wishbone maneuver file); the inputs are interpolated linearly at each
 * communication point. OUTPUTS.csv gets `time` and every output at t = 0
 * and after every step, printed with 17 digits so that runs on different
 * platforms can be compared bit for bit.
 *
 * Why it exists: fmpy and fmi-sim run only on the build machine, while the
 * Windows DLL runs under wine and the aarch64 .so under qemu-user; this
 * master is built for each of them (mingw, aarch64 gcc, native gcc) from
 * the same source, so the three runs differ in nothing but the FMU binary
 * and the platform's libm. It is also a strict master in the manner of
 * fmusim and OMSimulator:
 *
 * - any status other than fmi2OK from any call ends the run with exit
 *   code 1 and a message naming the call and the status;
 * - time advances on a floating-point grid, t += H, and the run ends with
 *   a remainder step from the last grid point to STOP (as OMSimulator's
 *   last step of about 1e-13 s after 2000 steps of 1 ms);
 * - at the first grid point at or past STOP/2 it saves the FMU state
 *   (fmi2GetFMUstate, serialized and deserialized into a second state),
 *   runs REPLAY steps, restores the state, reruns them and requires the
 *   same outputs bit for bit before going on.
 *
 * Build with -ffp-contract=off: the interpolation must round the same way
 * on every platform (aarch64 gcc fuses a*b+c into an FMA by default).
 */
/* mingw: C99 printf and a correctly rounded strtod (msvcrt's are neither),
 * so the inputs parse and the outputs print as on Linux. */
#define __USE_MINGW_ANSI_STDIO 1
/* POSIX with XSI: realpath and dlopen. */
#define _XOPEN_SOURCE 700
#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#if defined(__aarch64__)
#define ARCH "aarch64"
#elif defined(__x86_64__)
#define ARCH "x86_64"
#else
#define ARCH "an unknown architecture"
#endif

#ifdef _WIN32
#include <windows.h>
#define PLATFORM "win64"
#define LIBRARY_SUFFIX ".dll"
#else
#include <dlfcn.h>
#define PLATFORM "linux64"
#define LIBRARY_SUFFIX ".so"
#endif

/* ---- the FMI 2.0 C types (fmi2TypesPlatform.h, fmi2FunctionTypes.h) ---- */

typedef void *fmi2Component;
typedef void *fmi2ComponentEnvironment;
typedef void *fmi2FMUstate;
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Boolean;
typedef char fmi2Byte;
typedef const char *fmi2String;
typedef enum { fmi2OK, fmi2Warning, fmi2Discard, fmi2Error, fmi2Fatal, fmi2Pending } fmi2Status;
typedef enum { fmi2ModelExchange, fmi2CoSimulation } fmi2Type;

typedef struct {
    void (*logger)(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...);
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(fmi2ComponentEnvironment, fmi2Status);
    fmi2ComponentEnvironment componentEnvironment;
} fmi2CallbackFunctions;

/* The functions this master calls, resolved by name from the library. */
typedef struct {
    const char *(*GetVersion)(void);
    const char *(*GetTypesPlatform)(void);
    fmi2Component (*Instantiate)(fmi2String, fmi2Type, fmi2String, fmi2String,
                                 const fmi2CallbackFunctions *, fmi2Boolean, fmi2Boolean);
    void (*FreeInstance)(fmi2Component);
    fmi2Status (*SetDebugLogging)(fmi2Component, fmi2Boolean, size_t, const fmi2String *);
    fmi2Status (*SetupExperiment)(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean, fmi2Real);
    fmi2Status (*EnterInitializationMode)(fmi2Component);
    fmi2Status (*ExitInitializationMode)(fmi2Component);
    fmi2Status (*Terminate)(fmi2Component);
    fmi2Status (*GetReal)(fmi2Component, const fmi2ValueReference *, size_t, fmi2Real *);
    fmi2Status (*GetBoolean)(fmi2Component, const fmi2ValueReference *, size_t, fmi2Boolean *);
    fmi2Status (*SetReal)(fmi2Component, const fmi2ValueReference *, size_t, const fmi2Real *);
    fmi2Status (*GetFMUstate)(fmi2Component, fmi2FMUstate *);
    fmi2Status (*SetFMUstate)(fmi2Component, fmi2FMUstate);
    fmi2Status (*FreeFMUstate)(fmi2Component, fmi2FMUstate *);
    fmi2Status (*SerializedFMUstateSize)(fmi2Component, fmi2FMUstate, size_t *);
    fmi2Status (*SerializeFMUstate)(fmi2Component, fmi2FMUstate, fmi2Byte *, size_t);
    fmi2Status (*DeSerializeFMUstate)(fmi2Component, const fmi2Byte *, size_t, fmi2FMUstate *);
    fmi2Status (*DoStep)(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean);
} Fmi2;

/* Steps run twice around the saved FMU state. */
#define REPLAY 50

static const char *status_name(fmi2Status s) {
    static const char *names[] = {"fmi2OK", "fmi2Warning", "fmi2Discard", "fmi2Error", "fmi2Fatal", "fmi2Pending"};
    return (unsigned)s < 6 ? names[s] : "an unknown fmi2Status";
}

static void die(const char *format, ...) {
    va_list args;
    va_start(args, format);
    fputs("fmi2cs: error: ", stderr);
    vfprintf(stderr, format, args);
    fputc('\n', stderr);
    va_end(args);
    exit(1);
}

/* Strict: every call must answer fmi2OK. */
static void check(fmi2Status s, const char *call, double t) {
    if (s != fmi2OK) die("%s at t = %.17g returned %s", call, t, status_name(s));
}

static void *xmalloc(size_t n) {
    void *p = calloc(n ? n : 1, 1);
    if (!p) die("out of memory (%zu bytes)", n);
    return p;
}

static void logger(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    va_list args;
    (void)env;
    fprintf(stderr, "fmi2cs: [%s] %s %s: ", status_name(status), instance ? instance : "?",
            category ? category : "?");
    va_start(args, message);
    vfprintf(stderr, message, args);
    va_end(args);
    fputc('\n', stderr);
}

static char *read_file(const char *path) {
    FILE *f = fopen(path, "rb");
    size_t cap = 1 << 16, len = 0, n;
    char *text;
    if (!f) die("cannot open %s: %s", path, strerror(errno));
    text = xmalloc(cap + 1);
    while ((n = fread(text + len, 1, cap - len, f)) > 0) {
        len += n;
        if (len == cap) {
            cap *= 2;
            text = realloc(text, cap + 1);
            if (!text) die("out of memory reading %s", path);
        }
    }
    fclose(f);
    text[len] = '\0';
    return text;
}

/* ---- modelDescription.xml: the few attributes a CS master needs ---- */

typedef struct {
    char *name;
    fmi2ValueReference vr;
    int boolean; /* outputs: Boolean (1) or Real (0) */
} Variable;

typedef struct {
    char *guid, *identifier;
    Variable *inputs, *outputs;
    size_t n_inputs, n_outputs;
} Description;

/* The value of attribute `name` in the element starting at `tag` (up to its
 * closing '>'), with the five XML entities decoded; NULL if absent. */
static char *attribute(const char *tag, const char *name) {
    const char *end = strchr(tag, '>'), *p = tag;
    size_t n = strlen(name);
    while ((p = strstr(p, name)) && p < end) {
        if ((p[-1] == ' ' || p[-1] == '\n' || p[-1] == '\t' || p[-1] == '\r') && p[n] == '=' && p[n + 1] == '"') {
            const char *v = p + n + 2, *q = strchr(v, '"');
            char *out = xmalloc((size_t)(q - v) + 1), *o = out;
            static const char *entities[][2] = {{"&lt;", "<"}, {"&gt;", ">"}, {"&amp;", "&"}, {"&quot;", "\""}, {"&apos;", "'"}};
            while (v < q) {
                size_t e;
                for (e = 0; e < 5; e++)
                    if (strncmp(v, entities[e][0], strlen(entities[e][0])) == 0) break;
                if (e < 5) {
                    *o++ = entities[e][1][0];
                    v += strlen(entities[e][0]);
                } else {
                    *o++ = *v++;
                }
            }
            return out;
        }
        p += n;
    }
    return NULL;
}

static void describe(const char *xml_path, Description *d) {
    char *xml = read_file(xml_path);
    const char *p = xml, *cs = strstr(xml, "<CoSimulation");
    memset(d, 0, sizeof *d);
    d->guid = attribute(strstr(xml, "<fmiModelDescription") ? strstr(xml, "<fmiModelDescription") : xml, "guid");
    if (!d->guid) die("%s: no guid", xml_path);
    if (!cs || !(d->identifier = attribute(cs, "modelIdentifier"))) die("%s: no CoSimulation modelIdentifier", xml_path);
    while ((p = strstr(p, "<ScalarVariable"))) {
        char *causality = attribute(p, "causality"), *name = attribute(p, "name"), *vr = attribute(p, "valueReference");
        const char *type = strchr(p, '>') + 1;
        int input = causality && strcmp(causality, "input") == 0, output = causality && strcmp(causality, "output") == 0;
        Variable v;
        while (*type == ' ' || *type == '\n' || *type == '\r' || *type == '\t') type++;
        if (!name || !vr) die("%s: a ScalarVariable without name or valueReference", xml_path);
        v.name = name;
        v.vr = (fmi2ValueReference)strtoul(vr, NULL, 10);
        v.boolean = strncmp(type, "<Boolean", 8) == 0;
        if ((input || output) && strncmp(type, "<Real", 5) != 0 && !(output && v.boolean))
            die("%s: %s %s has a type this master does not handle", xml_path, causality, name);
        if (input) {
            d->inputs = realloc(d->inputs, (d->n_inputs + 1) * sizeof v);
            if (!d->inputs) die("out of memory");
            d->inputs[d->n_inputs++] = v;
        } else if (output) {
            d->outputs = realloc(d->outputs, (d->n_outputs + 1) * sizeof v);
            if (!d->outputs) die("out of memory");
            d->outputs[d->n_outputs++] = v;
        } else {
            free(name);
        }
        free(causality);
        free(vr);
        p = type;
    }
    free(xml);
}

/* ---- the inputs: a CSV with a time column, linearly interpolated ---- */

typedef struct {
    size_t rows, cols;  /* cols counts the time column */
    double *values;     /* rows x cols */
    int *column_of;     /* per FMU input: its CSV column, or -1 (start value kept) */
    size_t cursor;      /* last row found, for a forward scan */
} Inputs;

/* The next non-empty line of `*rest`, cut at its end; NULL at the end. */
static char *next_line(char **rest) {
    char *line = *rest, *end;
    while (*line == '\r' || *line == '\n') line++;
    if (!*line) return NULL;
    end = line + strcspn(line, "\r\n");
    *rest = *end ? end + 1 : end;
    *end = '\0';
    return line;
}

static void read_inputs(const char *path, const Description *d, Inputs *in) {
    char *text = read_file(path), *rest = text, *line, *cell;
    char **header = NULL;
    size_t cap = 0, i;
    memset(in, 0, sizeof *in);
    line = next_line(&rest);
    if (!line) die("%s is empty", path);
    for (cell = line; cell; in->cols++) {
        char *comma = strchr(cell, ',');
        if (comma) *comma = '\0';
        header = realloc(header, (in->cols + 1) * sizeof *header);
        if (!header) die("out of memory");
        header[in->cols] = cell;
        cell = comma ? comma + 1 : NULL;
    }
    if (strcmp(header[0], "time") != 0) die("%s: the first column is %s, not time", path, header[0]);
    in->column_of = xmalloc(d->n_inputs * sizeof *in->column_of);
    for (i = 0; i < d->n_inputs; i++) {
        size_t c;
        in->column_of[i] = -1;
        for (c = 1; c < in->cols; c++)
            if (strcmp(header[c], d->inputs[i].name) == 0) in->column_of[i] = (int)c;
        if (in->column_of[i] < 0) fprintf(stderr, "fmi2cs: input %s is not in %s: its start value stays\n", d->inputs[i].name, path);
    }
    for (i = 1; i < in->cols; i++) {
        size_t k;
        for (k = 0; k < d->n_inputs && strcmp(header[i], d->inputs[k].name) != 0; k++) {}
        if (k == d->n_inputs) die("%s: column %s names no input of the FMU", path, header[i]);
    }
    while ((line = next_line(&rest))) {
        char *p = line, *end;
        size_t c;
        if (in->rows == cap) {
            cap = cap ? 2 * cap : 4096;
            in->values = realloc(in->values, cap * in->cols * sizeof(double));
            if (!in->values) die("out of memory");
        }
        for (c = 0; c < in->cols; c++) {
            in->values[in->rows * in->cols + c] = strtod(p, &end);
            if (end == p || (*end != ',' && *end != '\0')) die("%s: row %zu, column %zu is not a number", path, in->rows + 2, c + 1);
            p = end + (*end == ',');
        }
        if (in->rows > 0 && in->values[in->rows * in->cols] < in->values[(in->rows - 1) * in->cols])
            die("%s: time goes backwards at row %zu", path, in->rows + 2);
        in->rows++;
    }
    if (in->rows == 0) die("%s has no rows", path);
    free(header);
    free(text);
}

/* Every input at time t: linear between rows, held before the first and
 * after the last. */
static void inputs_at(Inputs *in, double t, double *u, size_t n_inputs) {
    const double *v = in->values;
    size_t w = in->cols, k, i;
    if (in->cursor >= in->rows || v[in->cursor * w] > t) in->cursor = 0;
    while (in->cursor + 1 < in->rows && v[(in->cursor + 1) * w] <= t) in->cursor++;
    k = in->cursor;
    for (i = 0; i < n_inputs; i++) {
        int c = in->column_of[i];
        if (c < 0) continue;
        if (k + 1 >= in->rows || t <= v[k * w]) {
            u[i] = v[k * w + c];
        } else {
            double t0 = v[k * w], t1 = v[(k + 1) * w], s = (t - t0) / (t1 - t0);
            u[i] = v[k * w + c] + (v[(k + 1) * w + c] - v[k * w + c]) * s;
        }
    }
}

/* ---- the library ---- */

#ifdef _WIN32
typedef HMODULE Library;
#else
typedef void *Library;
#endif

/* An absolute path, and the file:// URI of it that fmi2Instantiate takes
 * (forward slashes, a drive path as file:///C:/..., percent-encoded). */
static char *absolute(const char *path) {
#ifdef _WIN32
    char *out = xmalloc(32768);
    if (!GetFullPathNameA(path, 32768, out, NULL)) die("cannot resolve %s", path);
#else
    char *out = realpath(path, NULL);
    if (!out) die("cannot resolve %s: %s", path, strerror(errno));
#endif
    return out;
}

static char *file_uri(const char *abs) {
    char *uri = xmalloc(3 * strlen(abs) + 16), *o = uri;
    const unsigned char *p = (const unsigned char *)abs;
    o += sprintf(o, "file://%s", abs[0] == '/' ? "" : "/");
    for (; *p; p++) {
        if (*p == '\\' || *p == '/') {
            *o++ = '/';
        } else if ((*p >= 'a' && *p <= 'z') || (*p >= 'A' && *p <= 'Z') || (*p >= '0' && *p <= '9') ||
                   strchr("-._~:", *p)) {
            *o++ = (char)*p;
        } else {
            o += sprintf(o, "%%%02X", *p);
        }
    }
    *o = '\0';
    return uri;
}

static Library open_library(const char *path) {
#ifdef _WIN32
    /* The DLL's own folder first for anything it depends on, as importers do. */
    Library lib = LoadLibraryExA(path, NULL, LOAD_WITH_ALTERED_SEARCH_PATH);
    if (!lib) die("LoadLibraryEx %s failed (error %lu)", path, (unsigned long)GetLastError());
#else
    Library lib = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!lib) die("dlopen %s failed: %s", path, dlerror());
#endif
    return lib;
}

static void *symbol(Library lib, const char *name) {
#ifdef _WIN32
    void *f = (void *)GetProcAddress(lib, name);
#else
    void *f = dlsym(lib, name);
#endif
    if (!f) die("the library does not export %s", name);
    return f;
}

static void close_library(Library lib) {
#ifdef _WIN32
    FreeLibrary(lib);
#else
    dlclose(lib);
#endif
}

static void resolve(Library lib, Fmi2 *f) {
#define RESOLVE(name) *(void **)&f->name = symbol(lib, "fmi2" #name)
    RESOLVE(GetVersion);
    RESOLVE(GetTypesPlatform);
    RESOLVE(Instantiate);
    RESOLVE(FreeInstance);
    RESOLVE(SetDebugLogging);
    RESOLVE(SetupExperiment);
    RESOLVE(EnterInitializationMode);
    RESOLVE(ExitInitializationMode);
    RESOLVE(Terminate);
    RESOLVE(GetReal);
    RESOLVE(GetBoolean);
    RESOLVE(SetReal);
    RESOLVE(GetFMUstate);
    RESOLVE(SetFMUstate);
    RESOLVE(FreeFMUstate);
    RESOLVE(SerializedFMUstateSize);
    RESOLVE(SerializeFMUstate);
    RESOLVE(DeSerializeFMUstate);
    RESOLVE(DoStep);
#undef RESOLVE
}

/* ---- the run ---- */

typedef struct {
    Fmi2 f;
    fmi2Component c;
    const Description *d;
    Inputs *in;
    fmi2ValueReference *in_vr, *real_vr, *bool_vr;
    size_t n_real, n_bool;
    double *u, *y_real;
    fmi2Boolean *y_bool;
} Run;

static void set_inputs(Run *r, double t) {
    inputs_at(r->in, t, r->u, r->d->n_inputs);
    check(r->f.SetReal(r->c, r->in_vr, r->d->n_inputs, r->u), "fmi2SetReal", t);
}

/* The outputs after a step, in XML order, into row[0 .. n_outputs). */
static void get_outputs(Run *r, double t, double *row) {
    size_t i, ir = 0, ib = 0;
    if (r->n_real) check(r->f.GetReal(r->c, r->real_vr, r->n_real, r->y_real), "fmi2GetReal", t);
    if (r->n_bool) check(r->f.GetBoolean(r->c, r->bool_vr, r->n_bool, r->y_bool), "fmi2GetBoolean", t);
    for (i = 0; i < r->d->n_outputs; i++)
        row[i] = r->d->outputs[i].boolean ? (r->y_bool[ib++] ? 1.0 : 0.0) : r->y_real[ir++];
}

static void write_row(FILE *out, double t, const double *row, size_t n) {
    size_t i;
    fprintf(out, "%.17g", t);
    for (i = 0; i < n; i++) fprintf(out, ",%.17g", row[i]);
    fputc('\n', out);
}

/* One communication step from t on the grid t += h, the last one a
 * remainder to stop; the new time. */
static double step(Run *r, double t, double h, double stop) {
    int last = !(t + h < stop);
    char call[96];
    set_inputs(r, t);
    snprintf(call, sizeof call, "fmi2DoStep(h = %.17g)", last ? stop - t : h);
    check(r->f.DoStep(r->c, t, last ? stop - t : h, 0), call, t);
    return last ? stop : t + h;
}

/* Save the state (through its serialized bytes, so that format is
 * exercised too), run up to REPLAY steps, restore, rerun them and require
 * identical outputs. Returns the time after them, having written them
 * and counted them in *steps. */
static double replay(Run *r, double t, double h, double stop, size_t *steps, FILE *out) {
    size_t no = r->d->n_outputs, size = 0, k;
    fmi2FMUstate saved = NULL, back = NULL;
    fmi2Byte *bytes;
    double *first = xmalloc(REPLAY * no * sizeof(double)), *row = xmalloc(no * sizeof(double));
    double t0 = t, times[REPLAY];
    size_t i, n;
    check(r->f.GetFMUstate(r->c, &saved), "fmi2GetFMUstate", t);
    check(r->f.SerializedFMUstateSize(r->c, saved, &size), "fmi2SerializedFMUstateSize", t);
    bytes = xmalloc(size);
    check(r->f.SerializeFMUstate(r->c, saved, bytes, size), "fmi2SerializeFMUstate", t);
    check(r->f.DeSerializeFMUstate(r->c, bytes, size, &back), "fmi2DeSerializeFMUstate", t);
    check(r->f.FreeFMUstate(r->c, &saved), "fmi2FreeFMUstate", t);
    for (i = 0; i < REPLAY && t < stop; i++) {
        t = step(r, t, h, stop);
        get_outputs(r, t, first + i * no);
        write_row(out, t, first + i * no, no);
        times[i] = t;
    }
    n = i;
    check(r->f.SetFMUstate(r->c, back), "fmi2SetFMUstate", t);
    t = t0;
    for (i = 0; i < n; i++) {
        t = step(r, t, h, stop);
        get_outputs(r, t, row);
        for (k = 0; k < no; k++)
            if (memcmp(&row[k], &first[i * no + k], sizeof(double)) != 0 || t != times[i])
                die("after fmi2SetFMUstate, %s at t = %.17g is %.17g, was %.17g", r->d->outputs[k].name, t,
                    row[k], first[i * no + k]);
    }
    check(r->f.FreeFMUstate(r->c, &back), "fmi2FreeFMUstate", t);
    free(bytes);
    free(first);
    free(row);
    *steps += n;
    return t;
}

int main(int argc, char **argv) {
    Description d;
    Inputs in;
    Run r;
    fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};
    char *xml_path, *library_path, *resources, *uri, *end;
    double h, stop, t = 0.0, *row;
    size_t i, steps = 0;
    int saved = 0;
    FILE *out;
    Library lib;

    if (argc != 6) {
        fprintf(stderr, "usage: fmi2cs FMU_DIR INPUTS.csv OUTPUTS.csv H STOP\n");
        return 2;
    }
    h = strtod(argv[4], &end);
    if (*end || !(h > 0)) die("step size %s is not a positive number", argv[4]);
    stop = strtod(argv[5], &end);
    if (*end || !(stop > 0)) die("stop time %s is not a positive number", argv[5]);

    xml_path = xmalloc(strlen(argv[1]) + 32);
    sprintf(xml_path, "%s/modelDescription.xml", argv[1]);
    describe(xml_path, &d);
    read_inputs(argv[2], &d, &in);
    library_path = xmalloc(strlen(argv[1]) + strlen(d.identifier) + 32);
    sprintf(library_path, "%s/binaries/" PLATFORM "/%s" LIBRARY_SUFFIX, argv[1], d.identifier);
    resources = xmalloc(strlen(argv[1]) + 16);
    sprintf(resources, "%s/resources", argv[1]);
    {
        char *abs_lib = absolute(library_path), *abs_res = absolute(resources);
        lib = open_library(abs_lib);
        uri = file_uri(abs_res);
        free(abs_lib);
        free(abs_res);
    }

    memset(&r, 0, sizeof r);
    resolve(lib, &r.f);
    if (strcmp(r.f.GetVersion(), "2.0") != 0) die("fmi2GetVersion is %s, not 2.0", r.f.GetVersion());
    if (strcmp(r.f.GetTypesPlatform(), "default") != 0) die("fmi2GetTypesPlatform is %s", r.f.GetTypesPlatform());
    r.d = &d;
    r.in = &in;
    r.in_vr = xmalloc(d.n_inputs * sizeof *r.in_vr);
    r.real_vr = xmalloc(d.n_outputs * sizeof *r.real_vr);
    r.bool_vr = xmalloc(d.n_outputs * sizeof *r.bool_vr);
    r.u = xmalloc(d.n_inputs * sizeof *r.u);
    r.y_real = xmalloc(d.n_outputs * sizeof *r.y_real);
    r.y_bool = xmalloc(d.n_outputs * sizeof *r.y_bool);
    row = xmalloc(d.n_outputs * sizeof *row);
    for (i = 0; i < d.n_inputs; i++) r.in_vr[i] = d.inputs[i].vr;
    for (i = 0; i < d.n_outputs; i++) {
        if (d.outputs[i].boolean) r.bool_vr[r.n_bool++] = d.outputs[i].vr;
        else r.real_vr[r.n_real++] = d.outputs[i].vr;
    }

    r.c = r.f.Instantiate("fmi2cs", fmi2CoSimulation, d.guid, uri, &callbacks, 0, 0);
    if (!r.c) die("fmi2Instantiate returned NULL (GUID %s, resources %s)", d.guid, uri);
    {
        /* So that a non-OK status comes with the FMU's reason. */
        fmi2String categories[] = {"logStatusWarning", "logStatusError"};
        check(r.f.SetDebugLogging(r.c, 1, 2, categories), "fmi2SetDebugLogging", t);
    }
    check(r.f.SetupExperiment(r.c, 0, 0.0, 0.0, 1, stop), "fmi2SetupExperiment", t);
    check(r.f.EnterInitializationMode(r.c), "fmi2EnterInitializationMode", t);
    set_inputs(&r, t);
    check(r.f.ExitInitializationMode(r.c), "fmi2ExitInitializationMode", t);

    out = fopen(argv[3], "w");
    if (!out) die("cannot write %s: %s", argv[3], strerror(errno));
    fputs("time", out);
    for (i = 0; i < d.n_outputs; i++) fprintf(out, ",%s", d.outputs[i].name);
    fputc('\n', out);
    get_outputs(&r, t, row);
    write_row(out, t, row, d.n_outputs);
    while (t < stop) {
        if (!saved && t >= stop / 2) {
            t = replay(&r, t, h, stop, &steps, out);
            saved = 1;
            continue;
        }
        t = step(&r, t, h, stop);
        get_outputs(&r, t, row);
        write_row(out, t, row, d.n_outputs);
        steps++;
    }
    if (fclose(out) != 0) die("cannot write %s", argv[3]);
    check(r.f.Terminate(r.c), "fmi2Terminate", t);
    r.f.FreeInstance(r.c);
    close_library(lib);
    fprintf(stderr, "fmi2cs: %s, binaries/" PLATFORM " on " ARCH ": %zu steps to t = %.17g, FMU state replayed over %d steps\n",
            d.identifier, steps, t, REPLAY);
    return 0;
}
