# SPDX-License-Identifier: MIT
# report.html in a real browser: headless Chromium (Debian's package; no browser is downloaded)
# driven by playwright-core, which `npm ci` installed into the build tree with the chart library
# (cmake/AttcalReportAssets.cmake). scripts/install-deps.sh installs chromium and node.
find_program(ATTCAL_NODE node REQUIRED DOC "Node.js, for the browser test (scripts/install-deps.sh)")
set(ATTCAL_CHROMIUM /usr/bin/chromium CACHE FILEPATH "Chromium for the browser test")

# attcal_browser_test(NAME [ARGS...]): report_test.cjs on a trial, its output under NAME/.
function(attcal_browser_test name)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/${name})
  add_test(NAME browser.${name}
           COMMAND ${ATTCAL_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/report_test.cjs --attcal $<TARGET_FILE:attcal>
                   --node-modules ${ATTCAL_WEB_DIR}/node_modules --chromium ${ATTCAL_CHROMIUM} --out ${out}
                   --screenshot ${out}/report.png ${ARGN})
  set_tests_properties(browser.${name} PROPERTIES LABELS browser TIMEOUT 300)
endfunction()

# The shipped demo (301 epochs, every one drawn); screenshot in demo_report/report.png.
attcal_browser_test(demo_report)
# A trial longer than the display buckets: 2000 s at 5 Hz, drawn as min/max per bucket.
attcal_browser_test(long_trial_report --simulate ${CMAKE_CURRENT_SOURCE_DIR}/long_trial.toml --expect-reduced)
# A comparison with another sensor on the real logs (tests/reference): the Palmer's Seapath 200
# against its Seapath 330 (three angles), and a gyrocompass against a Seapath (heading only).
attcal_browser_test(reference_report --survey ${PROJECT_BINARY_DIR}/tests/reference/surveys/nbp1406_s200_vs_s330.toml)
attcal_browser_test(reference_heading_report --survey ${PROJECT_BINARY_DIR}/tests/reference/surveys/skq_gyro1_vs_seapath.toml)
# From raw observations: the shipped four-antenna RINEX scenario (its baselines computed in the run).
attcal_browser_test(rinex_report --simulate ${PROJECT_SOURCE_DIR}/data/scenarios/rinex.toml)
