# ctest suite. Labels: unit, verification, stability (DESIGN.md section 8).
set(PRM_DIR ${CMAKE_SOURCE_DIR}/parameter_files)
set(TEST_OUTPUT ${CMAKE_BINARY_DIR}/tests/output)

# A test program linked against the DEM module.
function(demfe_add_test_program name source)
  add_executable(test_${name} ${source})
  deal_ii_setup_target(test_${name})
  target_link_libraries(test_${name} demfe_dem)
  target_include_directories(test_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endfunction()

demfe_add_test_program(linear_law unit/linear_law.cc)
add_test(NAME unit.linear_law COMMAND test_linear_law)
set_tests_properties(unit.linear_law PROPERTIES LABELS unit)

demfe_add_test_program(tangential_history unit/tangential_history.cc)
add_test(NAME unit.tangential_history COMMAND test_tangential_history)
set_tests_properties(unit.tangential_history PROPERTIES LABELS unit)

demfe_add_test_program(neighbour_list unit/neighbour_list.cc)
add_test(NAME unit.neighbour_list COMMAND test_neighbour_list)
set_tests_properties(unit.neighbour_list PROPERTIES LABELS unit)

demfe_add_test_program(spatial_order unit/spatial_order.cc)
add_test(NAME unit.spatial_order
  COMMAND test_spatial_order ${CMAKE_CURRENT_SOURCE_DIR}/unit/sorted_drivers.prm
          ${TEST_OUTPUT}/spatial_order)
set_tests_properties(unit.spatial_order PROPERTIES LABELS unit)

demfe_add_test_program(insertion unit/insertion.cc)
add_test(NAME unit.insertion COMMAND test_insertion ${CMAKE_CURRENT_SOURCE_DIR}/unit ${TEST_OUTPUT}/insertion)
set_tests_properties(unit.insertion PROPERTIES LABELS unit)
demfe_add_test_program(surface_detection unit/surface_detection.cc)
add_test(NAME unit.surface_detection COMMAND test_surface_detection)
set_tests_properties(unit.surface_detection PROPERTIES LABELS unit)

demfe_add_test_program(checkpoint_records unit/checkpoint_records.cc)
add_test(NAME unit.checkpoint_records COMMAND test_checkpoint_records)
set_tests_properties(unit.checkpoint_records PROPERTIES LABELS unit)

demfe_add_test_program(impact_overlap unit/impact_overlap.cc)
add_test(NAME unit.impact_overlap COMMAND test_impact_overlap)
set_tests_properties(unit.impact_overlap PROPERTIES LABELS "unit;stability")

demfe_add_test_program(central_difference unit/central_difference.cc)
add_test(NAME unit.central_difference
  COMMAND test_central_difference ${CMAKE_CURRENT_SOURCE_DIR}/unit/free_flight.prm
          ${CMAKE_CURRENT_SOURCE_DIR}/unit/drivers.prm
          ${CMAKE_CURRENT_SOURCE_DIR}/unit/driven_sweep.prm ${TEST_OUTPUT}/central_difference)
set_tests_properties(unit.central_difference PROPERTIES LABELS unit)

add_test(NAME unit.print_parameters
  COMMAND sh -c "$<TARGET_FILE:demfe-dem> --print-parameters 2 | grep -q 'set Coefficient of restitution' && $<TARGET_FILE:demfe-dem> --print-parameters | grep -q 'Stiffness area fraction'")
set_tests_properties(unit.print_parameters PROPERTIES LABELS unit)

# Bad input: exit code 1, a message naming key, value and range, no output.
# WHILE_RUNNING: the input is found bad only once the run goes (an output
# directory may exist, but nothing in it may hold NaN or inf).
function(demfe_bad_prm name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "WHILE_RUNNING" "" "")
  set(mode)
  if(arg_WHILE_RUNNING)
    set(mode --while-running)
  endif()
  add_test(NAME unit.bad_prm.${name}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/unit/check_bad_prm.sh ${mode} $<TARGET_FILE:demfe-dem>
            ${CMAKE_CURRENT_SOURCE_DIR}/unit/bad_prm/${name}.prm ${arg_UNPARSED_ARGUMENTS})
  set_tests_properties(unit.bad_prm.${name} PROPERTIES LABELS unit)
endfunction()
demfe_bad_prm(unknown_key "Colour" "bad_prm/unknown_key.prm")
demfe_bad_prm(malformed_value "Radius" "ten")
demfe_bad_prm(negative_radius "Particles/Particle 1/Radius' = -0.01" "\\(0, inf\\)")
demfe_bad_prm(negative_density "Materials/Material 0/Density' = -8000" "\\(0, inf\\)")
demfe_bad_prm(poisson_ratio "Poisson ratio' = 0.5" "\\(-1, 0.5\\)")
demfe_bad_prm(restitution_zero "Coefficient of restitution' = 0 " "\\(0, 1\\]")
demfe_bad_prm(restitution_above_one "Coefficient of restitution' = 1.5" "\\(0, 1\\]")
demfe_bad_prm(negative_friction "Friction coefficient' = -0.1" "\\[0, inf\\)")
demfe_bad_prm(time_step_above_critical "Time step' = 0.0001" "critical" "\\(0, 1.86")
demfe_bad_prm(bad_function "Particle 0/Force' = 'sin\\(t; 0; 0'" "function of t")
demfe_bad_prm(final_particle_file "Output/Final particle file' = 'beds/settled.csv'" "a file name without a directory")
demfe_bad_prm(wrong_components "Particle 0/Position' = '0, 0'" "exactly 3")
demfe_bad_prm(material_index "Particle 0/Material' = 3" "\\[0, 0\\]")
demfe_bad_prm(negative_skin "Contact detection/Skin' = -0.001" "\\[0, inf\\)")
demfe_bad_prm(inner_skin_fraction "Contact detection/Inner skin fraction' = 1.5" "\\(0, 1\\]")
demfe_bad_prm(particle_file_radius "Particle file' = '.*particle_file_radius.csv', line 3: radius = 0 " "\\(0, inf\\)")
demfe_bad_prm(wall_angular_velocity "Walls/Wall 0/Angular velocity' = '0; 1'" "3 components")
demfe_bad_prm(box_velocity "Walls/Box velocity' = '0; 0; sin\\(t'" "function of t")
demfe_bad_prm(probe_wall "Output/Probe walls' names wall 1" "\\[0, 1\\)")
demfe_bad_prm(particle_file_column "Particle file' = '.*particle_file_column.csv', line 1: unknown column 'vq'" "allowed columns: x, y, z, r, vx, vy, vz, wx, wy, wz, material")
demfe_bad_prm(particle_file_count "Particle file' = '.*particle_file_count.csv', line 3: expected 5 numbers, one per column of the header")
demfe_bad_prm(particle_file_no_radius "Particle file' = '.*particle_file_no_radius.csv', line 1: the header lacks the column 'r'" "required: x, y, z, r")
demfe_bad_prm(subnormal_modulus "Materials/Material 0/Young modulus' = '1e-310' is outside the range of a double" "2.2250738585072014e-308")
demfe_bad_prm(particle_file_empty_field "Particle file' = '.*particle_file_empty_field.csv', line 3: field 3 is empty" "allowed: a value in every field")
demfe_bad_prm(walton_braun_unloading "Walton-Braun unloading stiffness' = 1 N/m is below the loading stiffness k_L = " "eq. 77" "allowed range: \\[")
demfe_bad_prm(particle_file_bom "Particle file' = '.*particle_file_bom.csv', line 3: radius = 0 " "\\(0, inf\\)")
demfe_bad_prm(huge_force "at t = 0 s particle 0 has a position, velocity or force .*F = \\(1e\\+300, 0, 0\\) N\\) that is not finite or whose square is not" "magnitudes below 1.3e154" "the input gives it")
# Found after the first step, where the state check reads the forces only
# when the step found every position and velocity finite; and the same
# with a removal box (out of range is not out of the box).
demfe_bad_prm(runaway_velocity WHILE_RUNNING "at t = 1.86482548105248e-07 s particle 0 has a position, velocity or force .*v = \\(9.32412740526241e\\+192, 0, 0\\) m/s" "the run became unstable")
demfe_bad_prm(runaway_removal WHILE_RUNNING "at t = 1.86482548105248e-07 s particle 0 has a position, velocity or force .*v = \\(9.32412740526241e\\+299, 0, 0\\) m/s" "the run became unstable")
demfe_bad_prm(tiny_radius "particle 0 \\(radius 1e-300 m, density .* has a mass of 0 kg" "allowed: a radius and density")
demfe_bad_prm(insertion_deviation "Insertion/Radius standard deviation' = -0.0001" "\\(0, inf\\)")
demfe_bad_prm(insertion_window "Insertion/Radius minimum' = 0.0009999" "keep only" "at least 0.001")
demfe_bad_prm(insertion_mean "Insertion/Radius mean' = 0.001" "\\[0.0005, 0.0009\\]")
demfe_bad_prm(insertion_fractions "Insertion/Discrete fractions' = '0.5, 0.4' sums to 0.9")
demfe_bad_prm(insertion_count "asks for 5000 particles but only [0-9]+ could be placed" "packing fraction")
demfe_bad_prm(insertion_lattice_pour "Insertion/Insertion interval' = 0.01" "Method = random")
demfe_bad_prm(box_malformed "Walls/Box' = '0, 0; 1, 1, 1'" "lower < upper")
demfe_bad_prm(box_open_face "Walls/Box open faces' names the face 'roof'" "top, bottom")
demfe_bad_prm(restart_missing "Restart/File' = '.*no_such_checkpoint.bin': no such file")
demfe_bad_prm(restart_foreign "Restart/File' = '.*negative_skin.prm'" "not a demfe checkpoint")
demfe_bad_prm(surface_missing_file "Walls/Surface 0/File' = '.*no_such_file.stl': the file does not exist")
demfe_bad_prm(surface_bad_stl "Walls/Surface 0/File' = '.*not_an_stl.stl' is not a readable STL file")
demfe_bad_prm(surface_material "Walls/Surface 0/Material' = 2" "\\[0, 0\\]")
demfe_bad_prm(surface_bonds "Bonds' = true is not supported" "Number of surfaces' = 1")
demfe_bad_prm(surface_polyline "Walls/Surface 0/Vertices' = '0, 0; 1': entry '1' must be 'x, y'")
demfe_bad_prm(cylinder_radius "Walls/Cylinder 0/Radius' = -0.05" "\\(0, inf\\)")
demfe_bad_prm(cylinder_axis_zero "Walls/Cylinder 0/Axis' = '0, 0, 0' must be a finite vector other than zero")
# Axes of length 1e-170 and 1e300 are directions: the drum's wrong side found.
demfe_bad_prm(cylinder_axis_tiny "Walls/Cylinder 0/Radius' = 0.05 \\(Side = inside\\): particle 0" "wrong side of the surface, at 0.02 m beyond it")
demfe_bad_prm(cylinder_axis_huge "Walls/Cylinder 0/Radius' = 0.05 \\(Side = inside\\): particle 0" "wrong side of the surface, at 0.02 m beyond it")
demfe_bad_prm(surface_scale "Walls/Surface 0/Scale' = 1e\\+300" "\\[1e-12, 1000000000000\\]")
demfe_bad_prm(box_narrow "Walls/Box' = '-1, -0.0075, -1; 1, 0.0075, 1' is 0.015 m wide along y" "diameter 0.02 m")
demfe_bad_prm(cylinder_axis_2d "Walls/Cylinder 0/Axis' = '0, 0, 1' is not used in 2D" "allowed: empty")
demfe_bad_prm(cylinder_wrong_side "Walls/Cylinder 0/Radius' = 0.05 \\(Side = inside\\): particle 0" "wrong side" "allowed: centres on the inside")
demfe_bad_prm(cylinder_overlap "Walls/Cylinder 0/Radius' = 0.05 \\(Side = outside\\): particle 0" "overlap of 0.6 of its radius" "at most 0.5")
demfe_bad_prm(end_time_steps "Time/End time' = 1e\\+16 s takes .* steps of" "allowed: at most 1000000000000 steps")
demfe_bad_prm(lattice_sites "Lattice spacing', 0: the largest diameter\\) has .* sites" "allowed: at most 100000000 ")
demfe_bad_prm(conductance_factor_negative "Thermal/Conductance factor' evaluates to -1 at T = 350" "allowed range: \\[0, inf\\)")
demfe_bad_prm(impact_on_surface "radius 0.01 m and a wall or surface of material 0 would overlap by 1.46" "limit 0.5")
demfe_bad_prm(insertion_beyond_period "Insertion/Box': the insertion region spans \\[-0.01, 0.04\\] m along the periodic x axis" "allowed: within the periodic extent \\[0, 0.04\\] m")
demfe_bad_prm(periodic_extent "Walls/Box periodic axes': the periodic extent 0.03 m along x" "allowed: extent >= 0.04")
demfe_bad_prm(periodic_without_box "Walls/Box periodic axes' = 'x, y, z' needs 'Walls/Box'")
demfe_bad_prm(cylinder_probe "Probe contacts' entry '0-w1'" "k below 1")
demfe_bad_prm(probe_twice "Probe contacts' entry '00-w0' names contact c0_w0 twice" "allowed: each contact once")
demfe_bad_prm(probe_particle_twice "Probe particles' names particle 0 twice" "allowed: each particle once")
demfe_bad_prm(removal_box "Removal/Box' = '1, 1, 1; -1, -1, -1'" "lower < upper")
add_test(NAME unit.bad_prm.missing_file
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/unit/check_bad_prm.sh $<TARGET_FILE:demfe-dem>
          /nonexistent/scene.prm "/nonexistent/scene.prm' does not exist")
set_tests_properties(unit.bad_prm.missing_file PROPERTIES LABELS unit)

# Verification against the chapter's and analytic values (section 4.1).
foreach(name linear_collision linear_static_loads sliding_friction linear_time_step_sweep
             hertz_collision walton_braun_collision thornton_collision
             storakers_compression rolling_resistance bond_breakage
             law_time_step_sweeps energy_balance law_walls_and_2d thermal
             energy_conservation restart pouring pour_hopper cylinders periodic
             threads removal moving_planes fused_step)
  demfe_add_test_program(${name} verification/${name}.cc)
  add_test(NAME verification.${name} COMMAND test_${name} ${PRM_DIR} ${TEST_OUTPUT}/${name})
  set_tests_properties(verification.${name} PROPERTIES LABELS verification)
endforeach()

add_test(NAME unit.snapshots
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/unit/check_snapshots.py $<TARGET_FILE:demfe-dem>
          ${PRM_DIR}/collision_linear.prm ${TEST_OUTPUT}/snapshots)
set_tests_properties(unit.snapshots PROPERTIES LABELS unit)
add_test(NAME unit.stop_request
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/unit/check_stop_request.sh $<TARGET_FILE:demfe-dem>
          ${PRM_DIR}/periodic_gas.prm)
set_tests_properties(unit.stop_request PROPERTIES LABELS unit)
add_test(NAME unit.parameter_listings
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/unit/check_parameter_listings.sh $<TARGET_FILE:demfe-dem>
          $<TARGET_FILE:demfe-coupled> $<TARGET_FILE:demfe-fem> ${CMAKE_SOURCE_DIR}/doc)
set_tests_properties(unit.parameter_listings PROPERTIES LABELS unit)
add_test(NAME unit.progress_format
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/unit/check_progress_format.py $<TARGET_FILE:demfe-dem>
          ${PRM_DIR}/periodic_gas.prm ${TEST_OUTPUT}/progress_format)
set_tests_properties(unit.progress_format PROPERTIES LABELS unit)
add_test(NAME unit.run_timers
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/unit/check_run_timers.py $<TARGET_FILE:demfe-dem>
          ${CMAKE_CURRENT_SOURCE_DIR}/verification/scenes/fused_bed_2d.prm ${TEST_OUTPUT}/run_timers)
set_tests_properties(unit.run_timers PROPERTIES LABELS unit)
add_test(NAME unit.pour_truncated
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/unit/check_pour_truncated.py $<TARGET_FILE:demfe-dem>
          ${PRM_DIR}/pour_box.prm ${TEST_OUTPUT}/pour_truncated)
set_tests_properties(unit.pour_truncated PROPERTIES LABELS unit)
add_test(NAME unit.wall_snapshots
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/unit/check_wall_snapshots.py $<TARGET_FILE:demfe-dem>
          ${CMAKE_CURRENT_SOURCE_DIR}/verification/scenes ${TEST_OUTPUT}/wall_snapshots)
set_tests_properties(unit.wall_snapshots PROPERTIES LABELS unit)

# Stability: an unstable run stops by itself with a clear message.
add_test(NAME stability.step_above_critical
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/stability/check_caught_blowup.sh $<TARGET_FILE:demfe-dem>
          ${CMAKE_CURRENT_SOURCE_DIR}/stability/step_above_critical.prm
          "at t = .* (the contact of particle 0 with particle 1 overlaps by|the energy created)")
set_tests_properties(stability.step_above_critical PROPERTIES LABELS stability)
foreach(name law_walls_and_2d cylinders periodic removal moving_planes threads
             fused_step)
  target_compile_definitions(test_${name} PRIVATE
    DEMFE_TEST_SCENES="${CMAKE_CURRENT_SOURCE_DIR}/verification/scenes")
endforeach()

# The fem module (issue 5): one test program, linked against the library,
# one ctest entry per case; the mpi label runs the same case on 2 ranks and
# compares with the serial run.
set(DEMFE_MPIEXEC mpirun --allow-run-as-root --oversubscribe CACHE STRING
    "MPI launcher of the mpi tests (CI runs as root)")
set(DEMFE_MPI_RANKS 2 CACHE STRING "Ranks of the mpi tests")
add_executable(test_fem fem/fem_verification.cc)
deal_ii_setup_target(test_fem)
target_link_libraries(test_fem demfe_fem)
foreach(name elasticity_mms heat_mms cantilever dynamic_relaxation bar_vibration
             heat_slab heat_theta gmsh_mesh three_d nodal_loads)
  add_test(NAME verification.fem.${name}
    COMMAND test_fem ${name} ${PRM_DIR} ${TEST_OUTPUT}/fem/${name})
  set_tests_properties(verification.fem.${name} PROPERTIES LABELS verification)
  add_test(NAME mpi.fem.${name}
    COMMAND ${DEMFE_MPIEXEC} -np ${DEMFE_MPI_RANKS} $<TARGET_FILE:test_fem> ${name}
            ${PRM_DIR} ${TEST_OUTPUT}/fem_mpi/${name} --compare-serial)
  set_tests_properties(mpi.fem.${name} PROPERTIES LABELS mpi PROCESSORS ${DEMFE_MPI_RANKS})
endforeach()

# Bad input to demfe-fem: exit code 1, key, value and range named, no output.
function(demfe_fem_bad_prm name)
  add_test(NAME unit.bad_prm.fem_${name}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/unit/check_bad_prm.sh $<TARGET_FILE:demfe-fem>
            ${CMAKE_CURRENT_SOURCE_DIR}/fem/bad_prm/${name}.prm ${ARGN})
  set_tests_properties(unit.bad_prm.fem_${name} PROPERTIES LABELS unit)
endfunction()
demfe_fem_bad_prm(poisson_ratio "Material/Poisson ratio' = 0.5" "\\(-1, 0.5\\)")
demfe_fem_bad_prm(degree "Finite element/Degree' = 0" "\\[1, 4\\]")
demfe_fem_bad_prm(bad_function "Loads/Body force' = 'sin\\(x; 0'" "expression")
demfe_fem_bad_prm(components "Boundary condition 0/Function' = '0'" "2 muParser")
demfe_fem_bad_prm(time_step_above_critical "Time/Time step' = 1" "critical")
demfe_fem_bad_prm(unknown_key "Colour")
add_test(NAME unit.fem_print_parameters
  COMMAND sh -c "$<TARGET_FILE:demfe-fem> --print-parameters | grep -q 'set Problem' && $<TARGET_FILE:demfe-fem> --print-parameters | grep -q 'subsection Boundary condition 7'")
set_tests_properties(unit.fem_print_parameters PROPERTIES LABELS unit)

# VTU output of demfe-fem (all pieces, stress and rank fields) against beam
# theory, on 1 and on 2 ranks.
file(MAKE_DIRECTORY ${TEST_OUTPUT}/fem/stress_vtu ${TEST_OUTPUT}/fem_mpi/stress_vtu)
add_test(NAME verification.fem.stress_vtu
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/fem/check_stress_vtu.py
          output/fem_cantilever $<TARGET_FILE:demfe-fem> ${PRM_DIR}/fem_cantilever.prm
  WORKING_DIRECTORY ${TEST_OUTPUT}/fem/stress_vtu)
set_tests_properties(verification.fem.stress_vtu PROPERTIES LABELS verification)
# The damped critical step against the formula in 50-digit arithmetic.
add_test(NAME verification.fem.rayleigh_step
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/fem/check_rayleigh_step.py
          $<TARGET_FILE:demfe-fem> ${PRM_DIR}/fem_bar_vibration.prm ${TEST_OUTPUT}/fem/rayleigh_step)
set_tests_properties(verification.fem.rayleigh_step PROPERTIES LABELS verification)
add_test(NAME mpi.fem.stress_vtu
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/fem/check_stress_vtu.py
          output/fem_cantilever ${DEMFE_MPIEXEC} -np ${DEMFE_MPI_RANKS}
          $<TARGET_FILE:demfe-fem> ${PRM_DIR}/fem_cantilever.prm
  WORKING_DIRECTORY ${TEST_OUTPUT}/fem_mpi/stress_vtu)
set_tests_properties(mpi.fem.stress_vtu PROPERTIES LABELS mpi PROCESSORS ${DEMFE_MPI_RANKS})
demfe_fem_bad_prm(triangle "Mesh/File' = '.*triangle.msh' has triangles or tetrahedra" "allowed: quadrilaterals")
demfe_fem_bad_prm(garbage "Mesh/File' = '.*garbage.msh' is not a Gmsh mesh")
demfe_fem_bad_prm(huge_modulus "element stiffness or mass is not finite: 'Material/Young's modulus' = 1e\\+308 Pa" "allowed: smaller values")
demfe_fem_bad_prm(missing_boundary_id "Boundary condition 0/Boundary id' = 77 names no boundary of the mesh" "allowed: 0, 1, 2, 3")
demfe_fem_bad_prm(step_count_wrap "Time/End time' = 1 s takes 10000000000000 steps of 1e-13 s" "at most 1000000000000 steps")
demfe_fem_bad_prm(cell_count "the mesh would have 1000000000000 cells" "at most 10000000")
demfe_fem_bad_prm(infinite_corner "Mesh/Lower corner\\[0\\]' = -inf")
# Bad input found while the run goes (a function singular at a node).
add_test(NAME unit.bad_prm.fem_singular_boundary_function
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/unit/check_bad_prm.sh --while-running $<TARGET_FILE:demfe-fem>
          ${CMAKE_CURRENT_SOURCE_DIR}/fem/bad_prm/singular_boundary_function.prm
          "Boundary condition 0/Function' = '1/\\(x-0.5\\)' is not finite \\(-?inf\\) at x = \\(0.5, 0\\), t = 0")
set_tests_properties(unit.bad_prm.fem_singular_boundary_function PROPERTIES LABELS unit)
demfe_fem_bad_prm(no_dirichlet "Problem' = 'elasticity' needs at least one" "dirichlet")
demfe_fem_bad_prm(output_directory "Output/Directory' = '/dev/null/demfe': cannot create the directory")
demfe_fem_bad_prm(cylinder_radius "Mesh/Radius' = 1e-300" "\\[1e-100, 1e\\+100\\]")
demfe_fem_bad_prm(free_translation "leave rigid-body motions free: translation in y;" "allowed: conditions that fix every translation and rotation")
demfe_fem_bad_prm(free_rotation "leave rigid-body motions free: translation in y; translation in z; rotation about x \\(rotations about \\(0.3947368421[0-9]*, 0.3947368421[0-9]*, 0.3947368421[0-9]*\\)")
# Input functions finite at the origin but not where they are evaluated: the
# run stops once it has begun (its output may exist, none of it NaN).
function(demfe_fem_bad_while_running name)
  add_test(NAME unit.bad_prm.fem_${name}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/unit/check_bad_prm.sh --while-running $<TARGET_FILE:demfe-fem>
            ${CMAKE_CURRENT_SOURCE_DIR}/fem/bad_prm/${name}.prm ${ARGN})
  set_tests_properties(unit.bad_prm.fem_${name} PROPERTIES LABELS unit)
endfunction()
demfe_fem_bad_while_running(singular_body_force
  "Loads/Body force' = '0; sqrt\\(0.5-x\\)' is not finite \\(-?nan\\) at x = \\(0.55283121635[0-9]*, 0.10566243270[0-9]*\\), t = 1")
demfe_fem_bad_while_running(singular_heat_source
  "Loads/Heat source' = '1/sqrt\\(0.7-x\\)' is not finite \\(-?nan\\) at x = \\(0.80283121635[0-9]*, 0.05283121635[0-9]*\\)")
demfe_fem_bad_while_running(singular_initial_temperature
  "Initial conditions/Temperature' = 'sqrt\\(0.5-x\\)' is not finite \\(-?nan\\) at x = \\(0.75, 0\\)")
demfe_fem_bad_while_running(exact_solution_nan
  "Verification/Exact solution' = 'sqrt\\(0.5-x\\)' is not finite everywhere in the domain")
demfe_fem_bad_while_running(cg_max_iterations
  "CG on the static elasticity system did not converge: residual .* after 1 iterations" "Solver/Tolerance' = 1e-12" "Solver/Max iterations' \\(= 1\\)")
# Every rank stops on an output directory that rank 0 cannot make.
add_test(NAME mpi.bad_prm.fem_output_directory
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/unit/check_bad_prm.sh --launch "${demfe_mpi_launch}"
          $<TARGET_FILE:demfe-fem> ${CMAKE_CURRENT_SOURCE_DIR}/fem/bad_prm/output_directory.prm
          "Output/Directory' = '/dev/null/demfe': cannot create the directory")
set_tests_properties(mpi.bad_prm.fem_output_directory PROPERTIES LABELS mpi PROCESSORS ${DEMFE_MPI_RANKS} TIMEOUT 120)
# A run shorter than 1e-9 of its step takes one step.
add_test(NAME unit.fem_short_run
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/fem/check_short_run.py $<TARGET_FILE:demfe-fem>
          ${PRM_DIR} ${TEST_OUTPUT}/fem/short_run)
set_tests_properties(unit.fem_short_run PROPERTIES LABELS unit)
# The entry script refuses bad arguments before it builds anything.
add_test(NAME unit.demfe_script
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/unit/check_demfe_script.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(unit.demfe_script PROPERTIES LABELS unit)
# Every rank stops on a value one rank found (none waits in a collective).
string(REPLACE ";" " " demfe_mpi_launch "${DEMFE_MPIEXEC};-np;${DEMFE_MPI_RANKS}")
add_test(NAME mpi.bad_prm.fem_singular_body_force
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/unit/check_bad_prm.sh --while-running --launch "${demfe_mpi_launch}"
          $<TARGET_FILE:demfe-fem> ${CMAKE_CURRENT_SOURCE_DIR}/fem/bad_prm/singular_body_force.prm
          "Loads/Body force' = '0; sqrt\\(0.5-x\\)' is not finite")
set_tests_properties(mpi.bad_prm.fem_singular_body_force PROPERTIES LABELS mpi PROCESSORS ${DEMFE_MPI_RANKS} TIMEOUT 120)

# Thermal (section 6): a thermal step above its limit is refused before the
# run, and with the override the run stops by itself.
demfe_bad_prm(thermal_interval "Update interval' = 50000" "thermal critical step" "\\[1, 16755\\]")
demfe_bad_prm(thermal_mechanical_step "mechanical time step 1e-06 s" "thermal critical step" "no update interval helps" "'Time/Time step': \\(0, 1.67")
add_test(NAME stability.thermal_step_above_critical
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/stability/check_caught_blowup.sh $<TARGET_FILE:demfe-dem>
          ${CMAKE_CURRENT_SOURCE_DIR}/stability/thermal_step_above_critical.prm
          "at t = .* the temperature of particle [01] has oscillated with growing amplitude")
set_tests_properties(stability.thermal_step_above_critical PROPERTIES LABELS stability)
target_compile_definitions(test_thermal PRIVATE
  DEMFE_TEST_SCENES="${CMAKE_CURRENT_SOURCE_DIR}/verification/scenes")

# Runtime monitor (issue 8): a contact that stiffens beyond the estimate
# stops the run, or, with adaptive stepping, shrinks the step; a run above
# critical by override is stopped by its growing energy balance error.
add_test(NAME stability.contact_stiffens
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/stability/check_caught_blowup.sh $<TARGET_FILE:demfe-dem>
          ${CMAKE_CURRENT_SOURCE_DIR}/stability/contact_stiffens.prm
          "at t = .* the contact of particle 0 with particle 1 has the tangent stiffness .* its critical time step .* is below the time step")
# Temperature factors of the laws must stay in range; one out of range at
# the contacts of t = 0 is refused before any output.
foreach(case "modulus_factor_zero;Thermal/Young modulus factor' evaluates to 0 at T = .*allowed range: \\(0, inf\\)")
  list(GET case 0 name)
  list(GET case 1 pattern)
  add_test(NAME unit.bad_factor.${name}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/unit/check_bad_prm.sh $<TARGET_FILE:demfe-dem>
            ${CMAKE_CURRENT_SOURCE_DIR}/unit/bad_prm/${name}.prm "${pattern}")
  set_tests_properties(unit.bad_factor.${name} PROPERTIES LABELS unit)
endforeach()
# Overlaps the input gives are named as such, before any output.
add_test(NAME stability.initial_overlap
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/unit/check_bad_prm.sh $<TARGET_FILE:demfe-dem>
          ${CMAKE_CURRENT_SOURCE_DIR}/unit/bad_prm/initial_overlap.prm
          "at t = 0 s the contact of particle 0 with particle 1 overlaps by 1.6 of the smaller radius .*: the input places them so")
set_tests_properties(stability.initial_overlap PROPERTIES LABELS stability)
# A heat sink that drains a particle below 0 K stops the run.
add_test(NAME stability.temperature_below_zero
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/stability/check_caught_blowup.sh $<TARGET_FILE:demfe-dem>
          ${CMAKE_CURRENT_SOURCE_DIR}/unit/bad_prm/temperature_below_zero.prm
          "at t = .* s the temperature of particle 0 fell to .* K: its heat sinks .* allowed: temperatures above 0 K")
set_tests_properties(stability.temperature_below_zero PROPERTIES LABELS stability)
# A surface temperature must stay above 0 K while the run goes.
add_test(NAME unit.bad_prm.surface_temperature_below_zero
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/stability/check_caught_blowup.sh $<TARGET_FILE:demfe-dem>
          ${CMAKE_CURRENT_SOURCE_DIR}/unit/bad_prm/surface_temperature_below_zero.prm
          "parameter 'Walls/Surface 0/Temperature' evaluates to -.* at t = 0.0029.*; allowed range: \\(0, inf\\)")
set_tests_properties(unit.bad_prm.surface_temperature_below_zero PROPERTIES LABELS unit)
# The damped critical step against the formula in 500-digit arithmetic.
add_test(NAME stability.damping_ratio_step
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/stability/check_damping_ratio_step.py $<TARGET_FILE:demfe-dem>
          ${PRM_DIR}/collision_linear.prm ${TEST_OUTPUT}/damping_ratio_step)
set_tests_properties(stability.damping_ratio_step PROPERTIES LABELS stability)
# The same monitors for a contact with an STL surface (flat_square.stl).
add_test(NAME stability.surface_overlap
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/stability/check_caught_blowup.sh $<TARGET_FILE:demfe-dem>
          ${CMAKE_CURRENT_SOURCE_DIR}/stability/surface_overlap.prm
          "at t = .* s the contact of particle 0 with surface 0 overlaps by 0\\.[5-9]")
add_test(NAME stability.surface_stiffens
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/stability/check_caught_blowup.sh $<TARGET_FILE:demfe-dem>
          ${CMAKE_CURRENT_SOURCE_DIR}/stability/surface_stiffens.prm
          "at t = .* the contact of particle 0 with surface 0 has the tangent stiffness .* its critical time step .* is below the time step")
add_test(NAME stability.balance_error_blowup
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/stability/check_caught_blowup.sh $<TARGET_FILE:demfe-dem>
          ${CMAKE_CURRENT_SOURCE_DIR}/stability/balance_error_blowup.prm
          "at t = .* the energy created .* of the largest energy in play")
demfe_add_test_program(adaptive_time_step stability/adaptive_time_step.cc)
target_compile_definitions(test_adaptive_time_step PRIVATE
  DEMFE_TEST_SCENES="${CMAKE_CURRENT_SOURCE_DIR}/stability")
add_test(NAME stability.adaptive_time_step
  COMMAND test_adaptive_time_step ${PRM_DIR} ${TEST_OUTPUT}/adaptive_time_step)

# The stability campaign of parameter_files/stability/ (doc/stability.md is
# written by ./demfe verify; here the table goes to the build directory).
demfe_add_test_program(campaign_runner stability/campaign_runner.cc)
add_test(NAME stability.campaign
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/scripts/stability_campaign.py run
          --runner $<TARGET_FILE:test_campaign_runner> --coupled $<TARGET_FILE:demfe-coupled>
          --output ${TEST_OUTPUT}/stability_campaign
          --table ${TEST_OUTPUT}/stability_campaign/stability.md)
set_tests_properties(stability.contact_stiffens stability.balance_error_blowup
  stability.surface_overlap stability.surface_stiffens
  stability.adaptive_time_step stability.campaign PROPERTIES LABELS stability)

# The report driver of ./demfe verify end to end on two cases, into the build
# directory (doc/ is rewritten only by ./demfe verify). It runs ctest itself,
# so it is not in the verification label it runs.
add_test(NAME unit.verify_report
  COMMAND sh -c "/usr/bin/python3 ${CMAKE_SOURCE_DIR}/scripts/verify.py --build ${CMAKE_BINARY_DIR} --doc ${TEST_OUTPUT}/verify_report --tests '^verification\\.(storakers_compression|fem\\.heat_theta)$' && grep -q 'storakers_compression.*pass' ${TEST_OUTPUT}/verify_report/verification.md && grep -q 'fem.heat_theta.*pass' ${TEST_OUTPUT}/verify_report/verification.md && test -s ${TEST_OUTPUT}/verify_report/img/work_precision.png")
set_tests_properties(unit.verify_report PROPERTIES LABELS unit)

# Walls made of facets (doc/walls.md): STL and polyline surfaces against
# analytic values and the plane wall.
demfe_add_test_program(surfaces verification/surfaces.cc)
add_test(NAME verification.surfaces COMMAND test_surfaces ${PRM_DIR} ${TEST_OUTPUT}/surfaces)
set_tests_properties(verification.surfaces PROPERTIES LABELS verification)
target_compile_definitions(test_surfaces PRIVATE
  DEMFE_TEST_SCENES="${CMAKE_CURRENT_SOURCE_DIR}/verification/scenes")

# The coupling layer (issue 7): conservation of the transfer, serial and on
# two ranks.
add_executable(test_transfer_balance coupling/transfer_balance.cc)
deal_ii_setup_target(test_transfer_balance)
target_link_libraries(test_transfer_balance demfe_coupling)
target_include_directories(test_transfer_balance PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME unit.coupling.transfer_balance COMMAND test_transfer_balance)
set_tests_properties(unit.coupling.transfer_balance PROPERTIES LABELS "unit;coupling")
add_test(NAME mpi.coupling.transfer_balance
  COMMAND ${DEMFE_MPIEXEC} -np ${DEMFE_MPI_RANKS} $<TARGET_FILE:test_transfer_balance>)
set_tests_properties(mpi.coupling.transfer_balance PROPERTIES LABELS "mpi;coupling" PROCESSORS ${DEMFE_MPI_RANKS})

add_executable(test_coupling coupling/coupling_verification.cc)
deal_ii_setup_target(test_coupling)
target_link_libraries(test_coupling demfe_coupling)
target_include_directories(test_coupling PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
foreach(name impact beam heat)
  add_test(NAME verification.coupling.${name}
    COMMAND test_coupling ${name} ${PRM_DIR} ${TEST_OUTPUT}/coupling)
  set_tests_properties(verification.coupling.${name} PROPERTIES LABELS "verification;coupling")
endforeach()
# heat: the run hung on 2 ranks (a collective call on rank 0 alone).
foreach(name impact beam heat)
  add_test(NAME mpi.coupling.${name}
    COMMAND ${DEMFE_MPIEXEC} -np ${DEMFE_MPI_RANKS} $<TARGET_FILE:test_coupling> ${name}
            ${PRM_DIR} ${TEST_OUTPUT}/coupling_mpi --compare-serial)
  set_tests_properties(mpi.coupling.${name} PROPERTIES LABELS "mpi;coupling" PROCESSORS ${DEMFE_MPI_RANKS} TIMEOUT 600)
endforeach()

# Stop requests to a coupled run, on one process and on 2 ranks (the ranks
# agree on the FE step).
add_test(NAME mpi.coupling.stop_request
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/unit/check_coupled_stop.sh $<TARGET_FILE:demfe-coupled>
          ${PRM_DIR}/coupled ${DEMFE_MPIEXEC})
set_tests_properties(mpi.coupling.stop_request PROPERTIES LABELS "mpi;coupling" PROCESSORS ${DEMFE_MPI_RANKS})

# Coupled runs end with a whole FE step, Max FE steps limits quasi-static
# runs only, the FE probe records the temperature, a removed probe particle
# leaves empty cells.
add_test(NAME verification.coupling.runs
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/coupling/check_coupled_runs.py
          $<TARGET_FILE:demfe-coupled> ${PRM_DIR}/coupled ${TEST_OUTPUT}/coupled_runs)
set_tests_properties(verification.coupling.runs PROPERTIES LABELS "verification;coupling")

# The showcase of `./demfe run` passes its pre-run checks and runs (0.08 s).
add_test(NAME unit.coupling.showcase_runs
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/coupling/check_showcase.sh $<TARGET_FILE:demfe-coupled>
          ${PRM_DIR} ${TEST_OUTPUT}/showcase)
set_tests_properties(unit.coupling.showcase_runs PROPERTIES LABELS "unit;coupling")

# Bad input to demfe-coupled: exit code 1, key, value and range named, no output.
function(demfe_coupled_bad_prm name)
  add_test(NAME unit.bad_prm.coupled_${name}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/unit/check_bad_prm.sh $<TARGET_FILE:demfe-coupled>
            ${CMAKE_CURRENT_SOURCE_DIR}/coupling/bad_prm/${name}.prm ${ARGN})
  set_tests_properties(unit.bad_prm.coupled_${name} PROPERTIES LABELS "unit;coupling")
endfunction()
demfe_coupled_bad_prm(boundary_ids_absent "Coupling/Boundary ids' = '7': no boundary face of the FE mesh" "allowed: ids among 0, 1, 2, 3")
demfe_coupled_bad_prm(output_directory "Coupling/Output/Directory' = '/dev/null/demfe': cannot create the directory")
demfe_coupled_bad_prm(mesh_mismatch "meshes of 'Coupling/Mechanics parameter file' and 'Coupling/Heat parameter file' differ" "allowed: the same Mesh subsection")
demfe_coupled_bad_prm(surface_material "Coupling/Surface material' = 3" "\\[0, 0\\]")
demfe_coupled_bad_prm(missing_dem "DEM parameter file' = 'no_such_scene.prm'" "does not exist")
demfe_coupled_bad_prm(sub_steps "exceeds the FE step limit" "Coupling/Sub-steps': \\[1, 8\\]")
demfe_coupled_bad_prm(thermal_sub_steps "parameter 'Coupling/Sub-steps' = 4000 \\(thermal step .* exceeds the thermal critical step" "allowed range of 'Coupling/Sub-steps': \\[1, [0-9]+\\]")
demfe_coupled_bad_prm(empty_dem "DEM parameter file' = '.*empty_dem_scene.prm'.*'Dimension' = 3 \\(its default: the file does not set it\\) but a 2D scene was requested")
demfe_coupled_bad_prm(negative_surface_temperature "at t = 0 s the FE temperature at the coupling surface vertex \\(0, 0.05\\) is -10 K" "allowed: above 0 K")
demfe_coupled_bad_prm(increments_dynamic "Quasi-static/Load increments' = 4" "\\[1, 1\\]")
demfe_coupled_bad_prm(increments_zero "Quasi-static/Load increments' = 0" "\\[1, 1000000\\]")
demfe_coupled_bad_prm(adaptive "Time/Adaptive time step' = true of the DEM scene" "allowed: false")
demfe_coupled_bad_prm(bonds "Contact law/Bonds' = true of the DEM scene" "not supported in a coupled run" "allowed: false")
demfe_coupled_bad_prm(probe_outside "Coupling/Output/Probe point' = '5, 5' lies outside the FE mesh")
demfe_coupled_bad_prm(probe_nan "Coupling/Output/Probe point' = 'nan' is not a finite number")
demfe_coupled_bad_prm(boundary_fraction "Coupling/Boundary ids' lists 1.5, which is not a whole number")
demfe_coupled_bad_prm(checkpoint "Output/Checkpoint interval' = 100 of the DEM scene" "does not hold the FE state" "\\[0, 0\\]")
demfe_coupled_bad_prm(restart "Restart/File' = '.*checkpoint.bin' of the DEM scene" "cannot restart" "allowed: empty")

# Force chains (Output/Contact network): the contact network VTU against the
# contact model and k_n h, mu F_n.
demfe_add_test_program(force_chains verification/force_chains.cc)
add_test(NAME verification.force_chains COMMAND test_force_chains ${PRM_DIR} ${TEST_OUTPUT}/force_chains)
set_tests_properties(verification.force_chains PROPERTIES LABELS verification)
target_compile_definitions(test_force_chains PRIVATE
  DEMFE_TEST_SCENES="${CMAKE_CURRENT_SOURCE_DIR}/verification/scenes")
