# libFuzzer targets (option SEAWAY_BUILD_FUZZ, clang only; packaging/fuzz.sh builds and runs
# them). Every target links seaway::core, which the top level compiles with
# -fsanitize=fuzzer-no-link,address,undefined in this mode, so coverage guides the search
# through the project's code (yaml-cpp and assimp are Debian's uninstrumented libraries).
set(SEAWAY_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)

function(seaway_fuzz_target name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE seaway::core seaway_warnings)
  target_compile_options(${name} PRIVATE ${SEAWAY_FUZZ_FLAGS})
  target_link_options(${name} PRIVATE ${SEAWAY_FUZZ_FLAGS})
endfunction()

seaway_fuzz_target(fuzz_case fuzz_case.cpp)
foreach(ext stl ply obj)
  seaway_fuzz_target(fuzz_mesh_${ext} fuzz_mesh.cpp)
  target_compile_definitions(fuzz_mesh_${ext} PRIVATE SEAWAY_FUZZ_MESH_EXT=".${ext}")
endforeach()
seaway_fuzz_target(fuzz_wamit fuzz_wamit.cpp)
seaway_fuzz_target(fuzz_offsets fuzz_offsets.cpp)
seaway_fuzz_target(fuzz_wave_record fuzz_wave_record.cpp)
seaway_fuzz_target(fuzz_roll_record fuzz_roll_record.cpp)
