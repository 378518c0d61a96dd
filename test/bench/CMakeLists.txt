# SPDX-License-Identifier: MIT
# Benchmarks (`make bench`), not tests: built with the tests, run by Tools/bench/run_benchmarks.sh.
find_package(benchmark REQUIRED)
add_executable(bench_uorb bench_uorb.cpp)
target_link_libraries(bench_uorb PRIVATE rfa_posix benchmark::benchmark)
set_target_properties(bench_uorb PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
