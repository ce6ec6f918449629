# Render tests (label render): scene data, in-process rendering, and image regression through
# the seaway command line with no DISPLAY for each backend. Test programs carry the interposer.
file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(test_render ${srcs})
target_link_libraries(test_render PRIVATE seaway_test_support)
seaway_enable_render(test_render)
# VTK's own XML reader reads back the ParaView series (cli_paraview_test.cpp).
find_package(VTK 9.1 REQUIRED COMPONENTS IOXML)
target_link_libraries(test_render PRIVATE VTK::IOXML)
# A program that links seaway::render without the interposer, to check the refusal message.
add_executable(render_no_interposer ${CMAKE_CURRENT_SOURCE_DIR}/probe/no_interposer.cpp)
target_link_libraries(render_no_interposer PRIVATE seaway::render seaway_warnings)
target_compile_definitions(test_render PRIVATE
  SEAWAY_BASELINE_DIR="${CMAKE_SOURCE_DIR}/tests/baselines"
  SEAWAY_RENDER_OUTPUT_DIR="${CMAKE_BINARY_DIR}/render-output"
  SEAWAY_NO_INTERPOSER_PROBE="$<TARGET_FILE:render_no_interposer>")
add_dependencies(test_render seaway render_no_interposer)
gtest_discover_tests(test_render
  PROPERTIES LABELS render ENVIRONMENT_MODIFICATION "DISPLAY=unset:" DISCOVERY_TIMEOUT 120
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})

# The render benchmark (Google Benchmark), a program of its own, not a ctest test.
find_package(benchmark QUIET)
if(SEAWAY_BUILD_BENCH AND benchmark_FOUND)
  add_executable(render_bench ${CMAKE_CURRENT_SOURCE_DIR}/render_bench.cpp)
  target_link_libraries(render_bench PRIVATE seaway::core benchmark::benchmark seaway_warnings)
  seaway_enable_render(render_bench)
endif()
