# The seaway command line: every capability is reachable here.
file(GLOB SEAWAY_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(NOT TARGET seaway::render)
  # Without VTK (SEAWAY_BUILD_RENDER=OFF) the drawing subcommands are left out.
  list(FILTER SEAWAY_CLI_SOURCES EXCLUDE REGEX "cmd_(plot|render)\\.cpp$")
endif()
add_executable(seaway ${SEAWAY_CLI_SOURCES})
target_link_libraries(seaway PRIVATE seaway::core seaway_warnings)
if(TARGET seaway::render)
  target_link_libraries(seaway PRIVATE seaway::render)
  target_compile_definitions(seaway PRIVATE SEAWAY_HAVE_RENDER=1)
  seaway_enable_render(seaway)
  # The GL loader interposer in render must be visible to the dynamic linker.
  set_target_properties(seaway PROPERTIES ENABLE_EXPORTS ON)
endif()
install(TARGETS seaway RUNTIME DESTINATION bin COMPONENT runtime)

# The device reference (each registered type's paragraph and key table), generated from the
# component registry by the program itself, installed with the docs.
add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/doc/devices.md
                   COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/doc
                   COMMAND seaway devices --markdown --out ${CMAKE_BINARY_DIR}/doc/devices.md
                   DEPENDS seaway
                   COMMENT "device reference doc/devices.md from the registry")
add_custom_target(device_docs ALL DEPENDS ${CMAKE_BINARY_DIR}/doc/devices.md)
install(FILES ${CMAKE_BINARY_DIR}/doc/devices.md DESTINATION share/doc/seaway COMPONENT runtime)
