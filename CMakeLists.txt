cmake_minimum_required(VERSION 3.20)
project(hexnode VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
add_compile_options(-Wall -Wextra)
# The test command builds with GCC and Clang, both with -Werror (README).
option(HEXNODE_WERROR "treat compiler warnings as errors" OFF)
if(HEXNODE_WERROR)
  add_compile_options(-Werror)
endif()
# Sanitizers for every target (issue 20): cmake -DHEXNODE_SANITIZE=ON, then
# the test suite and its fuzz test ([fuzz]; the longer [.fuzz-long] run too).
option(HEXNODE_SANITIZE "build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(HEXNODE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Dependencies: Debian packages only (see README "Quick start").
find_package(PkgConfig REQUIRED)
pkg_check_modules(NAUTY REQUIRED IMPORTED_TARGET nauty)
pkg_check_modules(GVC REQUIRED IMPORTED_TARGET libgvc)
pkg_check_modules(NLOPT REQUIRED IMPORTED_TARGET nlopt)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
find_package(Boost 1.74 REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)

# The commit stamped into reports (prove's "commit", the database's runs
# table, --version): written at every build, not only at configure time, to
# build/generated/git_commit.h (rewritten only when it changes, so only its
# three users recompile); "-dirty" when the sources differ from HEAD,
# "unknown" outside a git checkout.
file(WRITE ${CMAKE_BINARY_DIR}/git_commit.cmake [=[
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY "${SRC}"
                OUTPUT_VARIABLE commit OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT commit)
  set(commit "unknown")
else()
  execute_process(COMMAND git diff --quiet HEAD -- src enumerate verify tests CMakeLists.txt WORKING_DIRECTORY "${SRC}"
                  RESULT_VARIABLE dirty ERROR_QUIET)
  if(dirty)
    set(commit "${commit}-dirty")
  endif()
endif()
set(text "#pragma once\n#define HEXNODE_GIT_COMMIT \"${commit}\"\n")
set(old "")
if(EXISTS "${OUT}")
  file(READ "${OUT}" old)
endif()
if(NOT old STREQUAL text)
  file(WRITE "${OUT}" "${text}")
endif()
]=])
add_custom_target(hexnode_git_commit
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${CMAKE_BINARY_DIR}/generated/git_commit.h -P ${CMAKE_BINARY_DIR}/git_commit.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/git_commit.h
  COMMENT "Stamping the git commit")

# The library: one static library per folder of src/, each linking only the
# libraries and packages it uses (docs/architecture.md, "Code map"; the map
# and these calls are checked against each other by tests/layout.cpp). A
# library's headers are on the include path of the libraries that link it and
# of no other, so an #include that goes the wrong way does not compile.
#   hexnode_library(NAME SOURCES ... USES <hexnode libraries> PRIVATE <packages>
#                   [PUBLIC <packages its headers include>])
function(hexnode_library name)
  cmake_parse_arguments(L "" "" "SOURCES;USES;PRIVATE;PUBLIC" ${ARGN})
  list(TRANSFORM L_SOURCES PREPEND src/${name}/)
  add_library(hexnode_${name} STATIC ${L_SOURCES})
  # Position-independent, so that the Python module (hexnode/) links the
  # same libraries; no semantic interposition, so that calls within a
  # library are inlined as in a non-PIC build.
  set_target_properties(hexnode_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_compile_options(hexnode_${name} PRIVATE -fno-semantic-interposition)
  target_include_directories(hexnode_${name} PUBLIC src/${name})
  target_link_libraries(hexnode_${name} PUBLIC ${L_USES} ${L_PUBLIC} PRIVATE ${L_PRIVATE})
endfunction()

# core/: errors, the enums of a decomposition, atomic files, markup, the memory budget.
hexnode_library(core
  SOURCES atomic_file.cpp markup.cpp memory_budget.cpp vocabulary.cpp
)
# sphere/: sphere triangulations: formats, signatures, canonical keys, splits,
# cycles, generation, recipes, decomposition trees.
hexnode_library(sphere
  SOURCES canonical.cpp cycles.cpp face_list.cpp generator.cpp graph6.cpp minimal_tree.cpp
          planar_code.cpp proposition1.cpp reader.cpp recipe.cpp signature.cpp split.cpp
          split_orbits.cpp tree_order.cpp triangulation.cpp tutte_embedding.cpp
  USES hexnode_core
  PRIVATE PkgConfig::NAUTY Boost::headers Threads::Threads
)
# certify/: certificates: the search, the database, the theorem run and its
# stream, a type's recipe tree.
hexnode_library(certify
  SOURCES certificate.cpp certificate_db.cpp certificate_stream.cpp certification.cpp
          certifier.cpp cost_estimate.cpp prover.cpp recipe_tree.cpp type_query.cpp
  USES hexnode_sphere
  PRIVATE SQLite::SQLite3 PkgConfig::ZSTD Threads::Threads
  PUBLIC nlohmann_json::nlohmann_json
)
# hexmesh/: hex meshes: files, topology, quality, refinement, the singular
# graph, the base complex.
hexnode_library(hexmesh
  SOURCES base_complex.cpp gmsh_mesh.cpp hex_mesh.cpp hex_refinement.cpp hex_topology.cpp mesh_format.cpp
          mesh_quality.cpp ovm_mesh.cpp singular_graph.cpp vtk_mesh.cpp
  USES hexnode_sphere
  PRIVATE ZLIB::ZLIB
)
# optimize/: moving vertices: the boundary's surface and features, quality
# optimisation, untangling, the star of a type.
hexnode_library(optimize
  SOURCES boundary_features.cpp boundary_pullback.cpp boundary_surface.cpp local_mesh.cpp
          mesh_optimizer.cpp shape_comparison.cpp shape_optimizer.cpp untangler.cpp
          vertex_search.cpp
  USES hexnode_hexmesh
  PRIVATE PkgConfig::NLOPT
)
# decompose/: sheets and the decomposition of a mesh's nodes (Algorithm 1);
# the scan report.
hexnode_library(decompose
  SOURCES decompose_report.cpp decomposition.cpp mesh_scan.cpp sheet.cpp
  USES hexnode_certify hexnode_optimize
  PUBLIC nlohmann_json::nlohmann_json
)
# report/: the paper's tables, drawings, Table 1 measured, the atlas.
hexnode_library(report
  SOURCES atlas.cpp drawing.cpp mesh_picture.cpp paper_tables.cpp quality_plot.cpp quality_table.cpp recipe_drawing.cpp
  USES hexnode_decompose
  PRIVATE PkgConfig::GVC Threads::Threads
  PUBLIC nlohmann_json::nlohmann_json
)
target_compile_definitions(hexnode_core PUBLIC HEXNODE_VERSION="${PROJECT_VERSION}")
# The database stamps its runs with the build's commit.
target_include_directories(hexnode_certify PRIVATE ${CMAKE_BINARY_DIR}/generated)
add_dependencies(hexnode_certify hexnode_git_commit)

# build/hexnode: the command-line front end.
add_executable(hexnode
  enumerate/main.cpp
  enumerate/cmd_atlas.cpp
  enumerate/cmd_certify.cpp
  enumerate/cmd_query.cpp
  enumerate/cmd_splits.cpp
  enumerate/cmd_check_recipe.cpp
  enumerate/cmd_minimal.cpp
  enumerate/type_arguments.cpp
  enumerate/cmd_decompose.cpp
  enumerate/shape_figures.cpp
  enumerate/cmd_enumerate.cpp
  enumerate/cmd_info.cpp
  enumerate/cmd_optimize.cpp
  enumerate/cmd_untangle.cpp
  enumerate/cmd_refine.cpp
  enumerate/cmd_convert.cpp
  enumerate/cmd_prove.cpp
  enumerate/cmd_quality.cpp
  enumerate/cmd_compare.cpp
  enumerate/cmd_split.cpp
  enumerate/cmd_tables.cpp
  enumerate/cmd_run.cpp
  enumerate/cmd_scan.cpp
  enumerate/cmd_local_mesh.cpp
  enumerate/cmd_draw.cpp
  enumerate/cmd_draw_recipe.cpp
)
target_link_libraries(hexnode PRIVATE hexnode_report CLI11::CLI11 nlohmann_json::nlohmann_json SQLite::SQLite3)
target_include_directories(hexnode PRIVATE ${CMAKE_BINARY_DIR}/generated)
add_dependencies(hexnode hexnode_git_commit)
set_target_properties(hexnode PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# The Python module: hexnode/ is the package (pure Python), hexnode/_core.cpp
# its bindings (pybind11), built into build/python/hexnode/_core*.so, where
# hexnode/__init__.py finds it (HEXNODE_BUILD names another build folder).
# `cmake --install build` installs the package with its module into the
# interpreter's site-packages (docs/python.md).
option(HEXNODE_PYTHON "build the Python module (needs pybind11-dev and python3-dev)" ON)
if(HEXNODE_PYTHON)
  # Debian's interpreter, which has python3-numpy and python3-meshio, before
  # any other python3 on the PATH (pyenv, conda); -DPython3_EXECUTABLE=...
  # chooses another.
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 REQUIRED COMPONENTS Interpreter Development)
  find_package(pybind11 CONFIG)
  if(NOT pybind11_FOUND)
    message(FATAL_ERROR "pybind11 not found: install Debian's pybind11-dev (README, Quick start), or configure with -DHEXNODE_PYTHON=OFF")
  endif()
  pybind11_add_module(hexnode_python NO_EXTRAS hexnode/_core.cpp)
  target_link_libraries(hexnode_python PRIVATE hexnode_report)
  target_include_directories(hexnode_python PRIVATE ${CMAKE_BINARY_DIR}/generated)
  add_dependencies(hexnode_python hexnode_git_commit)
  set_target_properties(hexnode_python PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/hexnode)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib', 'posix_prefix', vars={'base': '', 'platbase': ''}).lstrip('/'))"
                  OUTPUT_VARIABLE HEXNODE_PYTHON_SITE OUTPUT_STRIP_TRAILING_WHITESPACE)
  install(TARGETS hexnode_python LIBRARY DESTINATION ${HEXNODE_PYTHON_SITE}/hexnode)
  install(DIRECTORY hexnode/ DESTINATION ${HEXNODE_PYTHON_SITE}/hexnode FILES_MATCHING PATTERN "*.py" PATTERN "__pycache__" EXCLUDE)
endif()

# Tests (Catch2 v2). Tests tagged [.slow] are hidden: not in the default run.
enable_testing()
find_package(Catch2 REQUIRED)
include(Catch)
add_executable(hexnode_tests
  tests/main.cpp
  tests/fixtures.cpp
  tests/atlas.cpp
  tests/atomic_file.cpp
  tests/canonical.cpp
  tests/certificate.cpp
  tests/certificate_db.cpp
  tests/certification.cpp
  tests/certifier.cpp
  tests/tree_order.cpp
  tests/cli.cpp
  tests/cycles.cpp
  tests/decomposition.cpp
  tests/drawing.cpp
  tests/formats.cpp
  tests/fuzz.cpp
  tests/generator.cpp
  tests/hex_topology.cpp
  tests/hex_mesh.cpp
  tests/gmsh_mesh.cpp
  tests/vtk_mesh.cpp
  tests/ovm_mesh.cpp
  tests/hex_refinement.cpp
  tests/memory_budget.cpp
  tests/quality_table.cpp
  tests/layout.cpp
  tests/local_mesh.cpp
  tests/mesh_format.cpp
  tests/mesh_optimizer.cpp
  tests/boundary_surface.cpp
  tests/boundary_features.cpp
  tests/base_complex.cpp
  tests/shape_comparison.cpp
  tests/shape_optimizer.cpp
  tests/vertex_search.cpp
  tests/boundary_pullback.cpp
  tests/mesh_quality.cpp
  tests/mesh_scan.cpp
  tests/paper_tables.cpp
  tests/proposition1.cpp
  tests/prover.cpp
  tests/cost_estimate.cpp
  tests/recipe.cpp
  tests/recipe_drawing.cpp
  tests/readme.cpp
  tests/documents.cpp
  tests/recipe_tree.cpp
  tests/scan.cpp
  tests/sheet.cpp
  tests/signature.cpp
  tests/split.cpp
  tests/split_orbits.cpp
  tests/triangulation.cpp
  tests/tutte_embedding.cpp
  tests/untangler.cpp
  tests/verify.cpp
  verify/sphere.cpp
  verify/reference.cpp
  tests/certificate_stream.cpp
  tests/cluster.cpp
  tests/vocabulary.cpp
)
target_link_libraries(hexnode_tests PRIVATE hexnode_report Catch2::Catch2 nlohmann_json::nlohmann_json SQLite::SQLite3 PkgConfig::ZSTD)
target_compile_definitions(hexnode_tests PRIVATE
  HEXNODE_BINARY="$<TARGET_FILE:hexnode>" HEXNODE_VERIFY="$<TARGET_FILE:hexnode-verify>"
  HEXNODE_VERIFY_SANITIZED="$<TARGET_FILE:hexnode-verify-sanitized>" HEXNODE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(hexnode_tests hexnode hexnode-verify hexnode-verify-sanitized)
# A test case that cannot run here (a missing tool, ../shared/meshes absent)
# prints "[skipped] <reason>" (tests/fixtures.h): ctest reports it skipped.
# A name that does not reach Catch whole (CMake cuts names at ';') runs no
# test and exits 0: that fails, instead of passing unrun.
# The Python module's tests (pytest), on this build's module and CLI.
if(HEXNODE_PYTHON)
  add_test(NAME python COMMAND ${Python3_EXECUTABLE} -m pytest -q -rs -p no:cacheprovider tests/python WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(python PROPERTIES ENVIRONMENT "HEXNODE_BUILD=${CMAKE_BINARY_DIR};PYTHONPATH=${CMAKE_SOURCE_DIR}" FAIL_REGULAR_EXPRESSION "[0-9]+ failed")
endif()
catch_discover_tests(hexnode_tests PROPERTIES SKIP_REGULAR_EXPRESSION "\\[skipped\\]" FAIL_REGULAR_EXPRESSION "No test cases matched")

# Benchmarks (not tests): build/bench_enumerate.
add_executable(bench_enumerate tests/bench_enumerate.cpp)
target_link_libraries(bench_enumerate PRIVATE hexnode_sphere)
target_compile_definitions(bench_enumerate PRIVATE HEXNODE_BINARY="$<TARGET_FILE:hexnode>")
add_dependencies(bench_enumerate hexnode)
set_target_properties(bench_enumerate PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# build/hexnode-verify: the independent checker. Its own sources only, plus
# SQLite to read the file, zstd for the streams, nlohmann-json (header-only) to
# read the buckets' reports: it links neither nauty nor the library above.
add_executable(hexnode-verify verify/main.cpp verify/sphere.cpp verify/reference.cpp verify/theorem.cpp verify/counts.cpp verify/sha256.cpp verify/join.cpp)
target_link_libraries(hexnode-verify PRIVATE SQLite::SQLite3 PkgConfig::ZSTD nlohmann_json::nlohmann_json)
set_target_properties(hexnode-verify PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
# The same checker under AddressSanitizer and UndefinedBehaviorSanitizer,
# whatever the build type (issue 40): the suite has it verify the committed
# n <= 12 database and an n <= 12 stream, so that the trusted base is run
# under the sanitizers on every test run, not only in a sanitizer build.
set(HEXNODE_SANITIZER_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
add_executable(hexnode-verify-sanitized verify/main.cpp verify/sphere.cpp verify/reference.cpp verify/theorem.cpp verify/counts.cpp verify/sha256.cpp verify/join.cpp)
target_compile_options(hexnode-verify-sanitized PRIVATE ${HEXNODE_SANITIZER_FLAGS})
target_link_options(hexnode-verify-sanitized PRIVATE ${HEXNODE_SANITIZER_FLAGS})
target_link_libraries(hexnode-verify-sanitized PRIVATE SQLite::SQLite3 PkgConfig::ZSTD nlohmann_json::nlohmann_json)
set_target_properties(hexnode-verify-sanitized PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
add_executable(bench_decompose tests/bench_decompose.cpp)
target_link_libraries(bench_decompose PRIVATE hexnode_decompose)
target_compile_definitions(bench_decompose PRIVATE HEXNODE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
set_target_properties(bench_decompose PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
add_executable(bench_quality tests/bench_quality.cpp)
target_link_libraries(bench_quality PRIVATE hexnode_report)
target_compile_definitions(bench_quality PRIVATE HEXNODE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
set_target_properties(bench_quality PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
add_executable(bench_certify tests/bench_certify.cpp)
target_compile_definitions(bench_certify PRIVATE HEXNODE_BINARY_DIR="${CMAKE_BINARY_DIR}")
set_target_properties(bench_certify PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
add_executable(bench_verify tests/bench_verify.cpp)
target_compile_definitions(bench_verify PRIVATE HEXNODE_BINARY_DIR="${CMAKE_BINARY_DIR}")
add_dependencies(bench_verify hexnode hexnode-verify)
set_target_properties(bench_verify PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
add_executable(bench_prove tests/bench_prove.cpp)
target_link_libraries(bench_prove PRIVATE hexnode_certify nlohmann_json::nlohmann_json)
target_compile_definitions(bench_prove PRIVATE HEXNODE_VERIFY="$<TARGET_FILE:hexnode-verify>" HEXNODE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(bench_prove hexnode-verify)
set_target_properties(bench_prove PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
