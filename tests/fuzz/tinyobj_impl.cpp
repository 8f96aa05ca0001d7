// tinyobjloader's implementation compiled here from Debian's header, so that the fuzzers'
// sanitizers and coverage reach inside it (the shared library is not instrumented).
#define TINYOBJLOADER_IMPLEMENTATION
#include <tiny_obj_loader.h>
