# ptdoe::evaluation — the one service that runs engines for every command (map / synchronize),
# with its backends.
add_library(ptdoe_evaluation src/evaluator.cpp)
add_library(ptdoe::evaluation ALIAS ptdoe_evaluation)
target_include_directories(ptdoe_evaluation PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ptdoe_evaluation PUBLIC ptdoe::sim Threads::Threads)

ptdoe_add_test(evaluation_tests
  SOURCES tests/evaluator_test.cpp
  LIBS ptdoe::evaluation ptdoe::janssen)
