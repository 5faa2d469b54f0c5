#pragma once
// A thin RAII layer over the HDF5 C API: files, groups, 1-D and N x 3 datasets of doubles,
// int64 and uint8, scalar attributes. Every failure throws gouge::Error naming the file and
// the object, so readers give clear messages on truncated or foreign files.
#include <hdf5.h>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/vec3.h"

namespace gouge::h5 {

class Handle {
 public:
  Handle() = default;
  Handle(hid_t id, herr_t (*closer)(hid_t)) : m_id(id), m_closer(closer) {}
  Handle(Handle&& o) noexcept : m_id(o.m_id), m_closer(o.m_closer) { o.m_id = -1; }
  Handle& operator=(Handle&& o) noexcept;
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle();
  hid_t id() const { return m_id; }

 private:
  hid_t m_id = -1;
  herr_t (*m_closer)(hid_t) = nullptr;
};

// A file or group: both hold datasets, groups and attributes.
class Location {
 public:
  Location(Handle handle, std::string file, std::string path)
      : m_handle(std::move(handle)), m_file(std::move(file)), m_path(std::move(path)) {}
  hid_t id() const { return m_handle.id(); }
  const std::string& file() const { return m_file; }
  const std::string& path() const { return m_path; }

  Location create_group(const std::string& name) const;
  Location open_group(const std::string& name) const;
  bool exists(const std::string& name) const;

  void write(const std::string& name, const std::vector<double>& v) const;
  void write(const std::string& name, const std::vector<std::int64_t>& v) const;
  void write(const std::string& name, const std::vector<std::uint8_t>& v) const;
  void write(const std::string& name, const std::vector<Vec3>& v) const;  // N x 3 doubles

  std::vector<double> read_doubles(const std::string& name) const;
  std::vector<std::int64_t> read_int64s(const std::string& name) const;
  std::vector<std::uint8_t> read_uint8s(const std::string& name) const;
  std::vector<Vec3> read_vec3s(const std::string& name) const;

  void set_attribute(const std::string& name, double value) const;
  void set_attribute(const std::string& name, std::int64_t value) const;
  void set_attribute(const std::string& name, const std::string& value) const;
  double double_attribute(const std::string& name) const;
  std::int64_t int64_attribute(const std::string& name) const;
  std::string string_attribute(const std::string& name) const;
  bool has_attribute(const std::string& name) const;

  [[noreturn]] void fail(const std::string& what) const;

 private:
  Handle m_handle;
  std::string m_file;
  std::string m_path;
};

// Writes the HDF5 file `path`: fill(root) adds its content to a file built in memory (HDF5's
// core driver, no backing store: HDF5 itself never writes to disk, so no failing disk can leave
// it with a half-closed file); the whole image is then written to a temporary name and renamed
// (core/atomic_file), every write checked (core/output_file: a full disk throws StorageError
// naming the file, the free space and the size it needed). The image carries a checksum of its
// bytes (verify_checksum). Every HDF5 id is closed on every
// path, exceptions included. Costs the file's size in memory twice while the image is taken.
void write_file(const std::filesystem::path& path, const std::function<void(const Location& root)>& fill);

// Read-only. A file gouge wrote is checked against its checksum first (verify_checksum);
// `has_checksum`, when given, says whether it had one.
Location open_file(const std::filesystem::path& path, bool* has_checksum = nullptr);

// gouge's HDF5 files carry a CRC-32 of their bytes in HDF5's user block (the first 512 bytes,
// which HDF5 readers such as h5py skip). Returns whether `path` has one (false for files other
// programs wrote); throws naming the file when the bytes do not match it.
bool verify_checksum(const std::filesystem::path& path);

}  // namespace gouge::h5
