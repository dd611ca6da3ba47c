# SPDX-License-Identifier: BSD-3-Clause
# npm packages, pinned by a package-lock.json in the sources and installed into the build tree
# at build time (never into the sources):
#   web/             uPlot, the chart library of the live page, embedded in the library
#   tests/telemetry  Foxglove's ws-protocol client, ws and playwright-core for the telemetry tests
#   tests/mcap       @mcap/core for the MCAP test
# GLIDETRACK_NPM_PACKAGES=OFF, or no npm on PATH, leaves them out: the live page then draws no
# charts, and the tests that need them report themselves skipped.
option(GLIDETRACK_NPM_PACKAGES "Install the pinned npm packages of web/ and the Node.js tests (npm ci)" ON)
find_program(GLIDETRACK_NPM npm)
if(GLIDETRACK_NPM_PACKAGES AND NOT GLIDETRACK_NPM)
  message(WARNING "npm not found: the live page will draw no charts and the Node.js tests are skipped (scripts/setup.sh installs npm)")
endif()

# glidetrack_npm_ci(NAME SOURCE_DIR STAMP_VAR): npm ci of SOURCE_DIR's lock into
# <build>/node/NAME at build time; STAMP_VAR is set to the file the install produces (empty when
# npm packages are off). <build>/node/NAME/node_modules holds the packages.
function(glidetrack_npm_ci name source stamp_var)
  set(${stamp_var} "" PARENT_SCOPE)
  if(NOT (GLIDETRACK_NPM_PACKAGES AND GLIDETRACK_NPM))
    return()
  endif()
  set(dir ${PROJECT_BINARY_DIR}/node/${name})
  file(MAKE_DIRECTORY ${dir})
  set(stamp ${dir}/node_modules/.package-lock.json)
  add_custom_command(OUTPUT ${stamp}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${source}/package.json ${source}/package-lock.json ${dir}
    COMMAND ${GLIDETRACK_NPM} ci --no-audit --no-fund --loglevel=error
    WORKING_DIRECTORY ${dir}
    DEPENDS ${source}/package.json ${source}/package-lock.json
    COMMENT "Installing the npm packages of ${name} (npm ci)")
  set(${stamp_var} ${stamp} PARENT_SCOPE)
endfunction()
