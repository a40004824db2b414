# widgets: Qt widgets and the VTK viewport. VTK stays private to this target:
# no header of widgets/ includes a VTK header.
add_library(stampforge_widgets STATIC
  viewport/Viewport.cpp
  viewport/ViewportEvents.cpp
  viewport/CameraFit.cpp
  viewport/SkinGeometry.cpp
  viewport/GlSurface.cpp
  viewport/GridOverlay.cpp
  viewport/SceneStyle.cpp
  viewport/SkinPicking.cpp
  viewport/ToolSphere.cpp
  viewport/LineOverlay.cpp
  viewport/DetailOverlay.cpp
  viewport/ColourLegend.cpp
  viewport/SequentialColours.cpp
  panels/WorkflowPanel.cpp
  panels/ProjectSummaryPanel.cpp
  panels/SkinPanel.cpp
  panels/CoarsePanel.cpp
  panels/AccuratePanel.cpp
  panels/TrajectoryPanel.cpp
  panels/KeyframeDialog.cpp
  panels/ScriptEditor.cpp
  panels/ScriptHighlighter.cpp
  panels/TrainingPanel.cpp
  panels/StampBrowser.cpp
  panels/StampImages.cpp
  panels/ParameterSpinBox.cpp
  panels/FieldGuard.cpp
  panels/PendingEdits.cpp
  panels/CollapsibleGroup.cpp
)
target_include_directories(stampforge_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(stampforge_widgets
  PUBLIC stampforge_core Qt6::Widgets Qt6::OpenGLWidgets
  PRIVATE stampforge_io ${VTK_LIBRARIES})
set_target_properties(stampforge_widgets PROPERTIES AUTOMOC ON)
stampforge_target_defaults(stampforge_widgets)
vtk_module_autoinit(TARGETS stampforge_widgets MODULES ${VTK_LIBRARIES})
