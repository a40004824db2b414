cmake_minimum_required(VERSION 3.25)
# C is enabled because VTK's CMake package pulls in an MPI target that needs it.
project(StampForge VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(STAMPFORGE_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(STAMPFORGE_BUILD_GUI "Build the widgets and the GUI application" ON)

include(cmake/StampForgeWarnings.cmake)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(assimp REQUIRED)
find_package(OpenMesh REQUIRED)
set(STAMPFORGE_QT_COMPONENTS Core Qml Test)
if(STAMPFORGE_BUILD_GUI)
  list(APPEND STAMPFORGE_QT_COMPONENTS Gui Widgets OpenGL OpenGLWidgets Concurrent)
endif()
find_package(Qt6 REQUIRED COMPONENTS ${STAMPFORGE_QT_COMPONENTS})
if(STAMPFORGE_BUILD_GUI)
  find_package(VTK 9.1 REQUIRED COMPONENTS
    CommonCore CommonDataModel RenderingCore RenderingOpenGL2
    InteractionStyle RenderingFreeType RenderingAnnotation)
endif()

# Both executables in one folder: the GUI finds stampforge-cli next to itself.
set(STAMPFORGE_BIN_DIR ${PROJECT_BINARY_DIR}/bin)

enable_testing()

add_subdirectory(core)
if(STAMPFORGE_BUILD_GUI)
  add_subdirectory(widgets)
endif()
add_subdirectory(app)
add_subdirectory(tests)
