# Benchmarks, built on demand by ./demfe bench (not by ./demfe test).
add_executable(demfe-bench-contact EXCLUDE_FROM_ALL contact_pass.cc)
deal_ii_setup_target(demfe-bench-contact)
target_link_libraries(demfe-bench-contact demfe_dem)
# What linking libdeal.ii alone costs in resident memory (./demfe bench packing).
add_executable(demfe-library-floor EXCLUDE_FROM_ALL library_floor.cc)
deal_ii_setup_target(demfe-library-floor)
