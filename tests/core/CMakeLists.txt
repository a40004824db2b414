stampforge_add_test(tst_meshimport
  SOURCES tst_meshimport.cpp MeshFixtures.cpp
  LIBS stampforge_core assimp::assimp
  LABEL core)
stampforge_add_test(tst_supports SOURCES tst_supports.cpp LIBS stampforge_core LABEL core)
stampforge_add_test(tst_trajectory SOURCES tst_trajectory.cpp LIBS stampforge_core LABEL core)
stampforge_add_test(tst_trajectorysources SOURCES tst_trajectorysources.cpp ShapeFixtures.cpp LIBS stampforge_io stampforge_core LABEL core)
stampforge_add_test(tst_probecontact SOURCES tst_probecontact.cpp ShapeFixtures.cpp AllocationCounter.cpp LIBS stampforge_core LABEL core)
stampforge_add_test(tst_coarsemodel SOURCES tst_coarsemodel.cpp AllocationCounter.cpp LIBS stampforge_core LABEL core)
stampforge_add_test(tst_stepresponse SOURCES tst_stepresponse.cpp LIBS stampforge_core LABEL core)
stampforge_add_test(tst_simdkernels SOURCES tst_simdkernels.cpp LIBS stampforge_core LABEL core)
stampforge_add_test(tst_coarselocking SOURCES tst_coarselocking.cpp LIBS stampforge_core LABEL core)
# Runs over time steps, stiffnesses, Poisson ratios and sudden loads: minutes under
# AddressSanitizer on a loaded machine.
stampforge_add_test(tst_coarsestress SOURCES tst_coarsestress.cpp LIBS stampforge_core LABEL core TIMEOUT 900)
stampforge_add_test(tst_hexgrid SOURCES tst_hexgrid.cpp ShapeFixtures.cpp LIBS stampforge_core LABEL core)
stampforge_add_test(tst_probestress SOURCES tst_probestress.cpp LIBS stampforge_core LABEL core)
stampforge_add_test(tst_triplebuffer SOURCES tst_triplebuffer.cpp LIBS stampforge_core LABEL core)
stampforge_add_test(tst_neohookean SOURCES tst_neohookean.cpp LIBS stampforge_core LABEL core)
stampforge_add_test(tst_accuratesolver SOURCES tst_accuratesolver.cpp AllocationCounter.cpp LIBS stampforge_core LABEL core)
stampforge_add_test(tst_accuratelocking SOURCES tst_accuratelocking.cpp LIBS stampforge_core LABEL core)
stampforge_add_test(tst_accuratestage SOURCES tst_accuratestage.cpp ShapeFixtures.cpp LIBS stampforge_core LABEL core)
stampforge_add_test(tst_tandem SOURCES tst_tandem.cpp ShapeFixtures.cpp LIBS stampforge_core LABEL core)
stampforge_add_test(tst_tandemtrainer SOURCES tst_tandemtrainer.cpp ShapeFixtures.cpp TrainingFixtures.cpp LIBS stampforge_core LABEL core TIMEOUT 600)
stampforge_add_test(tst_accuratecoarseagreement SOURCES tst_accuratecoarseagreement.cpp LIBS stampforge_core LABEL core)
stampforge_add_test(tst_upaxis
  SOURCES tst_upaxis.cpp MeshFixtures.cpp ShapeFixtures.cpp
  LIBS stampforge_core
  LABEL core)
stampforge_add_test(tst_skinbuilder SOURCES tst_skinbuilder.cpp ShapeFixtures.cpp LIBS stampforge_core LABEL core)
stampforge_add_test(tst_stamps SOURCES tst_stamps.cpp ShapeFixtures.cpp LIBS stampforge_core LABEL core)
stampforge_add_test(tst_trajectoryscript SOURCES tst_trajectoryscript.cpp ShapeFixtures.cpp LIBS stampforge_script stampforge_core LABEL core)
