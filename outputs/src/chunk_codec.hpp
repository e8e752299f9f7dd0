// Encodes a chunk as HDF5's shuffle + deflate filter pipeline would, so that
// worker threads compress and the writer thread only stores the bytes
// (H5Dwrite_chunk). Private to the outputs layer.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace tailsweep::outputs::internal {

/// Byte shuffle (HDF5's H5Z_FILTER_SHUFFLE: byte k of every element, then
/// byte k + 1, ...) followed by zlib deflate at `level` (H5Z_FILTER_DEFLATE).
/// Throws std::runtime_error if zlib fails.
std::vector<unsigned char> shuffle_deflate(std::span<const unsigned char> raw, std::size_t element_size,
                                           int level);

}  // namespace tailsweep::outputs::internal
