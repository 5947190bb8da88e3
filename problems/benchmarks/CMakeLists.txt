columba_add_plugin(benchmarks SOURCES
  plugin.cpp
  sphere.cpp
  rosenbrock.cpp
  rastrigin.cpp
  ackley.cpp
  griewank.cpp
  schwefel.cpp
  styblinski_tang.cpp)
