# SPDX-License-Identifier: MIT
# The files report.html embeds (report/report_assets.hpp), as data beside the executable:
# <data mirror>/report/{uPlot.iife.min.js, uPlot.min.css, uPlot.LICENSE, report.js, report.css}.
# uPlot comes from npm, pinned by web/package-lock.json and installed with `npm ci` into the
# build tree (web/node_modules, never in the source tree); with the tests, the same `npm ci`
# installs the browser test's driver (playwright-core, a devDependency). Nothing is fetched when
# attcal runs. Included from apps/attcal/CMakeLists.txt, which defines data_mirror.
find_program(ATTCAL_NPM npm REQUIRED DOC "npm, to install the report's chart library (scripts/install-deps.sh)")

set(ATTCAL_WEB_DIR ${PROJECT_BINARY_DIR}/web CACHE INTERNAL "npm's folder in the build tree")
set(web_source ${PROJECT_SOURCE_DIR}/web)
set(npm_flags --no-audit --no-fund)
if(NOT ATTCAL_BUILD_TESTS)
  list(APPEND npm_flags --omit=dev)
endif()
add_custom_command(OUTPUT ${ATTCAL_WEB_DIR}/npm-ci.stamp
  COMMAND ${CMAKE_COMMAND} -E make_directory ${ATTCAL_WEB_DIR}
  COMMAND ${CMAKE_COMMAND} -E copy ${web_source}/package.json ${web_source}/package-lock.json ${ATTCAL_WEB_DIR}
  COMMAND ${ATTCAL_NPM} ci ${npm_flags}
  COMMAND ${CMAKE_COMMAND} -E touch ${ATTCAL_WEB_DIR}/npm-ci.stamp
  WORKING_DIRECTORY ${ATTCAL_WEB_DIR}
  DEPENDS ${web_source}/package.json ${web_source}/package-lock.json
  COMMENT "npm ci: the report's chart library")

set(uplot ${ATTCAL_WEB_DIR}/node_modules/uplot)
set(report_assets ${data_mirror}/report)
add_custom_command(OUTPUT ${report_assets}/.stamp
  COMMAND ${CMAKE_COMMAND} -E make_directory ${report_assets}
  COMMAND ${CMAKE_COMMAND} -E copy ${uplot}/dist/uPlot.iife.min.js ${uplot}/dist/uPlot.min.css ${report_assets}
  COMMAND ${CMAKE_COMMAND} -E copy ${uplot}/LICENSE ${report_assets}/uPlot.LICENSE
  COMMAND ${CMAKE_COMMAND} -E copy ${web_source}/report.js ${web_source}/report.css ${report_assets}
  COMMAND ${CMAKE_COMMAND} -E touch ${report_assets}/.stamp
  DEPENDS ${ATTCAL_WEB_DIR}/npm-ci.stamp ${web_source}/report.js ${web_source}/report.css
  COMMENT "The report's chart library, script and style beside the executable")
add_custom_target(attcal_report_assets ALL DEPENDS ${report_assets}/.stamp)
