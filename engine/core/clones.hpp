#pragma once
// FLOATSWEEP_VECTOR_CLONES before a hot function: GCC on x86-64 compiles it twice, for AVX2
// with FMA (x86-64-v3) and for the baseline, and the program picks the version for the
// processor when it loads (an ifunc); the results agree to round-off. Elsewhere (another
// compiler or architecture) the function is compiled once, as usual.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define FLOATSWEEP_VECTOR_CLONES __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#define FLOATSWEEP_VECTOR_CLONES
#endif
