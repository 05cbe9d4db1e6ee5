attcal_module(core SOURCES chi_square.cpp error.cpp tally.cpp)
