// HDF5 stays private to this file (the C library, as in postproc/src/hdf5_records.cpp).
#include <fmt/format.h>
#include <hdf5.h>

#include <cstdint>
#include <stdexcept>

#include "cvm/studies/study_table.hpp"

namespace cvm::studies {

namespace {

/// Closes an HDF5 handle on scope exit.
struct Handle {
  hid_t id;
  herr_t (*close)(hid_t);
  ~Handle() {
    if (id >= 0) close(id);
  }
};

void check(bool ok, const std::filesystem::path& path, const std::string& what) {
  if (!ok) throw std::runtime_error(fmt::format("{}: HDF5 could not write {}", path.string(), what));
}

void write_column(hid_t group, const std::string& name, hid_t type, const void* data, std::size_t n,
                  const std::filesystem::path& path) {
  const hsize_t dims[1] = {static_cast<hsize_t>(n)};
  Handle space{H5Screate_simple(1, dims, nullptr), H5Sclose};
  check(space.id >= 0, path, name);
  Handle set{H5Dcreate2(group, name.c_str(), type, space.id, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose};
  check(set.id >= 0, path, name);
  if (n > 0) check(H5Dwrite(set.id, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) >= 0, path, name);
}

}  // namespace

void write_study_hdf5(const StudyTable& table, const std::filesystem::path& path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors become the exception below, not stderr noise
  Handle file{H5Fcreate(path.string().c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose};
  check(file.id >= 0, path, "the file");
  Handle group{H5Gcreate2(file.id, "STUDY", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose};
  check(group.id >= 0, path, "group /STUDY");
  const std::size_t n = table.rows.size();
  std::vector<std::int64_t> index(n);
  for (std::size_t i = 0; i < n; ++i) index[i] = static_cast<std::int64_t>(table.rows[i].index);
  write_column(group.id, "INDEX", H5T_NATIVE_INT64, index.data(), n, path);
  std::vector<double> column(n);
  for (std::size_t j = 0; j < table.parameter_names.size(); ++j) {
    for (std::size_t i = 0; i < n; ++i) column[i] = table.rows[i].parameters.at(j);
    write_column(group.id, table.parameter_names[j], H5T_NATIVE_DOUBLE, column.data(), n, path);
  }
  for (std::size_t j = 0; j < table.response_names.size(); ++j) {
    for (std::size_t i = 0; i < n; ++i) column[i] = table.rows[i].responses.at(j);
    write_column(group.id, table.response_names[j], H5T_NATIVE_DOUBLE, column.data(), n, path);
  }
  for (std::size_t i = 0; i < n; ++i) column[i] = table.rows[i].seconds;
  write_column(group.id, "SECONDS", H5T_NATIVE_DOUBLE, column.data(), n, path);
  Handle text{H5Tcopy(H5T_C_S1), H5Tclose};
  check(text.id >= 0 && H5Tset_size(text.id, H5T_VARIABLE) >= 0, path, "a string type");
  std::vector<const char*> strings(n);
  for (std::size_t i = 0; i < n; ++i) strings[i] = table.rows[i].ok ? "ok" : "failed";
  write_column(group.id, "STATUS", text.id, strings.data(), n, path);
  for (std::size_t i = 0; i < n; ++i) strings[i] = table.rows[i].error.c_str();
  write_column(group.id, "ERROR", text.id, strings.data(), n, path);
}

}  // namespace cvm::studies
