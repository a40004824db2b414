add_executable(stampforge-cli
  main.cpp
  CliArgs.cpp
  Report.cpp
  MeshCommands.cpp
  ShowCommand.cpp
  SkinCommand.cpp
  CoarseCommands.cpp
  AccurateCommand.cpp
  CoarseOptions.cpp
  AccurateOptions.cpp
  Progress.cpp
  TrajectoryChoice.cpp
  TrajectoryCommand.cpp
  TrainCommand.cpp
  MergeCommand.cpp
)
target_include_directories(stampforge-cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(stampforge-cli PRIVATE stampforge_io stampforge_script stampforge_core Qt6::Core)
set_target_properties(stampforge-cli PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${STAMPFORGE_BIN_DIR})
stampforge_target_defaults(stampforge-cli)
