# Studio tests (QtTest). test_studio_document: the document model, undo/redo, validation,
# atomic save and the case round-trip, with Qt's offscreen platform (label unit).
# test_studio_gui: the main window under Xvfb (GL needs an X server): opens a sample case,
# runs, cancels, exports and saves a screenshot (labels studio and render).
# studio_program_german: seaway-studio --lang de --screenshot under Xvfb.
# studio_translations: lupdate finds no unfinished German entry (label unit).
# test_studio_run_worker: the run worker with Qt Core only (GoogleTest, label unit); also the
# race check of the ThreadSanitizer build, which builds no window (bootstrap.sh tsan).
add_executable(test_studio_run_worker run_worker_test.cpp)
target_link_libraries(test_studio_run_worker PRIVATE seaway_studio_run GTest::gtest seaway_warnings)
target_compile_definitions(test_studio_run_worker PRIVATE SEAWAY_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_test(NAME studio_run_worker COMMAND test_studio_run_worker)
set_tests_properties(studio_run_worker PROPERTIES LABELS unit TIMEOUT 900)
if(NOT TARGET seaway_studio_lib)
  return()
endif()

find_package(Qt6 COMPONENTS Test REQUIRED)
set(CMAKE_AUTOMOC ON)

add_executable(test_studio_document document_test.cpp)
target_link_libraries(test_studio_document PRIVATE seaway_studio_lib Qt6::Test seaway_warnings)
target_compile_definitions(test_studio_document PRIVATE
  SEAWAY_SOURCE_DIR="${CMAKE_SOURCE_DIR}" SEAWAY_CLI="$<TARGET_FILE:seaway>"
  SEAWAY_TEST_FMU_DIR="${SEAWAY_TEST_FMU_DIR}")
seaway_enable_render(test_studio_document)
add_dependencies(test_studio_document seaway seaway_test_fmus)
add_test(NAME studio_document COMMAND test_studio_document)
set_tests_properties(studio_document PROPERTIES LABELS unit TIMEOUT 300
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen")

find_program(SEAWAY_XVFB_RUN xvfb-run)
add_executable(test_studio_gui gui_test.cpp)
target_link_libraries(test_studio_gui PRIVATE seaway_studio_lib Qt6::Test seaway_warnings)
target_compile_definitions(test_studio_gui PRIVATE
  SEAWAY_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  SEAWAY_STUDIO_OUTPUT_DIR="${CMAKE_BINARY_DIR}/studio-output")
seaway_enable_render(test_studio_gui)
if(SEAWAY_XVFB_RUN)
  add_test(NAME studio_gui
    COMMAND ${SEAWAY_XVFB_RUN} -a -s "-screen 0 1600x1000x24" $<TARGET_FILE:test_studio_gui>)
  set_tests_properties(studio_gui PROPERTIES LABELS "studio;render" TIMEOUT 600
    ENVIRONMENT "QT_QPA_PLATFORM=xcb")
  # The program itself in German: opens a sample case, waits for the 3D view, saves a
  # screenshot and reports the (translated) status line.
  file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/studio-output)
  add_test(NAME studio_program_german
    COMMAND ${SEAWAY_XVFB_RUN} -a -s "-screen 0 1600x1000x24" $<TARGET_FILE:seaway-studio>
            --lang de --screenshot ${CMAKE_BINARY_DIR}/studio-output/main_window_de.png
            ${CMAKE_SOURCE_DIR}/resources/cases/stabilisers_s175_fins.yaml)
  set_tests_properties(studio_program_german PROPERTIES LABELS "studio;render" TIMEOUT 120
    ENVIRONMENT "QT_QPA_PLATFORM=xcb"
    PASS_REGULAR_EXPRESSION "wrote .*main_window_de.png \\(Der Fall ist gültig\\)")
  # --screenshot with a case that cannot be read: the message on stderr and exit status 2, not a
  # dialog nobody answers (it blocked forever).
  add_test(NAME studio_screenshot_bad_case
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/exit_status_under_xvfb.sh ${SEAWAY_XVFB_RUN}
      $<TARGET_FILE:seaway-studio> --screenshot ${CMAKE_BINARY_DIR}/studio-output/never.png
      ${CMAKE_SOURCE_DIR}/tests/data/no_such_case.yaml)
  set_tests_properties(studio_screenshot_bad_case PROPERTIES LABELS "studio" TIMEOUT 60
    ENVIRONMENT "QT_QPA_PLATFORM=xcb"
    PASS_REGULAR_EXPRESSION "no_such_case.yaml.*exit status 2")
else()
  message(WARNING "xvfb-run not found: the studio GUI tests are left out")
endif()

# The German translation is complete: lupdate over the studio's sources (and the device types'
# appendage roles' and law types' menu texts in core) into a copy of the .ts file leaves no unfinished
# entry.
add_test(NAME studio_translations
  COMMAND ${CMAKE_COMMAND} -DLUPDATE=$<TARGET_FILE:Qt6::lupdate>
          "-DSOURCES=${CMAKE_SOURCE_DIR}/app/studio|${CMAKE_SOURCE_DIR}/core/src/devices|${CMAKE_SOURCE_DIR}/core/src/case"
          -DTS_DIR=${CMAKE_SOURCE_DIR}/translations
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/translations-check
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_translations.cmake)
set_tests_properties(studio_translations PROPERTIES LABELS unit TIMEOUT 120)
