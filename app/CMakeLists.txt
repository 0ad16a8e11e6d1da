# The Qt desktop shell. It owns no numerics: it drives core/ and tools/ and
# draws what they compute. OpenSceneGraph draws the 3D view inside a
# QOpenGLWidget (see ../shared/docs/stack.md).
set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets Charts Svg Test)
find_package(OpenGL REQUIRED)
find_package(OpenSceneGraph 3.6 REQUIRED COMPONENTS osg osgViewer osgGA osgDB osgUtil osgText)

# FindOpenSceneGraph sets variables only; wrap them in a target.
add_library(kinesim_osg INTERFACE)
target_include_directories(kinesim_osg SYSTEM INTERFACE ${OPENSCENEGRAPH_INCLUDE_DIRS})
target_link_libraries(kinesim_osg INTERFACE ${OPENSCENEGRAPH_LIBRARIES} OpenGL::GL)

file(GLOB_RECURSE KINESIM_APP_SOURCES CONFIGURE_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp" "${CMAKE_CURRENT_SOURCE_DIR}/*/*.h")
add_library(kinesim_app STATIC ${KINESIM_APP_SOURCES})
target_include_directories(kinesim_app PUBLIC "${KINESIM_SOURCE_DIR}")
target_link_libraries(kinesim_app
  PUBLIC kinesim_tools Qt6::Core Qt6::Gui Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets
         Qt6::Charts Qt6::Svg kinesim_osg
  PRIVATE kinesim_warnings)
target_compile_definitions(kinesim_app PUBLIC KINESIM_DEFAULT_MODELS_DIR="${KINESIM_SOURCE_DIR}/models")

add_executable(kinesim main.cpp)
target_link_libraries(kinesim PRIVATE kinesim_app kinesim_warnings)
