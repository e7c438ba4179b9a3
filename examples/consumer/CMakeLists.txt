# A client project of the installed FlexBeam package (not part of the FlexBeam build): configure
# it with -DCMAKE_PREFIX_PATH=<FlexBeam install prefix>.
cmake_minimum_required(VERSION 3.16)
project(FlexBeamConsumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(FlexBeam 0.1 REQUIRED)
add_executable(quickstart quickstart.cpp)
target_link_libraries(quickstart PRIVATE FlexBeam::FlexBeam)
