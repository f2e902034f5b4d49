# Third-party dependencies, all from Debian 12 packages (see docs/dependencies.md).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
# toml++ (libtomlplusplus-dev): the vehicle description files (vehicle/, docs/vehicle.md).
find_package(tomlplusplus REQUIRED)
find_package(spectra REQUIRED PATHS /usr/share/spectra/cmake)
find_package(CvmSuiteSparse REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LAPACKE REQUIRED IMPORTED_TARGET lapacke)
pkg_check_modules(OPENBLAS REQUIRED IMPORTED_TARGET openblas)
if(CVM_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()
if(CVM_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()
# MUMPS sequential (libmumps-seq-dev): symmetric indefinite factorization for Sturm counts.
# Debian ships no CMake or pkg-config file for it; the sequential build needs its MPI stub.
find_path(CvmMumps_INCLUDE_DIR dmumps_c.h)
find_library(CvmMumps_dmumps_LIBRARY dmumps_seq)
find_library(CvmMumps_common_LIBRARY mumps_common_seq)
find_library(CvmMumps_mpiseq_LIBRARY mpiseq_seq)
find_library(CvmMumps_pord_LIBRARY pord_seq)
if(NOT CvmMumps_INCLUDE_DIR OR NOT CvmMumps_dmumps_LIBRARY OR NOT CvmMumps_common_LIBRARY OR NOT CvmMumps_mpiseq_LIBRARY)
  message(FATAL_ERROR "MUMPS (sequential) not found: install libmumps-seq-dev (scripts/install-deps)")
endif()
add_library(CvmMumps::dmumps INTERFACE IMPORTED)
set_target_properties(CvmMumps::dmumps PROPERTIES
  INTERFACE_INCLUDE_DIRECTORIES "${CvmMumps_INCLUDE_DIR}"
  INTERFACE_LINK_LIBRARIES "${CvmMumps_dmumps_LIBRARY};${CvmMumps_common_LIBRARY};${CvmMumps_pord_LIBRARY};${CvmMumps_mpiseq_LIBRARY}")
# HDF5 (libhdf5-dev, serial C library): the .cvmse reduced-component files and the reduction
# cache (docs/component_files.md). CMake's FindHDF5 locates Debian's /usr/include/hdf5/serial.
find_package(HDF5 REQUIRED COMPONENTS C)
# ARPACK-ng (libarpack2-dev): shift-invert Arnoldi for direct complex eigenvalues (issue 6), called
# through its Fortran interface (modal/src/operators/arpack_fortran.hpp), so only the library.
find_library(CvmArpack_LIBRARY arpack)
if(NOT CvmArpack_LIBRARY)
  message(FATAL_ERROR "ARPACK-ng not found: install libarpack2-dev (scripts/install-deps)")
endif()
add_library(CvmArpack::arpack INTERFACE IMPORTED)
set_target_properties(CvmArpack::arpack PROPERTIES INTERFACE_LINK_LIBRARIES "${CvmArpack_LIBRARY}")
# Ipopt 3.11 (coinor-libipopt-dev): interior-point NLP solver for `cvm study optimize` and `cvm fit`
# (issue 9, docs/fit.md). Debian ships its pkg-config file; linked privately to the studies module.
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
