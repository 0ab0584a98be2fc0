// Sanitizer defaults for every fuzz target, so that a run by hand behaves as scripts/fuzz.sh's
// (ASAN_OPTIONS and UBSAN_OPTIONS still override them). ASan's quarantine of freed memory
// (256 MB by default) counts against libFuzzer's -rss_limit_mb=256: at 16 MB it leaves room for
// the inputs' own memory, still catching a use after a recent free.
extern "C" const char* __asan_default_options() { return "quarantine_size_mb=16:detect_leaks=1"; }
extern "C" const char* __ubsan_default_options() { return "print_stacktrace=1:halt_on_error=1"; }
