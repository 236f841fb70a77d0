/* rotorsim's own declaration of the FMI 2.0 platform types (standard names and sizes).
 * Written for this project from the FMI 2.0.5 interface description; see
 * ../shared/notes/fmi2-cs-facts.md section 1. */
#ifndef fmi2TypesPlatform_h
#define fmi2TypesPlatform_h

#define fmi2TypesPlatform "default"

typedef void*           fmi2Component;            /* pointer to an FMU instance */
typedef void*           fmi2ComponentEnvironment; /* pointer to the importer's environment */
typedef void*           fmi2FMUstate;             /* pointer to a saved FMU state */
typedef unsigned int    fmi2ValueReference;
typedef double          fmi2Real;
typedef int             fmi2Integer;
typedef int             fmi2Boolean;              /* int, not C++ bool */
typedef char            fmi2Char;
typedef const fmi2Char* fmi2String;
typedef char            fmi2Byte;

#define fmi2True  1
#define fmi2False 0

#endif
