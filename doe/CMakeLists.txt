# ptdoe::doe — plans, orthogonal arrays, column assignment, dispatcher, result store, commands.
add_library(ptdoe_doe
  src/analysis_input.cpp
  src/calibrate.cpp
  src/column_assignment.cpp
  src/commands.cpp
  src/dispatcher.cpp
  src/orthogonal_array.cpp
  src/plan.cpp
  src/response_surface.cpp
  src/result_store.cpp
  src/run_journal.cpp
  src/version.cpp)
add_library(ptdoe::doe ALIAS ptdoe_doe)
add_dependencies(ptdoe_doe ptdoe_build_info)
target_include_directories(ptdoe_doe
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(ptdoe_doe
  PUBLIC ptdoe::sim ptdoe::evaluation ptdoe::engines ptdoe::stats ptdoe::reports yaml-cpp fmt::fmt Threads::Threads
  PRIVATE GSL::gsl Boost::headers)

add_executable(doe src/main.cpp)
target_include_directories(doe PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(doe PRIVATE ptdoe::doe CLI11::CLI11)

ptdoe_add_test(doe_tests
  SOURCES
    tests/orthogonal_array_test.cpp
    tests/column_assignment_test.cpp
    tests/plan_test.cpp
    tests/response_surface_test.cpp
    tests/result_store_test.cpp
    tests/run_journal_test.cpp
    tests/artifact_csv_test.cpp
  LIBS ptdoe::doe ptdoe::janssen)
