# engine/: the physics. One library; each subfolder is one room (see docs/architecture.md).
file(GLOB_RECURSE ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(fs_engine STATIC ${ENGINE_SOURCES})
target_include_directories(fs_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fs_engine PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX fftw3_dep suitesparse_dep)
# errno is never read: sqrt may then be a vector instruction (the line residual kernel).
target_compile_options(fs_engine PRIVATE -fno-math-errno)
