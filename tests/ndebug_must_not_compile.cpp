// Compiled with -DNDEBUG by the test build_refuses_NDEBUG, which passes only if this fails.
#include "flexbeam/ReducedBeam.h"
int flexbeamNdebugProbe() { return 0; }
