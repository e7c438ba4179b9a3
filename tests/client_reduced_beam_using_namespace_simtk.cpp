// Compile test (CTest: client_reduced_beam_using_namespace_SimTK_compiles): a Simbody client
// that includes only the Simbody-free ReducedBeam.h, with `using namespace SimTK;` at file
// scope, calls the functions that return fixed-size Eigen types (see
// client_using_namespace_simtk.cpp for the clash this guards against).

#include <Simbody.h>

#include "flexbeam/ReducedBeam.h"

using namespace SimTK;

double sectionLoadsAndJacobian(const flexbeam::ReducedBeam& beam, const ::Eigen::VectorXd& q) {
    const ::Eigen::Matrix<double, 6, 1> loads = beam.calcSectionLoads(0.5, q);
    const ::Eigen::Matrix<double, 6, ::Eigen::Dynamic> J = beam.calcSectionPoseJacobian(0.5, q);
    return loads(0) + (J * q)(0) + double(loads != beam.calcSectionLoads(0.25, q));
}
