# ptdoe::dem — the DEM engine's physics kernels (contacts, cohesion, drag, time step) and particle
# sizes. The engine loop, walls, neighbour search and scenes build on these (issue 4, in progress).
add_library(ptdoe_dem src/bed_scene.cpp src/contact.cpp src/drum_scene.cpp src/engine.cpp src/integration.cpp src/neighbours.cpp src/pair_forces.cpp src/wall_forces.cpp src/output.cpp src/packing.cpp src/repose_scene.cpp src/scene_parts.cpp src/size_distribution.cpp src/walls.cpp)
add_library(ptdoe::dem ALIAS ptdoe_dem)
target_include_directories(ptdoe_dem PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
find_package(OpenMP REQUIRED COMPONENTS CXX)
target_link_libraries(ptdoe_dem PUBLIC ptdoe::sim PRIVATE Boost::headers fmt::fmt OpenMP::OpenMP_CXX)
# sqrt without the errno check, and arithmetic under a condition that may be computed for every
# lane (a select in place of a branch), so that the contact loops vectorise. Neither changes a
# result: the first drops errno, the second the promise that a masked lane raises no FP trap (the
# project enables none); the arithmetic stays IEEE (no reassociation, no FMA).
target_compile_options(ptdoe_dem PRIVATE -fno-math-errno -fno-trapping-math)
# Indexed loads as scalar loads put into the vector, not as gather instructions, where GCC takes
# the choice: the force pass loads 28 values of the two particles of each pair, and on this AMD
# EPYC a gather of 8 doubles costs about 2.7 times what 8 loads put into a vector do (same values,
# so the same bits: the quick trial 9 3.4 % faster, the bed 1.5 %).
if(PTDOE_NATIVE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag("-mtune-ctrl=^use_gather" PTDOE_HAS_NO_GATHER_TUNING)
  if(PTDOE_HAS_NO_GATHER_TUNING)
    target_compile_options(ptdoe_dem PRIVATE "-mtune-ctrl=^use_gather")
  endif()
endif()

ptdoe_add_test(dem_tests SOURCES tests/contact_test.cpp tests/size_distribution_test.cpp tests/engine_test.cpp tests/packing_test.cpp tests/output_test.cpp LIBS ptdoe::dem OpenMP::OpenMP_CXX)

# Benchmark (not a test): the LIGGGHTS baseline bed.
add_executable(dem_bed_bench bench/bed_bench.cpp)
target_link_libraries(dem_bed_bench PRIVATE ptdoe::dem)
target_compile_definitions(dem_bed_bench PRIVATE PTDOE_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
