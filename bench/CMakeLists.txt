add_executable(tide_bench bench_main.cpp)
target_link_libraries(tide_bench PRIVATE tide_core CLI11::CLI11)
add_executable(tide_sort_bench sort_bench.cpp)
target_link_libraries(tide_sort_bench PRIVATE tide_core CLI11::CLI11)
