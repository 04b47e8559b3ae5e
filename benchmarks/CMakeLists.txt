# Benchmarks (not tests: nothing here is registered with ctest). docs/performance.md
# explains what each one measures and how the numbers in it were produced.
#
#   bench_kernels      Google Benchmark: one step / one recording step / one sample of the
#                      frictionless and frictional 4x4x200 bars and the 4x4x800 bar, and
#                      the neighbour-list build, on one core (SerialCommunicator).
#   bench_mpi_phases   plain MPI program: runs Simulation::step() under MpiCommunicator and
#                      times the communicator's phases (halo update, reductions, per-sample
#                      layer sums, migration) through a timing decorator, plus isolated
#                      loops of update_halo / sample() / migrate_and_rebuild_halo.
#   bench_eigen_dense  plain program: the all-modes eigen solve (SLEPc slicing) against
#                      LAPACK dsyevd on the same dense matrix.
find_package(benchmark REQUIRED)

add_executable(bench_kernels bench_kernels.cpp)
target_link_libraries(bench_kernels PRIVATE granwave_simulation benchmark::benchmark)
target_compile_definitions(bench_kernels PRIVATE GRANWAVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(bench_mpi_phases bench_mpi_phases.cpp)
target_link_libraries(bench_mpi_phases PRIVATE granwave_simulation granwave_parallel MPI::MPI_CXX)

# bench_eigen_dense: `granwave eigen`'s all-modes path vs LAPACK dsyevd on the same matrix.
add_executable(bench_eigen_dense bench_eigen_dense.cpp)
target_link_libraries(bench_eigen_dense PRIVATE granwave_simulation granwave_eigen)
