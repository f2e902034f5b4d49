# studies/: road and comfort spectra, sampling, study tables, Ipopt optimisation and model fitting
# (issues 9, 10). The drivers that run solutions for a study live in app/ (they need the solvers).
cvm_add_module(studies DEPS cvm::bulk_parser Eigen3::Eigen fmt::fmt tomlplusplus::tomlplusplus)
# HDF5 stays private: only src/study_table_h5.cpp includes it (the <name>_study.h5 table).
target_link_libraries(cvm_studies PRIVATE HDF5::HDF5)
