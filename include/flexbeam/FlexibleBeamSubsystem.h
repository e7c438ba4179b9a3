#ifndef FLEXBEAM_FLEXIBLE_BEAM_SUBSYSTEM_H_
#define FLEXBEAM_FLEXIBLE_BEAM_SUBSYSTEM_H_

/** @file
The force subsystem that owns the modal state of every flexible element in a MultibodySystem
and couples it exactly to Simbody's equations (docs/simbody.md).

Create it after every other force subsystem (it must see all other forces when it realizes
Dynamics; realizeTopology() throws otherwise):
@code
  MultibodySystem system;  SimbodyMatterSubsystem matter(system);
  GeneralForceSubsystem forces(system);
  flexbeam::FlexibleBeamSubsystem beams(system);   // last
@endcode
MultibodySystem::calcKineticEnergy() reports Simbody's matter only; the elements' kinetic energy
beyond it is calcKineticEnergy() here, and calcEnergy() gives the whole system's energy. */

#include <Simbody.h>

#include "flexbeam/BuildCheck.h"

namespace flexbeam {

namespace internal {
class SubsystemAccess;
}

class FlexibleBeamSubsystem : public SimTK::ForceSubsystem {
public:
    /** Adds itself to `system`, which takes ownership. */
    explicit FlexibleBeamSubsystem(SimTK::MultibodySystem& system);

    int getNumElements() const;

    /** Kinetic energy of the elements beyond what Simbody's matter subsystem reports
    (Velocity stage). */
    SimTK::Real calcKineticEnergy(const SimTK::State& state) const;
    /** Total energy of the whole system: Simbody's kinetic and potential energy (which includes
    this subsystem's potential energy) plus calcKineticEnergy() (Dynamics stage). */
    SimTK::Real calcEnergy(const SimTK::State& state) const;
    /** Largest difference between the interface accelerations predicted by the coupling at
    Dynamics stage and those Simbody computed at Acceleration stage: round-off when all is well
    (Acceleration stage). */
    SimTK::Real getCouplingResidual(const SimTK::State& state) const;
    /** Makes a state you set by hand consistent with the beams' constraints: each inextensible
    beam's tip axial mobility (and its rate) is set from the other tip mobilities and the normal
    modes so that the axial stretch is zero (Model stage; docs/simbody.md §3.5). The integrators
    keep it so; call this after changing q, u or Z yourself. */
    void projectConstraints(SimTK::State& state) const;

    const SimTK::MultibodySystem& getMultibodySystem() const;

    SimTK_PIMPL_DOWNCAST(FlexibleBeamSubsystem, SimTK::ForceSubsystem);

private:
    // The implementation, private as Simbody's handles keep their reps: the library reaches it
    // through internal::SubsystemAccess (docs/simbody.md §2.1).
    class Guts;
    const Guts& getGuts() const;
    Guts& updGuts();
    friend class internal::SubsystemAccess;
};

}  // namespace flexbeam

#endif  // FLEXBEAM_FLEXIBLE_BEAM_SUBSYSTEM_H_
