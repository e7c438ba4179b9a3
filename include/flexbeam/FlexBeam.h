#ifndef FLEXBEAM_FLEXBEAM_H_
#define FLEXBEAM_FLEXBEAM_H_

/** @file
Everything FlexBeam offers, in one include (as Simbody.h is for Simbody): the beam data and
reduced model (free of Simbody), the subsystem, single beams and beams in series, statics,
linearization about a steady state, and parallel sweeps. */

#include "flexbeam/BeamSection.h"
#include "flexbeam/ReductionOptions.h"
#include "flexbeam/BeamStationTable.h"
#include "flexbeam/FlexibleBeam.h"
#include "flexbeam/FlexibleBeamSeries.h"
#include "flexbeam/FlexibleBeamSubsystem.h"
#include "flexbeam/Linearization.h"
#include "flexbeam/ParallelSweep.h"
#include "flexbeam/ReducedBeam.h"
#include "flexbeam/SpinUpMotion.h"
#include "flexbeam/StaticEquilibrium.h"

#endif  // FLEXBEAM_FLEXBEAM_H_
