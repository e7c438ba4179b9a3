// Compile test (CTest: client_using_namespace_SimTK_compiles): a Simbody client with
// `using namespace SimTK;` at file scope, after its includes, calls every public function that
// returns a fixed-size Eigen type. Before FlexibleBeam.h completed those types itself, GCC
// instantiated them here and found SimTK's catch-all operator!= (SimTKcommon/internal/common.h)
// in Eigen's own `SizeAtCompileTime != 2`: "call to non-constexpr function
// SimTK::operator!=". Names of Eigen types need the leading :: here: SimTK has a class Eigen.

#include <Simbody.h>

#include <cmath>

#include "flexbeam/FlexBeam.h"

using namespace SimTK;

double sectionLoads(const flexbeam::ReducedBeam& beam, const ::Eigen::VectorXd& q) {
    const ::Eigen::Matrix<double, 6, 1> loads = beam.calcSectionLoads(0.5, q);
    const auto again = beam.calcSectionLoads(0.25, q);
    return loads(0) + again(1) + (loads - again).norm() + double(loads != again);
}

double sectionPoseJacobian(const flexbeam::ReducedBeam& beam, const ::Eigen::VectorXd& q) {
    const ::Eigen::Matrix<double, 6, ::Eigen::Dynamic> J = beam.calcSectionPoseJacobian(0.5, q);
    return (J * q)(0);
}

double modeDeflection(const flexbeam::FlexibleBeam& beam,
                      const flexbeam::SystemLinearization& linearization,
                      const flexbeam::SystemMode& mode) {
    const auto deflection = beam.calcModeDeflection(linearization, mode, 0.1);
    return std::abs(deflection(0));
}
