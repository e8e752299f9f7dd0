// Tests of the HDF5 C API layer (outputs/h5.hpp): errors carry the HDF5
// stack and print nothing, handles close, groups and datasets track creation
// order, chunks stay within the layout's bounds, values round-trip.
#include "tailsweep/outputs/h5.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <string>
#include <thread>
#include <vector>

#include "test_support.hpp"

namespace tailsweep::outputs {
namespace {

using test::TempFile;

/// Open HDF5 objects of every file (0 when nothing leaked).
ssize_t open_object_count() { return H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_ALL); }

TEST(H5Error, OpeningAMissingGroupThrowsErrorWithTheHdf5Stack) {
  TempFile file;
  Handle h5 = create_file(file.path());
  testing::internal::CaptureStderr();
  try {
    open_group(h5.id(), "no_such_group");
    FAIL() << "open_group did not throw";
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("H5Gopen2 no_such_group failed"), std::string::npos) << message;
    EXPECT_NE(message.find("HDF5 error stack:"), std::string::npos) << message;
    EXPECT_NE(message.find("H5Gopen2(): unable to open group"), std::string::npos) << message;
  }
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "") << "HDF5 printed its error stack";
}

TEST(H5Error, FailuresOnAnyThreadThrowWithoutPrinting) {
  TempFile file;
  Handle h5 = create_file(file.path());
  std::string message;
  testing::internal::CaptureStderr();
  std::thread([&] {
    try {
      open_dataset(h5.id(), "missing/dataset");
    } catch (const Error& e) {
      message = e.what();
    }
  }).join();
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
  EXPECT_NE(message.find("H5Dopen2 missing/dataset failed: HDF5 error stack:"), std::string::npos)
      << message;
}

TEST(H5Error, CallCheckedReturnsTheResultOfASuccessfulCall) {
  TempFile file;
  Handle h5 = create_file(file.path());
  Handle group = create_group(h5.id(), "g");
  EXPECT_EQ(call_checked("H5Lexists g", H5Lexists, h5.id(), "g", H5P_DEFAULT), 1);
  EXPECT_EQ(call_checked("H5Lexists h", H5Lexists, h5.id(), "h", H5P_DEFAULT), 0);
}

TEST(Handle, ClosesItsIdentifierOnceWhenDestroyedOrMoved) {
  TempFile file;
  const ssize_t before = open_object_count();
  {
    Handle h5 = create_file(file.path());
    Handle group = create_group(h5.id(), "g");
    const hid_t id = group.id();
    Handle moved = std::move(group);
    EXPECT_FALSE(group);
    EXPECT_EQ(moved.id(), id);
    EXPECT_GT(H5Iis_valid(id), 0);
    moved = Handle();
    EXPECT_EQ(H5Iis_valid(id), 0);
    EXPECT_EQ(open_object_count(), before + 1);  // the file
    h5.close();
    EXPECT_FALSE(h5);
  }
  EXPECT_EQ(open_object_count(), before);
}

TEST(H5Layer, GroupsAndDatasetsTrackAndIndexCreationOrder) {
  TempFile file;
  Handle h5 = create_file(file.path());
  Handle group = create_group(h5.id(), "g");
  const std::array<hsize_t, 1> dims{3};
  Handle dataset = create_dataset<double>(group.id(), "x", dims);
  constexpr unsigned kTrackedIndexed = H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED;
  Handle root = open_group(h5.id(), "/");
  for (hid_t g : {root.id(), group.id()}) {
    Handle gcpl = make_handle("H5Gget_create_plist", H5Gget_create_plist, g);
    unsigned links = 0;
    unsigned attributes = 0;
    H5Pget_link_creation_order(gcpl.id(), &links);
    H5Pget_attr_creation_order(gcpl.id(), &attributes);
    EXPECT_EQ(links, kTrackedIndexed);
    EXPECT_EQ(attributes, kTrackedIndexed);
  }
  Handle dcpl = make_handle("H5Dget_create_plist", H5Dget_create_plist, dataset.id());
  unsigned attributes = 0;
  H5Pget_attr_creation_order(dcpl.id(), &attributes);
  EXPECT_EQ(attributes, kTrackedIndexed);
}

TEST(ChunkDims, ChunksHoldBetween10KiBAnd1MiBOrTheWholeDataset) {
  struct Case {
    std::vector<hsize_t> dims;
    std::vector<hsize_t> max_dims;
    std::size_t element_size;
  };
  const std::vector<Case> cases{
      {{2, 5, 7}, {2, 5, 7}, 8},                      // smaller than any chunk: whole
      {{100, 181, 121}, {100, 181, 121}, 8},          // static grid of a design study
      {{3, 300, 300}, {3, 300, 300}, 1},              // paper grid, uint8
      {{1000000}, {1000000}, 8},                      // long 1-D
      {{0}, {H5S_UNLIMITED}, 8},                      // empty, extendable
      {{10, 3}, {H5S_UNLIMITED, 3}, 4},               // extendable rows
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(testing::Message() << "dims[0] = " << c.dims[0] << ", rank " << c.dims.size());
    const std::vector<hsize_t> chunk = chunk_dims_for(c.dims, c.max_dims, c.element_size);
    ASSERT_EQ(chunk.size(), c.dims.size());
    hsize_t chunk_bytes = c.element_size;
    hsize_t dataset_bytes = c.element_size;
    for (std::size_t i = 0; i < chunk.size(); ++i) {
      EXPECT_GE(chunk[i], 1u);
      if (c.max_dims[i] != H5S_UNLIMITED) {
        EXPECT_LE(chunk[i], c.max_dims[i]);
      }
      chunk_bytes *= chunk[i];
      dataset_bytes *= c.dims[i];
    }
    EXPECT_LE(chunk_bytes, 1u << 20);
    if (chunk != c.dims) {
      EXPECT_GE(chunk_bytes, 10u << 10);
    }
    if (dataset_bytes <= 10u << 10 && c.max_dims == c.dims) {
      EXPECT_EQ(chunk, c.dims);
    }
  }
}

TEST(H5Layer, DatasetsAreChunkedCompressedAndReadBackWithTheirFillValue) {
  TempFile file;
  Handle h5 = create_file(file.path());
  const std::array<hsize_t, 2> dims{4, 3};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Handle dataset = create_dataset<double>(h5.id(), "x", dims, nan);
  const std::array<double, 3> row{1.0, 2.0, 3.0};
  const std::array<hsize_t, 2> start{1, 0};
  const std::array<hsize_t, 2> extent{1, 3};
  write_hyperslab<double>(dataset.id(), start, extent, row);

  const std::vector<double> values = read_dataset<double>(dataset.id());
  ASSERT_EQ(values.size(), 12u);
  for (std::size_t i = 0; i < values.size(); ++i) {
    SCOPED_TRACE(i);
    if (i / 3 == 1) {
      EXPECT_EQ(values[i], row[i % 3]);
    } else {
      EXPECT_TRUE(std::isnan(values[i]));
    }
  }
  EXPECT_TRUE(std::isnan(read_fill_value<double>(dataset.id())));
  EXPECT_EQ(dataset_dims(dataset.id()), std::vector<hsize_t>(dims.begin(), dims.end()));

  Handle dcpl = make_handle("H5Dget_create_plist", H5Dget_create_plist, dataset.id());
  EXPECT_EQ(H5Pget_layout(dcpl.id()), H5D_CHUNKED);
  ASSERT_EQ(H5Pget_nfilters(dcpl.id()), 2);
  unsigned flags = 0;
  std::size_t n_values = 1;
  unsigned level = 0;
  EXPECT_EQ(H5Pget_filter2(dcpl.id(), 0, &flags, &n_values, &level, 0, nullptr, nullptr),
            H5Z_FILTER_SHUFFLE);
  n_values = 1;
  EXPECT_EQ(H5Pget_filter2(dcpl.id(), 1, &flags, &n_values, &level, 0, nullptr, nullptr),
            H5Z_FILTER_DEFLATE);
  EXPECT_GE(level, 1u);
  EXPECT_LE(level, 4u);
}

TEST(H5Layer, WritesRejectAMismatchedValueCount) {
  TempFile file;
  Handle h5 = create_file(file.path());
  const std::array<hsize_t, 1> dims{4};
  Handle dataset = create_dataset<std::int32_t>(h5.id(), "x", dims);
  const std::array<std::int32_t, 3> three{1, 2, 3};
  EXPECT_THROW(write_dataset<std::int32_t>(dataset.id(), three), std::invalid_argument);
}

TEST(H5Layer, AttributesRoundTripTextAndNumbers) {
  TempFile file;
  Handle h5 = create_file(file.path());
  set_attribute(h5.id(), "title", "first");
  set_attribute(h5.id(), "title", "replaced, longer text");
  set_attribute(h5.id(), "empty", "");
  set_attribute<std::uint64_t>(h5.id(), "seed", 18446744073709551615ull);
  const std::array<std::int8_t, 3> flags{0, 1, 2};
  set_attribute<std::int8_t>(h5.id(), "flag_values", flags);

  EXPECT_EQ(read_string_attribute(h5.id(), "title"), "replaced, longer text");
  EXPECT_EQ(read_string_attribute(h5.id(), "empty"), "");
  EXPECT_EQ(read_attribute<std::uint64_t>(h5.id(), "seed"),
            std::vector<std::uint64_t>{18446744073709551615ull});
  EXPECT_EQ(read_attribute<int>(h5.id(), "flag_values"), (std::vector<int>{0, 1, 2}));
  EXPECT_TRUE(has_attribute(h5.id(), "seed"));
  EXPECT_FALSE(has_attribute(h5.id(), "nope"));
  EXPECT_THROW(read_string_attribute(h5.id(), "nope"), Error);
}

TEST(H5Layer, StringDatasetsHoldTextsLargerThanAnAttributeCan) {
  TempFile file;
  Handle h5 = create_file(file.path());
  std::string text(200 * 1024, 'x');
  text += " end \xc3\xa9";  // UTF-8
  Handle dataset = write_string_dataset(h5.id(), "spec_json", text);
  EXPECT_EQ(read_string_dataset(dataset.id()), text);
  Handle scalar = write_scalar_dataset<double>(h5.id(), "wall_s", 12.5);
  EXPECT_EQ(dataset_dims(scalar.id()), std::vector<hsize_t>{});
  EXPECT_EQ(read_dataset<double>(scalar.id()), std::vector<double>{12.5});
}

TEST(H5Layer, DimensionScalesAttachToEveryAxis) {
  TempFile file;
  Handle h5 = create_file(file.path());
  const std::array<hsize_t, 1> two{2};
  const std::array<hsize_t, 1> three{3};
  const std::array<hsize_t, 2> both{2, 3};
  Handle x = create_dataset<double>(h5.id(), "x", two);
  Handle y = create_dataset<double>(h5.id(), "y", three);
  set_dimension_scale(x.id(), "x");
  set_dimension_scale(y.id(), "y");
  Handle z = create_dataset<float>(h5.id(), "z", both);
  attach_dimension_scale(z.id(), x.id(), 0);
  attach_dimension_scale(z.id(), y.id(), 1);
  EXPECT_TRUE(is_dimension_scale(x.id()));
  EXPECT_FALSE(is_dimension_scale(z.id()));
  EXPECT_TRUE(is_scale_attached(z.id(), x.id(), 0));
  EXPECT_TRUE(is_scale_attached(z.id(), y.id(), 1));
  EXPECT_FALSE(is_scale_attached(z.id(), x.id(), 1));
  EXPECT_THROW(attach_dimension_scale(z.id(), y.id(), 2), Error);
}

}  // namespace
}  // namespace tailsweep::outputs
