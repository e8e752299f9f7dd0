// Tests of SweepWriter (outputs/sweep_file.hpp): columns from several
// threads land where they belong in degrees, unwritten points keep the fill
// values, every axis has its dimension scale, envelopes become CF ragged
// arrays, the run ends "complete" (or "partial" when it did not finish).
#include "tailsweep/outputs/sweep_file.hpp"

#include <gtest/gtest.h>
#include <hdf5_hl.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "tailsweep/outputs/file_info.hpp"
#include "tailsweep/outputs/h5.hpp"
#include "test_support.hpp"

namespace tailsweep::outputs {
namespace {

using engine::Envelope;
using engine::TrimPoint;
using engine::TrimStatus;

using test::kDegPerRad;
using test::TempFile;

DesignTable two_designs() {
  DesignTable designs;
  designs.count = 2;
  designs.names = {"m", "T_cap", "CDa"};
  designs.units = {"kg", "N", "-"};
  designs.values = {{0.87, 1.1}, {6.25, 7.0}, {0.15, 0.15}};
  return designs;
}

StaticAxes small_axes() { return {{-90.0, -60.0, -30.0, 0.0}, {0.0, 5.0, 10.0, 15.0, 20.0, 25.0}}; }

/// A distinct synthetic trim point for every (design, pitch, airspeed).
TrimPoint synthetic_point(std::size_t d, std::size_t p, std::size_t a) {
  TrimPoint point;
  point.alpha_out = 0.01 * static_cast<double>(p + 1) + 0.1 * static_cast<double>(a) +
                    static_cast<double>(d);
  point.alpha_in = point.alpha_out / 2;
  point.elevon = -0.05 * static_cast<double>(p);
  point.thrust = 10.0 + static_cast<double>(a + 100 * d);
  point.flight_path = 0.3;
  point.residual = 1e-13 * static_cast<double>(p + 1);
  point.iterations = static_cast<std::int32_t>(p + 10 * a + 100 * d);
  point.status = static_cast<TrimStatus>(1 + (p + a) % 4);  // every status but not_run
  return point;
}

std::vector<TrimPoint> synthetic_column(std::size_t d, std::size_t a, std::size_t n_pitch) {
  std::vector<TrimPoint> column;
  for (std::size_t p = 0; p < n_pitch; ++p) column.push_back(synthetic_point(d, p, a));
  return column;
}

RunInfo run_info() { return test::test_run_info("test sweep"); }

/// Names of the links of `group` in creation order.
std::vector<std::string> links_in_creation_order(hid_t group) {
  H5G_info_t info;
  H5Gget_info(group, &info);
  std::vector<std::string> names;
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    char name[256];
    H5Lget_name_by_idx(group, ".", H5_INDEX_CRT_ORDER, H5_ITER_INC, i, name, sizeof name, H5P_DEFAULT);
    names.emplace_back(name);
  }
  return names;
}

TEST(SweepWriter, WritesColumnsFromSeveralThreads) {
  TempFile file;
  const StaticAxes axes = small_axes();
  const std::size_t n_pitch = axes.pitch_deg.size();
  const std::size_t n_airspeed = axes.airspeed_mps.size();
  const std::size_t skipped_airspeed = 4;  // design 1 never submits this column
  {
    SweepWriter writer(file.path(), two_designs(), axes, 2);
    std::vector<std::thread> workers;
    for (std::size_t d = 0; d < 2; ++d) {
      workers.emplace_back([&, d] {
        for (std::size_t a = 0; a < n_airspeed; ++a) {
          if (d == 1 && a == skipped_airspeed) continue;
          writer.submit_static_column(d, a, synthetic_column(d, a, n_pitch));
        }
      });
    }
    for (std::thread& worker : workers) worker.join();
    writer.finish(run_info());
  }
  EXPECT_EQ(H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_ALL), 0) << "the writer left objects open";

  Handle h5 = open_file(file.path());
  Handle group = open_group(h5.id(), "static");
  const auto read = [&](const char* name) {
    Handle dataset = open_dataset(group.id(), name);
    EXPECT_EQ(dataset_dims(dataset.id()), (std::vector<hsize_t>{2, n_pitch, n_airspeed})) << name;
    return read_dataset<double>(dataset.id());
  };
  const std::vector<double> alpha_out = read("alpha_out");
  const std::vector<double> alpha_in = read("alpha_in");
  const std::vector<double> elevon = read("elevon");
  const std::vector<double> thrust = read("thrust");
  const std::vector<double> flight_path = read("flight_path");
  const std::vector<double> residual = read("residual");
  const std::vector<double> status = read("status");
  const std::vector<double> trimmed = read("trimmed");
  const std::vector<double> iterations = read("iterations");
  for (std::size_t d = 0; d < 2; ++d) {
    for (std::size_t p = 0; p < n_pitch; ++p) {
      for (std::size_t a = 0; a < n_airspeed; ++a) {
        SCOPED_TRACE(testing::Message() << "design " << d << " pitch " << p << " airspeed " << a);
        const std::size_t i = (d * n_pitch + p) * n_airspeed + a;
        if (d == 1 && a == skipped_airspeed) {
          EXPECT_TRUE(std::isnan(alpha_out[i]));
          EXPECT_TRUE(std::isnan(thrust[i]));
          EXPECT_TRUE(std::isnan(residual[i]));
          EXPECT_EQ(status[i], 0);  // not_run
          EXPECT_EQ(trimmed[i], 0);
          EXPECT_EQ(iterations[i], 0);
          continue;
        }
        const TrimPoint expected = synthetic_point(d, p, a);
        EXPECT_DOUBLE_EQ(alpha_out[i], expected.alpha_out * kDegPerRad);
        EXPECT_DOUBLE_EQ(alpha_in[i], expected.alpha_in * kDegPerRad);
        EXPECT_DOUBLE_EQ(elevon[i], expected.elevon * kDegPerRad);
        EXPECT_DOUBLE_EQ(flight_path[i], expected.flight_path * kDegPerRad);
        EXPECT_DOUBLE_EQ(thrust[i], expected.thrust);  // N, unconverted
        EXPECT_DOUBLE_EQ(residual[i], expected.residual);
        EXPECT_EQ(status[i], static_cast<int>(expected.status));
        EXPECT_EQ(trimmed[i], expected.status == TrimStatus::kTrimmed ? 1 : 0);
        EXPECT_EQ(iterations[i], expected.iterations);
      }
    }
  }
}

TEST(SweepWriter, StoresFillValuesAsHdf5FillAndAsFillValueAttributeOfTheSameType) {
  TempFile file;
  SweepWriter(file.path(), two_designs(), small_axes()).finish(run_info());
  Handle h5 = open_file(file.path());
  Handle group = open_group(h5.id(), "static");
  struct Expected {
    const char* name;
    H5T_class_t type_class;
    std::size_t size;
    bool is_nan;
  };
  for (const Expected& e : {Expected{"alpha_out", H5T_FLOAT, 8, true},
                            Expected{"residual", H5T_FLOAT, 8, true},
                            Expected{"v_min", H5T_FLOAT, 8, true}}) {
    SCOPED_TRACE(e.name);
    Handle dataset = open_dataset(group.id(), e.name);
    Handle type = make_handle("H5Dget_type", H5Dget_type, dataset.id());
    EXPECT_EQ(H5Tget_class(type.id()), e.type_class);
    EXPECT_EQ(H5Tget_size(type.id()), e.size);
    Handle attribute = make_handle("H5Aopen", H5Aopen, dataset.id(), "_FillValue", H5P_DEFAULT);
    Handle attribute_type = make_handle("H5Aget_type", H5Aget_type, attribute.id());
    EXPECT_GT(H5Tequal(type.id(), attribute_type.id()), 0);
    const double fill = read_fill_value<double>(dataset.id());
    const std::vector<double> attribute_fill = read_attribute<double>(dataset.id(), "_FillValue");
    ASSERT_EQ(attribute_fill.size(), 1u);
    EXPECT_EQ(std::isnan(fill), e.is_nan);
    EXPECT_EQ(std::isnan(attribute_fill[0]), e.is_nan);
  }
  // Coordinates carry no _FillValue, nor do variables where 0 is a value;
  // nor does status, whose unwritten elements read as HDF5's fill 0, the
  // flag not_run (a _FillValue would collide with that flag and make xarray
  // decode the int8 flags to float).
  Handle status_variable = open_dataset(group.id(), "status");
  EXPECT_EQ(read_fill_value<double>(status_variable.id()), 0);
  for (const char* name : {"design", "pitch", "airspeed", "boundary_point", "trimmed", "iterations", "status"}) {
    Handle dataset = open_dataset(group.id(), name);
    EXPECT_FALSE(has_attribute(dataset.id(), "_FillValue")) << name;
  }
  Handle status = open_dataset(group.id(), "status");
  EXPECT_EQ(read_attribute<int>(status.id(), "flag_values"), (std::vector<int>{0, 1, 2, 3, 4, 5}));
  EXPECT_EQ(read_string_attribute(status.id(), "flag_meanings"),
            "not_run trimmed no_trim undecided error time_limit");
}

TEST(SweepWriter, AttachesADimensionScaleToEveryAxisOfEveryVariable) {
  TempFile file;
  SweepWriter(file.path(), two_designs(), small_axes()).finish(run_info());
  Handle h5 = open_file(file.path());
  const std::map<std::string, std::vector<std::string>> expected_dims{
      {"trimmed", {"design", "pitch", "airspeed"}},  {"status", {"design", "pitch", "airspeed"}},
      {"alpha_out", {"design", "pitch", "airspeed"}}, {"alpha_in", {"design", "pitch", "airspeed"}},
      {"elevon", {"design", "pitch", "airspeed"}},   {"thrust", {"design", "pitch", "airspeed"}},
      {"flight_path", {"design", "pitch", "airspeed"}},
      {"residual", {"design", "pitch", "airspeed"}}, {"iterations", {"design", "pitch", "airspeed"}},
      {"v_min", {"design", "pitch"}},                {"v_max", {"design", "pitch"}},
      {"intervals", {"design", "pitch"}},            {"boundary_row_size", {"design"}},
      {"boundary_pitch", {"boundary_point"}},        {"boundary_airspeed", {"boundary_point"}},
      {"interval_lo", {"interval"}},                 {"interval_hi", {"interval"}},
      {"boundary_ring_size", {"boundary_ring"}},     {"boundary_ring_design", {"boundary_ring"}},
      {"boundary_ring_hole", {"boundary_ring"}},     {"roots", {"design", "pitch", "airspeed"}},
      {"design_id", {"design"}},                     {"m", {"design"}},
      {"T_cap", {"design"}},                         {"CDa", {"design"}},
      {"job_id", {"design", "airspeed"}},
  };
  for (const char* group_name : {"static", "designs"}) {
    Handle group = open_group(h5.id(), group_name);
    for (const std::string& name : links_in_creation_order(group.id())) {
      SCOPED_TRACE(std::string(group_name) + "/" + name);
      Handle dataset = open_dataset(group.id(), name);
      if (name != "job_id") {  // texts have no units
        EXPECT_TRUE(has_attribute(dataset.id(), "units"));
      }
      EXPECT_TRUE(has_attribute(dataset.id(), "long_name"));
      if (is_dimension_scale(dataset.id())) {
        const std::vector<double> values = read_dataset<double>(dataset.id());
        for (std::size_t i = 1; i < values.size(); ++i) EXPECT_LT(values[i - 1], values[i]);
        continue;
      }
      const auto dims = expected_dims.find(name);
      ASSERT_NE(dims, expected_dims.end());
      ASSERT_EQ(dataset_dims(dataset.id()).size(), dims->second.size());
      for (unsigned axis = 0; axis < dims->second.size(); ++axis) {
        Handle scale = open_dataset(group.id(), dims->second[axis]);
        EXPECT_EQ(H5DSget_num_scales(dataset.id(), axis), 1);
        EXPECT_TRUE(is_scale_attached(dataset.id(), scale.id(), axis)) << "axis " << axis;
      }
    }
  }
  Handle designs = open_group(h5.id(), "designs");
  Handle cda = open_dataset(designs.id(), "CDa");
  EXPECT_EQ(read_string_attribute(cda.id(), "units"), "1");  // "-" spelled as UDUNITS
  Handle mass = open_dataset(designs.id(), "m");
  EXPECT_EQ(read_dataset<double>(mass.id()), (std::vector<double>{0.87, 1.1}));
  EXPECT_EQ(read_string_attribute(mass.id(), "units"), "kg");
}

TEST(SweepWriter, FinishesWithProvenanceAndCompleteRunStatus) {
  TempFile file;
  SweepWriter(file.path(), two_designs(), small_axes()).finish(run_info());
  Handle h5 = open_file(file.path());
  EXPECT_EQ(links_in_creation_order(h5.id()),
            (std::vector<std::string>{"provenance", "designs", "static"}));
  EXPECT_EQ(read_string_attribute(h5.id(), "Conventions"), "CF-1.8");
  EXPECT_EQ(read_string_attribute(h5.id(), "title"), "test sweep");
  EXPECT_EQ(read_string_attribute(h5.id(), "format_version"), "1.0");
  EXPECT_EQ(read_string_attribute(h5.id(), "created"), "2024-01-01T00:00:00Z");
  EXPECT_EQ(read_attribute<std::uint64_t>(h5.id(), "seed"), std::vector<std::uint64_t>{42});
  EXPECT_EQ(read_string_attribute(h5.id(), "run_status"), "complete");

  Handle provenance = open_group(h5.id(), "provenance");
  const auto text = [&](const char* name) {
    Handle dataset = open_dataset(provenance.id(), name);
    return read_string_dataset(dataset.id());
  };
  const auto number = [&](const std::string& name) {
    Handle dataset = open_dataset(provenance.id(), name);
    return read_dataset<double>(dataset.id()).at(0);
  };
  EXPECT_EQ(text("spec_json"), R"({"grid": "small"})");
  EXPECT_EQ(text("vehicle_json"), R"({"m": 0.87})");
  EXPECT_EQ(text("host"), "testhost");
  EXPECT_EQ(text("finished"), "2024-01-01T00:01:00Z");
  EXPECT_EQ(number("threads"), 2);
  EXPECT_EQ(number("ranks"), 1);
  EXPECT_EQ(number("wall_s"), 60.0);
  EXPECT_EQ(number("jobs_trimmed"), 10);
  EXPECT_EQ(number("jobs_no_trim"), 3);
}

TEST(SweepWriter, WritesEnvelopesAsRaggedArraysInDesignOrder) {
  TempFile file;
  DesignTable designs = two_designs();
  designs.count = 3;
  for (auto& column : designs.values) column.push_back(1.0);
  const StaticAxes axes = small_axes();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  {
    SweepWriter writer(file.path(), designs, axes);
    // Design 2 first, design 1 never: the file orders boundaries by design.
    // Pitch in degree, the unit of the StaticAxes grid the envelope was found on.
    writer.submit_envelope(2, Envelope{{nan, 5, 10, nan}, {nan, 15, 20, nan}, {0, 1, 1, 0},
                                       {5, 10}, {15, 20},
                                       {-60, -30, -60}, {5, 20, 5}, {3}, {0}});
    writer.submit_envelope(0, Envelope{{0, 0, 0, 0}, {25, 25, 25, 25}, {1, 1, 2, 1},
                                       {0, 0, 0, 12, 0}, {25, 25, 8, 25, 25},
                                       {-90, 0, -90, -45, -50, -45}, {0, 25, 0, 9, 10, 9}, {3, 3}, {0, 1}});
    // Intervals not matching their counts, rings not matching the boundary: refused.
    EXPECT_THROW(writer.submit_envelope(0, Envelope{{0, 0, 0, 0}, {1, 1, 1, 1}, {1, 1, 1, 1}, {0}, {1}, {}, {}, {}, {}}),
                 std::invalid_argument);
    EXPECT_THROW(writer.submit_envelope(1, Envelope{{0, 0, 0, 0}, {1, 1, 1, 1}, {0, 0, 0, 0}, {}, {}, {0, 1}, {0, 1}, {3}, {0}}),
                 std::invalid_argument);
    writer.finish(run_info());
  }
  Handle h5 = open_file(file.path());
  Handle group = open_group(h5.id(), "static");
  const auto read = [&](const char* name) {
    Handle dataset = open_dataset(group.id(), name);
    return read_dataset<double>(dataset.id());
  };
  EXPECT_EQ(read("boundary_row_size"), (std::vector<double>{6, 0, 3}));
  EXPECT_EQ(read("boundary_point"), (std::vector<double>{0, 1, 2, 3, 4, 5, 6, 7, 8}));
  EXPECT_EQ(read("boundary_pitch"), (std::vector<double>{-90, 0, -90, -45, -50, -45, -60, -30, -60}));
  EXPECT_EQ(read("boundary_airspeed"), (std::vector<double>{0, 25, 0, 9, 10, 9, 5, 20, 5}));
  EXPECT_EQ(read("boundary_ring_size"), (std::vector<double>{3, 3, 3}));
  EXPECT_EQ(read("boundary_ring_design"), (std::vector<double>{0, 0, 2}));
  EXPECT_EQ(read("boundary_ring_hole"), (std::vector<double>{0, 1, 0}));
  EXPECT_EQ(read("interval_lo"), (std::vector<double>{0, 0, 0, 12, 0, 5, 10}));
  EXPECT_EQ(read("interval_hi"), (std::vector<double>{25, 25, 8, 25, 25, 15, 20}));
  Handle counts = open_dataset(group.id(), "intervals");
  EXPECT_FALSE(has_attribute(counts.id(), "sample_dimension")) << "a contiguous ragged layout, not declared";

  const std::vector<double> v_min = read("v_min");
  const std::vector<double> intervals = read("intervals");
  ASSERT_EQ(v_min.size(), 12u);
  EXPECT_EQ(v_min[0], 0);
  for (std::size_t p = 0; p < 4; ++p) {
    EXPECT_TRUE(std::isnan(v_min[4 + p])) << "design 1 has no envelope";
    EXPECT_EQ(intervals[4 + p], 0);
  }
  EXPECT_EQ(v_min[9], 5);
  EXPECT_EQ(read("v_max")[10], 20);
  EXPECT_EQ(intervals[2], 2);
  // Not declared a CF ragged array: that would be a second featureType.
  Handle row_size = open_dataset(group.id(), "boundary_row_size");
  EXPECT_FALSE(has_attribute(row_size.id(), "sample_dimension"));
}

TEST(SweepWriter, DeclaresAnEmptyBoundaryDimensionWhenNoEnvelopeWasSubmitted) {
  TempFile file;
  SweepWriter(file.path(), two_designs(), small_axes()).finish(run_info());
  Handle h5 = open_file(file.path());
  Handle group = open_group(h5.id(), "static");
  Handle point = open_dataset(group.id(), "boundary_point");
  Handle pitch = open_dataset(group.id(), "boundary_pitch");
  EXPECT_EQ(dataset_dims(point.id()), std::vector<hsize_t>{0});
  EXPECT_EQ(dataset_dims(pitch.id()), std::vector<hsize_t>{0});
  EXPECT_TRUE(is_dimension_scale(point.id()));
  EXPECT_TRUE(is_scale_attached(pitch.id(), point.id(), 0));
}

TEST(SweepWriter, MarksTheFilePartialWhenDestroyedUnfinished) {
  TempFile file;
  {
    SweepWriter writer(file.path(), two_designs(), small_axes());
    writer.submit_static_column(0, 0, synthetic_column(0, 0, 4));
  }
  Handle h5 = open_file(file.path());
  EXPECT_EQ(read_string_attribute(h5.id(), "run_status"), "partial");
  Handle group = open_group(h5.id(), "static");
  Handle thrust = open_dataset(group.id(), "thrust");
  EXPECT_DOUBLE_EQ(read_dataset<double>(thrust.id())[0], synthetic_point(0, 0, 0).thrust);
}

// The job records are deflated chunk by chunk in parallel and stored as
// raw chunks: HDF5 must read back every byte, the partial last chunk
// included, and the dataset must say it is deflated.
TEST(SweepWriter, StoresJobRecordsOfManyChunksByteForByte) {
  TempFile file;
  RunInfo info = run_info();
  info.job_records.resize(3 * 256 * 1024 + 12345);
  std::uint32_t state = 7;
  for (auto& b : info.job_records) {
    state = state * 1664525u + 1013904223u;
    b = static_cast<std::uint8_t>((state >> 24) % 16);  // compressible, not constant
  }
  SweepWriter(file.path(), two_designs(), small_axes()).finish(info);
  EXPECT_EQ(read_job_records(file.path()), info.job_records);
  Handle h5 = open_file(file.path());
  Handle records = open_dataset(h5.id(), "provenance/job_records");
  Handle dcpl(H5Dget_create_plist(records.id()));
  EXPECT_GE(H5Pget_nfilters(dcpl.id()), 1);
  EXPECT_LT(H5Dget_storage_size(records.id()), info.job_records.size());
}

TEST(SweepWriter, MarksARunThatWasNotCompletePartial) {
  TempFile file;
  RunInfo info = run_info();
  info.complete = false;
  SweepWriter(file.path(), two_designs(), small_axes()).finish(info);
  Handle h5 = open_file(file.path());
  EXPECT_EQ(read_string_attribute(h5.id(), "run_status"), "partial");
}

TEST(SweepWriter, RethrowsWriterThreadErrorsFromSubmitAndFinish) {
  TempFile file;
  SweepWriter writer(file.path(), two_designs(), small_axes());
  // Fault injection: close the writer's datasets behind its back.
  std::vector<hid_t> ids(static_cast<std::size_t>(H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_DATASET)));
  H5Fget_obj_ids(H5F_OBJ_ALL, H5F_OBJ_DATASET, ids.size(), ids.data());
  for (hid_t id : ids) H5Dclose(id);

  // Columns reach the writer a block of airspeeds at a time: submit whole rows.
  bool submit_threw = false;
  for (int attempt = 0; attempt < 2000 && !submit_threw; ++attempt) {
    try {
      for (std::size_t a = 0; a < small_axes().airspeed_mps.size(); ++a)
        writer.submit_static_column(0, a, synthetic_column(0, a, small_axes().pitch_deg.size()));
    } catch (const Error&) {
      submit_threw = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  EXPECT_TRUE(submit_threw);
  EXPECT_THROW(writer.finish(run_info()), Error);
  EXPECT_THROW(writer.finish(run_info()), std::logic_error);

  Handle h5 = open_file(file.path());
  EXPECT_EQ(read_string_attribute(h5.id(), "run_status"), "partial");
}

TEST(SweepWriter, RejectsBadInputWithTheOffendingField) {
  TempFile file;
  const auto message_of = [&](const DesignTable& designs, const StaticAxes& axes) {
    try {
      SweepWriter writer(file.path(), designs, axes);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  StaticAxes unordered = small_axes();
  unordered.pitch_deg[2] = -70;
  EXPECT_NE(message_of(two_designs(), unordered).find("StaticAxes.pitch_deg[2]"), std::string::npos);
  DesignTable short_column = two_designs();
  short_column.values[1].pop_back();
  EXPECT_NE(message_of(short_column, small_axes()).find("DesignTable.values[1] (T_cap)"),
            std::string::npos);
  DesignTable clash = two_designs();
  clash.names[0] = "design_id";
  EXPECT_NE(message_of(clash, small_axes()).find("DesignTable.names[0]"), std::string::npos);

  SweepWriter writer(file.path(), two_designs(), small_axes());
  EXPECT_THROW(writer.submit_static_column(2, 0, synthetic_column(0, 0, 4)), std::invalid_argument);
  EXPECT_THROW(writer.submit_static_column(0, 6, synthetic_column(0, 0, 4)), std::invalid_argument);
  EXPECT_THROW(writer.submit_static_column(0, 0, synthetic_column(0, 0, 3)), std::invalid_argument);
  EXPECT_THROW(writer.submit_envelope(0, Envelope{}), std::invalid_argument);
  writer.finish(run_info());
  EXPECT_THROW(writer.submit_static_column(0, 0, synthetic_column(0, 0, 4)), std::logic_error);
}

}  // namespace
}  // namespace tailsweep::outputs
