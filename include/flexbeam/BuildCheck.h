#ifndef FLEXBEAM_BUILD_CHECK_H_
#define FLEXBEAM_BUILD_CHECK_H_

/** @file
Debian's Simbody 3.7 is compiled with assertions on, and SimTK::CacheEntryInfo has members that
exist only without NDEBUG. Code compiled with -DNDEBUG against it disagrees about that class's
layout and crashes in realizeTopology. Every FlexBeam header includes this check so such a
build fails at compile time instead (cmake/FlexBeamCompilerSettings.cmake strips NDEBUG). */

#ifdef NDEBUG
#error "FlexBeam and its clients must be compiled without NDEBUG (Debian's Simbody 3.7 is built with assertions on; see flexbeam/BuildCheck.h)"
#endif

#endif  // FLEXBEAM_BUILD_CHECK_H_
