# The FMUs and plug-ins the tests drive (tests/core/control/external_law_test.cpp): C sources
# written in the project, built as shared libraries and zipped with their model descriptions
# (cmake -E tar --format=zip) into build/tests/fmu/<name>.fmu:
#   seaway_pd_roll.fmu, seaway_pi_roll.fmu   the PD and PI roll laws
#   me_only.fmu, fmi1.fmu, fmi3.fmu          a model-exchange-only FMU, FMI 1.0 and 3.0
#   deg_units.fmu                            its roll input declared in degrees
#   no_binary.fmu                            the model description alone
# and libseaway_pd_plugin.so, libseaway_abi99_plugin.so (the plug-in ABI's mismatch).
set(fmu_dir ${CMAKE_CURRENT_BINARY_DIR})
foreach(law pd pi)
  string(TOUPPER ${law} LAW)
  add_library(seaway_${law}_roll MODULE roll_law_fmu.c)
  target_compile_definitions(seaway_${law}_roll PRIVATE SEAWAY_FMU_${LAW})
  target_include_directories(seaway_${law}_roll PRIVATE ${CMAKE_SOURCE_DIR}/core/include)
  set_target_properties(seaway_${law}_roll PROPERTIES PREFIX "" C_VISIBILITY_PRESET default)
endforeach()

set(cosim "<CoSimulation modelIdentifier=\"@id@\" canHandleVariableCommunicationStepSize=\"true\"/>")
set(me "<ModelExchange modelIdentifier=\"@id@\"/>")
# seaway_fmu(NAME LIBRARY VERSION INTERFACE ROLL_UNIT WITH_BINARY)
function(seaway_fmu name lib version interface rollUnit withBinary)
  set(stage ${fmu_dir}/${name}.stage)
  set(FMU_ID ${lib})
  set(FMU_VERSION ${version})
  string(REPLACE "@id@" ${lib} FMU_INTERFACE "${interface}")
  set(FMU_ROLL_UNIT ${rollUnit})
  configure_file(${CMAKE_CURRENT_SOURCE_DIR}/modelDescription.xml.in
                 ${stage}/modelDescription.xml @ONLY)
  if(withBinary)
    set(content modelDescription.xml binaries)
    set(copy COMMAND ${CMAKE_COMMAND} -E make_directory ${stage}/binaries/linux64
             COMMAND ${CMAKE_COMMAND} -E copy $<TARGET_FILE:${lib}>
                     ${stage}/binaries/linux64/${lib}.so)
    set(deps ${lib})
  else()
    set(content modelDescription.xml)
    set(copy "")
    set(deps "")
  endif()
  add_custom_command(OUTPUT ${fmu_dir}/${name}.fmu
    ${copy}
    COMMAND ${CMAKE_COMMAND} -E tar cf ${fmu_dir}/${name}.fmu --format=zip ${content}
    WORKING_DIRECTORY ${stage}
    DEPENDS ${deps} ${stage}/modelDescription.xml
    COMMENT "Zipping the test FMU ${name}.fmu")
  set_property(GLOBAL APPEND PROPERTY SEAWAY_TEST_FMUS ${fmu_dir}/${name}.fmu)
endfunction()

seaway_fmu(seaway_pd_roll seaway_pd_roll 2.0 "${cosim}" rad ON)
seaway_fmu(seaway_pi_roll seaway_pi_roll 2.0 "${cosim}" rad ON)
seaway_fmu(me_only seaway_pd_roll 2.0 "${me}" rad ON)
seaway_fmu(fmi1 seaway_pd_roll 1.0 "${cosim}" rad ON)
seaway_fmu(fmi3 seaway_pd_roll 3.0 "${cosim}" rad ON)
seaway_fmu(deg_units seaway_pd_roll 2.0 "${cosim}" deg ON)
seaway_fmu(no_binary seaway_pd_roll 2.0 "${cosim}" rad OFF)
get_property(fmus GLOBAL PROPERTY SEAWAY_TEST_FMUS)

add_library(seaway_pd_plugin MODULE roll_law_plugin.c)
add_library(seaway_abi99_plugin MODULE roll_law_plugin.c)
target_compile_definitions(seaway_abi99_plugin PRIVATE SEAWAY_TEST_ABI=99)
foreach(p seaway_pd_plugin seaway_abi99_plugin)
  target_include_directories(${p} PRIVATE ${CMAKE_SOURCE_DIR}/core/include)
endforeach()

add_custom_target(seaway_test_fmus ALL DEPENDS ${fmus} seaway_pd_plugin seaway_abi99_plugin)
set(SEAWAY_TEST_FMU_DIR ${fmu_dir} PARENT_SCOPE)
