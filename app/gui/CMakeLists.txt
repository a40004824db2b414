# The GUI: a library (so GUI tests drive the real window) and the executable.
add_library(stampforge_gui STATIC
  MainWindow.cpp
  CoarseEdit.cpp
  AccurateEdit.cpp
  UpAxisEdit.cpp
  UpAxisChoice.cpp
  SkinEdit.cpp
  SkinTools.cpp
  AccurateSolveJob.cpp
  AccurateTools.cpp
  TrainingEdit.cpp
  TrainingJob.cpp
  TrainingTools.cpp
  PathTools.cpp
  CoarseTools.cpp
  GridPreview.cpp
  InteractiveProbe.cpp
  ProbeWorker.cpp
  ProjectDocument.cpp
  MeshImportJob.cpp
  RecoveryStore.cpp
  Settings.cpp
  PreferencesDialog.cpp
  HelpDialogs.cpp
  ToolIcons.cpp
)
target_include_directories(stampforge_gui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(stampforge_gui PUBLIC stampforge_widgets stampforge_io stampforge_script Qt6::Widgets Qt6::Concurrent)
set_target_properties(stampforge_gui PROPERTIES AUTOMOC ON)
stampforge_target_defaults(stampforge_gui)
qt_add_resources(stampforge_gui "help"
  PREFIX "/help"
  BASE ${PROJECT_SOURCE_DIR}/resources/help
  FILES ${PROJECT_SOURCE_DIR}/resources/help/getting-started.html)

add_executable(stampforge main.cpp)
target_link_libraries(stampforge PRIVATE stampforge_gui)
target_compile_definitions(stampforge PRIVATE STAMPFORGE_VERSION="${PROJECT_VERSION}")
set_target_properties(stampforge PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${STAMPFORGE_BIN_DIR})
add_dependencies(stampforge stampforge-cli) # imports run in stampforge-cli
stampforge_target_defaults(stampforge)
