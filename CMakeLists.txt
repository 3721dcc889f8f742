cmake_minimum_required(VERSION 3.13)

# Release by default: the verification suite runs millions of steps.
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Debug or Release" FORCE)
endif()

find_package(deal.II 9.4 REQUIRED HINTS ${DEAL_II_DIR} $ENV{DEAL_II_DIR})
deal_ii_initialize_cached_variables()
project(demfe CXX)

# Debian's deal.II flags carry its package build's -g. With the DEM module's
# templates every test binary then holds ~360 MB of debug information
# (12 GB for the suite), which filled the CI machine's disk. Debug
# information is opt-in.
option(DEMFE_DEBUG_INFO "Compile with debug information (-g)" OFF)
if(NOT DEMFE_DEBUG_INFO)
  string(REGEX REPLACE "(^| )-g( |$)" " " DEAL_II_CXX_FLAGS "${DEAL_II_CXX_FLAGS}")
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

find_package(nlohmann_json 3 REQUIRED)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# One library per module; the include direction is core <- dem (<- coupling -> fem).
function(demfe_add_library name)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/source/${name}/*.cc)
  add_library(demfe_${name} STATIC ${sources})
  target_include_directories(demfe_${name} PUBLIC ${CMAKE_SOURCE_DIR}/include)
  deal_ii_setup_target(demfe_${name})
endfunction()

demfe_add_library(core)
target_link_libraries(demfe_core nlohmann_json::nlohmann_json)
demfe_add_library(dem)
# The contact loops are instantiated in contact_model_<normal slot>.cc. A
# batch of pair contacts is one loop that GCC vectorizes at -O3 for the
# vector unit of the build machine (doc/engine.md, "Batches"). The results
# stay IEEE and independent of the vector width: no contraction into FMA,
# and sqrt and division are correctly rounded in every lane. Without errno
# and trapping math a square root is an instruction, not a possible call.
option(DEMFE_NATIVE_ARCH
  "Compile the contact loops for the build machine's instruction set" ON)
set(demfe_contact_flags -O3 -fvect-cost-model=dynamic -ffp-contract=off
  -fno-math-errno -fno-trapping-math)
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-march=native DEMFE_HAVE_MARCH_NATIVE)
if(DEMFE_NATIVE_ARCH AND DEMFE_HAVE_MARCH_NATIVE)
  # ccache keys on the command line and the preprocessed source, not on what
  # -march=native means here: a cache shared with another CPU could hand
  # back its objects (ccache issue 824). The digest of the options it
  # enables enters the source (source/dem/contact_model_for.h).
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -march=native -Q --help=target
    OUTPUT_VARIABLE demfe_native_options ERROR_QUIET)
  string(MD5 demfe_native_digest "${demfe_native_options}")
  list(APPEND demfe_contact_flags -march=native
    -DDEMFE_NATIVE_TARGET=${demfe_native_digest})
endif()
file(GLOB demfe_contact_models CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/source/dem/contact_model_*.cc)
set_source_files_properties(${demfe_contact_models}
  PROPERTIES COMPILE_OPTIONS "${demfe_contact_flags}")
# Assimp reads the STL files of surface walls (it comes with deal.II).
target_link_libraries(demfe_dem demfe_core assimp)
demfe_add_library(fem)
target_link_libraries(demfe_fem demfe_core)

# The coupling layer: FE boundaries as DEM surfaces (DESIGN.md section 6).
demfe_add_library(coupling)
target_link_libraries(demfe_coupling demfe_dem demfe_fem)

add_subdirectory(applications)
add_subdirectory(benchmarks)

enable_testing()
add_subdirectory(tests)
