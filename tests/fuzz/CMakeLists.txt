# Every seed and regression input of fuzz/ through the fuzzers' entry points, in the normal suite.
imitate_add_test(fuzz_regressions_test SOURCES fuzz_regressions_test.cpp LIBS imitate_fuzz_entry)
