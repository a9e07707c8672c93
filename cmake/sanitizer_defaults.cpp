// Linked into every executable of a sanitizer build (-DSYMDYN_SANITIZE=..., and the fuzz
// harnesses of -DSYMDYN_FUZZ=ON): the defaults the sanitizer runtimes read at start-up.
//
// LeakSanitizer: CLN allocates a string in a static initializer (cl_prin_globals_init_helper)
// and never frees it; that is not ours and happens once per process. The stack of an allocation
// made inside the uninstrumented libcln ends there, so the suppression names the library. A
// leaked GiNaC or symdyn object is still reported: it is a direct leak allocated outside libcln.
extern "C" const char* __lsan_default_suppressions() { return "leak:libcln.so\n"; }
// ... and without the "Suppressions used" table at exit: the CLI's stderr must stay one error
// line (the tests check it).
extern "C" const char* __lsan_default_options() { return "print_suppressions=0"; }

// UndefinedBehaviorSanitizer: a stack trace with every report (the build also passes
// -fno-sanitize-recover, so the first report ends the process with a failure).
extern "C" const char* __ubsan_default_options() { return "print_stacktrace=1"; }
