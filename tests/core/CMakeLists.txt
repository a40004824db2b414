stampforge_add_test(tst_meshimport
  SOURCES tst_meshimport.cpp MeshFixtures.cpp
  LIBS stampforge_core assimp::assimp
  LABEL core)
