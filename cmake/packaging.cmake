# SPDX-License-Identifier: BSD-3-Clause
# Debian packages of glidetrack, built by CPack from the install components:
#   glidetrack_<version>_<arch>.deb      the CLI, config/, the figure scripts, the docs
#   glidetrack-dev_<version>_<arch>.deb  the library, headers, CMake package, pkg-config file
#   python3-glidetrack_<version>_<arch>.deb  the Python module (native builds only)
# for the architecture of the build: amd64 natively, arm64 from the aarch64 cross build
# (cmake/aarch64-linux-gnu.cmake), e.g. for a Raspberry Pi 4 running 64-bit Raspberry Pi OS
# or Debian 12:
#   cpack --config build/CPackConfig.cmake -B build/packages
#   cpack --config build-aarch64/CPackConfig.cmake -B build-aarch64/packages
# The run-time dependencies are listed here, not computed by dpkg-shlibdeps, so that the
# cross build needs no arm64 packaging tools. tests/install/check_deb.sh proves them
# complete: every shared library the executable needs belongs to a listed package, and the
# paper study runs in a root that holds only the package and those dependencies; it also runs
# lintian on every package (no errors, no warnings).
# What only a Debian package needs (cmake/deb_staging.cmake, run by CPack on the staged files
# before it packs them): each package's /usr/share/doc/<package> with a DEP-5 copyright file
# and a changelog.gz (from LICENSE, the embedded uPlot's licence and CHANGELOG.md), its lintian
# overrides (cmake/debian/<package>.lintian-overrides), and the Python module moved from the
# local-install place lib/python3.X/dist-packages to Debian's lib/python3/dist-packages.
# No Homepage field: the project has no public address yet; set CPACK_DEBIAN_PACKAGE_HOMEPAGE
# when it has one.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(aarch64|arm64)$")
  set(GLIDETRACK_DEB_ARCH arm64)
elseif(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  set(GLIDETRACK_DEB_ARCH amd64)
else()
  set(GLIDETRACK_DEB_ARCH ${CMAKE_SYSTEM_PROCESSOR})
endif()

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME glidetrack)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "The glidetrack contributors")
set(CPACK_PACKAGE_CONTACT "glidetrack contributors <glidetrack@users.noreply.github.com>")
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_COMPONENTS_ALL runtime development)
# The Python module (python/CMakeLists.txt) is built for the build machine's Python only, so
# the cross build has no python3-glidetrack package.
if(GLIDETRACK_BUILD_PYTHON AND NOT CMAKE_CROSSCOMPILING AND NOT GLIDETRACK_SANITIZE)
  list(APPEND CPACK_COMPONENTS_ALL python)
endif()
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_ARCHITECTURE ${GLIDETRACK_DEB_ARCH})
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)

set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME glidetrack)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_DEPENDS "libc6 (>= 2.36), libgcc-s1 (>= 12), libstdc++6 (>= 12), libyaml-cpp0.7 (>= 0.7.0)")
# The figures (study, identify, plot) need Python with numpy and matplotlib.
set(CPACK_DEBIAN_RUNTIME_PACKAGE_RECOMMENDS "python3, python3-numpy, python3-matplotlib")
# The descriptions: the synopsis, then the long description, which CPack indents (and whose
# empty lines it writes as " ."): what glidetrack is, then what the package holds. The summary
# is empty, or CPack would put it (by default the project's DESCRIPTION) before each synopsis.
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "")
set(GLIDETRACK_DEB_ABOUT "glidetrack simulates and controls underwater gliders and gliding robotic
fish. It implements the 6-DOF model of a gliding robotic fish, the
backstepping controller with the modified pitch error, baseline backstepping
and PID, the simulation and experimental studies of the paper, estimation,
parameter identification, path following, and a 10 Hz control runtime for a
robot on a Raspberry Pi with live telemetry for Foxglove and the browser.")
set(CPACK_DEBIAN_RUNTIME_DESCRIPTION "trajectory tracking for underwater gliding robots
${GLIDETRACK_DEB_ABOUT}

This package holds the glidetrack command with its manual pages and bash
completion, the shipped configs (glidetrack study paper_simulation), the
figure scripts (with python3-matplotlib) and the documentation.")

set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_NAME glidetrack-dev)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_DEPENDS
  "glidetrack (= ${PROJECT_VERSION}), libeigen3-dev (>= 3.4), nlohmann-json3-dev (>= 3.10), libyaml-cpp-dev")
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_SECTION libdevel)
set(CPACK_DEBIAN_DEVELOPMENT_DESCRIPTION "trajectory tracking for underwater gliding robots - development files
${GLIDETRACK_DEB_ABOUT}

This package holds the static C++17 library libglidetrack.a, its headers,
the CMake package (find_package(glidetrack)) and the pkg-config file
glidetrack.pc, for programs built on the library.")

# python3-glidetrack: the module for Debian 12's Python 3.11, in /usr/lib/python3/dist-packages
# (the extension's name carries its cpython-311 tag), and the Python tutorials. It reads the
# shipped configs of the glidetrack package.
set(CPACK_DEBIAN_PYTHON_PACKAGE_NAME python3-glidetrack)
set(CPACK_DEBIAN_PYTHON_PACKAGE_DEPENDS
  "glidetrack (= ${PROJECT_VERSION}), python3 (>= 3.11), python3 (<< 3.12), python3-numpy, libc6 (>= 2.36), libgcc-s1 (>= 12), libstdc++6 (>= 12), libyaml-cpp0.7 (>= 0.7.0)")
set(CPACK_DEBIAN_PYTHON_PACKAGE_RECOMMENDS "python3-matplotlib")
set(CPACK_DEBIAN_PYTHON_PACKAGE_SECTION python)
set(CPACK_DEBIAN_PYTHON_DESCRIPTION "trajectory tracking for underwater gliding robots - Python 3 module
${GLIDETRACK_DEB_ABOUT}

This package holds the Python 3 module: import glidetrack gives the model,
references, controllers and their presets, simulation runs and studies,
estimation and identification, with logs as numpy arrays. Controllers and
references may be written in Python. Tutorials are in
/usr/share/doc/python3-glidetrack/examples/python.")

# cmake/deb_staging.cmake reads these.
set(CPACK_GLIDETRACK_SOURCE_DIR ${PROJECT_SOURCE_DIR})
set(CPACK_GLIDETRACK_STRIP ${CMAKE_STRIP})
# The uPlot files embedded in the library for the live page (CMakeLists.txt), with its licence.
set(CPACK_GLIDETRACK_UPLOT_DIR ${GLIDETRACK_UPLOT_DIR}/..)
set(CPACK_PRE_BUILD_SCRIPTS ${PROJECT_SOURCE_DIR}/cmake/deb_staging.cmake)

include(CPack)
