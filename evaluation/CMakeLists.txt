# ptdoe::evaluation — the one service that runs engines for every command (map / synchronize),
# with its backends.
# The MPI backend is built when Open MPI's headers are there (setup installs libopenmpi-dev);
# without them `doe` runs everywhere else and says so under mpirun.
if(MPI_C_FOUND)
  set(PTDOE_MPI_SOURCE src/mpi_evaluator.cpp)
else()
  set(PTDOE_MPI_SOURCE src/mpi_unavailable.cpp)
endif()
add_library(ptdoe_evaluation src/evaluator.cpp src/wire.cpp ${PTDOE_MPI_SOURCE})
add_library(ptdoe::evaluation ALIAS ptdoe_evaluation)
target_include_directories(ptdoe_evaluation PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ptdoe_evaluation PUBLIC ptdoe::sim Threads::Threads PRIVATE nlohmann_json::nlohmann_json)
if(MPI_C_FOUND)
  target_link_libraries(ptdoe_evaluation PRIVATE MPI::MPI_C)
  # The C interface only: no C++ bindings (deprecated, and a library of their own to link).
  target_compile_definitions(ptdoe_evaluation PRIVATE OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
endif()

ptdoe_add_test(evaluation_tests
  SOURCES tests/evaluator_test.cpp
  LIBS ptdoe::evaluation ptdoe::janssen)
