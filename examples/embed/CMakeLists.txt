# A small application that embeds the engine from an installed tree:
#   cmake -S examples/embed -B build-embed -DCMAKE_PREFIX_PATH=/path/to/prefix
cmake_minimum_required(VERSION 3.22)
project(haptic_embed_example LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(HapticEngine 0.1 REQUIRED)
add_executable(embed main.cpp)
target_link_libraries(embed PRIVATE haptic::engine)
