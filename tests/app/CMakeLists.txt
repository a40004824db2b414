stampforge_add_test(tst_cli
  SOURCES tst_cli.cpp ../core/MeshFixtures.cpp
  LABEL app)
add_dependencies(tst_cli stampforge-cli)

stampforge_add_test(tst_mainwindow
  SOURCES tst_mainwindow.cpp ../core/MeshFixtures.cpp
  LIBS stampforge_gui
  LABEL app)
add_dependencies(tst_mainwindow stampforge-cli)

stampforge_add_test(tst_cli_coarse
  SOURCES tst_cli_coarse.cpp ../core/MeshFixtures.cpp
  LIBS stampforge_io
  LABEL app)
add_dependencies(tst_cli_coarse stampforge-cli)

stampforge_add_test(tst_coarsetools
  SOURCES tst_coarsetools.cpp ../core/ShapeFixtures.cpp
  LIBS stampforge_gui
  LABEL app)

stampforge_add_test(tst_accuratetools
  SOURCES tst_accuratetools.cpp ../core/ShapeFixtures.cpp
  LIBS stampforge_gui
  LABEL app)

stampforge_add_test(tst_cli_accurate SOURCES tst_cli_accurate.cpp LABEL app)
add_dependencies(tst_cli_accurate stampforge-cli)

stampforge_add_test(tst_cli_upaxis
  SOURCES tst_cli_upaxis.cpp ../core/MeshFixtures.cpp ../core/ShapeFixtures.cpp
  LIBS stampforge_io
  LABEL app)
add_dependencies(tst_cli_upaxis stampforge-cli)
stampforge_add_test(tst_cli_skin SOURCES tst_cli_skin.cpp LIBS stampforge_io LABEL app)
add_dependencies(tst_cli_skin stampforge-cli)
stampforge_add_test(tst_cli_trajectory SOURCES tst_cli_trajectory.cpp LIBS stampforge_io LABEL app)
add_dependencies(tst_cli_trajectory stampforge-cli)
stampforge_add_test(tst_cli_train SOURCES tst_cli_train.cpp LIBS stampforge_io LABEL app TIMEOUT 900)
add_dependencies(tst_cli_train stampforge-cli)

stampforge_add_test(tst_skintools
  SOURCES tst_skintools.cpp ../core/ShapeFixtures.cpp
  LIBS stampforge_gui
  LABEL app)

# Mutated mesh files through stampforge-cli info, as users' files arrive.
stampforge_add_test(tst_importfuzz SOURCES tst_importfuzz.cpp ../core/MeshFixtures.cpp LABEL app)
add_dependencies(tst_importfuzz stampforge-cli)

stampforge_add_test(tst_trainingtools
  SOURCES tst_trainingtools.cpp ../core/ShapeFixtures.cpp ../core/TrainingFixtures.cpp
  LIBS stampforge_gui
  LABEL app
  TIMEOUT 900)

stampforge_add_test(tst_pathtools
  SOURCES tst_pathtools.cpp ../core/ShapeFixtures.cpp ../core/TrainingFixtures.cpp
  LIBS stampforge_gui
  LABEL app
  TIMEOUT 300)

# Sharded training on a one-node Slurm cluster (skipped, and saying so, where
# Slurm is not installed).
add_test(NAME tst_slurm_training
  COMMAND bash ${PROJECT_SOURCE_DIR}/tests/slurm/tst_slurm_training.sh $<TARGET_FILE:stampforge-cli>)
set_tests_properties(tst_slurm_training PROPERTIES LABELS app SKIP_RETURN_CODE 77 TIMEOUT 600
  RUN_SERIAL TRUE)
