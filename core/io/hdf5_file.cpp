#include "io/hdf5_file.hpp"

#include <algorithm>

#include "common/error.hpp"

namespace soilfabric::hdf5 {

Handle& Handle::operator=(Handle&& other) noexcept {
  if (this != &other) {
    reset();
    id_ = other.id_;
    closer_ = other.closer_;
    other.id_ = -1;
  }
  return *this;
}

void Handle::reset() {
  if (id_ >= 0 && closer_ != nullptr) closer_(id_);
  id_ = -1;
}

QuietErrors::QuietErrors() {
  H5Eget_auto2(H5E_DEFAULT, &old_func_, &old_data_);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

QuietErrors::~QuietErrors() { H5Eset_auto2(H5E_DEFAULT, old_func_, old_data_); }

namespace {

// HDF5 closes what is still open when the program exits. After a corrupt file, a file
// whose metadata cannot be evicted never closes, and that last attempt prints "infinite
// loop closing library" and a list of its internals after SoilFabric's own error. Every
// handle SoilFabric opens is closed by Handle (and files are written atomically), so
// nothing is left for that pass to do. It must be turned off before HDF5's first call.
[[maybe_unused]] const bool kNoCloseAtExit = H5dont_atexit() >= 0;

void check(herr_t status, const std::string& what) {
  if (status < 0) throw Error("HDF5: " + what + " failed");
}

InputError missing(const std::string& context, const std::string& name, const std::string& what) {
  return InputError(context + ": " + what + " \"" + name +
                    "\" is missing or unreadable (file corrupt, cut short, or not a "
                    "SoilFabric result)");
}

// Creation properties without modification times, so the same content gives the same
// bytes (runs must be reproducible byte for byte).
Handle untimedCreation(hid_t property_class) {
  Handle plist(H5Pcreate(property_class), H5Pclose);
  H5Pset_obj_track_times(plist.get(), false);
  return plist;
}

Handle dataspace(std::size_t rows, std::size_t columns) {
  const hsize_t dims[2] = {rows, columns};
  return Handle(H5Screate_simple(columns == 1 ? 1 : 2, dims, nullptr), H5Sclose);
}

void writeUnits(hid_t dataset, const std::string& units) {
  writeStringAttribute(dataset, "units", units);
}

void writeTyped(hid_t parent, const std::string& name, hid_t file_type, hid_t memory_type,
                const void* data, std::size_t rows, std::size_t columns, const std::string& units) {
  Handle space = dataspace(rows, columns);
  Handle creation = untimedCreation(H5P_DATASET_CREATE);
  if (rows * columns > 0) {
    // A checksum on every chunk: damaged values are refused on reading, where without it
    // a flipped byte in a position or a velocity read back as a plausible wrong number.
    // Chunks of at most about 1 MiB (whole rows) keep reading memory-friendly.
    constexpr std::size_t kChunkBytes = std::size_t{1} << 20;
    const std::size_t chunk_rows = std::clamp<std::size_t>(kChunkBytes / (8 * columns), 1, rows);
    const hsize_t chunk[2] = {chunk_rows, columns};
    check(H5Pset_chunk(creation.get(), columns == 1 ? 1 : 2, chunk), "chunked layout");
    check(H5Pset_fletcher32(creation.get()), "checksum filter");
  }
  Handle set(H5Dcreate2(parent, name.c_str(), file_type, space.get(), H5P_DEFAULT, creation.get(),
                        H5P_DEFAULT),
             H5Dclose);
  if (!set.valid()) throw Error("HDF5: creating dataset " + name + " failed");
  if (rows * columns > 0) {
    check(H5Dwrite(set.get(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data),
          "writing dataset " + name);
  }
  writeUnits(set.get(), units);
}

// An open dataset with its rank (-1 if unreadable) and up to two dimensions.
struct OpenDataset {
  Handle set;
  int rank = -1;
  hsize_t dims[2] = {0, 0};
  bool dims_ok = false;
};

OpenDataset openDataset(hid_t parent, const std::string& name, const std::string& context) {
  if (!exists(parent, name)) throw missing(context, name, "dataset");
  OpenDataset d;
  d.set = Handle(H5Dopen2(parent, name.c_str(), H5P_DEFAULT), H5Dclose);
  if (!d.set.valid()) throw missing(context, name, "dataset");
  Handle space(H5Dget_space(d.set.get()), H5Sclose);
  d.rank = space.valid() ? H5Sget_simple_extent_ndims(space.get()) : -1;
  d.dims_ok =
      d.rank >= 1 && d.rank <= 2 && H5Sget_simple_extent_dims(space.get(), d.dims, nullptr) >= 0;
  return d;
}

// Opens a dataset and checks its shape; returns the row count.
Handle openShaped(hid_t parent, const std::string& name, std::size_t& rows, std::size_t columns,
                  const std::string& context) {
  OpenDataset d = openDataset(parent, name, context);
  const hsize_t* dims = d.dims;
  const int expected_rank = columns == 1 ? 1 : 2;
  if (d.rank != expected_rank || !d.dims_ok || (columns != 1 && dims[1] != columns) ||
      (rows != kAnyRows && dims[0] != rows)) {
    throw InputError(context + ": dataset \"" + name + "\" has the wrong shape (expected " +
                     (rows == kAnyRows ? std::string("N") : std::to_string(rows)) + " x " +
                     std::to_string(columns) + ")");
  }
  rows = static_cast<std::size_t>(dims[0]);
  return std::move(d.set);
}

template <typename T>
std::vector<T> readTyped(hid_t parent, const std::string& name, std::size_t rows,
                         std::size_t columns, hid_t memory_type, const std::string& context) {
  Handle set = openShaped(parent, name, rows, columns, context);
  std::vector<T> out(rows * columns);
  if (!out.empty() &&
      H5Dread(set.get(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0) {
    throw InputError(
        context + ": dataset \"" + name +
        "\" cannot be read (file corrupt or cut short: a chunk is missing or fails its checksum)");
  }
  return out;
}

}  // namespace

Handle createFile(const std::string& path) {
  // The 1.8+ object format stores attributes above 64 kB (a scene with many explicit
  // particles) densely; the 1.6 default would refuse them. The 1.10 format indexes a
  // checksummed dataset of one chunk in its header: without it every dataset's chunk
  // B-tree would make a small result file two to three times larger.
  Handle access(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  H5Pset_libver_bounds(access.get(), H5F_LIBVER_V110, H5F_LIBVER_LATEST);
  // The root group records no modification time either (see untimedCreation).
  Handle creation = untimedCreation(H5P_FILE_CREATE);
  Handle file(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, creation.get(), access.get()), H5Fclose);
  if (!file.valid()) throw Error("cannot create HDF5 file " + path);
  return file;
}

Handle openFile(const std::string& path) {
  const htri_t is_hdf5 = H5Fis_hdf5(path.c_str());
  if (is_hdf5 <= 0) {
    throw InputError(path + ": not a readable HDF5 file (missing, corrupt or cut short)");
  }
  Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file.valid()) {
    throw InputError(path + ": cannot be opened as HDF5 (corrupt or cut short)");
  }
  return file;
}

Handle createGroup(hid_t parent, const std::string& name) {
  Handle creation = untimedCreation(H5P_GROUP_CREATE);
  Handle group(H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, creation.get(), H5P_DEFAULT),
               H5Gclose);
  if (!group.valid()) throw Error("HDF5: creating group " + name + " failed");
  return group;
}

bool exists(hid_t parent, const std::string& name) {
  return H5Lexists(parent, name.c_str(), H5P_DEFAULT) > 0;
}

bool attributeExists(hid_t object, const std::string& name) {
  return H5Aexists(object, name.c_str()) > 0;
}

Handle openGroup(hid_t parent, const std::string& name, const std::string& context) {
  if (!exists(parent, name)) throw missing(context, name, "group");
  Handle group(H5Gopen2(parent, name.c_str(), H5P_DEFAULT), H5Gclose);
  if (!group.valid()) throw missing(context, name, "group");
  return group;
}

void writeStringAttribute(hid_t object, const std::string& name, const std::string& value) {
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  check(H5Tset_size(type.get(), value.empty() ? 1 : value.size()), "string type");
  check(H5Tset_cset(type.get(), H5T_CSET_UTF8), "string charset");
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle attr(H5Acreate2(object, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
              H5Aclose);
  if (!attr.valid()) throw Error("HDF5: creating attribute " + name + " failed");
  const std::string padded = value.empty() ? std::string(1, '\0') : value;
  check(H5Awrite(attr.get(), type.get(), padded.data()), "writing attribute " + name);
}

void writeDoubleAttribute(hid_t object, const std::string& name, double value) {
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle attr(
      H5Acreate2(object, name.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT),
      H5Aclose);
  if (!attr.valid()) throw Error("HDF5: creating attribute " + name + " failed");
  check(H5Awrite(attr.get(), H5T_NATIVE_DOUBLE, &value), "writing attribute " + name);
}

std::string readStringAttribute(hid_t object, const std::string& name, const std::string& context) {
  if (H5Aexists(object, name.c_str()) <= 0) throw missing(context, name, "attribute");
  Handle attr(H5Aopen(object, name.c_str(), H5P_DEFAULT), H5Aclose);
  Handle type(attr.valid() ? H5Aget_type(attr.get()) : -1, H5Tclose);
  if (!type.valid() || H5Tget_class(type.get()) != H5T_STRING ||
      H5Tis_variable_str(type.get()) > 0) {
    throw InputError(context + ": attribute \"" + name + "\" is not a fixed-length string");
  }
  const std::size_t size = H5Tget_size(type.get());
  if (size == 0 || size > (std::size_t{1} << 31)) {
    throw InputError(context + ": attribute \"" + name + "\" has an impossible size");
  }
  std::string value(size, '\0');
  if (H5Aread(attr.get(), type.get(), value.data()) < 0) throw missing(context, name, "attribute");
  if (auto end = value.find('\0'); end != std::string::npos) value.resize(end);
  return value;
}

double readDoubleAttribute(hid_t object, const std::string& name, const std::string& context) {
  if (H5Aexists(object, name.c_str()) <= 0) throw missing(context, name, "attribute");
  Handle attr(H5Aopen(object, name.c_str(), H5P_DEFAULT), H5Aclose);
  Handle type(attr.valid() ? H5Aget_type(attr.get()) : -1, H5Tclose);
  Handle space(attr.valid() ? H5Aget_space(attr.get()) : -1, H5Sclose);
  double value = 0.0;
  if (!type.valid() || H5Tget_class(type.get()) != H5T_FLOAT || !space.valid() ||
      H5Sget_simple_extent_npoints(space.get()) != 1 ||
      H5Aread(attr.get(), H5T_NATIVE_DOUBLE, &value) < 0) {
    throw InputError(context + ": attribute \"" + name + "\" is not a number");
  }
  return value;
}

void writeDoubles(hid_t parent, const std::string& name, const double* data, std::size_t rows,
                  std::size_t columns, const std::string& units) {
  writeTyped(parent, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, data, rows, columns, units);
}

void writeInt64s(hid_t parent, const std::string& name, const std::int64_t* data, std::size_t rows,
                 const std::string& units) {
  writeTyped(parent, name, H5T_STD_I64LE, H5T_NATIVE_INT64, data, rows, 1, units);
}

void writeInt32s(hid_t parent, const std::string& name, const std::int32_t* data, std::size_t rows,
                 const std::string& units) {
  writeTyped(parent, name, H5T_STD_I32LE, H5T_NATIVE_INT32, data, rows, 1, units);
}

void writeInt32Table(hid_t parent, const std::string& name, const std::int32_t* data,
                     std::size_t rows, std::size_t columns, const std::string& units) {
  writeTyped(parent, name, H5T_STD_I32LE, H5T_NATIVE_INT32, data, rows, columns, units);
}

void writeInt8s(hid_t parent, const std::string& name, const std::int8_t* data, std::size_t rows,
                const std::string& units) {
  writeTyped(parent, name, H5T_STD_I8LE, H5T_NATIVE_INT8, data, rows, 1, units);
}

std::vector<double> readDoubles(hid_t parent, const std::string& name, std::size_t rows,
                                std::size_t columns, const std::string& context) {
  return readTyped<double>(parent, name, rows, columns, H5T_NATIVE_DOUBLE, context);
}

std::vector<std::int64_t> readInt64s(hid_t parent, const std::string& name, std::size_t rows,
                                     const std::string& context) {
  return readTyped<std::int64_t>(parent, name, rows, 1, H5T_NATIVE_INT64, context);
}

std::vector<std::int32_t> readInt32s(hid_t parent, const std::string& name, std::size_t rows,
                                     const std::string& context) {
  return readTyped<std::int32_t>(parent, name, rows, 1, H5T_NATIVE_INT32, context);
}

std::vector<std::int32_t> readInt32Table(hid_t parent, const std::string& name, std::size_t rows,
                                         std::size_t columns, const std::string& context) {
  return readTyped<std::int32_t>(parent, name, rows, columns, H5T_NATIVE_INT32, context);
}

std::vector<std::int8_t> readInt8s(hid_t parent, const std::string& name, std::size_t rows,
                                   const std::string& context) {
  return readTyped<std::int8_t>(parent, name, rows, 1, H5T_NATIVE_INT8, context);
}

std::size_t columnCount(hid_t parent, const std::string& name, const std::string& context) {
  const OpenDataset d = openDataset(parent, name, context);
  if (!d.dims_ok)
    throw InputError(context + ": dataset \"" + name + "\" is not a table (file corrupt)");
  return d.rank == 1 ? 1 : static_cast<std::size_t>(d.dims[1]);
}

std::size_t rowCount(hid_t parent, const std::string& name, const std::string& context) {
  if (!exists(parent, name)) throw missing(context, name, "dataset");
  Handle set(H5Dopen2(parent, name.c_str(), H5P_DEFAULT), H5Dclose);
  Handle space(set.valid() ? H5Dget_space(set.get()) : -1, H5Sclose);
  hsize_t dims[2] = {0, 0};
  const int rank = space.valid() ? H5Sget_simple_extent_ndims(space.get()) : -1;
  if (rank < 1 || rank > 2 || H5Sget_simple_extent_dims(space.get(), dims, nullptr) < 0) {
    throw missing(context, name, "dataset");
  }
  return static_cast<std::size_t>(dims[0]);
}

}  // namespace soilfabric::hdf5
