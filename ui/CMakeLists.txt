# davit_plot: the polar heat map painter and its PNG/SVG/PDF/CSV exporters. Qt Gui + Svg only
# (no widgets, no VTK), so headless tools (davit-cli run) can link it with a QGuiApplication on
# the offscreen platform.
# davit_ui: Qt Widgets GUI over davit_core. VTK is PRIVATE and used only in ui/hullview.
set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)

set(DAVIT_PLOT_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/polar_painter.cpp
                       ${CMAKE_CURRENT_SOURCE_DIR}/polar_painter.h
                       ${CMAKE_CURRENT_SOURCE_DIR}/polar_export.cpp
                       ${CMAKE_CURRENT_SOURCE_DIR}/polar_policy.cpp
                       ${CMAKE_CURRENT_SOURCE_DIR}/polar_policy.h)
add_library(davit_plot STATIC ${DAVIT_PLOT_SOURCES})
target_include_directories(davit_plot PUBLIC ${PROJECT_SOURCE_DIR}/ui ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(davit_plot PUBLIC Qt6::Gui Qt6::Svg Eigen3::Eigen davit_study)
davit_set_warnings(davit_plot)

file(GLOB DAVIT_UI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/*.h ${CMAKE_CURRENT_SOURCE_DIR}/*.qrc)
list(REMOVE_ITEM DAVIT_UI_SOURCES ${DAVIT_PLOT_SOURCES})
add_library(davit_ui STATIC ${DAVIT_UI_SOURCES})
target_include_directories(davit_ui PUBLIC ${PROJECT_SOURCE_DIR}/ui ${PROJECT_SOURCE_DIR})
target_link_libraries(davit_ui PUBLIC davit_core davit_plot Qt6::Widgets Qt6::Charts Qt6::Svg
                                      Qt6::OpenGLWidgets)
davit_set_warnings(davit_ui)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/hullview/CMakeLists.txt)
  add_subdirectory(hullview)
  target_link_libraries(davit_ui PUBLIC davit_hullview)
endif()
