# SPDX-License-Identifier: BSD-3-Clause
# Run by CPack (CPACK_PRE_BUILD_SCRIPTS, cmake/packaging.cmake) after it has installed each
# component into its staging folder and before it makes the .deb files. It adds what only a
# Debian package needs, so that a plain `cmake --install` stays as it is:
#  - /usr/share/doc/<package>/ for every package: the files the install put in
#    share/doc/glidetrack for a component of another package move to its own folder;
#    LICENSE gives way to copyright, a DEP-5 (machine-readable) file made from LICENSE and,
#    where the live page embeds it, uPlot's licence; changelog.gz is the Debian changelog of
#    this native package, one entry per release of CHANGELOG.md (gzip -9n);
#  - /usr/share/lintian/overrides/<package> from cmake/debian/<package>.lintian-overrides;
#  - the Python module from lib/python3.X/dist-packages, where Python looks for local
#    installs (/usr/local), to lib/python3/dist-packages, Debian's place for packaged modules;
#  - the compilers' .comment and .note sections out of the (already stripped) binaries and
#    the static library, as dh_strip does, and the archive made deterministic.
cmake_minimum_required(VERSION 3.22)
set(src "${CPACK_GLIDETRACK_SOURCE_DIR}")
set(maintainer "${CPACK_PACKAGE_CONTACT}")
set(version "${CPACK_PACKAGE_VERSION}")
find_program(GZIP gzip REQUIRED)
find_program(DATE date REQUIRED)

# The copyright file: glidetrack's licence, and uPlot's for a package with a binary that
# embeds it (the live page's, in the library's telemetry server: the command and the static
# library; the Python module does not link the server).
file(READ "${src}/LICENSE" license)
string(REGEX MATCH "Copyright \\(c\\) ([^\n]*)" _ "${license}")
set(holders "${CMAKE_MATCH_1}")
string(REGEX REPLACE "^.*\n(Redistribution and use)" "\\1" bsd_text "${license}")
function(license_paragraph text out)  # DEP-5 continuation lines: " text", " ." for a blank line
  string(STRIP "${text}" text)
  string(REPLACE ";" "<semicolon>" text "${text}")  # a list is split at semicolons
  string(REPLACE "\n" ";" lines "${text}")
  set(para "")
  foreach(line IN LISTS lines)
    if(line STREQUAL "")
      string(APPEND para " .\n")
    else()
      string(APPEND para " ${line}\n")
    endif()
  endforeach()
  string(REPLACE "<semicolon>" ";" para "${para}")
  set(${out} "${para}" PARENT_SCOPE)
endfunction()
license_paragraph("${bsd_text}" bsd_para)
set(copyright "Format: https://www.debian.org/doc/packaging-manuals/copyright-format/1.0/
Upstream-Name: glidetrack
Upstream-Contact: ${maintainer}
Comment: glidetrack ${version}, packaged from its sources with CPack
 (cmake/packaging.cmake).

Files: *
Copyright: ${holders}
License: BSD-3-Clause
")
set(uplot "${CPACK_GLIDETRACK_UPLOT_DIR}")
set(licenses "License: BSD-3-Clause\n${bsd_para}")
set(copyright_uplot "")
set(licenses_uplot "${licenses}")
if(EXISTS "${uplot}/dist/uPlot.iife.min.js" AND EXISTS "${uplot}/LICENSE")
  file(READ "${uplot}/package.json" uplot_json)
  string(JSON uplot_version GET "${uplot_json}" version)
  file(READ "${uplot}/LICENSE" mit)
  string(REGEX MATCH "Copyright \\(c\\) ([^\n]*)" _ "${mit}")
  set(uplot_holders "${CMAKE_MATCH_1}")
  string(REGEX REPLACE "^.*\n(Permission is hereby granted)" "\\1" mit_text "${mit}")
  license_paragraph("${mit_text}" mit_para)
  set(copyright_uplot "
Files: node/web/node_modules/uplot/dist/*
Copyright: ${uplot_holders}
License: Expat
Comment: uPlot ${uplot_version} (https://github.com/leeoniya/uPlot), the chart library of
 the live telemetry page, installed from npm at build time (web/package-lock.json) and
 embedded in the library and in the glidetrack command.
")
  string(APPEND licenses_uplot "\nLicense: Expat\n${mit_para}")
endif()

# changelog.gz: the releases of CHANGELOG.md ("## [X.Y.Z] - YYYY-MM-DD"), newest first. A
# version not released there yet is the top entry, UNRELEASED, dated now.
file(STRINGS "${src}/CHANGELOG.md" releases REGEX "^## \\[[0-9][^]]*\\] - [0-9]+-[0-9]+-[0-9]+")
function(changelog_entry package entry_version distribution day out)
  if(day STREQUAL "")
    execute_process(COMMAND ${DATE} -u -R OUTPUT_VARIABLE stamp OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
    set(what "glidetrack ${entry_version}, not released yet; the changes since the last release")
  else()
    execute_process(COMMAND ${DATE} -u -R -d "${day}" OUTPUT_VARIABLE stamp OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
    set(what "Release ${entry_version}; its changes")
  endif()
  set(${out} "${package} (${entry_version}) ${distribution}; urgency=medium

  * ${what} are listed in
    /usr/share/doc/glidetrack/CHANGELOG.md.

 -- ${maintainer}  ${stamp}
" PARENT_SCOPE)
endfunction()

foreach(component IN LISTS CPACK_COMPONENTS_ALL)
  string(TOUPPER "${component}" upper)
  set(package "${CPACK_DEBIAN_${upper}_PACKAGE_NAME}")
  set(root "${CPACK_TEMPORARY_DIRECTORY}/${component}${CPACK_PACKAGING_INSTALL_PREFIX}")
  if(package STREQUAL "" OR NOT IS_DIRECTORY "${root}")
    message(FATAL_ERROR "deb_staging: no package name or staging folder for the component ${component} (${root})")
  endif()
  # The Python module.
  file(GLOB versioned LIST_DIRECTORIES true "${root}/lib/python3.*/dist-packages")
  foreach(dir IN LISTS versioned)
    file(MAKE_DIRECTORY "${root}/lib/python3")
    file(RENAME "${dir}" "${root}/lib/python3/dist-packages")
    get_filename_component(parent "${dir}" DIRECTORY)
    file(REMOVE_RECURSE "${parent}")
  endforeach()
  # ELF files and static libraries; does one embed uPlot (its banner names its repository)?
  set(embeds_uplot OFF)
  file(GLOB_RECURSE files LIST_DIRECTORIES false "${root}/*")
  foreach(f IN LISTS files)
    if(IS_SYMLINK "${f}")
      continue()
    endif()
    file(READ "${f}" magic LIMIT 8 HEX)
    if(magic MATCHES "^7f454c46")
      set(how --remove-section=.comment --remove-section=.note)
    elseif(magic STREQUAL "213c617263683e0a")
      set(how --strip-debug --remove-section=.comment --remove-section=.note --enable-deterministic-archives)
    else()
      continue()
    endif()
    execute_process(COMMAND "${CPACK_GLIDETRACK_STRIP}" ${how} "${f}" RESULT_VARIABLE rc ERROR_VARIABLE err)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "deb_staging: ${CPACK_GLIDETRACK_STRIP} ${how} ${f}: ${err}")
    endif()
    file(STRINGS "${f}" banner REGEX "leeoniya/uPlot" LIMIT_COUNT 1)
    if(banner)
      set(embeds_uplot ON)
    endif()
  endforeach()
  if(embeds_uplot AND copyright_uplot STREQUAL "")
    message(FATAL_ERROR "deb_staging: ${package} embeds uPlot, whose licence is not at ${uplot}/LICENSE")
  endif()
  # The doc folder.
  set(doc "${root}/share/doc/${package}")
  if(NOT package STREQUAL "glidetrack" AND IS_DIRECTORY "${root}/share/doc/glidetrack")
    file(RENAME "${root}/share/doc/glidetrack" "${doc}")
  endif()
  file(MAKE_DIRECTORY "${doc}")
  file(REMOVE "${doc}/LICENSE")
  if(embeds_uplot)
    file(WRITE "${doc}/copyright" "${copyright}${copyright_uplot}\n${licenses_uplot}")
  else()
    file(WRITE "${doc}/copyright" "${copyright}\n${licenses}")
  endif()
  set(entries "")
  set(have_version OFF)
  foreach(line IN LISTS releases)
    string(REGEX MATCH "^## \\[([^]]*)\\] - ([0-9-]+)" _ "${line}")
    set(v "${CMAKE_MATCH_1}")
    set(day "${CMAKE_MATCH_2}")
    if(v STREQUAL version)
      set(have_version ON)
    endif()
    if(entries STREQUAL "" AND NOT have_version)
      changelog_entry("${package}" "${version}" UNRELEASED "" top)
      set(entries "${top}")
    endif()
    changelog_entry("${package}" "${v}" unstable "${day}" entry)
    if(NOT entries STREQUAL "")
      string(APPEND entries "\n")
    endif()
    string(APPEND entries "${entry}")
  endforeach()
  if(entries STREQUAL "")
    changelog_entry("${package}" "${version}" UNRELEASED "" entries)
  endif()
  file(WRITE "${doc}/changelog" "${entries}")
  execute_process(COMMAND ${GZIP} -9nf "${doc}/changelog" COMMAND_ERROR_IS_FATAL ANY)
  file(CHMOD "${doc}/copyright" "${doc}/changelog.gz" PERMISSIONS OWNER_READ OWNER_WRITE GROUP_READ WORLD_READ)
  # Lintian overrides, each with the reason it does not apply.
  set(overrides "${src}/cmake/debian/${package}.lintian-overrides")
  if(EXISTS "${overrides}")
    file(MAKE_DIRECTORY "${root}/share/lintian/overrides")
    configure_file("${overrides}" "${root}/share/lintian/overrides/${package}" COPYONLY)
    file(CHMOD "${root}/share/lintian/overrides/${package}" PERMISSIONS OWNER_READ OWNER_WRITE GROUP_READ WORLD_READ)
  endif()
endforeach()
