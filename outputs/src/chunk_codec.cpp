// Shuffle + deflate of one chunk, byte-compatible with HDF5's filters.
#include "chunk_codec.hpp"

#include <stdexcept>
#include <string>

#include <zlib.h>

namespace tailsweep::outputs::internal {

std::vector<unsigned char> shuffle_deflate(std::span<const unsigned char> raw, std::size_t element_size,
                                           int level) {
  std::vector<unsigned char> shuffled(raw.size());
  const std::size_t n = element_size > 0 ? raw.size() / element_size : 0;
  if (element_size <= 1 || n * element_size != raw.size()) {
    shuffled.assign(raw.begin(), raw.end());  // HDF5 leaves such data unshuffled too
  } else {
    for (std::size_t b = 0; b < element_size; ++b)
      for (std::size_t i = 0; i < n; ++i) shuffled[b * n + i] = raw[i * element_size + b];
  }
  uLongf size = compressBound(static_cast<uLong>(shuffled.size()));
  std::vector<unsigned char> out(size);
  const int rc = compress2(out.data(), &size, shuffled.data(), static_cast<uLong>(shuffled.size()), level);
  if (rc != Z_OK) throw std::runtime_error("zlib compress2 failed with code " + std::to_string(rc));
  out.resize(size);
  return out;
}

}  // namespace tailsweep::outputs::internal
