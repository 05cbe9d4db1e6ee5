add_executable(attcal main.cpp attitude_command.cpp run_command.cpp correct_command.cpp simulate_command.cpp demo_command.cpp)
target_sources(attcal PRIVATE data_dir.cpp man_page.cpp)
target_sources(attcal PRIVATE progress.cpp)
target_sources(attcal PRIVATE plan_command.cpp)
target_link_libraries(attcal PRIVATE attcal::plan)
target_sources(attcal PRIVATE gnss_info_command.cpp spp_command.cpp)
target_sources(attcal PRIVATE baselines_command.cpp)
target_link_libraries(attcal PRIVATE attcal::gnss)
target_link_libraries(attcal PRIVATE attcal::trial attcal::sim attcal::io CLI11::CLI11 attcal_build_flags attcal_allocator)
install(TARGETS attcal RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)

# The build tree mirrors the installed layout for the data the executable reads (data_dir.hpp):
# <folder of the executable>/../share/attcal.
file(GLOB_RECURSE attcal_data CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/data/demo/* ${PROJECT_SOURCE_DIR}/data/scenarios/*)
set(data_mirror ${CMAKE_CURRENT_BINARY_DIR}/../share/attcal)
add_custom_command(OUTPUT ${data_mirror}/.stamp
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${PROJECT_SOURCE_DIR}/data/demo ${data_mirror}/demo
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${PROJECT_SOURCE_DIR}/data/scenarios ${data_mirror}/scenarios
  COMMAND ${CMAKE_COMMAND} -E touch ${data_mirror}/.stamp
  DEPENDS ${attcal_data} COMMENT "Data beside the executable")
add_custom_target(attcal_data ALL DEPENDS ${data_mirror}/.stamp)
include(AttcalReportAssets)
add_dependencies(attcal attcal_report_assets)

# Manual pages from the CLI definitions (man_page.hpp), installed gzipped.
set(man_dir ${PROJECT_BINARY_DIR}/man)
set(man_gz_dir ${PROJECT_BINARY_DIR}/man-gz)
add_custom_command(OUTPUT ${man_dir}/attcal.1 ${man_gz_dir}/attcal.1.gz
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${man_dir}
  COMMAND attcal --man-pages ${man_dir}
  COMMAND ${CMAKE_COMMAND} -DMAN_DIR=${man_dir} -DOUT_DIR=${man_gz_dir} -P ${CMAKE_CURRENT_SOURCE_DIR}/gzip_man_pages.cmake
  DEPENDS attcal ${CMAKE_CURRENT_SOURCE_DIR}/gzip_man_pages.cmake COMMENT "Manual pages")
add_custom_target(attcal_man ALL DEPENDS ${man_dir}/attcal.1 ${man_gz_dir}/attcal.1.gz)
install(DIRECTORY ${man_gz_dir}/ DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 COMPONENT runtime)
