# SPDX-License-Identifier: MIT
# libFuzzer targets, one per parser of outside input (RFA_FUZZ=ON, clang); run.sh runs them.
add_custom_target(fuzzers)

# rfa_add_fuzzer(NAME LIBS...): fuzz_NAME from NAME.cpp, seed corpus in NAME/.
function(rfa_add_fuzzer name)
	add_executable(fuzz_${name} ${name}.cpp)
	target_link_libraries(fuzz_${name} PRIVATE ${ARGN})
	target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
	set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
	add_dependencies(fuzzers fuzz_${name})
endfunction()

rfa_add_fuzzer(tokenizer rfa_shell)
rfa_add_fuzzer(script rfa_shell)
rfa_add_fuzzer(param_file rfa_param_store)
rfa_add_fuzzer(world_file sim_plant)
rfa_add_fuzzer(dshot sensors_processing)
rfa_add_fuzzer(plant_replay_csv sim_replay_csv)
rfa_add_fuzzer(scenario scenario_options scenario_syntax rfa_shell)
