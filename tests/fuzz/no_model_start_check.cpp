// The fuzz targets exercise the input parsers without Simbody: the one model computation of a load, the multibody
// trim's start check (scenarios/io/model_start_check.cpp), is left out of them. The ordinary build's corpus replay
// (replay_*) links the real one.
#include "scenarios/io/model_start_check.hpp"

namespace lgsim {

void checkModelStart(const Scenario&) {}

}  // namespace lgsim
