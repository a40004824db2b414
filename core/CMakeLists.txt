# core: the headless product logic. stampforge_core links no Qt at all;
# stampforge_io (the project file) is the one place QtCore is allowed.
add_library(stampforge_core STATIC
  mesh/IndexedMesh.cpp
  mesh/MeshRepair.cpp
  mesh/SurfaceMesh.cpp
  mesh/MeshStats.cpp
  mesh/UpAxis.cpp
  mesh/DeclaredUpAxis.cpp
  mesh/MeshImport.cpp
  mesh/IsolatedImport.cpp
  mesh/Voxeliser.cpp
  mesh/InsideTest.cpp
  mesh/SurfaceCells.cpp
  mesh/CellConnectivity.cpp
  mesh/Embedding.cpp
  mesh/NearestElement.cpp
  mesh/ShellLayers.cpp
  mesh/SkinRecipe.cpp
  mesh/SkinBuilder.cpp
  mesh/TriangleGeometry.cpp
  mesh/OutwardNormals.cpp
  mesh/SurfaceRegion.cpp
  mesh/SurfaceSamples.cpp
  mesh/TriangleTree.cpp
  mesh/HausdorffDistance.cpp
  project/AccurateStage.cpp
  project/SkinStage.cpp
  project/UpAxisChange.cpp
  # sim/fem: what both models share (material, the hexahedron, supports, the
  # elements around each node)
  sim/fem/Material.cpp
  sim/fem/HexElement.cpp
  sim/fem/Supports.cpp
  sim/fem/SupportAgreement.cpp
  sim/fem/NodeElements.cpp
  # sim/solve: linear algebra and the worker pool
  sim/solve/ProfileLdlt.cpp
  sim/solve/SimdKernels.cpp
  # sim/coarse: the co-rotational model
  sim/coarse/PolarDecomposition.cpp
  sim/coarse/CorotationalHexes.cpp
  sim/coarse/RestPreconditioner.cpp
  sim/coarse/CoarseModel.cpp
  sim/coarse/CoarseStep.cpp
  sim/coarse/StepResponse.cpp
  # sim/contact: the probe against the coarse skin
  sim/contact/SkinTriangleIndex.cpp
  sim/contact/ProbeContact.cpp
  sim/contact/ProbeSimulation.cpp
  train/Keyframes.cpp
  train/PressPoint.cpp
  train/TrajectoryGenerator.cpp
  train/Trajectory.cpp
)
target_include_directories(stampforge_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(stampforge_core
  PUBLIC Eigen3::Eigen OpenMeshCore
  PRIVATE assimp::assimp OpenMeshTools)
# OpenMesh's headers need _USE_MATH_DEFINES on some platforms and warn under -Wshadow.
target_compile_definitions(stampforge_core PUBLIC _USE_MATH_DEFINES)
set_target_properties(stampforge_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
stampforge_target_defaults(stampforge_core)

add_library(stampforge_io STATIC
  io/ProjectFile.cpp
  io/AtomicFile.cpp
  io/CborFields.cpp
  io/Envelope.cpp
  io/MeshBytes.cpp
  io/ProjectSections.cpp
  io/PackedArrays.cpp
  io/StageSections.cpp
  io/GridFields.cpp
  io/AccurateSection.cpp
  io/ToolTrackCsv.cpp
  io/ExamplesSection.cpp
  io/StampsSection.cpp
  io/TrainingDigest.cpp
  io/SkinRecipeSection.cpp
)
target_link_libraries(stampforge_io PUBLIC stampforge_core PRIVATE Qt6::Core)
stampforge_target_defaults(stampforge_io)

# stampforge_script: trajectories written as JavaScript, run in QJSEngine (the
# one place besides io where Qt, here QtQml, is allowed).
add_library(stampforge_script STATIC script/TrajectoryScript.cpp)
target_link_libraries(stampforge_script PUBLIC stampforge_core PRIVATE Qt6::Qml)
set_target_properties(stampforge_script PROPERTIES AUTOMOC ON)
stampforge_target_defaults(stampforge_script)

# The accurate model (method.md, pre-computation step 3); its element loops
# run on a small std::thread pool.
# Its sparse Cholesky factor is CHOLMOD's (libsuitesparse-dev).
find_package(Threads REQUIRED)
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
target_include_directories(stampforge_core PRIVATE ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(stampforge_core PUBLIC Threads::Threads PRIVATE ${CHOLMOD_LIBRARY} ${CMAKE_DL_LIBS})
target_sources(stampforge_core PRIVATE
  sim/solve/WorkerPool.cpp
  sim/solve/HexSparsity.cpp
  sim/solve/CholeskyFactor.cpp
  sim/solve/PreconditionedCg.cpp
  sim/solve/LocalCorrection.cpp
  sim/accurate/StableNeoHookean.cpp
  sim/accurate/NeoHookeanHex.cpp
  sim/accurate/AccurateSettings.cpp
  sim/accurate/AccurateModel.cpp
  sim/accurate/QuasiStaticSolve.cpp
  train/TandemSimulation.cpp
  train/TandemTrainer.cpp
  train/QuantisedVectors.cpp
  train/Stamp.cpp
  train/StampBaker.cpp
  train/ExampleSelection.cpp
  train/ShardMerge.cpp
)
