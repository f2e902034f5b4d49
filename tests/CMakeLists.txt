cvm_add_test_suite(bulk_parser DEPS cvm::bulk_parser)
cvm_add_test_suite(superelements DEPS cvm::superelements)
cvm_add_test_suite(modal DEPS cvm::modal)
cvm_add_test_suite(postproc DEPS cvm::postproc)
cvm_add_test_suite(tyre_boundary DEPS cvm::tyre_boundary cvm::app_core)
cvm_add_test_suite(app DEPS cvm::bulk_parser cvm::app_core)
cvm_add_test_suite(studies DEPS cvm::studies cvm::app_core)
cvm_add_test_suite(vehicle DEPS cvm::vehicle nlohmann_json::nlohmann_json)
# The component file tests damage .cvmse files through HDF5 itself.
if(TARGET superelements_tests)
  target_link_libraries(superelements_tests PRIVATE HDF5::HDF5)
endif()
# The .h5 result tests read the files back through HDF5 itself.
if(TARGET postproc_tests)
  target_link_libraries(postproc_tests PRIVATE HDF5::HDF5)
endif()
# scripts/plot_results.py with Debian's interpreter (docs/plots.md); skipped without matplotlib.
if(EXISTS /usr/bin/python3)
  add_test(NAME plot_results
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/plot_results_test.py
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/plot_results $<$<TARGET_EXISTS:cvm>:$<TARGET_FILE:cvm>>)
  set_tests_properties(plot_results PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
endif()
