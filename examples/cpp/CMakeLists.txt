# skinpose as another project uses it: against the installed package.
#   cmake -S examples/cpp -B build-example -DCMAKE_PREFIX_PATH=PREFIX && cmake --build build-example
#   build-example/pose_like SOURCE REFERENCE OUT
cmake_minimum_required(VERSION 3.25)
project(pose_like LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(skinpose 0.1 CONFIG REQUIRED)
add_executable(pose_like pose_like.cpp)
target_link_libraries(pose_like PRIVATE skinpose::skinpose)
target_compile_definitions(pose_like PRIVATE SHIPPED_MODEL="${skinpose_MODEL}")
