#pragma once
/// \file
/// A thin RAII layer over the HDF5 C API: owned handles, typed datasets and string
/// attributes, and errors turned into soilfabric exceptions instead of HDF5's own
/// printed error stack.

#include <hdf5.h>

#include <cstdint>
#include <string>
#include <vector>

namespace soilfabric::hdf5 {

/// An owned HDF5 identifier, closed with the matching H5?close on destruction.
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle() = default;
  Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  ~Handle() { reset(); }
  Handle(Handle&& other) noexcept : id_(other.id_), closer_(other.closer_) { other.id_ = -1; }
  Handle& operator=(Handle&& other) noexcept;
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;

  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }
  void reset();

 private:
  hid_t id_ = -1;
  Closer closer_ = nullptr;
};

/// Silences HDF5's automatic error printing for the lifetime of the object, so a corrupt
/// file gives one clear message from SoilFabric rather than a stack dump.
class QuietErrors {
 public:
  QuietErrors();
  ~QuietErrors();
  QuietErrors(const QuietErrors&) = delete;
  QuietErrors& operator=(const QuietErrors&) = delete;

 private:
  H5E_auto2_t old_func_ = nullptr;
  void* old_data_ = nullptr;
};

/// Creates (truncating) a file for writing. Throws Error on failure.
Handle createFile(const std::string& path);
/// Opens an existing file read-only. Throws InputError if it is missing or not HDF5.
Handle openFile(const std::string& path);

Handle createGroup(hid_t parent, const std::string& name);
/// Throws InputError naming `context` if the group is missing.
Handle openGroup(hid_t parent, const std::string& name, const std::string& context);
bool exists(hid_t parent, const std::string& name);
/// Whether `object` has an attribute `name` (for attributes newer versions added).
bool attributeExists(hid_t object, const std::string& name);

void writeStringAttribute(hid_t object, const std::string& name, const std::string& value);
void writeDoubleAttribute(hid_t object, const std::string& name, double value);
/// Throws InputError naming `context` if the attribute is missing or of the wrong type.
std::string readStringAttribute(hid_t object, const std::string& name, const std::string& context);
double readDoubleAttribute(hid_t object, const std::string& name, const std::string& context);

/// A dataset of `rows` x `columns` values (columns 1 gives a 1-D dataset), with a "units"
/// attribute. Data is row-major.
void writeDoubles(hid_t parent, const std::string& name, const double* data, std::size_t rows,
                  std::size_t columns, const std::string& units);
void writeInt64s(hid_t parent, const std::string& name, const std::int64_t* data, std::size_t rows,
                 const std::string& units);
void writeInt32s(hid_t parent, const std::string& name, const std::int32_t* data, std::size_t rows,
                 const std::string& units);
void writeInt8s(hid_t parent, const std::string& name, const std::int8_t* data, std::size_t rows,
                const std::string& units);
/// An int32 dataset of `rows` x `columns` values, row-major.
void writeInt32Table(hid_t parent, const std::string& name, const std::int32_t* data,
                     std::size_t rows, std::size_t columns, const std::string& units);

/// Reads a dataset that must have exactly `rows` x `columns` values (rows may be
/// kAnyRows to accept any length). Throws InputError naming `context` otherwise.
inline constexpr std::size_t kAnyRows = static_cast<std::size_t>(-1);
std::vector<double> readDoubles(hid_t parent, const std::string& name, std::size_t rows,
                                std::size_t columns, const std::string& context);
std::vector<std::int64_t> readInt64s(hid_t parent, const std::string& name, std::size_t rows,
                                     const std::string& context);
std::vector<std::int32_t> readInt32s(hid_t parent, const std::string& name, std::size_t rows,
                                     const std::string& context);
/// An int32 table of exactly `rows` (or kAnyRows) x `columns` values, row-major.
std::vector<std::int32_t> readInt32Table(hid_t parent, const std::string& name, std::size_t rows,
                                         std::size_t columns, const std::string& context);
std::vector<std::int8_t> readInt8s(hid_t parent, const std::string& name, std::size_t rows,
                                   const std::string& context);
/// Number of columns of a dataset (1 for a 1-D one). Throws InputError naming `context`
/// if it is missing or has more than two dimensions.
std::size_t columnCount(hid_t parent, const std::string& name, const std::string& context);
/// Number of rows of a dataset. Throws InputError naming `context` if it is missing.
std::size_t rowCount(hid_t parent, const std::string& name, const std::string& context);

}  // namespace soilfabric::hdf5
