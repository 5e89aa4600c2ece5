cmake_minimum_required(VERSION 3.25)
project(ptdoe VERSION 0.1.0 LANGUAGES C CXX)

# Design-of-experiments driver for particle-technology simulation.
# One library target per module, each with a ptdoe:: alias; the doe executable stays thin.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PTDOE_BUILD_TESTS "Build the GoogleTest suite" ON)
# The building machine's instruction set makes the DEM kernels about 6 % faster (poured bed, one
# core). Contraction into fused multiply-adds stays off: the results are then bit for bit those of
# a portable build, and a pair's force is exactly antisymmetric in its two particles. Turn it off
# for a binary that must run on other processors.
option(PTDOE_NATIVE "Compile for the processor of the building machine (-march=native)" ON)

# The test suite under AddressSanitizer and UndefinedBehaviorSanitizer (scripts/sanitize.sh), and
# the libFuzzer targets of the readers (scripts/fuzz.sh; clang only, sanitizers included).
option(PTDOE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PTDOE_FUZZ "Build the libFuzzer targets in tests/fuzz (clang; implies PTDOE_SANITIZE)" OFF)
if(PTDOE_SANITIZE OR PTDOE_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(PTDOE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "PTDOE_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(GSL REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(Boost 1.74 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(MPI COMPONENTS C)  # optional: the MPI backend of the evaluator

add_compile_options(-Wall -Wextra -Wpedantic)
if(PTDOE_NATIVE)
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-march=native PTDOE_HAS_MARCH_NATIVE)
  if(PTDOE_HAS_MARCH_NATIVE)
    add_compile_options(-march=native -ffp-contract=off)
  endif()
endif()

# Version string compiled into the program and stored with every result file; the commit it was
# built from, refreshed at every build (doe --version).
configure_file(cmake/version.hpp.in ${CMAKE_BINARY_DIR}/generated/ptdoe/version.hpp @ONLY)
add_custom_target(ptdoe_build_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${CMAKE_BINARY_DIR}/generated/ptdoe/build_info.hpp
          -P ${PROJECT_SOURCE_DIR}/cmake/build_info.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/ptdoe/build_info.hpp
  COMMENT "" VERBATIM)

if(PTDOE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

# ptdoe_add_test(NAME SOURCES... LIBS ... [LABELS ...]): one GoogleTest executable, each TEST registered
# with CTest (with the labels given: `ctest -L physics` runs those, `-LE physics` leaves them out).
function(ptdoe_add_test name)
  if(NOT PTDOE_BUILD_TESTS)
    return()
  endif()
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_compile_definitions(${name} PRIVATE
    PTDOE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PTDOE_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
    PTDOE_DOE_EXE="$<TARGET_FILE:doe>")
  if(T_LABELS)
    gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${T_LABELS}")
  else()
    gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

add_subdirectory(stats)
add_subdirectory(reports)
add_subdirectory(simulators/common)
add_subdirectory(simulators/compaction_janssen)
add_subdirectory(simulators/compaction_mc)
add_subdirectory(simulators/dem)
add_subdirectory(simulators/dem_spreading)
add_subdirectory(simulators/lattice)
add_subdirectory(simulators/registry)
add_subdirectory(evaluation)
add_subdirectory(doe)
add_subdirectory(tests)
