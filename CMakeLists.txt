cmake_minimum_required(VERSION 3.16)
project(kpmp VERSION 0.6.0 LANGUAGES C CXX
        DESCRIPTION "Knowledge-oriented physics-based motion planning kernel")

# The ABI version: bump KPMP_ABI_VERSION (and the soname) when a released
# function changes its signature or meaning.
set(KPMP_ABI_VERSION 1)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# Only the C ABI is exported from the shared library.
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_C_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(KPMP_BUILD_TESTS "Build the cmocka test suite" ${PROJECT_IS_TOP_LEVEL})
set(KPMP_SANITIZE "" CACHE STRING "Sanitizers to build with: address,undefined or thread (empty: none)")
option(KPMP_FUZZ "Build the fuzz targets for libFuzzer (needs clang; implies address,undefined)" OFF)

if(KPMP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "KPMP_FUZZ needs clang: configure with CC=clang CXX=clang++")
  endif()
  set(KPMP_SANITIZE "address,undefined")
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(KPMP_SANITIZE)
  add_compile_options(-fsanitize=${KPMP_SANITIZE} -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${KPMP_SANITIZE})
  if(KPMP_SANITIZE MATCHES "undefined")
    add_compile_options(-fno-sanitize-recover=all)
  endif()
endif()

include(GNUInstallDirs)
find_package(PkgConfig REQUIRED)
find_package(box2d REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
# OMPL's config gives variables only (no imported target); its ompl.pc is broken.
# Its OMPL_LIBRARIES also lists Boost and ODE development libraries that
# libompl.so already links itself: link libompl alone.
find_package(ompl REQUIRED)
find_library(KPMP_OMPL_LIBRARY NAMES ompl PATHS ${OMPL_LIBRARY_DIRS} REQUIRED)
pkg_check_modules(SERD REQUIRED IMPORTED_TARGET serd-0)

add_subdirectory(src)
add_subdirectory(capi)
add_subdirectory(cli)
add_subdirectory(bench)

if(KPMP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(bindings)
endif()
if(KPMP_BUILD_TESTS OR KPMP_FUZZ)
  add_subdirectory(fuzz)
endif()

include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/kpmpConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/kpmpConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/kpmp)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/kpmpConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
# Relocatable: the prefix is found from where the .pc file lies.
file(RELATIVE_PATH KPMP_PC_TO_PREFIX ${CMAKE_INSTALL_FULL_LIBDIR}/pkgconfig ${CMAKE_INSTALL_PREFIX})
configure_file(cmake/kpmp.pc.in ${CMAKE_CURRENT_BINARY_DIR}/kpmp.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/kpmpConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/kpmpConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/kpmp)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/kpmp.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
install(DIRECTORY scenes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/kpmp/scenes)
