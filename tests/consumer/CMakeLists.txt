# A program of someone else's, built against an installed texmap (tests/consumer/run.sh installs it and builds this).
cmake_minimum_required(VERSION 3.20)
project(texmap_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(texmap 0.1 CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE texmap::mapping)
