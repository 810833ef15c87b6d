/* Test fixture: a shared object with only two of the fmi2 functions, to check that the
 * importer names the first missing one. */
const char* fmi2GetTypesPlatform(void) { return "default"; }
const char* fmi2GetVersion(void) { return "2.0"; }
