// Sanitizer builds only (GRANWAVE_SANITIZE, linked into every executable by CMakeLists.txt):
// dlclose does nothing, so that Open MPI's and PETSc's plugins stay mapped until LeakSanitizer runs
// at exit. When MPI_Finalize unloads them first, their never-freed registries are reported from an
// "<unknown module>", which no suppression can name, and would hide a leak of our own among
// a hundred false ones. Unloading at exit frees nothing that the exit does not free anyway.
extern "C" int dlclose(void* /*handle*/) noexcept { return 0; }
