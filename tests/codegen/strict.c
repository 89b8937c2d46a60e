/* Includes a generated C header and has every function in it emitted, so the
 * strict-flags test compiles all of it and the disassembly test finds
 * NS_evaluate. HEADER names the header; NS is its prefix. */
#include HEADER

#if !defined(__STDC_VERSION__) || __STDC_VERSION__ != 199901L
#error "compile this as C99"
#endif

#define JOIN_(a, b) a##b
#define JOIN(a, b) JOIN_(a, b)
#define NAME(suffix) JOIN(NS, suffix)

typedef NAME(_outputs) (*scalar_form)(const NAME(_inputs) *);
typedef void (*array_of_structs)(const NAME(_inputs) *, NAME(_outputs) *, size_t);
typedef void (*struct_of_arrays)(const NAME(_input_arrays) *, const NAME(_output_arrays) *, size_t);

scalar_form probe_scalar(void);
array_of_structs probe_array_of_structs(void);
struct_of_arrays probe_struct_of_arrays(void);

scalar_form probe_scalar(void) { return &NAME(_evaluate); }
array_of_structs probe_array_of_structs(void) { return &NAME(_evaluate_aos); }
struct_of_arrays probe_struct_of_arrays(void) { return &NAME(_evaluate_soa); }
