# Benchmarks, built on demand by ./demfe bench (not by ./demfe test).
add_executable(demfe-bench-contact EXCLUDE_FROM_ALL contact_pass.cc)
deal_ii_setup_target(demfe-bench-contact)
target_link_libraries(demfe-bench-contact demfe_dem)
