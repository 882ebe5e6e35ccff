# libFuzzer targets (configure with -DMOORSPEC_FUZZ=ON and clang; scripts/fuzz does both).
# The library is built with -fsanitize=fuzzer-no-link,address,undefined by the top-level file.
foreach(target fuzz_design_json fuzz_sea_state_json fuzz_wamit fuzz_mesh)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE moorspec_lib)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
# The command line: the real command tree (src/cli without main.cpp).
file(GLOB MOORSPEC_FUZZ_CLI_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/cli/cmd_*.cpp)
add_executable(fuzz_cli fuzz_cli.cpp ${PROJECT_SOURCE_DIR}/src/cli/registry.cpp ${MOORSPEC_FUZZ_CLI_SOURCES})
target_include_directories(fuzz_cli PRIVATE ${PROJECT_SOURCE_DIR}/src/cli ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(fuzz_cli PRIVATE moorspec_lib moorspec_source_dir CLI11::CLI11)
target_link_options(fuzz_cli PRIVATE -fsanitize=fuzzer)
