# columba/gradient_check.hpp, the helper plugin authors test their gradients with.
columba_add_test(gradient_check_test SOURCES gradient_check_test.cpp)
