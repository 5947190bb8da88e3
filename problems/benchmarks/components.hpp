#pragma once
// The seven components of the benchmarks plugin, one per source file.

#include "columba/plugin.hpp"

namespace columba::benchmarks {

Component sphere();
Component rosenbrock();
Component rastrigin();
Component ackley();
Component griewank();
Component schwefel();
Component styblinski_tang();

}  // namespace columba::benchmarks
