// The benchmarks plugin: seven classic test functions, each a problem component with a `dim`
// option.

#include "components.hpp"

COLUMBA_PLUGIN(columba::benchmarks::sphere(), columba::benchmarks::rosenbrock(),
               columba::benchmarks::rastrigin(), columba::benchmarks::ackley(),
               columba::benchmarks::griewank(), columba::benchmarks::schwefel(),
               columba::benchmarks::styblinski_tang())
