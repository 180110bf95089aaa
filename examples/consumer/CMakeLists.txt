# A project outside the imitate tree that uses the installed package, as a roboticist would.
cmake_minimum_required(VERSION 3.22)
project(imitate_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(imitate 0.1 CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE imitate::adapt)
