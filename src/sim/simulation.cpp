// The one translation unit that compiles the engine: Simulation<D> for the three
// dimensions (sim/simulation.hpp declares them extern everywhere else).
#include "sim/simulation_impl.hpp"

namespace undex {

template class Simulation<1>;
template class Simulation<2>;
template class Simulation<3>;

}  // namespace undex
