# Benchmarks, built on demand by ./demfe bench (not by ./demfe test).
add_executable(demfe-bench-contact EXCLUDE_FROM_ALL contact_pass.cc)
deal_ii_setup_target(demfe-bench-contact)
target_link_libraries(demfe-bench-contact demfe_dem)
# What linking libdeal.ii alone costs in resident memory (./demfe bench packing).
add_executable(demfe-library-floor EXCLUDE_FROM_ALL library_floor.cc)
deal_ii_setup_target(demfe-library-floor)
# The load latency and stream bandwidth of this machine (./demfe bench packing).
add_executable(demfe-memory-hierarchy EXCLUDE_FROM_ALL memory_hierarchy.cc)
# Optimized as the code it stands for (the project has no release flags of
# its own; deal.II's come with deal_ii_setup_target).
target_compile_options(demfe-memory-hierarchy PRIVATE -O2 -Wall -Wextra -pedantic)
# Whether the two vCPUs are two cores of the host now (./demfe bench packing).
add_executable(demfe-core-pair EXCLUDE_FROM_ALL core_pair.cc)
find_package(Threads REQUIRED)
target_link_libraries(demfe-core-pair Threads::Threads)
target_compile_options(demfe-core-pair PRIVATE -O3 -march=native -mprefer-vector-width=256 -Wall -Wextra -pedantic)
