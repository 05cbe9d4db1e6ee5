attcal_module(core SOURCES error.cpp tally.cpp)
