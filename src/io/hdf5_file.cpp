#include "io/hdf5_file.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <string_view>

#include "core/atomic_file.h"
#include "core/crc32.h"
#include "core/error.h"
#include "core/large_buffer.h"
#include "core/output_file.h"

namespace gouge::h5 {

namespace {

struct SilenceHdf5Errors {
  // HDF5 prints its own error stack to stderr by default; our messages say what went wrong.
  SilenceHdf5Errors() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }
};
const SilenceHdf5Errors silence;

std::string join(const std::string& path, const std::string& name) {
  return path == "/" ? "/" + name : path + "/" + name;
}

template <typename T>
hid_t native_type();
template <>
hid_t native_type<double>() { return H5T_NATIVE_DOUBLE; }
template <>
hid_t native_type<std::int64_t>() { return H5T_NATIVE_INT64; }
template <>
hid_t native_type<std::uint8_t>() { return H5T_NATIVE_UINT8; }

// Creation properties without HDF5's object time stamps: the same content gives the same bytes,
// so that two runs' files compare with cmp, not only h5diff.
Handle untimed(hid_t property_class) {
  Handle p(H5Pcreate(property_class), H5Pclose);
  H5Pset_obj_track_times(p.id(), false);
  return p;
}

// The user block: "gouge-crc32 <8 hex digits> <bytes>\n", then zeros, over the bytes after it.
constexpr std::size_t kChecksumBlockBytes = 512;  // (HDF5's smallest user block)
constexpr std::string_view kChecksumMagic = "gouge-crc32 ";

std::string checksum_header(std::uint32_t crc, std::size_t bytes) {
  char text[64];
  const int n = std::snprintf(text, sizeof text, "%.*s%08x %zu\n", static_cast<int>(kChecksumMagic.size()),
                              kChecksumMagic.data(), crc, bytes);
  return std::string(text, static_cast<std::size_t>(n));
}

void write_dataset(const Location& loc, const std::string& name, hid_t type, const void* data,
                   int rank, const hsize_t* dims) {
  Handle space(H5Screate_simple(rank, dims, nullptr), H5Sclose);
  if (space.id() < 0) loc.fail("cannot create dataspace for " + name);
  const Handle dcpl = untimed(H5P_DATASET_CREATE);
  Handle dset(H5Dcreate2(loc.id(), name.c_str(), type, space.id(), H5P_DEFAULT, dcpl.id(),
                         H5P_DEFAULT),
              H5Dclose);
  if (dset.id() < 0) loc.fail("cannot create dataset " + name);
  if (dims[0] > 0 && H5Dwrite(dset.id(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
    loc.fail("cannot write dataset " + name);
}

// Opens a dataset, checks its rank and trailing dimension, returns (handle, rows).
std::pair<Handle, hsize_t> open_dataset(const Location& loc, const std::string& name, int rank,
                                        hsize_t columns) {
  if (!loc.exists(name)) loc.fail("missing dataset '" + name + "'");
  Handle dset(H5Dopen2(loc.id(), name.c_str(), H5P_DEFAULT), H5Dclose);
  if (dset.id() < 0) loc.fail("cannot open dataset " + name);
  Handle space(H5Dget_space(dset.id()), H5Sclose);
  const int r = H5Sget_simple_extent_ndims(space.id());
  hsize_t dims[2] = {0, 0};
  if (r != rank) loc.fail("dataset '" + name + "' has rank " + std::to_string(r) +
                          ", expected " + std::to_string(rank));
  H5Sget_simple_extent_dims(space.id(), dims, nullptr);
  if (rank == 2 && dims[1] != columns)
    loc.fail("dataset '" + name + "' has " + std::to_string(dims[1]) + " columns, expected " +
             std::to_string(columns));
  return {std::move(dset), dims[0]};
}

template <typename T>
std::vector<T> read_1d(const Location& loc, const std::string& name) {
  auto [dset, rows] = open_dataset(loc, name, 1, 0);
  std::vector<T> out;
  resize_large(out, rows);
  if (rows > 0 &&
      H5Dread(dset.id(), native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0)
    loc.fail("cannot read dataset " + name);
  return out;
}

Handle open_attribute(const Location& loc, const std::string& name) {
  if (!loc.has_attribute(name)) loc.fail("missing attribute '" + name + "'");
  Handle attr(H5Aopen(loc.id(), name.c_str(), H5P_DEFAULT), H5Aclose);
  if (attr.id() < 0) loc.fail("cannot open attribute " + name);
  return attr;
}

template <typename T>
void set_scalar_attribute(const Location& loc, const std::string& name, const T& value) {
  if (loc.has_attribute(name)) H5Adelete(loc.id(), name.c_str());
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle attr(H5Acreate2(loc.id(), name.c_str(), native_type<T>(), space.id(), H5P_DEFAULT,
                         H5P_DEFAULT),
              H5Aclose);
  if (attr.id() < 0 || H5Awrite(attr.id(), native_type<T>(), &value) < 0)
    loc.fail("cannot write attribute " + name);
}

template <typename T>
T scalar_attribute(const Location& loc, const std::string& name) {
  Handle attr = open_attribute(loc, name);
  T value{};
  if (H5Aread(attr.id(), native_type<T>(), &value) < 0) loc.fail("cannot read attribute " + name);
  return value;
}

}  // namespace

bool verify_checksum(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path.string() + ": cannot open for reading");
  std::string block(kChecksumBlockBytes, '\0');
  in.read(block.data(), static_cast<std::streamsize>(block.size()));
  if (in.gcount() < static_cast<std::streamsize>(kChecksumMagic.size()) ||
      block.compare(0, kChecksumMagic.size(), kChecksumMagic) != 0)
    return false;  // (not written by gouge, or before gouge kept checksums)
  unsigned stored_crc = 0;
  std::size_t stored_bytes = 0;
  if (std::sscanf(block.c_str() + kChecksumMagic.size(), "%8x %zu", &stored_crc, &stored_bytes) != 2)
    throw Error(path.string() + ": damaged: its checksum record is unreadable");
  std::uint32_t crc = 0;
  std::size_t bytes = 0;
  std::string buffer(std::size_t{1} << 20, '\0');
  while (in) {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    const auto got = static_cast<std::size_t>(in.gcount());
    crc = crc32_of(buffer.data(), got, crc);
    bytes += got;
  }
  if (bytes != stored_bytes)
    throw Error(path.string() + ": damaged or truncated: " + std::to_string(bytes + kChecksumBlockBytes) +
                " bytes where gouge wrote " + std::to_string(stored_bytes + kChecksumBlockBytes));
  if (crc != stored_crc)
    throw Error(path.string() + ": damaged: its content does not match the checksum gouge wrote with it "
                "(a flipped bit on the disk or an edit)");
  return true;
}

Handle& Handle::operator=(Handle&& o) noexcept {
  if (this != &o) {
    if (m_id >= 0 && m_closer) m_closer(m_id);
    m_id = o.m_id;
    m_closer = o.m_closer;
    o.m_id = -1;
  }
  return *this;
}

Handle::~Handle() {
  if (m_id >= 0 && m_closer) m_closer(m_id);
}

void Location::fail(const std::string& what) const {
  throw Error(m_file + ": " + (m_path == "/" ? "" : m_path + ": ") + what);
}

Location Location::create_group(const std::string& name) const {
  const Handle gcpl = untimed(H5P_GROUP_CREATE);
  Handle g(H5Gcreate2(id(), name.c_str(), H5P_DEFAULT, gcpl.id(), H5P_DEFAULT), H5Gclose);
  if (g.id() < 0) fail("cannot create group " + name);
  return Location(std::move(g), m_file, join(m_path, name));
}

Location Location::open_group(const std::string& name) const {
  if (!exists(name)) fail("missing group '" + name + "'");
  Handle g(H5Gopen2(id(), name.c_str(), H5P_DEFAULT), H5Gclose);
  if (g.id() < 0) fail("cannot open group " + name);
  return Location(std::move(g), m_file, join(m_path, name));
}

bool Location::exists(const std::string& name) const {
  return H5Lexists(id(), name.c_str(), H5P_DEFAULT) > 0;
}

void Location::write(const std::string& name, const std::vector<double>& v) const {
  const hsize_t dims[1] = {v.size()};
  write_dataset(*this, name, H5T_NATIVE_DOUBLE, v.data(), 1, dims);
}
void Location::write(const std::string& name, const std::vector<std::int64_t>& v) const {
  const hsize_t dims[1] = {v.size()};
  write_dataset(*this, name, H5T_NATIVE_INT64, v.data(), 1, dims);
}
void Location::write(const std::string& name, const std::vector<std::uint8_t>& v) const {
  const hsize_t dims[1] = {v.size()};
  write_dataset(*this, name, H5T_NATIVE_UINT8, v.data(), 1, dims);
}
void Location::write(const std::string& name, const std::vector<Vec3>& v) const {
  static_assert(sizeof(Vec3) == 3 * sizeof(double));
  const hsize_t dims[2] = {v.size(), 3};
  write_dataset(*this, name, H5T_NATIVE_DOUBLE, v.data(), 2, dims);
}

std::vector<double> Location::read_doubles(const std::string& name) const {
  return read_1d<double>(*this, name);
}
std::vector<std::int64_t> Location::read_int64s(const std::string& name) const {
  return read_1d<std::int64_t>(*this, name);
}
std::vector<std::uint8_t> Location::read_uint8s(const std::string& name) const {
  return read_1d<std::uint8_t>(*this, name);
}
std::vector<Vec3> Location::read_vec3s(const std::string& name) const {
  auto [dset, rows] = open_dataset(*this, name, 2, 3);
  std::vector<Vec3> out;
  resize_large(out, rows);
  if (rows > 0 &&
      H5Dread(dset.id(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0)
    fail("cannot read dataset " + name);
  return out;
}

void Location::set_attribute(const std::string& name, double value) const {
  set_scalar_attribute(*this, name, value);
}
void Location::set_attribute(const std::string& name, std::int64_t value) const {
  set_scalar_attribute(*this, name, value);
}
void Location::set_attribute(const std::string& name, const std::string& value) const {
  if (has_attribute(name)) H5Adelete(id(), name.c_str());
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.id(), value.empty() ? 1 : value.size());
  H5Tset_strpad(type.id(), H5T_STR_NULLTERM);
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle attr(H5Acreate2(id(), name.c_str(), type.id(), space.id(), H5P_DEFAULT, H5P_DEFAULT),
              H5Aclose);
  if (attr.id() < 0 || H5Awrite(attr.id(), type.id(), value.empty() ? "" : value.c_str()) < 0)
    fail("cannot write attribute " + name);
}

double Location::double_attribute(const std::string& name) const {
  return scalar_attribute<double>(*this, name);
}
std::int64_t Location::int64_attribute(const std::string& name) const {
  return scalar_attribute<std::int64_t>(*this, name);
}
std::string Location::string_attribute(const std::string& name) const {
  Handle attr = open_attribute(*this, name);
  Handle type(H5Aget_type(attr.id()), H5Tclose);
  if (H5Tget_class(type.id()) != H5T_STRING) fail("attribute '" + name + "' is not a string");
  if (H5Tis_variable_str(type.id()) > 0) {
    char* buf = nullptr;
    Handle mem(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(mem.id(), H5T_VARIABLE);
    // h5py writes UTF-8 variable-length strings: the memory type must carry the same charset.
    H5Tset_cset(mem.id(), H5Tget_cset(type.id()));
    if (H5Aread(attr.id(), mem.id(), &buf) < 0) fail("cannot read attribute " + name);
    std::string s = buf ? buf : "";
    H5free_memory(buf);
    return s;
  }
  const std::size_t size = H5Tget_size(type.id());
  std::string s(size, '\0');
  if (H5Aread(attr.id(), type.id(), s.data()) < 0) fail("cannot read attribute " + name);
  s.resize(s.find('\0') == std::string::npos ? size : s.find('\0'));
  return s;
}

bool Location::has_attribute(const std::string& name) const {
  return H5Aexists(id(), name.c_str()) > 0;
}

void write_file(const std::filesystem::path& path, const std::function<void(const Location& root)>& fill) {
  std::string image;
  {
    Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
    // Grown 8 MiB at a time (realloc: a large block moves by remapping, not copying).
    if (fapl.id() < 0 || H5Pset_fapl_core(fapl.id(), std::size_t{8} << 20, false) < 0)
      throw Error(path.string() + ": cannot set up an HDF5 file in memory");
    // The user block holds the checksum of the rest (filled in once the image is taken).
    const Handle fcpl = untimed(H5P_FILE_CREATE);
    if (fcpl.id() < 0 || H5Pset_userblock(fcpl.id(), kChecksumBlockBytes) < 0)
      throw Error(path.string() + ": cannot set up an HDF5 file in memory");
    // (the name only names it: nothing is created on disk)
    Handle f(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, fcpl.id(), fapl.id()), H5Fclose);
    if (f.id() < 0) throw Error("cannot create HDF5 file " + path.string() + " (in memory)");
    const Location root(std::move(f), path.string(), "/");
    fill(root);
    if (H5Fflush(root.id(), H5F_SCOPE_LOCAL) < 0) root.fail("cannot complete the file in memory");
    const ssize_t size = H5Fget_file_image(root.id(), nullptr, 0);
    if (size < 0) root.fail("cannot take the file's image");
    image.resize(static_cast<std::size_t>(size));
    if (size > 0 && H5Fget_file_image(root.id(), image.data(), image.size()) != size)
      root.fail("cannot take the file's image");
  }  // (the file in memory is closed here, before its image is written)
  // (the image starts at the superblock, whose addresses count from the user block's end)
  std::string header = checksum_header(crc32_of(image.data(), image.size()), image.size());
  header.resize(kChecksumBlockBytes, '\0');
  write_atomically(path, [&](const std::filesystem::path& tmp) {
    OutputFile out(tmp, OutputFile::Mode::truncate);
    out.write(header, static_cast<std::int64_t>(header.size() + image.size()));
    out.write(image, static_cast<std::int64_t>(header.size() + image.size()));
    out.close();
  });
}

Location open_file(const std::filesystem::path& path, bool* has_checksum) {
  if (!std::filesystem::exists(path)) throw Error(path.string() + ": no such file");
  const bool checked = verify_checksum(path);
  if (has_checksum) *has_checksum = checked;
  Handle f(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (f.id() < 0) throw Error(path.string() + ": not a readable HDF5 file");
  return Location(std::move(f), path.string(), "/");
}

}  // namespace gouge::h5
