# Thin applications: parse the prm, build the problem, run.
add_executable(demfe-dem dem/main.cc)
deal_ii_setup_target(demfe-dem)
target_link_libraries(demfe-dem demfe_dem)

add_executable(demfe-fem fem/main.cc)
deal_ii_setup_target(demfe-fem)
target_link_libraries(demfe-fem demfe_fem)

add_executable(demfe-coupled coupled/main.cc)
deal_ii_setup_target(demfe-coupled)
target_link_libraries(demfe-coupled demfe_coupling)
