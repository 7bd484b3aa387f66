// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_ADVANCING_FRONT_MESHING_INTERNAL_VOLUME_IO_H
#define CGAL_ADVANCING_FRONT_MESHING_INTERNAL_VOLUME_IO_H

// Helpers of read_volume.h (which includes this file after declaring Volume_sample_type):
// checked binary reading with byte swapping and conversion, and the parsers of the INR and NRRD
// headers. Every failure throws Meshing_error(INVALID_INPUT) with a one-line message naming
// the file.

#ifndef CGAL_ADVANCING_FRONT_MESHING_READ_VOLUME_H
#error "include <CGAL/Advancing_front_meshing/read_volume.h> instead"
#endif

#include <CGAL/Advancing_front_meshing/Meshing_error.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Advancing_front_meshing {

namespace internal {

[[noreturn]] inline void volume_input_error(const std::string& path, const std::string& what) {
  throw Meshing_error(Error_code::INVALID_INPUT, "cannot read volume '" + path + "': " + what);
}

inline bool host_is_little_endian() {
  const std::uint16_t one = 1;
  unsigned char b[2];
  std::memcpy(b, &one, 2);
  return b[0] == 1;
}

// the size of a regular file, or throws
inline std::uint64_t volume_file_size(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in)
    volume_input_error(path, std::string("cannot open the file (") + std::strerror(errno) + ")");
  const std::streamoff end = in.tellg();
  if (end < 0)
    volume_input_error(path, "cannot determine the size of the file");
  return static_cast<std::uint64_t>(end);
}

// x * y * z without overflow, or throws
inline std::uint64_t volume_sample_count(const std::string& path,
                                         const std::array<std::size_t, 3>& n) {
  std::uint64_t c = 1;
  for (int i = 0; i < 3; ++i) {
    if (n[i] == 0)
      volume_input_error(path, "a dimension is 0");
    if (c > (std::numeric_limits<std::uint64_t>::max)() / 16 / n[i])
      volume_input_error(path, "the dimensions are too large");
    c *= n[i];
  }
  return c;
}

// a file sample converted to Value; integer Values must hold it exactly
template <class Value>
Value volume_convert_sample(double v, const std::string& path) {
  if (std::is_integral<Value>::value) {
    if (!(v >= double((std::numeric_limits<Value>::min)()) &&
          v <= double((std::numeric_limits<Value>::max)()) && v == std::floor(v)))
      volume_input_error(path, "a sample does not fit in the requested sample type");
  }
  return static_cast<Value>(v);
}

inline double volume_decode_sample(const unsigned char* b, Volume_sample_type t, bool swap) {
  unsigned char c[8];
  const std::size_t n = volume_sample_size(t);
  for (std::size_t i = 0; i < n; ++i)
    c[i] = swap ? b[n - 1 - i] : b[i];
  switch (t) {
  case Volume_sample_type::INT8: {
    std::int8_t v;
    std::memcpy(&v, c, 1);
    return v;
  }
  case Volume_sample_type::UINT8:
    return c[0];
  case Volume_sample_type::INT16: {
    std::int16_t v;
    std::memcpy(&v, c, 2);
    return v;
  }
  case Volume_sample_type::UINT16: {
    std::uint16_t v;
    std::memcpy(&v, c, 2);
    return v;
  }
  case Volume_sample_type::INT32: {
    std::int32_t v;
    std::memcpy(&v, c, 4);
    return v;
  }
  case Volume_sample_type::UINT32: {
    std::uint32_t v;
    std::memcpy(&v, c, 4);
    return v;
  }
  case Volume_sample_type::FLOAT32: {
    float v;
    std::memcpy(&v, c, 4);
    return v;
  }
  case Volume_sample_type::FLOAT64: {
    double v;
    std::memcpy(&v, c, 8);
    return v;
  }
  }
  return 0;
}

// Reads `count` samples of type `t` and byte order `big_endian` from `in` (positioned at the
// first sample), converting them to Value. Throws if the stream ends early.
template <class Value>
void volume_read_samples(std::istream& in, std::uint64_t count, Volume_sample_type t,
                         bool big_endian, std::vector<Value>& out, const std::string& path) {
  const bool swap = volume_sample_size(t) > 1 && big_endian == host_is_little_endian();
  const std::size_t size = volume_sample_size(t);
  out.clear();
  out.reserve(static_cast<std::size_t>(count));
  std::vector<unsigned char> buffer;
  const std::uint64_t chunk = (std::uint64_t(1) << 20) / size;
  std::uint64_t done = 0;
  while (done < count) {
    const std::uint64_t n = (std::min)(chunk, count - done);
    buffer.resize(static_cast<std::size_t>(n * size));
    in.read(reinterpret_cast<char*>(buffer.data()), std::streamsize(buffer.size()));
    const std::uint64_t got = std::uint64_t(in.gcount()) / size;
    for (std::uint64_t i = 0; i < got; ++i)
      out.push_back(volume_convert_sample<Value>(
          volume_decode_sample(buffer.data() + i * size, t, swap), path));
    done += got;
    if (got < n) {
      std::ostringstream s;
      s << "truncated data: " << count << " samples of " << volume_sample_type_name(t)
        << " expected, the file holds " << done;
      volume_input_error(path, s.str());
    }
  }
}

// ------------------------------------------------------------------------------------------
// Text helpers
// ------------------------------------------------------------------------------------------

inline std::string volume_trim(const std::string& s) {
  std::size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b])))
    ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1])))
    --e;
  return s.substr(b, e - b);
}

inline std::string volume_lower(std::string s) {
  for (char& c : s)
    c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// a printable excerpt of a header value for error messages
inline std::string volume_quote(const std::string& s) {
  std::string q;
  for (char c : s.substr(0, 60))
    q += (c >= 32 && c < 127) ? c : '?';
  return "'" + q + (s.size() > 60 ? "...'" : "'");
}

inline bool volume_parse_double(const std::string& text, double& v) {
  const std::string t = volume_trim(text);
  if (t.empty())
    return false;
  std::istringstream in(t);
  in.imbue(std::locale::classic());
  in >> v;
  if (in.fail())
    return false;
  in >> std::ws;
  return in.eof() && std::isfinite(v);
}

inline bool volume_parse_size(const std::string& text, std::size_t& v) {
  const std::string t = volume_trim(text);
  if (t.empty() || !std::isdigit(static_cast<unsigned char>(t[0])))
    return false;
  errno = 0;
  char* end = nullptr;
  const unsigned long long x = std::strtoull(t.c_str(), &end, 10);
  if (errno == ERANGE || *end != '\0' || x > (std::numeric_limits<std::size_t>::max)())
    return false;
  v = static_cast<std::size_t>(x);
  return true;
}

inline std::vector<std::string> volume_split(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  std::string w;
  while (in >> w)
    out.push_back(w);
  return out;
}

// ------------------------------------------------------------------------------------------
// INR
// ------------------------------------------------------------------------------------------

struct Inr_header {
  std::array<std::size_t, 3> dims = {{0, 0, 0}};
  std::size_t vdim = 1;
  Volume_sample_type type = Volume_sample_type::UINT8;
  std::array<double, 3> spacing = {{1, 1, 1}};
  std::array<double, 3> origin = {{0, 0, 0}};
  bool big_endian = false;
  std::size_t header_bytes = 0; // data offset
};

// Parses an INR-4 header (the text up to and including the line "##}"); `text` holds at least
// the start of the file. Throws with a precise message.
inline Inr_header parse_inr_header(const std::string& text, const std::string& path) {
  Inr_header h;
  const std::string magic = "#INRIMAGE-4#{\n";
  if (text.compare(0, magic.size(), magic) != 0)
    volume_input_error(path, "not an INR file (no #INRIMAGE-4#{ magic)");
  const std::size_t end = text.find("##}");
  if (end == std::string::npos)
    volume_input_error(path, "truncated INR header (no ##} line)");
  std::size_t eol = text.find('\n', end);
  if (eol == std::string::npos)
    volume_input_error(path, "truncated INR header (no end of line after ##})");
  h.header_bytes = eol + 1;
  std::istringstream lines(text.substr(magic.size(), end - magic.size()));
  std::string line, type_word;
  std::size_t bits = 0;
  bool has[3] = {false, false, false}, has_type = false, has_bits = false, has_cpu = false;
  while (std::getline(lines, line)) {
    // as CGAL's ImageIO: the fields end at the first empty line or comment
    if (line.empty() || line[0] == '#')
      break;
    line = volume_trim(line);
    const std::size_t eq = line.find('=');
    if (eq == std::string::npos)
      volume_input_error(path, "malformed INR header line " + volume_quote(line));
    const std::string key = line.substr(0, eq), value = volume_trim(line.substr(eq + 1));
    auto need_size = [&](std::size_t& v) {
      if (!volume_parse_size(value, v))
        volume_input_error(path, "INR field " + key +
                                     " is not a non-negative integer: " + volume_quote(value));
    };
    auto need_double = [&](double& v) {
      if (!volume_parse_double(value, v))
        volume_input_error(path, "INR field " + key + " is not a number: " + volume_quote(value));
    };
    if (key == "XDIM" || key == "YDIM" || key == "ZDIM") {
      const int i = key[0] - 'X';
      need_size(h.dims[i]);
      has[i] = true;
    } else if (key == "VDIM") {
      need_size(h.vdim);
    } else if (key == "TYPE") {
      type_word = value;
      has_type = true;
    } else if (key == "PIXSIZE") {
      const std::vector<std::string> w = volume_split(value);
      if (w.size() != 2 || w[1] != "bits" || !volume_parse_size(w[0], bits))
        volume_input_error(path, "INR field PIXSIZE is not 'N bits': " + volume_quote(value));
      has_bits = true;
    } else if (key == "CPU") {
      const std::string c = volume_lower(value);
      if (c == "decm" || c == "alpha" || c == "pc")
        h.big_endian = false;
      else if (c == "sun" || c == "sgi")
        h.big_endian = true;
      else
        volume_input_error(path, "unknown INR CPU " + volume_quote(value));
      has_cpu = true;
    } else if (key == "VX" || key == "VY" || key == "VZ") {
      need_double(h.spacing[key[1] - 'X']);
    } else if (key == "TX" || key == "TY" || key == "TZ") {
      need_double(h.origin[key[1] - 'X']);
    }
    // SCALE, XO/YO/ZO, RX/RY/RZ and unknown fields do not change the samples
  }
  for (int i = 0; i < 3; ++i)
    if (!has[i])
      volume_input_error(path, std::string("INR header without ") + char('X' + i) + "DIM");
  if (!has_type || !has_bits)
    volume_input_error(path, "INR header without TYPE or PIXSIZE");
  if (!has_cpu && bits > 8)
    volume_input_error(path, "INR header without CPU (byte order)");
  if (h.vdim != 1)
    volume_input_error(path, "vector image (VDIM=" + std::to_string(h.vdim) +
                                 "): only scalar volumes are supported");
  const std::string t = volume_lower(type_word);
  if (t == "float" && bits == 32)
    h.type = Volume_sample_type::FLOAT32;
  else if (t == "float" && bits == 64)
    h.type = Volume_sample_type::FLOAT64;
  else if (t == "unsigned fixed" && bits == 8)
    h.type = Volume_sample_type::UINT8;
  else if (t == "unsigned fixed" && bits == 16)
    h.type = Volume_sample_type::UINT16;
  else if (t == "unsigned fixed" && bits == 32)
    h.type = Volume_sample_type::UINT32;
  else if (t == "signed fixed" && bits == 8)
    h.type = Volume_sample_type::INT8;
  else if (t == "signed fixed" && bits == 16)
    h.type = Volume_sample_type::INT16;
  else if (t == "signed fixed" && bits == 32)
    h.type = Volume_sample_type::INT32;
  else
    volume_input_error(path, "unsupported INR sample type " + volume_quote(type_word) + " of " +
                                 std::to_string(bits) + " bits");
  for (int i = 0; i < 3; ++i)
    if (!(h.spacing[i] > 0))
      volume_input_error(path, "INR voxel size is not positive");
  return h;
}

// ------------------------------------------------------------------------------------------
// NRRD
// ------------------------------------------------------------------------------------------

struct Nrrd_header {
  std::array<std::size_t, 3> dims = {{0, 0, 0}};
  Volume_sample_type type = Volume_sample_type::UINT8;
  std::array<double, 3> spacing = {{1, 1, 1}};
  std::array<double, 3> origin = {{0, 0, 0}};
  std::array<bool, 3> flip = {{false, false, false}}; // negative space direction along an axis
  bool big_endian = false;
  std::string data_file;   // empty: attached
  long long byte_skip = 0; // -1: the data ends the file
  std::size_t line_skip = 0;
  std::size_t header_bytes = 0; // data offset of an attached header
};

// parses "(a,b,c)" into v
inline bool nrrd_parse_vector(const std::string& text, std::array<double, 3>& v) {
  std::string t = volume_trim(text);
  if (t.size() < 2 || t.front() != '(' || t.back() != ')')
    return false;
  t = t.substr(1, t.size() - 2);
  std::size_t start = 0;
  for (int i = 0; i < 3; ++i) {
    const std::size_t comma = t.find(',', start);
    if ((i < 2) != (comma != std::string::npos))
      return false;
    const std::string part = t.substr(start, i < 2 ? comma - start : std::string::npos);
    if (!volume_parse_double(part, v[i]))
      return false;
    start = comma + 1;
  }
  return true;
}

// splits "(a,b,c) (d,e,f) none" into its vectors (and "none")
inline std::vector<std::string> nrrd_split_vectors(const std::string& text) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i])))
      ++i;
    if (i >= text.size())
      break;
    if (text[i] == '(') {
      const std::size_t close = text.find(')', i);
      if (close == std::string::npos) {
        out.push_back(text.substr(i));
        break;
      }
      out.push_back(text.substr(i, close - i + 1));
      i = close + 1;
    } else {
      std::size_t j = i;
      while (j < text.size() && !std::isspace(static_cast<unsigned char>(text[j])))
        ++j;
      out.push_back(text.substr(i, j - i));
      i = j;
    }
  }
  return out;
}

// Parses the header of a NRRD file given its first bytes (at least the whole header for an
// attached header; a detached header may end at the end of `text`).
inline Nrrd_header parse_nrrd_header(const std::string& text, const std::string& path) {
  Nrrd_header h;
  if (text.size() < 8 || text.compare(0, 7, "NRRD000") != 0 || text[7] < '1' || text[7] > '5')
    volume_input_error(path, "not a NRRD file (no NRRD0001..NRRD0005 magic)");
  std::size_t pos = text.find('\n');
  if (pos == std::string::npos)
    volume_input_error(path, "truncated NRRD header");
  ++pos;
  bool has_dim = false, has_type = false, has_sizes = false, has_encoding = false,
       has_endian = false, has_spacings = false, has_directions = false;
  std::size_t dimension = 0;
  bool ended = false;
  while (pos < text.size()) {
    std::size_t eol = text.find('\n', pos);
    const bool last = eol == std::string::npos;
    std::string line = text.substr(pos, last ? std::string::npos : eol - pos);
    pos = last ? text.size() : eol + 1;
    if (!line.empty() && line.back() == '\r')
      line.pop_back();
    if (volume_trim(line).empty()) { // the blank line ending the header
      ended = true;
      break;
    }
    if (line[0] == '#')
      continue;
    if (line.find(":=") != std::string::npos && line.find(":=") < line.find(": "))
      continue; // key/value pair
    const std::size_t colon = line.find(": ");
    if (colon == std::string::npos)
      volume_input_error(path, "malformed NRRD header line " + volume_quote(line));
    const std::string field = volume_lower(volume_trim(line.substr(0, colon)));
    const std::string value = volume_trim(line.substr(colon + 2));
    if (field == "dimension") {
      if (!volume_parse_size(value, dimension))
        volume_input_error(path, "NRRD dimension is not an integer: " + volume_quote(value));
      if (dimension != 3)
        volume_input_error(path, "NRRD dimension is " + std::to_string(dimension) +
                                     ": only 3D scalar volumes are supported");
      has_dim = true;
    } else if (field == "type") {
      if (!parse_volume_sample_type(value, h.type))
        volume_input_error(path, "unsupported NRRD type " + volume_quote(value) +
                                     " (int8, uint8, int16, uint16, int32, uint32, float, "
                                     "double are supported)");
      has_type = true;
    } else if (field == "sizes") {
      const std::vector<std::string> w = volume_split(value);
      if (w.size() != 3)
        volume_input_error(path, "NRRD sizes " + volume_quote(value) + " are not 3 sizes");
      for (int i = 0; i < 3; ++i)
        if (!volume_parse_size(w[i], h.dims[i]))
          volume_input_error(path, "NRRD size " + volume_quote(w[i]) + " is not an integer");
      has_sizes = true;
    } else if (field == "encoding") {
      const std::string e = volume_lower(value);
      if (e != "raw")
        volume_input_error(path, "unsupported NRRD encoding " + volume_quote(value) +
                                     " (only raw is supported)");
      has_encoding = true;
    } else if (field == "endian") {
      const std::string e = volume_lower(value);
      if (e == "little")
        h.big_endian = false;
      else if (e == "big")
        h.big_endian = true;
      else
        volume_input_error(path, "NRRD endian is neither little nor big: " + volume_quote(value));
      has_endian = true;
    } else if (field == "spacings") {
      const std::vector<std::string> w = volume_split(value);
      if (w.size() != 3)
        volume_input_error(path, "NRRD spacings " + volume_quote(value) + " are not 3 numbers");
      for (int i = 0; i < 3; ++i)
        if (!volume_parse_double(w[i], h.spacing[i]) || !(h.spacing[i] != 0))
          volume_input_error(path,
                             "NRRD spacing " + volume_quote(w[i]) + " is not a non-zero number");
      has_spacings = true;
    } else if (field == "space directions") {
      const std::vector<std::string> w = nrrd_split_vectors(value);
      if (w.size() != 3)
        volume_input_error(path,
                           "NRRD space directions " + volume_quote(value) + " are not 3 vectors");
      for (int i = 0; i < 3; ++i) {
        std::array<double, 3> d;
        if (!nrrd_parse_vector(w[i], d))
          volume_input_error(path,
                             "NRRD space direction " + volume_quote(w[i]) + " is not a 3D vector");
        for (int j = 0; j < 3; ++j)
          if (j != i && d[j] != 0)
            volume_input_error(path, "NRRD space directions are not axis-aligned (rotated or "
                                     "permuted axes are not supported)");
        if (!(d[i] != 0))
          volume_input_error(path, "NRRD space direction " + volume_quote(w[i]) + " is zero");
        h.spacing[i] = std::abs(d[i]);
        h.flip[i] = d[i] < 0;
      }
      has_directions = true;
    } else if (field == "space origin") {
      if (!nrrd_parse_vector(value, h.origin))
        volume_input_error(path,
                           "NRRD space origin " + volume_quote(value) + " is not a 3D vector");
    } else if (field == "space dimension") {
      std::size_t sd = 0;
      if (!volume_parse_size(value, sd) || sd != 3)
        volume_input_error(path, "NRRD space dimension " + volume_quote(value) +
                                     " is not 3 (only 3D spaces are supported)");
    } else if (field == "data file" || field == "datafile") {
      const std::vector<std::string> w = volume_split(value);
      if (w.empty())
        volume_input_error(path, "empty NRRD data file");
      if (w.size() > 1 || value == "LIST")
        volume_input_error(path, "NRRD data split over several files is not supported");
      h.data_file = w[0];
    } else if (field == "byte skip" || field == "byteskip") {
      errno = 0;
      char* end = nullptr;
      const long long v = std::strtoll(value.c_str(), &end, 10);
      if (errno == ERANGE || end == value.c_str() || *end != '\0' || v < -1)
        volume_input_error(path,
                           "NRRD byte skip " + volume_quote(value) + " is not an integer >= -1");
      h.byte_skip = v;
    } else if (field == "line skip" || field == "lineskip") {
      if (!volume_parse_size(value, h.line_skip))
        volume_input_error(path, "NRRD line skip " + volume_quote(value) +
                                     " is not a non-negative integer");
    } else if (field == "block size" || field == "blocksize") {
      volume_input_error(path, "NRRD block type is not supported");
    }
    // other fields (content, kinds, centers, units, min, max, space, measurement frame, ...)
    // do not change the samples
  }
  if (!has_dim || !has_type || !has_sizes || !has_encoding)
    volume_input_error(path, std::string("NRRD header without the required field ") +
                                 (!has_dim     ? "dimension"
                                  : !has_type  ? "type"
                                  : !has_sizes ? "sizes"
                                               : "encoding"));
  if (!has_endian && volume_sample_size(h.type) > 1)
    volume_input_error(path, "NRRD header without endian (needed for multi-byte samples)");
  if (has_spacings && has_directions)
    volume_input_error(path, "NRRD header with both spacings and space directions");
  if (has_spacings)
    for (int i = 0; i < 3; ++i)
      if (h.spacing[i] < 0) {
        h.spacing[i] = -h.spacing[i];
        h.flip[i] = true;
      }
  if (h.data_file.empty() && !ended)
    volume_input_error(path, "truncated NRRD header (no blank line before the data)");
  h.header_bytes = pos;
  return h;
}

// the directory part of `path` (with the trailing separator), or ""
inline std::string volume_directory(const std::string& path) {
  const std::size_t slash = path.find_last_of("/\\");
  return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

// reads at most `n` bytes from the start of `path`
inline std::string volume_file_head(const std::string& path, std::size_t n) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    volume_input_error(path, std::string("cannot open the file (") + std::strerror(errno) + ")");
  std::string s(n, '\0');
  in.read(&s[0], std::streamsize(n));
  s.resize(static_cast<std::size_t>(in.gcount()));
  return s;
}

} // namespace internal
} // namespace Advancing_front_meshing
} // namespace CGAL

#endif // CGAL_ADVANCING_FRONT_MESHING_INTERNAL_VOLUME_IO_H
