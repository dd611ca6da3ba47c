# SPDX-License-Identifier: BSD-3-Clause
# The manual pages, made by help2man from the --help of the built command (CMakeLists.txt):
# glidetrack(1), whose SEE ALSO names one page per command, glidetrack-<command>(1) (as git
# and other programs with commands have them), each gzip -9n'd into OUT_DIR.
#   cmake -DGLIDETRACK=exe [-DEMULATOR=...] -DHELP2MAN=... -DGZIP=... -DVERSION=...
#         -DINCLUDE=cmake/glidetrack.h2m -DOUT_DIR=... -DSTAMP=... -P man_pages.cmake
# help2man runs a small wrapper per page, which passes the command's name and shows the
# program as plain `glidetrack` rather than by its path in the build tree.
# SOURCE_DATE_EPOCH, where set, dates the pages (help2man reads it).
set(work "${OUT_DIR}/wrappers")
file(REMOVE_RECURSE "${OUT_DIR}")
file(MAKE_DIRECTORY "${work}")
execute_process(COMMAND ${EMULATOR} "${GLIDETRACK}" --help OUTPUT_VARIABLE help RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "man_pages: ${GLIDETRACK} --help failed (${rc})")
endif()
# The commands: the lines of the "Subcommands:" section, "  name  description".
string(REGEX MATCH "\nSubcommands:\n(.*)" _ "${help}")
string(REGEX REPLACE "\n\n.*" "" section "${CMAKE_MATCH_1}")
string(REPLACE "\n" ";" lines "${section}")
set(commands "")
foreach(line IN LISTS lines)
  if(line MATCHES "^  ([a-z][a-z0-9-]*)  +(.*)$")
    list(APPEND commands "${CMAKE_MATCH_1}")
    set(summary_${CMAKE_MATCH_1} "${CMAKE_MATCH_2}")
  endif()
endforeach()
if(NOT commands)
  message(FATAL_ERROR "man_pages: no commands in the --help of ${GLIDETRACK}")
endif()

function(page name command summary include)
  string(REPLACE ";" " " emulator "${EMULATOR}")
  file(WRITE "${work}/${name}" "#!/bin/sh\n${emulator} '${GLIDETRACK}' ${command} \"$@\" 2>&1 | sed 's|${GLIDETRACK}|glidetrack|g'\n")
  file(CHMOD "${work}/${name}" PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
  execute_process(COMMAND "${HELP2MAN}" --no-info --no-discard-stderr --section=1
      "--version-string=${VERSION}" "--name=${summary}" "--source=glidetrack ${VERSION}"
      "--manual=glidetrack manual" "--include=${include}" "--output=${OUT_DIR}/${name}.1" "${work}/${name}"
    RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "man_pages: help2man failed for ${name}: ${err}")
  endif()
  execute_process(COMMAND "${GZIP}" -9nf "${OUT_DIR}/${name}.1" RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "man_pages: gzip failed for ${name}.1")
  endif()
endfunction()

set(see_also "")
foreach(command IN LISTS commands)
  string(REPLACE "-" "\\-" escaped "${command}")
  string(APPEND see_also ".BR glidetrack\\-${escaped} (1),\n")
endforeach()
file(READ "${INCLUDE}" include_text)
string(REGEX REPLACE "^(#[^\n]*\n)+" "" include_text "${include_text}")
set(docs "the documentation in\n.I share/doc/glidetrack\nof the installation\n(\\fI/usr/share/doc/glidetrack\\fR from the Debian package).\n")
file(WRITE "${work}/glidetrack.h2m" "${include_text}\n[SEE ALSO]\n${see_also}and ${docs}")
page(glidetrack "" "trajectory tracking for underwater gliding robots" "${work}/glidetrack.h2m")
foreach(command IN LISTS commands)
  file(WRITE "${work}/${command}.h2m" "[SEE ALSO]\n.BR glidetrack (1)\nand ${docs}")
  page(glidetrack-${command} ${command} "${summary_${command}}" "${work}/${command}.h2m")
endforeach()
file(REMOVE_RECURSE "${work}")
file(WRITE "${STAMP}" "${commands}\n")
