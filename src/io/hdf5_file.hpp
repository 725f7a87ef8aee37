// A small RAII layer over the HDF5 C API: one file, groups, 1-D datasets, scalar attributes,
// each dataset and each object's attributes with the SHA-256 of their values.
#pragma once

#include <hdf5.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <cstddef>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <new>
#include <set>
#include <span>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "io/sha256.hpp"

namespace undex {

/// An HDF5 identifier closed by its own H5?close when it goes out of scope.
class Hdf5Id {
 public:
  using Closer = herr_t (*)(hid_t);
  Hdf5Id() = default;
  /// Takes ownership of `id`; a negative id (the C API's failure) throws `what`.
  Hdf5Id(hid_t id, Closer close, const std::string& what) : id_(id), close_(close) {
    if (id_ < 0) throw std::runtime_error(what);
  }
  Hdf5Id(const Hdf5Id&) = delete;
  Hdf5Id& operator=(const Hdf5Id&) = delete;
  Hdf5Id(Hdf5Id&& o) noexcept : id_(std::exchange(o.id_, -1)), close_(o.close_) {}
  Hdf5Id& operator=(Hdf5Id&& o) noexcept {
    if (this != &o) {
      reset();
      id_ = std::exchange(o.id_, -1);
      close_ = o.close_;
    }
    return *this;
  }
  ~Hdf5Id() { reset(); }
  hid_t get() const { return id_; }

 private:
  void reset() {
    if (id_ >= 0 && close_) close_(id_);
    id_ = -1;
  }
  hid_t id_ = -1;
  Closer close_ = nullptr;
};

/// The HDF5 memory type of T (the types the checkpoints use).
template <class T>
hid_t hdf5Type() {
  if constexpr (std::is_same_v<T, double>) return H5T_NATIVE_DOUBLE;
  else if constexpr (std::is_same_v<T, std::int32_t>) return H5T_NATIVE_INT32;
  else if constexpr (std::is_same_v<T, std::int64_t>) return H5T_NATIVE_INT64;
  else if constexpr (std::is_same_v<T, std::uint8_t>) return H5T_NATIVE_UINT8;
  else if constexpr (std::is_same_v<T, std::uint64_t>) return H5T_NATIVE_UINT64;
  else static_assert(sizeof(T) == 0, "no HDF5 type for T");
}

/// One HDF5 file, built in memory for writing or opened for reading. Objects are named by
/// paths from the root ("particles/x0"); "." is the root group. Failures throw
/// std::runtime_error naming the object; HDF5's own error printing is off meanwhile.
///
/// HDF5 never writes to disk here. A write that fails at H5Fclose (a full disk) leaves
/// HDF5 1.10 with a file id it can neither close nor forget: H5Fclose frees the file and
/// fails, the id stays behind, and the library's exit cleanup crashes on it (HDF5 issue
/// 2257, CVE-2020-10812; Debian 12 has 1.10.8). So a file to write is built with the core
/// driver, without a backing store, and its image() is written out by the caller as bytes.
///
/// Integrity: every dataset carries the attribute `sha256`, the SHA-256 of its values (the
/// numbers' little-endian bytes; a text's bytes), and every object with attributes carries
/// `attributes_sha256`, the SHA-256 of the others as lines `<name> <length> <value>\n` in
/// name order (numbers in the shortest text that reads back to the same bits). Reading
/// checks them: a damaged value throws naming its dataset or object. (HDF5's own Fletcher-32
/// filter cannot tell a 16-bit word 0x0000 from 0xFFFF, and attributes have no checksum in
/// the default file format.)
///
/// The file's own structure (superblock, object headers, where the attributes and links
/// are) is written in the format of HDF5 1.8 and later, which carries a checksum of each
/// piece, and HDF5 checks them as it reads. A file of the earlier format (superblock
/// version 0 or 1, no checksums) is refused before HDF5 parses it: HDF5 1.10.8 reads
/// damaged metadata of that format past its buffers (one changed byte of a checkpoint in
/// seven made it crash or ask for terabytes, found by fuzz_checkpoint_bytes).
class Hdf5File {
 public:
  /// An empty file in memory, named `name` (in HDF5's messages only); `sizeHint` [bytes]
  /// is the size expected, so that the buffer is allocated once.
  static Hdf5File createInMemory(const std::string& name, std::size_t sizeHint) {
    Hdf5File f;
    f.buffer_ = std::make_unique<CoreBuffer>();
    const Hdf5Id fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, "cannot make a file access property list");
    const std::size_t increment = std::max<std::size_t>(sizeHint, std::size_t{1} << 20);
    H5FD_file_image_callbacks_t callbacks{&CoreBuffer::allocate, &CoreBuffer::copy, &CoreBuffer::reallocate,
                                          &CoreBuffer::release, &CoreBuffer::share, &CoreBuffer::keep, f.buffer_.get()};
    if (H5Pset_fapl_core(fapl.get(), increment, /*backing_store=*/0) < 0 ||
        H5Pset_file_image_callbacks(fapl.get(), &callbacks) < 0 ||
        H5Pset_libver_bounds(fapl.get(), kFileFormat, kFileFormat) < 0)
      throw std::runtime_error("cannot select HDF5's in-memory driver");
    f.groupProps_ = untimed(H5P_GROUP_CREATE);
    f.datasetProps_ = untimed(H5P_DATASET_CREATE);
    const Hdf5Id fcpl = untimed(H5P_FILE_CREATE);  // the root group's
    f.file_ = Hdf5Id(H5Fcreate(name.c_str(), H5F_ACC_TRUNC, fcpl.get(), fapl.get()), H5Fclose,
                     "cannot create the file in memory");
    return f;
  }
  static Hdf5File openReadOnly(const std::filesystem::path& file) {
    Hdf5File f;
    if (H5Fis_hdf5(file.c_str()) <= 0) throw std::runtime_error("not an HDF5 file");
    std::ifstream in(file, std::ios::binary);
    checkSuperblock([&](std::uint64_t offset, char* out, std::size_t n) {
      return in.seekg(static_cast<std::streamoff>(offset)) && in.read(out, static_cast<std::streamsize>(n));
    });
    f.file_ = Hdf5Id(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose,
                     "cannot open it as HDF5 (truncated or damaged)");
    return f;
  }

  /// A file from its bytes (what a file on disk holds), read-only, in memory; `name`
  /// stands for it in HDF5's messages. The bytes are copied.
  static Hdf5File openImage(std::span<const char> bytes, const std::string& name) {
    Hdf5File f;
    if (bytes.empty()) throw std::runtime_error("not an HDF5 file (no bytes)");  // else HDF5 opens `name`
    checkSuperblock([&](std::uint64_t offset, char* out, std::size_t n) {
      if (offset > bytes.size() || n > bytes.size() - offset) return false;
      std::memcpy(out, bytes.data() + offset, n);
      return true;
    });
    const Hdf5Id fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, "cannot make a file access property list");
    if (H5Pset_fapl_core(fapl.get(), std::size_t{1} << 20, /*backing_store=*/0) < 0 ||
        H5Pset_file_image(fapl.get(), const_cast<char*>(bytes.data()), bytes.size()) < 0)
      throw std::runtime_error("cannot hand the bytes to HDF5's in-memory driver");
    f.file_ = Hdf5Id(H5Fopen(name.c_str(), H5F_ACC_RDONLY, fapl.get()), H5Fclose,
                     "cannot open it as HDF5 (truncated or damaged)");
    return f;
  }

  /// The bytes of a file made by createInMemory, what a file on disk holds. Call it once,
  /// when everything is written: it adds the attributes' digests and closes the file.
  ///
  /// The bytes are the driver's buffer as HDF5 leaves it when it closes the file, not
  /// H5Fget_file_image's: for a file open for writing, HDF5 1.10.8 clears the superblock's
  /// write-access flag in that image but keeps the checksum taken with the flag set, so it
  /// refuses its own image.
  std::vector<char> image() {
    for (const auto& [object, texts] : attributeTexts_)
      writeStringAttribute(object, kAttributesDigest, sha256Of(attributeLines(texts)));
    attributeTexts_.clear();
    if (H5Fflush(file_.get(), H5F_SCOPE_GLOBAL) < 0) throw std::runtime_error("cannot flush the file in memory");
    const ssize_t size = H5Fget_file_image(file_.get(), nullptr, 0);  // the end of what is allocated in the file
    file_ = Hdf5Id();  // the driver hands its buffer to CoreBuffer::release
    if (buffer_ && buffer_->outOfMemory) throw std::bad_alloc();
    if (size <= 0 || !buffer_ || !buffer_->closed || buffer_->bytes.size() < static_cast<std::size_t>(size))
      throw std::runtime_error("cannot take the image of the file in memory");
    buffer_->bytes.resize(static_cast<std::size_t>(size));
    return std::move(buffer_->bytes);
  }

  void createGroup(const std::string& path) {
    Hdf5Id(H5Gcreate2(file_.get(), path.c_str(), H5P_DEFAULT, groupProps_.get(), H5P_DEFAULT), H5Gclose,
           "cannot create group '" + path + "'");
  }

  /// Whether a group or dataset of this path exists (every step of the path is checked).
  bool exists(const std::string& path) const {
    std::size_t from = 0;
    while (true) {
      const std::size_t slash = path.find('/', from);
      const std::string prefix = path.substr(0, slash);
      const htri_t there = H5Lexists(file_.get(), prefix.c_str(), H5P_DEFAULT);
      if (there < 0) throw std::runtime_error("cannot look for '" + prefix + "': the file is damaged");
      if (there == 0) return false;
      if (slash == std::string::npos) return true;
      from = slash + 1;
    }
  }

  /// The names of the links in a group, in name order.
  std::vector<std::string> members(const std::string& group) const {
    if (!exists(group)) throw std::runtime_error("group '" + group + "' is missing");
    Names names;
    hsize_t index = 0;
    const herr_t listed = H5Literate_by_name(file_.get(), group.c_str(), H5_INDEX_NAME, H5_ITER_INC, &index,
                                             collectLinkName, &names, H5P_DEFAULT);
    if (names.outOfMemory) throw std::bad_alloc();
    if (listed < 0) throw std::runtime_error("cannot list group '" + group + "'");
    return std::move(names.list);
  }

  /// A 1-D dataset and its digest.
  template <class T>
  void writeArray(const std::string& path, std::span<const T> values) {
    const hsize_t n = values.size();
    const Hdf5Id space(H5Screate_simple(1, &n, nullptr), H5Sclose, "cannot make a dataspace for '" + path + "'");
    const Hdf5Id ds(H5Dcreate2(file_.get(), path.c_str(), hdf5Type<T>(), space.get(), H5P_DEFAULT, datasetProps_.get(),
                               H5P_DEFAULT),
                    H5Dclose, "cannot create dataset '" + path + "'");
    if (n > 0 && H5Dwrite(ds.get(), hdf5Type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0)
      throw std::runtime_error("cannot write dataset '" + path + "'");
    writeStringAttribute(path, kDigest, digestOf(values));
  }
  template <class T>
  void writeArray(const std::string& path, const std::vector<T>& values) {
    writeArray(path, std::span<const T>(values));
  }

  /// A 1-D dataset of exactly type T (no conversion), checked against its digest.
  template <class T>
  std::vector<T> readArray(const std::string& path) const {
    const Hdf5Id ds = openDataset(path);
    checkType(Hdf5Id(H5Dget_type(ds.get()), H5Tclose, "cannot read the type of '" + path + "'"), hdf5Type<T>(),
              "dataset '" + path + "'");
    const Hdf5Id space(H5Dget_space(ds.get()), H5Sclose, "cannot read the shape of '" + path + "'");
    hsize_t n = 0;
    if (H5Sget_simple_extent_ndims(space.get()) != 1 || H5Sget_simple_extent_dims(space.get(), &n, nullptr) != 1)
      throw std::runtime_error("dataset '" + path + "' is not one-dimensional");
    if (n > fileSize() / sizeof(T))
      throw std::runtime_error(fmt::format("dataset '{}' claims {} entries, more than the file holds", path, n));
    std::vector<T> values(n);
    if (n > 0 && H5Dread(ds.get(), hdf5Type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0)
      throw std::runtime_error("cannot read dataset '" + path + "'");
    checkDigest(path, digestOf(std::span<const T>(values)));
    return values;
  }

  /// A scalar string dataset (for long text; attributes are limited to 64 KiB) and its digest.
  void writeString(const std::string& path, const std::string& text) {
    const Hdf5Id type = stringType(text.size());
    const Hdf5Id space(H5Screate(H5S_SCALAR), H5Sclose, "cannot make a dataspace for '" + path + "'");
    const Hdf5Id ds(H5Dcreate2(file_.get(), path.c_str(), type.get(), space.get(), H5P_DEFAULT, datasetProps_.get(),
                               H5P_DEFAULT),
                    H5Dclose, "cannot create dataset '" + path + "'");
    if (H5Dwrite(ds.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, paddedText(text).data()) < 0)
      throw std::runtime_error("cannot write dataset '" + path + "'");
    writeStringAttribute(path, kDigest, sha256Of(text));
  }
  std::string readString(const std::string& path) const {
    const Hdf5Id ds = openDataset(path);
    const Hdf5Id type(H5Dget_type(ds.get()), H5Tclose, "cannot read the type of '" + path + "'");
    std::vector<char> buf = stringBuffer(type, "dataset '" + path + "'");
    if (H5Dread(ds.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()) < 0)
      throw std::runtime_error("cannot read dataset '" + path + "'");
    std::string text = unpad(buf);
    checkDigest(path, sha256Of(text));
    return text;
  }

  /// Attribute `name` of the group or dataset `object` (a number or a text).
  template <class T>
  void setAttribute(const std::string& object, const std::string& name, T value) {
    const Hdf5Id space(H5Screate(H5S_SCALAR), H5Sclose, "cannot make a dataspace");
    const Hdf5Id a(H5Acreate_by_name(file_.get(), object.c_str(), name.c_str(), hdf5Type<T>(), space.get(), H5P_DEFAULT,
                                     H5P_DEFAULT, H5P_DEFAULT),
                   H5Aclose, "cannot create attribute '" + name + "' of '" + object + "'");
    if (H5Awrite(a.get(), hdf5Type<T>(), &value) < 0)
      throw std::runtime_error("cannot write attribute '" + name + "' of '" + object + "'");
    attributeTexts_[object][name] = fmt::format("{}", value);
  }
  void setAttribute(const std::string& object, const std::string& name, const std::string& text) {
    writeStringAttribute(object, name, text);
    attributeTexts_[object][name] = text;
  }

  /// Attribute `name` of `object`, once the object's attributes matched their digest.
  template <class T>
  T attribute(const std::string& object, const std::string& name) const {
    checkAttributes(object);
    return uncheckedAttribute<T>(object, name);
  }
  std::string stringAttribute(const std::string& object, const std::string& name) const {
    checkAttributes(object);
    return uncheckedStringAttribute(object, name);
  }
  /// Without the digest: for the format number, which says whether the file has digests.
  template <class T>
  T uncheckedAttribute(const std::string& object, const std::string& name) const {
    const Hdf5Id a = openAttribute(object, name);
    checkType(Hdf5Id(H5Aget_type(a.get()), H5Tclose, "cannot read the type of attribute '" + name + "'"), hdf5Type<T>(),
              "attribute '" + name + "' of '" + object + "'");
    T value{};
    if (H5Aread(a.get(), hdf5Type<T>(), &value) < 0)
      throw std::runtime_error("cannot read attribute '" + name + "' of '" + object + "'");
    return value;
  }

 private:
  static constexpr const char* kDigest = "sha256";
  static constexpr const char* kAttributesDigest = "attributes_sha256";
  /// The file format written: HDF5 1.8's (superblock version 2, metadata checksums), which
  /// HDF5 1.8 and later read.
  static constexpr H5F_libver_t kFileFormat = H5F_LIBVER_V18;

  /// Refuses a file whose superblock has no checksum (version 0 or 1) before HDF5 reads
  /// it. `read(offset, out, n)` reads n bytes at offset, false past the end. HDF5 looks for
  /// its signature at 0, 512, 1024, 2048, … (after a user block); the version follows it.
  template <class Read>
  static void checkSuperblock(Read&& read) {
    constexpr std::array<char, 8> kSignature = {'\x89', 'H', 'D', 'F', '\r', '\n', '\x1a', '\n'};
    std::array<char, kSignature.size() + 1> head{};
    for (std::uint64_t offset = 0; read(offset, head.data(), head.size()); offset = std::max<std::uint64_t>(512, 2 * offset)) {
      if (!std::equal(kSignature.begin(), kSignature.end(), head.begin())) continue;
      const int version = static_cast<unsigned char>(head.back());
      if (version >= 2) return;
      throw std::runtime_error(fmt::format("an HDF5 file without metadata checksums (superblock version {}), which "
                                           "this undex does not read: damaged, or written by an older undex (continue "
                                           "it with that version, or run the case again)",
                                           version));
    }
    throw std::runtime_error("not an HDF5 file (no superblock)");
  }

  /// Creation properties of class `cls` without the objects' times: the object headers of
  /// HDF5's 1.8 format would hold the second each object was made, and the bytes of a
  /// checkpoint are a function of what it holds.
  static Hdf5Id untimed(hid_t cls) {
    Hdf5Id p(H5Pcreate(cls), H5Pclose, "cannot make a creation property list");
    if (H5Pset_obj_track_times(p.get(), 0) < 0) throw std::runtime_error("cannot make a creation property list");
    return p;
  }

  /// The core driver's buffer of a file being written, allocated through these callbacks
  /// (H5Pset_file_image_callbacks) as a std::vector that the driver writes into and that
  /// stays when the file closes, so that image() moves it out instead of copying it (a copy
  /// would take as much memory again as the particles, at the run's peak).
  struct CoreBuffer {
    std::vector<char> bytes;  ///< the driver's buffer, then the file's bytes at close
    bool closed = false;
    bool outOfMemory = false;  ///< a growth failed (no exception may cross HDF5's C frames)

    static CoreBuffer& of(void* udata) { return *static_cast<CoreBuffer*>(udata); }
    // Zeroed, as the driver's own buffer is: HDF5 leaves gaps it never writes, and the
    // bytes of the file must not depend on what the memory held before.
    static void* allocate(std::size_t size, H5FD_file_image_op_t, void* udata) noexcept {
      return of(udata).resize(size);
    }
    static void* copy(void* dest, const void* src, std::size_t size, H5FD_file_image_op_t, void*) {
      return std::memcpy(dest, src, size);
    }
    static void* reallocate(void*, std::size_t size, H5FD_file_image_op_t, void* udata) noexcept {
      return of(udata).resize(size);
    }
    static herr_t release(void*, H5FD_file_image_op_t op, void* udata) noexcept {
      CoreBuffer& b = of(udata);
      if (op == H5FD_FILE_IMAGE_OP_FILE_CLOSE) b.closed = true;  // the bytes stay for image()
      else b.bytes = {};
      return 0;
    }
    void* resize(std::size_t size) noexcept {
      try {
        bytes.resize(size);  // zero-fills what it adds
        return bytes.data();
      } catch (const std::bad_alloc&) {
        outOfMemory = true;
        return nullptr;
      }
    }
    static void* share(void* udata) { return udata; }  // the property list's copies: this one buffer
    static herr_t keep(void*) { return 0; }             // owned by the Hdf5File
  };

  /// Silences HDF5's printing of its error stack for the life of the file: failures are
  /// reported by the exceptions instead.
  class QuietErrors {
   public:
    QuietErrors() {
      H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
      H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    }
    QuietErrors(const QuietErrors&) = delete;
    QuietErrors& operator=(const QuietErrors&) = delete;
    ~QuietErrors() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }

   private:
    H5E_auto2_t func_ = nullptr;
    void* data_ = nullptr;
  };

  Hdf5File() : quiet_(std::make_unique<QuietErrors>()) {}

  /// The SHA-256 of the values as little-endian bytes, whatever this machine's order.
  template <class T>
  static std::string digestOf(std::span<const T> values) {
    if constexpr (std::endian::native == std::endian::little || sizeof(T) == 1) {
      return sha256Hex(std::as_bytes(values));
    } else {
      Sha256 h;
      for (const T& x : values) {
        auto bytes = std::bit_cast<std::array<std::byte, sizeof(T)>>(x);
        std::reverse(bytes.begin(), bytes.end());
        h.update(bytes);
      }
      return h.hex();
    }
  }
  static std::string sha256Of(const std::string& text) { return sha256Hex(std::as_bytes(std::span(text))); }
  /// The text the attributes' digest is taken of: `<name> <length> <value>\n`, by name.
  static std::string attributeLines(const std::map<std::string, std::string>& texts) {
    std::string lines;
    for (const auto& [name, text] : texts) lines += fmt::format("{} {} {}\n", name, text.size(), text);
    return lines;
  }

  void checkDigest(const std::string& path, const std::string& actual) const {
    if (uncheckedStringAttribute(path, kDigest) != actual)
      throw std::runtime_error("dataset '" + path + "' is damaged: its values do not match their SHA-256");
  }
  /// Reads every attribute of `object` but the digests, as setAttribute wrote their text,
  /// and compares with attributes_sha256 (once per object).
  void checkAttributes(const std::string& object) const {
    if (checkedAttributes_.count(object) > 0) return;
    if (object != "." && !exists(object)) throw std::runtime_error("'" + object + "' is missing");
    Names names;
    hsize_t index = 0;
    const herr_t listed = H5Aiterate_by_name(file_.get(), object.c_str(), H5_INDEX_NAME, H5_ITER_INC, &index,
                                             collectAttributeName, &names, H5P_DEFAULT);
    if (names.outOfMemory) throw std::bad_alloc();
    if (listed < 0) throw std::runtime_error("cannot list the attributes of '" + object + "'");
    std::map<std::string, std::string> texts;
    for (const std::string& name : names.list)
      if (name != kDigest && name != kAttributesDigest) texts[name] = attributeText(object, name);
    if (uncheckedStringAttribute(object, kAttributesDigest) != sha256Of(attributeLines(texts)))
      throw std::runtime_error("the attributes of '" + object + "' are damaged: they do not match their SHA-256");
    checkedAttributes_.insert(object);
  }
  /// An attribute's value as setAttribute wrote its text: an 8-byte number or a text.
  std::string attributeText(const std::string& object, const std::string& name) const {
    const Hdf5Id a = openAttribute(object, name);
    const Hdf5Id type(H5Aget_type(a.get()), H5Tclose, "cannot read the type of attribute '" + name + "'");
    const H5T_class_t cls = H5Tget_class(type.get());
    if (cls == H5T_STRING) return uncheckedStringAttribute(object, name);
    if (cls == H5T_FLOAT) return fmt::format("{}", uncheckedAttribute<double>(object, name));
    if (cls == H5T_INTEGER && H5Tget_sign(type.get()) == H5T_SGN_2)
      return fmt::format("{}", uncheckedAttribute<std::int64_t>(object, name));
    if (cls == H5T_INTEGER) return fmt::format("{}", uncheckedAttribute<std::uint64_t>(object, name));
    throw std::runtime_error("attribute '" + name + "' of '" + object + "' has another type than expected");
  }

  void writeStringAttribute(const std::string& object, const std::string& name, const std::string& text) {
    const Hdf5Id type = stringType(text.size());
    const Hdf5Id space(H5Screate(H5S_SCALAR), H5Sclose, "cannot make a dataspace");
    const Hdf5Id a(H5Acreate_by_name(file_.get(), object.c_str(), name.c_str(), type.get(), space.get(), H5P_DEFAULT,
                                     H5P_DEFAULT, H5P_DEFAULT),
                   H5Aclose, "cannot create attribute '" + name + "' of '" + object + "'");
    if (H5Awrite(a.get(), type.get(), paddedText(text).data()) < 0)
      throw std::runtime_error("cannot write attribute '" + name + "' of '" + object + "'");
  }
  std::string uncheckedStringAttribute(const std::string& object, const std::string& name) const {
    const Hdf5Id a = openAttribute(object, name);
    const Hdf5Id type(H5Aget_type(a.get()), H5Tclose, "cannot read the type of attribute '" + name + "'");
    std::vector<char> buf = stringBuffer(type, "attribute '" + name + "' of '" + object + "'");
    if (H5Aread(a.get(), type.get(), buf.data()) < 0)
      throw std::runtime_error("cannot read attribute '" + name + "' of '" + object + "'");
    return unpad(buf);
  }

  /// The names H5Literate and H5Aiterate hand to the callbacks below. No exception may
  /// cross HDF5's C frames: a failed allocation stops the iteration and is thrown after it.
  struct Names {
    std::vector<std::string> list;
    bool outOfMemory = false;
  };
  static herr_t collectName(const char* name, void* out) noexcept {
    Names& names = *static_cast<Names*>(out);
    try {
      names.list.emplace_back(name);
      return 0;
    } catch (const std::bad_alloc&) {
      names.outOfMemory = true;
      return -1;
    }
  }
  static herr_t collectLinkName(hid_t, const char* name, const H5L_info_t*, void* out) noexcept {
    return collectName(name, out);
  }
  static herr_t collectAttributeName(hid_t, const char* name, const H5A_info_t*, void* out) noexcept {
    return collectName(name, out);
  }
  Hdf5Id openDataset(const std::string& path) const {
    if (!exists(path)) throw std::runtime_error("dataset '" + path + "' is missing");
    return Hdf5Id(H5Dopen2(file_.get(), path.c_str(), H5P_DEFAULT), H5Dclose, "cannot open dataset '" + path + "'");
  }
  Hdf5Id openAttribute(const std::string& object, const std::string& name) const {
    if (object != "." && !exists(object)) throw std::runtime_error("'" + object + "' is missing");
    const htri_t there = H5Aexists_by_name(file_.get(), object.c_str(), name.c_str(), H5P_DEFAULT);
    if (there < 0) throw std::runtime_error("cannot read the attributes of '" + object + "': the file is damaged");
    if (there == 0) throw std::runtime_error("attribute '" + name + "' of '" + object + "' is missing");
    return Hdf5Id(H5Aopen_by_name(file_.get(), object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
                  "cannot open attribute '" + name + "' of '" + object + "'");
  }
  static void checkType(const Hdf5Id& fileType, hid_t memType, const std::string& what) {
    const Hdf5Id native(H5Tget_native_type(fileType.get(), H5T_DIR_DEFAULT), H5Tclose, "cannot read the type of " + what);
    if (H5Tequal(native.get(), memType) <= 0) throw std::runtime_error(what + " has another type than expected");
  }
  /// Fixed-length, NUL-padded; at least one byte (HDF5 has no empty fixed-length string).
  static Hdf5Id stringType(std::size_t length) {
    Hdf5Id t(H5Tcopy(H5T_C_S1), H5Tclose, "cannot make a string type");
    if (H5Tset_size(t.get(), std::max<std::size_t>(length, 1)) < 0 || H5Tset_strpad(t.get(), H5T_STR_NULLPAD) < 0)
      throw std::runtime_error("cannot make a string type");
    return t;
  }
  static std::string paddedText(const std::string& text) { return text.empty() ? std::string(1, '\0') : text; }
  std::vector<char> stringBuffer(const Hdf5Id& type, const std::string& what) const {
    if (H5Tget_class(type.get()) != H5T_STRING || H5Tis_variable_str(type.get()) > 0)
      throw std::runtime_error(what + " is not a fixed-length string");
    const std::size_t size = H5Tget_size(type.get());
    if (size > fileSize()) throw std::runtime_error(fmt::format("{} claims {} bytes, more than the file holds", what, size));
    return std::vector<char>(size);
  }
  /// The size of the file [bytes]: no dataset or text of it can be longer, so a length
  /// beyond it is damage, refused before it is allocated (a std::bad_alloc is then always
  /// memory running out, never a damaged file).
  std::uint64_t fileSize() const {
    hsize_t size = 0;
    if (H5Fget_filesize(file_.get(), &size) < 0) throw std::runtime_error("cannot read the file's size");
    return size;
  }
  static std::string unpad(const std::vector<char>& buf) {
    std::string s(buf.begin(), buf.end());
    return s.substr(0, s.find('\0'));
  }

  std::unique_ptr<QuietErrors> quiet_;  // first: alive while the handles below close
  std::unique_ptr<CoreBuffer> buffer_;  // writing: before file_, which hands it the bytes as it closes
  Hdf5Id groupProps_, datasetProps_;    // writing: the creation properties (untimed)
  Hdf5Id file_;
  /// Writing: the attributes set, by object and name, as text for their digest.
  std::map<std::string, std::map<std::string, std::string>> attributeTexts_;
  /// Reading: the objects whose attributes matched their digest.
  mutable std::set<std::string> checkedAttributes_;
};

}  // namespace undex
