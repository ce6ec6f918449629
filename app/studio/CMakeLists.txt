# seaway-studio: the Qt 6 Widgets studio. A static library holds everything but main() so that
# the QtTest programs in tests/studio drive the same windows; VTK draws in a QOpenGLWidget
# through the render library's ScenePainter.
#
# The run worker needs only Qt Core and the core library: it is a library of its own, built
# whenever Qt Core is found (also without the render library), so that the ThreadSanitizer
# build (bootstrap.sh tsan) can test it.
find_package(Qt6 6.2 QUIET COMPONENTS Core)
if(NOT Qt6_FOUND)
  set(SEAWAY_STUDIO_SUMMARY "not built (needs Qt 6)" PARENT_SCOPE)
  return()
endif()
set(CMAKE_AUTOMOC ON)
add_library(seaway_studio_run STATIC run_worker.cpp run_worker.h)
target_include_directories(seaway_studio_run PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(seaway_studio_run PUBLIC Qt6::Core seaway::core PRIVATE seaway_warnings)

find_package(Qt6 6.2 QUIET COMPONENTS Widgets OpenGLWidgets Charts Concurrent LinguistTools)
if(NOT Qt6_FOUND OR NOT TARGET Qt6::Charts OR NOT TARGET Qt6::OpenGLWidgets
   OR NOT TARGET Qt6::Concurrent OR NOT TARGET Qt6::lupdate)
  set(SEAWAY_STUDIO_SUMMARY "not built (needs Qt 6 Widgets, OpenGLWidgets, Charts, Concurrent, LinguistTools)" PARENT_SCOPE)
  return()
endif()
if(NOT TARGET seaway::render)
  set(SEAWAY_STUDIO_SUMMARY "not built (needs the render library: SEAWAY_BUILD_RENDER)" PARENT_SCOPE)
  return()
endif()
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore RenderingCore RenderingOpenGL2)

set(studio_sources
  case_document.cpp case_document.h
  hull_dialog.cpp hull_dialog.h
  main_window.cpp main_window.h
  plot_panel.cpp plot_panel.h
  property_editor.cpp property_editor.h
  response_panels.cpp response_panels.h
  scene_view.cpp scene_view.h
  assessment_panel.cpp assessment_panel.h
  sweep_panel.cpp sweep_panel.h
  table_files.cpp table_files.h
  unit_hints.cpp unit_hints.h)
add_library(seaway_studio_lib STATIC ${studio_sources})
target_include_directories(seaway_studio_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(seaway_studio_lib
  PUBLIC seaway_studio_run Qt6::Widgets Qt6::OpenGLWidgets Qt6::Charts Qt6::Concurrent
         seaway::core seaway::render
         yaml-cpp ${VTK_LIBRARIES}
  PRIVATE seaway_warnings)
vtk_module_autoinit(TARGETS seaway_studio_lib MODULES ${VTK_LIBRARIES})

# The icon, and the translations (translations/seaway_<lang>.ts, compiled into the program;
# `update_translations` refreshes the .ts files from the sources).
qt_add_resources(seaway_studio_lib "studio_resources" PREFIX /seaway
  BASE ${CMAKE_SOURCE_DIR}/resources FILES ${CMAKE_SOURCE_DIR}/resources/seaway-studio.svg)
set(SEAWAY_TS_FILES ${CMAKE_SOURCE_DIR}/translations/seaway_de.ts)
file(GLOB SEAWAY_COMPONENT_SOURCES ${CMAKE_SOURCE_DIR}/core/src/devices/*.cpp
     ${CMAKE_SOURCE_DIR}/core/src/case/*.cpp)
qt_add_translations(seaway_studio_lib TS_FILES ${SEAWAY_TS_FILES}
  # The device types', appendage roles' and law types' menu texts come from core
  # (SEAWAY_TRANSLATABLE, components.h).
  SOURCES ${studio_sources} run_worker.cpp run_worker.h main.cpp ${SEAWAY_COMPONENT_SOURCES}
  LUPDATE_OPTIONS -no-obsolete -locations none
                  -tr-function-alias QT_TRANSLATE_NOOP+=SEAWAY_TRANSLATABLE
  RESOURCE_PREFIX /i18n)

add_executable(seaway-studio main.cpp)
target_link_libraries(seaway-studio PRIVATE seaway_studio_lib seaway_warnings)
seaway_enable_render(seaway-studio)
install(TARGETS seaway-studio RUNTIME DESTINATION bin COMPONENT runtime)

set(SEAWAY_STUDIO_SUMMARY "Qt ${Qt6_VERSION}" PARENT_SCOPE)
