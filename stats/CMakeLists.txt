# ptdoe::stats — regression ANOVA, Taguchi analysis, weighted-mean fit, expressions, CSV tables.
# Knows nothing of engines or plans: it works on tables of factors and responses.
add_library(ptdoe_stats
  src/analysis.cpp
  src/csv.cpp
  src/expression.cpp
  src/regression.cpp
  src/summary.cpp
  src/taguchi.cpp
  src/text.cpp
  src/weighted_mean.cpp)
add_library(ptdoe::stats ALIAS ptdoe_stats)
target_include_directories(ptdoe_stats PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ptdoe_stats PUBLIC Eigen3::Eigen Boost::headers nlohmann_json::nlohmann_json PRIVATE fmt::fmt)

ptdoe_add_test(stats_tests
  SOURCES tests/regression_test.cpp tests/taguchi_test.cpp tests/weighted_mean_test.cpp tests/expression_test.cpp tests/text_test.cpp tests/analysis_test.cpp tests/summary_test.cpp
  LIBS ptdoe::stats)
