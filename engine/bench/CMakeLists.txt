# The benchmark library: metrics, stability classifier, runner, report, plots
# (no CLI code here; engine/cli calls it).
file(GLOB HAPTIC_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(haptic_bench STATIC ${HAPTIC_BENCH_SOURCES})
add_library(haptic::bench ALIAS haptic_bench)
target_include_directories(haptic_bench PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(haptic_bench PUBLIC haptic::engine)
