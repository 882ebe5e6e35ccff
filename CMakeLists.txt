cmake_minimum_required(VERSION 3.22)
project(moorspec VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(NLopt REQUIRED)
find_package(Catch2 2 REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenMP)
# Reliability builds (docs/reliability.md): scripts/sanitize configures build-sanitize with
# MOORSPEC_FUZZ (clang; implies the sanitizers), shared by scripts/sanitize and scripts/fuzz.
option(MOORSPEC_SANITIZE "Build everything with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(MOORSPEC_FUZZ "Build the libFuzzer targets in fuzz/ (clang; implies the sanitizers)" OFF)
if(MOORSPEC_SANITIZE OR MOORSPEC_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(MOORSPEC_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
# SuiteSparse (CHOLMOD) from Debian ships no CMake config in bookworm: find it by hand.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
find_library(SUITESPARSECONFIG_LIBRARY suitesparseconfig REQUIRED)

# The library: every module under src/ (one concept per file), public headers in include/moorspec/.
file(GLOB_RECURSE MOORSPEC_LIB_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*.cpp)
list(FILTER MOORSPEC_LIB_SOURCES EXCLUDE REGEX ".*/src/(cli|paths|mpi)/.*")
add_library(moorspec_lib STATIC ${MOORSPEC_LIB_SOURCES})
# src/ is a private include root so that a domain reaches another domain's internal header as
# "core/quadrature.hpp"; public headers are reached as "moorspec/<domain>/<module>.hpp".
target_include_directories(moorspec_lib PUBLIC ${PROJECT_SOURCE_DIR}/include
                           PRIVATE ${PROJECT_SOURCE_DIR}/src ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(moorspec_lib PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json NLopt::nlopt
                      ${CHOLMOD_LIBRARY} ${SUITESPARSECONFIG_LIBRARY} Threads::Threads)
if(OpenMP_CXX_FOUND)
  target_link_libraries(moorspec_lib PUBLIC OpenMP::OpenMP_CXX)
endif()
target_compile_options(moorspec_lib PRIVATE -Wall -Wextra)

# The configured source path lives in one object (src/paths/), linked by the CLI, the tests, the
# benchmarks and the tools; no other object carries it, so ccache can share objects between trees.
add_library(moorspec_source_dir STATIC ${PROJECT_SOURCE_DIR}/src/paths/source_dir.cpp)
target_compile_definitions(moorspec_source_dir PRIVATE MOORSPEC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(moorspec_source_dir PUBLIC ${PROJECT_SOURCE_DIR}/src/paths)

# The command line: a thin layer, one file per subcommand, each registering itself.
file(GLOB MOORSPEC_CLI_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/cli/*.cpp)
add_executable(moorspec ${MOORSPEC_CLI_SOURCES})
target_link_libraries(moorspec PRIVATE moorspec_lib moorspec_source_dir CLI11::CLI11)
target_compile_options(moorspec PRIVATE -Wall -Wextra)

# Installation: the binary and the default (Withnell Bay) hydro database, which the CLI finds as
# <prefix>/share/moorspec/hydro beside its bin/ (response/berth_case.hpp: the search path).
include(GNUInstallDirs)
install(TARGETS moorspec RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/hydro/ DESTINATION ${CMAKE_INSTALL_DATADIR}/moorspec/hydro)

# Tests: one Catch2 executable per tests/<domain>/test_*.cpp, each registered with CTest.
enable_testing()
add_library(moorspec_catch_main STATIC ${PROJECT_SOURCE_DIR}/tests/support/catch_main.cpp)
target_link_libraries(moorspec_catch_main PUBLIC Catch2::Catch2 moorspec_source_dir)
file(GLOB_RECURSE MOORSPEC_TEST_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/test_*.cpp)
if(MOORSPEC_SANITIZE OR MOORSPEC_FUZZ)
  # The allocation-count test replaces malloc and operator new, which AddressSanitizer owns: it
  # runs in the normal build only (docs/reliability.md).
  list(FILTER MOORSPEC_TEST_SOURCES EXCLUDE REGEX ".*/test_response_no_allocation\\.cpp$")
endif()
foreach(test_source ${MOORSPEC_TEST_SOURCES})
  get_filename_component(test_name ${test_source} NAME_WE)
  add_executable(${test_name} ${test_source})
  target_include_directories(${test_name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_link_libraries(${test_name} PRIVATE moorspec_lib moorspec_catch_main)
  add_test(NAME ${test_name} COMMAND ${test_name})
  set_tests_properties(${test_name} PROPERTIES
    ENVIRONMENT "MOORSPEC_SHARED_DATA=${PROJECT_SOURCE_DIR}/../shared/data;MOORSPEC_CLI=$<TARGET_FILE:moorspec>;MOORSPEC_HYDRO=${PROJECT_SOURCE_DIR}/hydro"
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endforeach()

# The browser test decodes Chromium's PNG screenshots with libpng (libpng-dev).
find_package(PNG)
if(TARGET test_report_browser AND PNG_FOUND)
  target_link_libraries(test_report_browser PRIVATE PNG::PNG)
  target_compile_definitions(test_report_browser PRIVATE MOORSPEC_HAVE_PNG=1)
endif()

# Optional MPI driver of batches (OpenMPI from Debian: openmpi-bin libopenmpi-dev). When it is
# built, test_batch_mpi runs it with mpirun -n 2 against the serial batch.
option(MOORSPEC_MPI "build the MPI batch driver moorspec-mpi when MPI is found" ON)
if(MOORSPEC_MPI)
  find_package(MPI COMPONENTS CXX)
  if(MPI_CXX_FOUND)
    add_executable(moorspec-mpi ${PROJECT_SOURCE_DIR}/src/mpi/moorspec_mpi.cpp)
    target_link_libraries(moorspec-mpi PRIVATE moorspec_lib moorspec_source_dir MPI::MPI_CXX CLI11::CLI11)
    target_compile_options(moorspec-mpi PRIVATE -Wall -Wextra)
    if(TARGET test_batch_mpi)
      set_property(TEST test_batch_mpi APPEND PROPERTY ENVIRONMENT "MOORSPEC_MPI_DRIVER=$<TARGET_FILE:moorspec-mpi>")
      add_dependencies(test_batch_mpi moorspec-mpi)
      if(MOORSPEC_SANITIZE OR MOORSPEC_FUZZ)
        # OpenMPI keeps MPI_Init's allocations to exit: suppressed by library, on full stacks.
        set_property(TEST test_batch_mpi APPEND PROPERTY ENVIRONMENT
          "ASAN_OPTIONS=halt_on_error=1:detect_leaks=1:fast_unwind_on_malloc=0"
          "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/sanitize/lsan-openmpi.supp")
      endif()
    endif()
  else()
    message(STATUS "MPI not found: moorspec-mpi is not built (install openmpi-bin libopenmpi-dev)")
  endif()
endif()

# Benchmarks: not part of the timed tests (scripts/bench runs them).
file(GLOB MOORSPEC_BENCH_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/bench/bench_*.cpp)
add_custom_target(benchmarks)
foreach(bench_source ${MOORSPEC_BENCH_SOURCES})
  get_filename_component(bench_name ${bench_source} NAME_WE)
  add_executable(${bench_name} EXCLUDE_FROM_ALL ${bench_source})
  target_include_directories(${bench_name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_link_libraries(${bench_name} PRIVATE moorspec_lib moorspec_source_dir)
  add_dependencies(benchmarks ${bench_name})
endforeach()

# One-off engineering tools (e.g. the Withnell Bay geometry calibration): built on request.
file(GLOB MOORSPEC_TOOL_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tools/*.cpp)
foreach(tool_source ${MOORSPEC_TOOL_SOURCES})
  get_filename_component(tool_name ${tool_source} NAME_WE)
  add_executable(${tool_name} EXCLUDE_FROM_ALL ${tool_source})
  target_include_directories(${tool_name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_link_libraries(${tool_name} PRIVATE moorspec_lib moorspec_source_dir)
endforeach()

if(MOORSPEC_FUZZ)
  add_subdirectory(fuzz)
endif()

# The CI tier of the sanitized suite (scripts/sanitize --quick): one target for the tests listed
# in tests/sanitize/quick.txt, so that make builds them in parallel (CMake's top-level Makefile
# builds several --target goals one after another).
if(MOORSPEC_SANITIZE OR MOORSPEC_FUZZ)
  file(STRINGS ${PROJECT_SOURCE_DIR}/tests/sanitize/quick.txt MOORSPEC_QUICK_LINES)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/sanitize/quick.txt)
  add_custom_target(sanitize_quick)
  add_dependencies(sanitize_quick moorspec)
  foreach(line ${MOORSPEC_QUICK_LINES})
    string(STRIP "${line}" name)
    if(name MATCHES "^test_[A-Za-z0-9_]+$")
      if(NOT TARGET ${name})
        message(FATAL_ERROR "tests/sanitize/quick.txt names ${name}, which is not a test target")
      endif()
      add_dependencies(sanitize_quick ${name})
    endif()
  endforeach()
endif()
