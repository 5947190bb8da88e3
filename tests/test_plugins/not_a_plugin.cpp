// A genuine shared library that is not a Columba plugin (no columba_abi_version, no descriptor).

extern "C" __attribute__((visibility("default"))) int columba_test_not_a_plugin() { return 42; }
