// ThreadSanitizer suppressions, linked into every executable of a thread-sanitized build
// (robostral_sanitizer_support in cmake/RobostralOptions.cmake).
// Only libraries that are not built with TSan are named, so the project's own threads are still
// checked: GDAL (pulled in by OpenCV's image codecs) takes its own mutexes in an order TSan reports as
// a potential deadlock, and Cyclone DDS's internal threads synchronise in ways TSan cannot see.
extern "C" const char* __tsan_default_suppressions();

extern "C" const char* __tsan_default_suppressions() {
  return "deadlock:libgdal.so\n"
         "race:libddsc.so\n"
         "deadlock:libddsc.so\n";
}
