# scheduler/: running cases (one, or a campaign) and the command line that drives them.
file(GLOB_RECURSE SCHED_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER SCHED_SOURCES EXCLUDE REGEX ".*/cli/main\\.cpp$")
add_library(fs_scheduler STATIC ${SCHED_SOURCES})
target_include_directories(fs_scheduler PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fs_scheduler PUBLIC fs_io fs_engine CLI11::CLI11)
target_compile_definitions(fs_scheduler PUBLIC FLOATSWEEP_VERSION="${PROJECT_VERSION}")

add_executable(floatsweep cli/main.cpp)
target_link_libraries(floatsweep PRIVATE fs_scheduler)
set_target_properties(floatsweep PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# Campaigns spread over MPI ranks (scheduler/execute). MPI_Init is called only when a
# launcher started the process, so a plain run needs no MPI runtime.
find_package(MPI REQUIRED COMPONENTS C)
target_link_libraries(fs_scheduler PUBLIC MPI::MPI_C)
