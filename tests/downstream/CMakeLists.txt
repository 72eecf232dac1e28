# A user's project on the installed library: find_package(jist), link jist::jist.
cmake_minimum_required(VERSION 3.25)
project(jist_downstream LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(jist 0.2 REQUIRED)
add_executable(app app.cc)
target_link_libraries(app jist::jist)
