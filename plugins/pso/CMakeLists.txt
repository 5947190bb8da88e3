columba_add_plugin(pso SOURCES pso.cpp)
# Lets the vectoriser turn the move's clamps into vector min/max; values are unchanged: nothing
# here reads floating-point exception flags. No contraction into FMA, so the AVX2 clone
# (COLUMBA_VECTOR_CLONES) gives the baseline's bits.
target_compile_options(columba_plugin_pso PRIVATE -fno-trapping-math -ffp-contract=off)
