// System B's plant properties (tests/magnetic/magnetic_plant_properties.hpp) in 50 digits. (Separate from
// test_magnetic_plant.cpp so that the multiprecision instantiation compiles alone.)
#include "magnetic_plant_properties.hpp"

#include <rapidcheck/gtest.h>

namespace rcac::testing::magnetic_plant {
namespace {

RC_GTEST_PROP(MagneticPlantMp50, EnergyAndMomentumRatesMatchTheTorque, ()) { energy_and_momentum_rates<mp50>(); }
RC_GTEST_PROP(MagneticPlantMp50, MotionDoesNotDependOnTheBodyAxes, ()) { body_axes_invariance<mp50>(); }
RC_GTEST_PROP(MagneticPlantMp50, TorqueIsPerpendicularAndTheFieldIsOnlyRotated, ()) { torque_and_field_geometry<mp50>(); }
RC_GTEST_PROP(MagneticPlantMp50, SaturationKeepsEveryCoilWithinItsLimit, ()) { allocation_and_saturation<mp50>(); }
RC_GTEST_PROP(MagneticRcacMp50, RetrospectiveControlIsTheExactMinimizer, ()) { retrospective_control_is_the_minimizer<mp50>(); }
RC_GTEST_PROP(MagneticRcacMp50, RlsIsTheBatchMinimizerAndThePrintedFormAProjection, ()) { rls_is_the_batch_minimizer<mp50>(); }
RC_GTEST_PROP(MagneticRcacMp50, RefitAllWithAConstantHIsTheRls, ()) { refit_all_with_a_constant_H_is_the_rls<mp50>(); }

}  // namespace
}  // namespace rcac::testing::magnetic_plant
