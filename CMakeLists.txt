cmake_minimum_required(VERSION 3.25)
project(pushgrasp VERSION 0.1.0 LANGUAGES CXX)

# Options ------------------------------------------------------------------------------------
option(PUSHGRASP_WERROR "Treat compiler warnings as errors (CI)" OFF)
option(PUSHGRASP_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(PUSHGRASP_EXPENSIVE_CHECKS "Enable CheckInvariants() after every region operation" OFF)
option(PUSHGRASP_BUILD_TESTS "Build the test suite" ON)
option(PUSHGRASP_BUILD_BENCH "Build the benchmarks" ON)
option(PUSHGRASP_FUZZ "Link the fuzz targets with libFuzzer (Clang) and let ctest run them (tests/fuzz)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  # CGAL Boolean operations are ~50x slower unoptimised; default to an optimised build.
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
# Contract violations name their source file relative to the repository (geometry/errors/contract.hpp).
# ccache with CCACHE_BASEDIR passes sources relative to the build directory ("../robot/arm.cpp"),
# so that prefix is mapped too.
file(RELATIVE_PATH PUSHGRASP_SOURCE_FROM_BUILD ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR})
string(REGEX REPLACE "/$" "" PUSHGRASP_SOURCE_FROM_BUILD "${PUSHGRASP_SOURCE_FROM_BUILD}")
add_compile_options(-fmacro-prefix-map=${PROJECT_SOURCE_DIR}/=)
if(PUSHGRASP_SOURCE_FROM_BUILD)
  add_compile_options(-fmacro-prefix-map=${PUSHGRASP_SOURCE_FROM_BUILD}/=)
endif()

# Dependencies (Debian packages; scripts/install-deps.sh installs them) ------------------------
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_package(CGAL REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)

# Warnings for our own targets only (third-party headers are SYSTEM includes).
add_library(pushgrasp_warnings INTERFACE)
target_compile_options(pushgrasp_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
  -Wnon-virtual-dtor -Wcast-align -Woverloaded-virtual)
if(PUSHGRASP_WERROR)
  target_compile_options(pushgrasp_warnings INTERFACE -Werror)
endif()
if(PUSHGRASP_SANITIZE)
  # vptr is off: CGAL's arrangement iterators downcast halfedge/face bases by design
  # (Arrangement_2_iterators.h), which UBSan's vptr check reports as a bad downcast.
  # GCC 12 issues -Wmaybe-uninitialized false positives under ASan at -O1 (seen in std::regex
  # and in CGAL's arrangements); the Release build keeps the warning.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=vptr -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
  add_link_options(-fsanitize=address,undefined -fno-sanitize=vptr)
endif()
if(PUSHGRASP_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "PUSHGRASP_FUZZ needs Clang (libFuzzer); configure with CXX=clang++-14")
endif()
if(PUSHGRASP_EXPENSIVE_CHECKS)
  add_compile_definitions(PUSHGRASP_EXPENSIVE_CHECKS=1)
endif()

# Libraries: one per folder; the link graph is the dependency rule.
add_subdirectory(geometry)
add_subdirectory(regions)
add_subdirectory(robot)
add_subdirectory(planner)
add_subdirectory(apps)

if(PUSHGRASP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PUSHGRASP_BUILD_BENCH)
  add_subdirectory(bench)
endif()
