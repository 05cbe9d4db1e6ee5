attcal_test(gnss_test SOURCES rinex_obs_test.cpp rinex_obs_real_test.cpp rinex_nav_test.cpp orbit_reference_test.cpp
            spp_test.cpp spp_real_test.cpp pos_writer_test.cpp
            LIBS attcal::gnss attcal::io)
attcal_test(gnss_lambda_test SOURCES lambda_test.cpp rigid_body_check_test.cpp LIBS attcal::gnss)

# RTKLIB as a peer: rnx2rtkp (Debian package rtklib, scripts/install-deps.sh) runs at test time on
# the real files; its solutions and trace are what gnss_rtklib_test compares against.
find_program(ATTCAL_RNX2RTKP rnx2rtkp)
set(gnss_data ${ATTCAL_SHARED_DIR}/data/gnss-real)
set(rtklib_out ${CMAKE_CURRENT_BINARY_DIR}/rtklib)
add_test(NAME gnss.rtklib_mosaic_base
         COMMAND ${CMAKE_COMMAND} -DRNX2RTKP=${ATTCAL_RNX2RTKP} -DCONF=${CMAKE_CURRENT_SOURCE_DIR}/rtklib/single.conf
                 -DOUT=${rtklib_out}/base_single.pos
                 "-DINPUTS=${gnss_data}/mosaic-x5-1m-static/base.obs|${gnss_data}/mosaic-x5-1m-static/base.nav"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/rtklib/run_rnx2rtkp.cmake)
set_tests_properties(gnss.rtklib_mosaic_base PROPERTIES FIXTURES_SETUP gnss_rtklib LABELS unit)
foreach(station 0759 3040)
  add_test(NAME gnss.rtklib_geonet_${station}
           COMMAND ${CMAKE_COMMAND} -DRNX2RTKP=${ATTCAL_RNX2RTKP} -DCONF=${CMAKE_CURRENT_SOURCE_DIR}/rtklib/single.conf
                   -DOUT=${rtklib_out}/geonet_${station}_single.pos
                   "-DINPUTS=${gnss_data}/geonet-0759-3040-3km/${station}0920.05o|${gnss_data}/geonet-0759-3040-3km/${station}0920.05n"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/rtklib/run_rnx2rtkp.cmake)
  set_tests_properties(gnss.rtklib_geonet_${station} PROPERTIES FIXTURES_SETUP gnss_rtklib LABELS unit)
endforeach()
add_executable(gnss_rtklib_test rtklib_peer_test.cpp)
target_link_libraries(gnss_rtklib_test PRIVATE attcal_test_support attcal::gnss)
target_compile_definitions(gnss_rtklib_test PRIVATE ATTCAL_RTKLIB_OUT="${rtklib_out}")
gtest_discover_tests(gnss_rtklib_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit FIXTURES_REQUIRED gnss_rtklib)
attcal_test(gnss_baseline_test SOURCES double_difference_test.cpp baseline_filter_test.cpp baseline_real_test.cpp LIBS attcal::gnss)
attcal_test(gnss_baselines_out_test SOURCES baselines_csv_test.cpp LIBS attcal::gnss attcal::io)
attcal_test(gnss_baseline_geonet_test SOURCES baseline_geonet_test.cpp LIBS attcal::gnss)
