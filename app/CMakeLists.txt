file(GLOB _app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(NOT _app_sources)  # no main yet on this branch
  return()
endif()
# Everything but main() is a library, so tests/app can test the solution drivers directly.
list(REMOVE_ITEM _app_sources ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(cvm_app_core STATIC ${_app_sources})
target_include_directories(cvm_app_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cvm_app_core PUBLIC cvm::bulk_parser cvm::superelements cvm::tyre_boundary cvm::modal cvm::postproc cvm::vehicle cvm::studies
                                          CLI11::CLI11 fmt::fmt PRIVATE cvm_options)
target_compile_definitions(cvm_app_core PRIVATE CVM_VERSION="${PROJECT_VERSION}")
add_library(cvm::app_core ALIAS cvm_app_core)
add_executable(cvm ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
target_link_libraries(cvm PRIVATE cvm::app_core CLI11::CLI11 fmt::fmt cvm_options)
target_compile_definitions(cvm PRIVATE CVM_VERSION="${PROJECT_VERSION}")
