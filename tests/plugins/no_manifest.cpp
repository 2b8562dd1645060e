// A shared library that is not a CharToon plugin at all.
extern "C" __attribute__((visibility("default"))) int someOtherFunction() { return 7; }
