# SPH3D: a package of LAMMPS styles (3-D weakly compressible SPH) built as one
# shared library against the LAMMPS that Debian 12 ships (liblammps0, 29 Sep 2021).
cmake_minimum_required(VERSION 3.16)
project(SPH3D VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 11)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# -fno-math-errno: sqrt need not set errno, so that the pair loops vectorise
# (bench/peer/build.sh compiles the peer with the same flags)
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG -fno-math-errno")

# --- the installed LAMMPS library --------------------------------------------
find_library(LAMMPS_LIBRARY NAMES lammps
             HINTS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE} /usr/lib/x86_64-linux-gnu)
if(NOT LAMMPS_LIBRARY)
  message(FATAL_ERROR "SPH3D: liblammps not found; install Debian's liblammps-dev (tools/setup.sh does)")
endif()

# --- headers that match it: src/ of the Debian source package of that version ---
set(LAMMPS_SOURCE_DIR "" CACHE PATH "src/ folder of the LAMMPS source matching the installed library")
if(NOT EXISTS "${LAMMPS_SOURCE_DIR}/version.h" OR NOT EXISTS "${LAMMPS_SOURCE_DIR}/fmt/format.h")
  message(FATAL_ERROR "SPH3D: LAMMPS_SOURCE_DIR='${LAMMPS_SOURCE_DIR}' holds no LAMMPS src/ with fmt/. "
                      "Run tools/setup.sh (or 'make build'), which fetches the matching headers.")
endif()
file(STRINGS "${LAMMPS_SOURCE_DIR}/version.h" _ver REGEX "LAMMPS_VERSION")
string(REGEX REPLACE ".*\"(.*)\".*" "\\1" SPH3D_LAMMPS_VERSION "${_ver}")

# refuse headers from another version than the installed library
find_program(DPKG_QUERY dpkg-query)
if(DPKG_QUERY AND EXISTS "${LAMMPS_SOURCE_DIR}/../debian-version")
  execute_process(COMMAND ${DPKG_QUERY} -W -f=\${Version} liblammps0
                  OUTPUT_VARIABLE _binver RESULT_VARIABLE _rc ERROR_QUIET)
  file(STRINGS "${LAMMPS_SOURCE_DIR}/../debian-version" _srcver)
  string(REGEX REPLACE "\\+b[0-9]+$" "" _binsrc "${_binver}")
  if(_rc EQUAL 0 AND NOT _binsrc STREQUAL _srcver)
    message(FATAL_ERROR "SPH3D: the headers in ${LAMMPS_SOURCE_DIR} are from LAMMPS source ${_srcver}, "
                        "but the installed liblammps0 is ${_binver}. Rerun tools/setup.sh.")
  endif()
endif()
message(STATUS "SPH3D: building against LAMMPS ${SPH3D_LAMMPS_VERSION} (${LAMMPS_LIBRARY})")

# --- MPI: the Open MPI that liblammps uses ---------------------------------------
find_package(MPI REQUIRED COMPONENTS CXX)

file(GLOB SPH3D_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/SPH3D/*.cpp)
add_library(sph3d SHARED ${SPH3D_SOURCES})
target_include_directories(sph3d PRIVATE ${CMAKE_SOURCE_DIR}/src/SPH3D ${LAMMPS_SOURCE_DIR})
# Debian's liblammps is built with these: the integer sizes must agree
target_compile_definitions(sph3d PRIVATE LAMMPS_SMALLBIG OMPI_SKIP_MPICXX)
target_compile_options(sph3d PRIVATE -Wall -Wextra -Wno-unused-parameter)
# the vector paths of the hot loops give the same bits only without fused multiply-adds (sph3d_simd.h)
set_source_files_properties(${CMAKE_SOURCE_DIR}/src/SPH3D/sph3d_simd.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
target_link_libraries(sph3d PRIVATE ${LAMMPS_LIBRARY} MPI::MPI_CXX)
set_target_properties(sph3d PROPERTIES OUTPUT_NAME sph3d
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
install(TARGETS sph3d LIBRARY DESTINATION lib)
