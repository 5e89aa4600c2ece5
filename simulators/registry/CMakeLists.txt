# ptdoe::engines — the registry of engine kinds (see engine_table.inc for how to add one).
add_library(ptdoe_engines registry.cpp)
add_library(ptdoe::engines ALIAS ptdoe_engines)
target_include_directories(ptdoe_engines PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(ptdoe_engines PUBLIC ptdoe::sim PRIVATE ptdoe::janssen ptdoe::compaction_mc ptdoe::dem_spreading ptdoe::dem ptdoe::lattice)
