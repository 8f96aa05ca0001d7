add_executable(tide_bench bench_main.cpp)
target_link_libraries(tide_bench PRIVATE tide_core CLI11::CLI11)
