// The parts of Simbody the multibody model uses, for C++20. Simbody 3.7's index types compare with
// an int only (operator==(int) plus a conversion to int), so comparing two indices of the same type
// is ambiguous under C++20's reversed-operator rules, and simmath's ContactGeometry.h does exactly that
// in inline code. An exact-match comparison for Simbody index types, declared before those headers,
// resolves it with the meaning the headers intend (compare the integer values).
//
// Debian's Simbody 3.7 is built without NDEBUG, and some of its inline code and class layouts differ
// with NDEBUG (a release build of ours crashed in State::realizeModel). So the Simbody headers are read
// with NDEBUG undefined, and NDEBUG is restored afterwards for the rest of the file.
#pragma once

#ifdef NDEBUG
#undef NDEBUG
#define LGSIM_RESTORE_NDEBUG
#endif
#include <cassert>

#include <SimTKcommon.h>

#include <concepts>

namespace SimTK {
template <class Index>
  requires requires(const Index& i) {
    { i.isValidExtended() } -> std::same_as<bool>;
    static_cast<int>(i);
  }
bool operator==(const Index& a, const Index& b) {
  return static_cast<int>(a) == static_cast<int>(b);
}
}  // namespace SimTK

#include <simmath/CPodesIntegrator.h>
#include <simmath/ExplicitEulerIntegrator.h>
#include <simmath/RungeKutta2Integrator.h>
#include <simmath/RungeKutta3Integrator.h>
#include <simmath/RungeKuttaFeldbergIntegrator.h>
#include <simmath/RungeKuttaMersonIntegrator.h>
#include <simmath/SemiExplicitEuler2Integrator.h>
#include <simmath/SemiExplicitEulerIntegrator.h>
#include <simmath/TimeStepper.h>
#include <simmath/VerletIntegrator.h>
#include <simbody/internal/Body.h>
#include <simbody/internal/Force.h>
#include <simbody/internal/Force_Custom.h>
#include <simbody/internal/Visualizer.h>
#include <simbody/internal/Visualizer_Reporter.h>
#include <simbody/internal/Force_Gravity.h>
#include <simbody/internal/GeneralForceSubsystem.h>
#include <simbody/internal/MobilizedBody_Free.h>
#include <simbody/internal/MobilizedBody_Ground.h>
#include <simbody/internal/MobilizedBody_Pin.h>
#include <simbody/internal/MobilizedBody_Planar.h>
#include <simbody/internal/MobilizedBody_Slider.h>
#include <simbody/internal/MultibodySystem.h>
#include <simbody/internal/SimbodyMatterSubsystem.h>

#ifdef LGSIM_RESTORE_NDEBUG
#define NDEBUG
#undef LGSIM_RESTORE_NDEBUG
#include <cassert>
#endif
