// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_ADVANCING_FRONT_MESHING_READ_VOLUME_H
#define CGAL_ADVANCING_FRONT_MESHING_READ_VOLUME_H

// Readers of regular-grid volumes: INR (.inr, .inr.gz, through CGAL::Image_3), raw files of given
// dimensions and sample type, and NRRD files with a raw payload (attached or detached).

#include <CGAL/Advancing_front_meshing/Meshing_error.h>
#include <CGAL/Advancing_front_meshing/Regular_grid_volume.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Image_3.h>

#ifdef CGAL_USE_ZLIB
#include <zlib.h>
#endif

#include <algorithm>
#include <array>
#include <cctype>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Advancing_front_meshing {

/// \ingroup PkgAdvancingFrontMeshingRef
/// The type of the samples stored in a volume file.
enum class Volume_sample_type { INT8, UINT8, INT16, UINT16, INT32, UINT32, FLOAT32, FLOAT64 };

/// \ingroup PkgAdvancingFrontMeshingRef
/// the size in bytes of a sample of type `t`
inline std::size_t volume_sample_size(Volume_sample_type t) {
  switch (t) {
  case Volume_sample_type::INT8:
  case Volume_sample_type::UINT8:
    return 1;
  case Volume_sample_type::INT16:
  case Volume_sample_type::UINT16:
    return 2;
  case Volume_sample_type::INT32:
  case Volume_sample_type::UINT32:
  case Volume_sample_type::FLOAT32:
    return 4;
  case Volume_sample_type::FLOAT64:
    return 8;
  }
  return 0;
}

/// \ingroup PkgAdvancingFrontMeshingRef
/// the name of `t`: int8, uint8, int16, uint16, int32, uint32, float32 or float64
inline const char* volume_sample_type_name(Volume_sample_type t) {
  switch (t) {
  case Volume_sample_type::INT8:
    return "int8";
  case Volume_sample_type::UINT8:
    return "uint8";
  case Volume_sample_type::INT16:
    return "int16";
  case Volume_sample_type::UINT16:
    return "uint16";
  case Volume_sample_type::INT32:
    return "int32";
  case Volume_sample_type::UINT32:
    return "uint32";
  case Volume_sample_type::FLOAT32:
    return "float32";
  case Volume_sample_type::FLOAT64:
    return "float64";
  }
  return "unknown";
}

/// \ingroup PkgAdvancingFrontMeshingRef
/// parses the name of a sample type as written by `volume_sample_type_name()` (also accepted:
/// the C names and the NRRD synonyms: `uchar`, `unsigned char`, `short`, `ushort`, `int`,
/// `uint`, `float`, `double`, ..., case-insensitive); returns false if `name` is none of them.
inline bool parse_volume_sample_type(const std::string& name, Volume_sample_type& t) {
  std::string s;
  for (char c : name)
    s += char(std::tolower(static_cast<unsigned char>(c)));
  const char* i8[] = {"int8", "int8_t", "signed char", "char"};
  const char* u8[] = {"uint8", "uint8_t", "uchar", "unsigned char"};
  const char* i16[] = {"int16",     "int16_t",      "short",
                       "short int", "signed short", "signed short int"};
  const char* u16[] = {"uint16", "uint16_t", "ushort", "unsigned short", "unsigned short int"};
  const char* i32[] = {"int32", "int32_t", "int", "signed int"};
  const char* u32[] = {"uint32", "uint32_t", "uint", "unsigned int"};
  const char* f32[] = {"float32", "float"};
  const char* f64[] = {"float64", "double"};
  auto in = [&s](const char* const* names, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i)
      if (s == names[i])
        return true;
    return false;
  };
#define CGAL_AFM_TRY_TYPE(list, value)                                                             \
  if (in(list, sizeof(list) / sizeof(list[0]))) {                                                  \
    t = Volume_sample_type::value;                                                                 \
    return true;                                                                                   \
  }
  CGAL_AFM_TRY_TYPE(i8, INT8)
  CGAL_AFM_TRY_TYPE(u8, UINT8)
  CGAL_AFM_TRY_TYPE(i16, INT16)
  CGAL_AFM_TRY_TYPE(u16, UINT16)
  CGAL_AFM_TRY_TYPE(i32, INT32)
  CGAL_AFM_TRY_TYPE(u32, UINT32)
  CGAL_AFM_TRY_TYPE(f32, FLOAT32)
  CGAL_AFM_TRY_TYPE(f64, FLOAT64)
#undef CGAL_AFM_TRY_TYPE
  return false;
}

} // namespace Advancing_front_meshing
} // namespace CGAL

#include <CGAL/Advancing_front_meshing/internal/Volume_io.h>

namespace CGAL {
namespace Advancing_front_meshing {

/// \ingroup PkgAdvancingFrontMeshingRef
/// \brief The layout of a raw volume file: `dimensions[0] x dimensions[1] x dimensions[2]`
/// samples of type `type`, x fastest, after `header_bytes` bytes, nothing after them.
struct Raw_volume_layout {
  std::array<std::size_t, 3> dimensions = {{0, 0, 0}}; ///< samples along x, y, z (each >= 2)
  Volume_sample_type type = Volume_sample_type::UINT8; ///< type of the samples
  std::array<double, 3> spacing = {{1, 1, 1}};         ///< distance between samples
  std::array<double, 3> origin = {{0, 0, 0}};          ///< position of the first sample
  bool big_endian = false;                             ///< byte order of multi-byte samples
  std::size_t header_bytes = 0;                        ///< bytes skipped at the start
};

/// \ingroup PkgAdvancingFrontMeshingRef
/// \brief What a volume reader found in the file.
struct Volume_file_info {
  std::string format;                                  ///< "inr", "nrrd" or "raw"
  Volume_sample_type type = Volume_sample_type::UINT8; ///< sample type in the file
  std::array<std::size_t, 3> dimensions = {{0, 0, 0}}; ///< samples along x, y, z
  std::array<double, 3> spacing = {{1, 1, 1}};         ///< as stored in the volume
  std::array<double, 3> origin = {{0, 0, 0}};          ///< as stored in the volume
  std::string data_file;                               ///< the file holding the samples
  bool flipped[3] = {false, false, false}; ///< axes reversed to make the spacing positive (NRRD)
};

namespace internal {

template <class Value, class GeomTraits>
Regular_grid_volume<Value, GeomTraits>
make_volume(const std::string& path, const std::array<std::size_t, 3>& dims,
            std::vector<Value>&& samples, const std::array<double, 3>& spacing,
            const std::array<double, 3>& origin) {
  try {
    return Regular_grid_volume<Value, GeomTraits>(dims, std::move(samples), spacing, origin);
  } catch (const Meshing_error& e) {
    volume_input_error(path, e.what());
  }
}

inline std::string volume_lower_path(const std::string& path) { return volume_lower(path); }

inline bool volume_ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// the INR header (and, for a compressed file, the size of the uncompressed data) of `path`
inline Inr_header read_inr_header(const std::string& path, bool compressed,
                                  std::uint64_t& data_bytes) {
  if (!compressed) {
    const std::uint64_t size = volume_file_size(path);
    const Inr_header h = parse_inr_header(volume_file_head(path, 1 << 16), path);
    data_bytes = size - h.header_bytes;
    return h;
  }
#ifdef CGAL_USE_ZLIB
  gzFile gz = gzopen(path.c_str(), "rb");
  if (gz == nullptr)
    volume_input_error(path, std::string("cannot open the file (") + std::strerror(errno) + ")");
  std::string head;
  std::vector<char> buffer(1 << 16);
  std::uint64_t total = 0;
  bool error = false;
  for (;;) {
    const int n = gzread(gz, buffer.data(), unsigned(buffer.size()));
    if (n < 0) {
      error = true;
      break;
    }
    if (n == 0)
      break;
    if (head.size() < (1u << 16))
      head.append(buffer.data(), std::size_t((std::min)(n, int((1u << 16) - head.size()))));
    total += std::uint64_t(n);
  }
  gzclose(gz);
  if (error)
    volume_input_error(path, "corrupt gzip data");
  const Inr_header h = parse_inr_header(head, path);
  data_bytes = total - h.header_bytes;
  return h;
#else
  volume_input_error(path, "reading gzip-compressed INR files needs zlib (define CGAL_USE_ZLIB "
                           "and link zlib, e.g. through the CMake target CGAL::CGAL_ImageIO)");
#endif
}

} // namespace internal

/// \ingroup PkgAdvancingFrontMeshingRef
/// \brief reads a raw volume: the samples of `layout.type`, x fastest, after
/// `layout.header_bytes` bytes.
///
/// \tparam Value the sample type of the volume; the samples are converted with `static_cast`
/// (`float`, the default, holds 8- and 16-bit integers and `float32` samples exactly; integer
/// types must hold every sample exactly).
/// \throws Meshing_error `INVALID_INPUT` if the file cannot be read, if its size is not
/// `header_bytes` plus the size of the samples (a truncated file, or wrong dimensions or type),
/// if a dimension is below 2, a spacing is not positive, or a sample is not finite.
template <class Value = float,
          class GeomTraits = CGAL::Exact_predicates_inexact_constructions_kernel>
Regular_grid_volume<Value, GeomTraits> read_raw_volume(const std::string& path,
                                                       const Raw_volume_layout& layout,
                                                       Volume_file_info* info = nullptr) {
  const std::uint64_t size = internal::volume_file_size(path);
  for (int i = 0; i < 3; ++i) {
    if (layout.dimensions[i] < 2)
      internal::volume_input_error(path, "dimension " + std::to_string(layout.dimensions[i]) +
                                             " given: at least 2 samples per axis are needed");
    if (!(layout.spacing[i] > 0 && std::isfinite(layout.spacing[i])))
      internal::volume_input_error(path, "the spacing must be positive and finite");
  }
  const std::uint64_t count = internal::volume_sample_count(path, layout.dimensions);
  const std::uint64_t need = count * volume_sample_size(layout.type);
  const std::uint64_t have = size >= layout.header_bytes ? size - layout.header_bytes : 0;
  if (have != need) {
    std::ostringstream s;
    s << (have < need ? "truncated file: " : "file larger than expected: ") << layout.dimensions[0]
      << "x" << layout.dimensions[1] << "x" << layout.dimensions[2] << " samples of "
      << volume_sample_type_name(layout.type) << " need " << need << " bytes";
    if (layout.header_bytes > 0)
      s << " after " << layout.header_bytes << " header bytes";
    s << ", the file holds " << have << (have < need ? "" : " (wrong dimensions or type?)");
    internal::volume_input_error(path, s.str());
  }
  std::ifstream in(path, std::ios::binary);
  if (!in)
    internal::volume_input_error(path, "cannot open the file");
  in.seekg(std::streamoff(layout.header_bytes));
  std::vector<Value> samples;
  internal::volume_read_samples(in, count, layout.type, layout.big_endian, samples, path);
  if (info) {
    info->format = "raw";
    info->type = layout.type;
    info->dimensions = layout.dimensions;
    info->spacing = layout.spacing;
    info->origin = layout.origin;
    info->data_file = path;
  }
  return internal::make_volume<Value, GeomTraits>(path, layout.dimensions, std::move(samples),
                                                  layout.spacing, layout.origin);
}

/// \ingroup PkgAdvancingFrontMeshingRef
/// \brief reads an INR volume (`.inr`, or gzip-compressed `.inr.gz` if zlib is available:
/// `CGAL_USE_ZLIB`) with `CGAL::Image_3`.
///
/// The header is checked first (scalar images of 8-, 16- or 32-bit integers or 32- or 64-bit
/// floats; dimensions; the size of the data), so that bad files give one precise error. The
/// spacing is (VX, VY, VZ), the origin (TX, TY, TZ).
/// \tparam Value as for `read_raw_volume()`
/// \throws Meshing_error `INVALID_INPUT` if the file cannot be read, is not an INR file, is
/// truncated or longer than its header announces, or has an unsupported sample type.
template <class Value = float,
          class GeomTraits = CGAL::Exact_predicates_inexact_constructions_kernel>
Regular_grid_volume<Value, GeomTraits> read_inr_volume(const std::string& path,
                                                       Volume_file_info* info = nullptr) {
  // gzip data (magic 1f 8b), whatever the extension: ImageIO compressed its output when zlib is
  // available
  const std::string magic = internal::volume_file_head(path, 2);
  const bool compressed = magic.size() == 2 && static_cast<unsigned char>(magic[0]) == 0x1f &&
                          static_cast<unsigned char>(magic[1]) == 0x8b;
  std::uint64_t data_bytes = 0;
  const internal::Inr_header h = internal::read_inr_header(path, compressed, data_bytes);
  const std::uint64_t count = internal::volume_sample_count(path, h.dims);
  const std::uint64_t need = count * volume_sample_size(h.type);
  if (data_bytes != need) {
    std::ostringstream s;
    s << (data_bytes < need ? "truncated data: " : "more data than the header announces: ")
      << h.dims[0] << "x" << h.dims[1] << "x" << h.dims[2] << " samples of "
      << volume_sample_type_name(h.type) << " need " << need << " bytes, the file holds "
      << data_bytes;
    internal::volume_input_error(path, s.str());
  }
  CGAL::Image_3 image;
  if (!image.read(path))
    internal::volume_input_error(path, "CGAL::Image_3 could not read the file");
  const _image* im = image.image();
  if (im == nullptr || im->xdim != h.dims[0] || im->ydim != h.dims[1] || im->zdim != h.dims[2] ||
      im->vdim != 1 || im->wdim != volume_sample_size(h.type) || im->data == nullptr)
    internal::volume_input_error(path, "CGAL::Image_3 read the file differently from its header");
  // ImageIO has converted the samples to the byte order of this machine
  std::vector<Value> samples;
  samples.reserve(static_cast<std::size_t>(count));
  const unsigned char* data = static_cast<const unsigned char*>(im->data);
  const std::size_t size = volume_sample_size(h.type);
  for (std::uint64_t i = 0; i < count; ++i)
    samples.push_back(internal::volume_convert_sample<Value>(
        internal::volume_decode_sample(data + i * size, h.type, false), path));
  if (info) {
    info->format = "inr";
    info->type = h.type;
    info->dimensions = h.dims;
    info->spacing = h.spacing;
    info->origin = h.origin;
    info->data_file = path;
  }
  return internal::make_volume<Value, GeomTraits>(path, h.dims, std::move(samples), h.spacing,
                                                  h.origin);
}

/// \ingroup PkgAdvancingFrontMeshingRef
/// \brief reads a NRRD volume (`.nrrd` with attached data, or `.nhdr` detached header) with
/// raw encoding.
///
/// Supported: dimension 3; types int8, uint8, int16, uint16, int32, uint32, float, double (and
/// their NRRD synonyms); `endian`; `spacings` or axis-aligned `space directions` (one non-zero
/// component per axis, on the axis of the same index: permuted or rotated axes are rejected; a
/// negative direction or spacing reverses the samples along that axis, so that the spacing of
/// the volume is positive and the positions of the samples are unchanged); `space origin`;
/// `data file` (one file, relative to the directory of the header), `line skip`, `byte skip`
/// (-1: the data ends the file). Fields that do not change the samples are ignored.
/// \tparam Value as for `read_raw_volume()`
/// \throws Meshing_error `INVALID_INPUT` if a file cannot be read, the header is malformed or
/// uses an unsupported feature (another encoding or dimension, ...), or the data file is
/// shorter or longer than the header announces.
template <class Value = float,
          class GeomTraits = CGAL::Exact_predicates_inexact_constructions_kernel>
Regular_grid_volume<Value, GeomTraits> read_nrrd_volume(const std::string& path,
                                                        Volume_file_info* info = nullptr) {
  const std::string head = internal::volume_file_head(path, 1 << 20);
  const internal::Nrrd_header h = internal::parse_nrrd_header(head, path);
  std::string data_path = path;
  if (!h.data_file.empty()) {
    const bool absolute = h.data_file[0] == '/' || h.data_file[0] == '\\' ||
                          (h.data_file.size() > 1 && h.data_file[1] == ':');
    data_path = absolute ? h.data_file : internal::volume_directory(path) + h.data_file;
  }
  const std::uint64_t size = internal::volume_file_size(data_path);
  const std::uint64_t count = internal::volume_sample_count(path, h.dims);
  const std::uint64_t need = count * volume_sample_size(h.type);
  std::uint64_t offset = h.data_file.empty() ? h.header_bytes : 0;
  std::ifstream in(data_path, std::ios::binary);
  if (!in)
    internal::volume_input_error(data_path, "cannot open the file");
  if (h.byte_skip == -1) {
    if (size < need)
      internal::volume_input_error(data_path, "truncated data: " + std::to_string(need) +
                                                  " bytes needed, the file holds " +
                                                  std::to_string(size));
    offset = size - need;
  } else {
    in.seekg(std::streamoff(offset));
    for (std::size_t l = 0; l < h.line_skip; ++l) {
      std::string skipped;
      if (!std::getline(in, skipped))
        internal::volume_input_error(data_path, "the file has fewer lines than 'line skip'");
    }
    offset = std::uint64_t(in.tellg()) + std::uint64_t(h.byte_skip);
  }
  const std::uint64_t have = size >= offset ? size - offset : 0;
  if (have != need) {
    std::ostringstream s;
    s << (have < need ? "truncated data: " : "more data than the header announces: ") << h.dims[0]
      << "x" << h.dims[1] << "x" << h.dims[2] << " samples of " << volume_sample_type_name(h.type)
      << " need " << need << " bytes, the file holds " << have;
    internal::volume_input_error(data_path, s.str());
  }
  in.clear();
  in.seekg(std::streamoff(offset));
  std::vector<Value> samples;
  internal::volume_read_samples(in, count, h.type, h.big_endian, samples, data_path);
  std::array<double, 3> origin = h.origin;
  if (h.flip[0] || h.flip[1] || h.flip[2]) {
    std::vector<Value> flipped(samples.size());
    const std::size_t nx = h.dims[0], ny = h.dims[1], nz = h.dims[2];
    for (std::size_t k = 0; k < nz; ++k)
      for (std::size_t j = 0; j < ny; ++j)
        for (std::size_t i = 0; i < nx; ++i) {
          const std::size_t si = h.flip[0] ? nx - 1 - i : i, sj = h.flip[1] ? ny - 1 - j : j,
                            sk = h.flip[2] ? nz - 1 - k : k;
          flipped[i + nx * (j + ny * k)] = samples[si + nx * (sj + ny * sk)];
        }
    samples.swap(flipped);
    for (int a = 0; a < 3; ++a)
      if (h.flip[a])
        origin[a] -= double(h.dims[a] - 1) * h.spacing[a];
  }
  if (info) {
    info->format = "nrrd";
    info->type = h.type;
    info->dimensions = h.dims;
    info->spacing = h.spacing;
    info->origin = origin;
    info->data_file = data_path;
    for (int a = 0; a < 3; ++a)
      info->flipped[a] = h.flip[a];
  }
  return internal::make_volume<Value, GeomTraits>(path, h.dims, std::move(samples), h.spacing,
                                                  origin);
}

/// \ingroup PkgAdvancingFrontMeshingRef
/// \brief reads a volume: raw with `*raw_layout` if `raw_layout` is not null, else by the
/// extension of `path`: `.inr`, `.inr.gz` (`read_inr_volume()`), `.nrrd`, `.nhdr`
/// (`read_nrrd_volume()`).
/// \throws Meshing_error `INVALID_INPUT` as the readers do, or for an unknown extension
template <class Value = float,
          class GeomTraits = CGAL::Exact_predicates_inexact_constructions_kernel>
Regular_grid_volume<Value, GeomTraits> read_volume(const std::string& path,
                                                   const Raw_volume_layout* raw_layout = nullptr,
                                                   Volume_file_info* info = nullptr) {
  if (raw_layout)
    return read_raw_volume<Value, GeomTraits>(path, *raw_layout, info);
  const std::string p = internal::volume_lower(path);
  if (internal::volume_ends_with(p, ".inr") || internal::volume_ends_with(p, ".inr.gz"))
    return read_inr_volume<Value, GeomTraits>(path, info);
  if (internal::volume_ends_with(p, ".nrrd") || internal::volume_ends_with(p, ".nhdr"))
    return read_nrrd_volume<Value, GeomTraits>(path, info);
  internal::volume_input_error(path, "unknown volume format (expected .inr, .inr.gz, .nrrd or "
                                     ".nhdr, or a raw file with its dimensions and sample type)");
}

} // namespace Advancing_front_meshing
} // namespace CGAL

#endif // CGAL_ADVANCING_FRONT_MESHING_READ_VOLUME_H
