add_executable(attcal main.cpp attitude_command.cpp run_command.cpp correct_command.cpp simulate_command.cpp demo_command.cpp)
target_link_libraries(attcal PRIVATE attcal::trial attcal::sim attcal::io CLI11::CLI11 attcal_build_flags)
# The demo data ships with the source; the installed layout is handled by the packaging.
target_compile_definitions(attcal PRIVATE ATTCAL_DEMO_DIR="${PROJECT_SOURCE_DIR}/data/demo")
