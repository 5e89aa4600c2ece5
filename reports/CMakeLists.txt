# ptdoe::reports — report.md and a self-contained report.html with gnuplot plots.
add_library(ptdoe_reports src/document.cpp src/gnuplot.cpp src/line_plot.cpp src/report.cpp)
add_library(ptdoe::reports ALIAS ptdoe_reports)
target_include_directories(ptdoe_reports PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ptdoe_reports PUBLIC ptdoe::stats PRIVATE fmt::fmt Boost::headers)

ptdoe_add_test(reports_tests SOURCES tests/report_test.cpp LIBS ptdoe::reports)
