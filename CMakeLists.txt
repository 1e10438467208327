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

# The library.
add_library(hexnode_core STATIC
  src/atlas.cpp
  src/atomic_file.cpp
  src/canonical.cpp
  src/certificate.cpp
  src/certificate_db.cpp
  src/certificate_stream.cpp
  src/certification.cpp
  src/certifier.cpp
  src/tree_order.cpp
  src/cycles.cpp
  src/decomposition.cpp
  src/drawing.cpp
  src/face_list.cpp
  src/generator.cpp
  src/graph6.cpp
  src/hex_mesh.cpp
  src/hex_topology.cpp
  src/hex_refinement.cpp
  src/memory_budget.cpp
  src/quality_table.cpp
  src/local_mesh.cpp
  src/markup.cpp
  src/mesh_format.cpp
  src/mesh_optimizer.cpp
  src/boundary_surface.cpp
  src/boundary_features.cpp
  src/base_complex.cpp
  src/vertex_search.cpp
  src/shape_optimizer.cpp
  src/shape_comparison.cpp
  src/boundary_pullback.cpp
  src/mesh_quality.cpp
  src/mesh_scan.cpp
  src/minimal_tree.cpp
  src/paper_tables.cpp
  src/planar_code.cpp
  src/proposition1.cpp
  src/prover.cpp
  src/reader.cpp
  src/recipe.cpp
  src/recipe_drawing.cpp
  src/recipe_tree.cpp
  src/sheet.cpp
  src/signature.cpp
  src/singular_graph.cpp
  src/split.cpp
  src/split_orbits.cpp
  src/triangulation.cpp
  src/tutte_embedding.cpp
  src/untangler.cpp
  src/vocabulary.cpp
)
target_include_directories(hexnode_core PUBLIC src ${CMAKE_BINARY_DIR}/generated)
add_dependencies(hexnode_core hexnode_git_commit)
target_link_libraries(hexnode_core PUBLIC PkgConfig::NAUTY Boost::headers Threads::Threads SQLite::SQLite3)
target_link_libraries(hexnode_core PRIVATE PkgConfig::GVC PkgConfig::NLOPT PkgConfig::ZSTD)
target_compile_definitions(hexnode_core PUBLIC
  HEXNODE_VERSION="${PROJECT_VERSION}")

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
  enumerate/cmd_enumerate.cpp
  enumerate/cmd_info.cpp
  enumerate/cmd_optimize.cpp
  enumerate/cmd_untangle.cpp
  enumerate/cmd_refine.cpp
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
target_link_libraries(hexnode PRIVATE hexnode_core CLI11::CLI11 nlohmann_json::nlohmann_json SQLite::SQLite3)
set_target_properties(hexnode PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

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
  tests/recipe.cpp
  tests/recipe_drawing.cpp
  tests/readme.cpp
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
  tests/certificate_stream.cpp
  tests/cluster.cpp
  tests/vocabulary.cpp
)
target_link_libraries(hexnode_tests PRIVATE hexnode_core Catch2::Catch2 nlohmann_json::nlohmann_json)
target_compile_definitions(hexnode_tests PRIVATE
  HEXNODE_BINARY="$<TARGET_FILE:hexnode>" HEXNODE_VERIFY="$<TARGET_FILE:hexnode-verify>"
  HEXNODE_VERIFY_SANITIZED="$<TARGET_FILE:hexnode-verify-sanitized>" HEXNODE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(hexnode_tests hexnode hexnode-verify hexnode-verify-sanitized)
# A test case that cannot run here (a missing tool, ../shared/meshes absent)
# prints "[skipped] <reason>" (tests/fixtures.h): ctest reports it skipped.
# A name that does not reach Catch whole (CMake cuts names at ';') runs no
# test and exits 0: that fails, instead of passing unrun.
catch_discover_tests(hexnode_tests PROPERTIES SKIP_REGULAR_EXPRESSION "\\[skipped\\]" FAIL_REGULAR_EXPRESSION "No test cases matched")

# Benchmarks (not tests): build/bench_enumerate.
add_executable(bench_enumerate tests/bench_enumerate.cpp)
target_link_libraries(bench_enumerate PRIVATE hexnode_core)
target_compile_definitions(bench_enumerate PRIVATE HEXNODE_BINARY="$<TARGET_FILE:hexnode>")
add_dependencies(bench_enumerate hexnode)
set_target_properties(bench_enumerate PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# build/hexnode-verify: the independent checker. Its own sources only, plus
# SQLite to read the file: it links neither nauty nor the library above.
add_executable(hexnode-verify verify/main.cpp verify/sphere.cpp verify/theorem.cpp verify/counts.cpp)
target_link_libraries(hexnode-verify PRIVATE SQLite::SQLite3 PkgConfig::ZSTD)
set_target_properties(hexnode-verify PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
# The same checker under AddressSanitizer and UndefinedBehaviorSanitizer,
# whatever the build type (issue 40): the suite has it verify the committed
# n <= 12 database and an n <= 12 stream, so that the trusted base is run
# under the sanitizers on every test run, not only in a sanitizer build.
set(HEXNODE_SANITIZER_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
add_executable(hexnode-verify-sanitized verify/main.cpp verify/sphere.cpp verify/theorem.cpp verify/counts.cpp)
target_compile_options(hexnode-verify-sanitized PRIVATE ${HEXNODE_SANITIZER_FLAGS})
target_link_options(hexnode-verify-sanitized PRIVATE ${HEXNODE_SANITIZER_FLAGS})
target_link_libraries(hexnode-verify-sanitized PRIVATE SQLite::SQLite3 PkgConfig::ZSTD)
set_target_properties(hexnode-verify-sanitized PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
add_executable(bench_decompose tests/bench_decompose.cpp)
target_link_libraries(bench_decompose PRIVATE hexnode_core)
target_compile_definitions(bench_decompose PRIVATE HEXNODE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
set_target_properties(bench_decompose PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
add_executable(bench_quality tests/bench_quality.cpp)
target_link_libraries(bench_quality PRIVATE hexnode_core)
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
target_link_libraries(bench_prove PRIVATE hexnode_core nlohmann_json::nlohmann_json)
target_compile_definitions(bench_prove PRIVATE HEXNODE_VERIFY="$<TARGET_FILE:hexnode-verify>" HEXNODE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(bench_prove hexnode-verify)
set_target_properties(bench_prove PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
