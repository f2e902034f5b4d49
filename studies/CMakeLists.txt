# studies/: road and comfort spectra, sampling, study tables, Ipopt optimisation and model fitting
# (issues 9, 10). The drivers that run solutions for a study live in app/ (they need the solvers).
cvm_add_module(studies DEPS cvm::bulk_parser Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json
                            tomlplusplus::tomlplusplus)
# Ipopt and HDF5 stay private: only the NLP solver and src/study_table_h5.cpp include them.
target_link_libraries(cvm_studies PRIVATE PkgConfig::IPOPT HDF5::HDF5)
