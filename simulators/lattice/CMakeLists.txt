# ptdoe::lattice — the lattice (truss) model of a particle packing, seed 001 (`lattice.shear`).
add_library(ptdoe_lattice src/truss.cpp src/packing.cpp src/settled_packing.cpp src/lattice_model.cpp src/lattice_engine.cpp)
add_library(ptdoe::lattice ALIAS ptdoe_lattice)
target_include_directories(ptdoe_lattice PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ptdoe_lattice PUBLIC ptdoe::sim Eigen3::Eigen PRIVATE ptdoe::dem fmt::fmt)

ptdoe_add_test(lattice_tests SOURCES tests/truss_test.cpp tests/lattice_test.cpp tests/packing_test.cpp LIBS ptdoe::lattice)

# Benchmark (not a test): cost against size, sparse against dense.
add_executable(lattice_bench bench/lattice_bench.cpp)
target_link_libraries(lattice_bench PRIVATE ptdoe::lattice)
