# ptdoe::dem_spreading — the powder-spreading scene `dem.spreading` on the DEM engine, and the
# surface-quality metrics of a spread layer.
add_library(ptdoe_dem_spreading src/metrics_command.cpp src/spreading_scene.cpp src/surface_metrics.cpp)
add_library(ptdoe::dem_spreading ALIAS ptdoe_dem_spreading)
target_include_directories(ptdoe_dem_spreading PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# ptdoe::stats for its CSV reader (the layer tables of `doe metrics`).
target_link_libraries(ptdoe_dem_spreading PUBLIC ptdoe::sim ptdoe::dem ptdoe::stats PRIVATE fmt::fmt nlohmann_json::nlohmann_json)

ptdoe_add_test(surface_metrics_tests SOURCES tests/surface_metrics_test.cpp LIBS ptdoe::dem_spreading)
ptdoe_add_test(spreading_tests SOURCES tests/spreading_test.cpp LIBS ptdoe::dem_spreading ptdoe::dem yaml-cpp)
# Whole trials on several heaps (minutes): label `physics`, outside the default suite.
ptdoe_add_test(spreading_physics_tests SOURCES tests/spreading_physics_test.cpp LIBS ptdoe::dem_spreading yaml-cpp LABELS physics)

# Benchmark (not a test): run time against error over the fidelity presets, and the two heap builds.
add_executable(spreading_bench bench/spreading_bench.cpp)
target_link_libraries(spreading_bench PRIVATE ptdoe::dem_spreading ptdoe::reports ptdoe::stats yaml-cpp fmt::fmt)
