# A program that uses FlowCert as an installed library (the README's "FlowCert as a library"):
#   cmake -S examples/consumer -B build-consumer -DCMAKE_PREFIX_PATH=<FlowCert's install prefix>
#   cmake --build build-consumer && build-consumer/critical_and_check points.xyz
cmake_minimum_required(VERSION 3.16)
project(FlowCertConsumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(FlowCert 0.1 REQUIRED)
add_executable(critical_and_check critical_and_check.cpp)
target_link_libraries(critical_and_check PRIVATE FlowCert::checks)
