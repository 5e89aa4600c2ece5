# ptdoe::compaction_mc — de Silva's Monte Carlo force-transmission model of die compaction
# (`compaction.mc`): contact statistics, particle equilibrium, random walks, profiles.
add_library(ptdoe_compaction_mc src/contact_statistics.cpp src/transmission.cpp src/profiles.cpp src/engine.cpp)
add_library(ptdoe::compaction_mc ALIAS ptdoe_compaction_mc)
target_include_directories(ptdoe_compaction_mc PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
find_package(OpenMP REQUIRED COMPONENTS CXX)
target_link_libraries(ptdoe_compaction_mc PUBLIC ptdoe::sim Eigen3::Eigen PRIVATE ptdoe::janssen fmt::fmt OpenMP::OpenMP_CXX)

ptdoe_add_test(compaction_mc_tests SOURCES tests/contact_statistics_test.cpp tests/transmission_test.cpp
               tests/engine_test.cpp tests/stress_test.cpp LIBS ptdoe::compaction_mc ptdoe::janssen)

# Benchmark (not a test): walks per second, run time against error, the seed case's curves.
add_executable(compaction_mc_bench bench/mc_bench.cpp)
target_link_libraries(compaction_mc_bench PRIVATE ptdoe::compaction_mc ptdoe::janssen ptdoe::reports fmt::fmt nlohmann_json::nlohmann_json)
